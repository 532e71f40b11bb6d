// The ray marcher, function for function the twin of src/core/cpu/cpu_ray_marcher.cpp: change one,
// change the other (the GL tests compare their pictures). Needs ray_march_constants.glsl. Only
// the ways of skipping differ (leaps over cubes of empty bricks, MIP's stop at the volume's
// largest value): they change how many samples are taken, never what a sample gives.
// render::RayMarchProgram has a typed setter for each uniform below and in ray_setup.glsl; a
// uniform added here needs one there (tests/gl/ray_march_program_test.cpp checks).

uniform sampler3D volumeTexture;     // R8 or R16, linear, clamp to edge
uniform sampler1D transferTexture;   // 256 RGBA32F texels, linear, clamp to edge
uniform float valueScale;            // 255 or 65535: texture value to raw voxel value
uniform vec2 valueDomain;            // raw values of entry 0 and entry 255
uniform float mipStopValue;          // MIP ends once a sample reaches the volume's largest value
uniform vec3 extent;                 // the box's size in local space
uniform vec3 dims;                   // voxels per axis
uniform vec3 spacingInMinSpacings;   // spacing / smallest spacing
uniform float stepLocal;             // sample distance in local units
uniform float stepVoxels;            // sample distance in voxels of the smallest spacing
uniform float gradientStepVoxels;    // h of the central differences, voxels per axis
uniform vec4 phong;                  // ambient, diffuse, specular, shininess
uniform usampler3D occupancyTexture; // per brick: 0 where the transfer function shows something,
                                     // else how many bricks away the nearest such brick is
uniform sampler3D brickRangeTexture; // per brick: the smallest and largest raw value a sample
                                     // can read
uniform ivec3 brickCount;
uniform sampler3D gradientTexture;   // RGBA8 per voxel, core::GradientVolume's encoding
uniform float gradientScale;         // the volume's value range / the domain's
uniform vec3 cropLow;                // the crop box in local space (core::croppedBox)
uniform vec3 cropHigh;
uniform bool clipEnabled;
uniform vec4 clipPlane;              // keep normal . p >= distance: (normal, distance), local
uniform float isoValue;              // the isosurface's raw value
// core::GradientOpacity's factors, four to a vec4, and its lookup scale: the table position
// of a gradient (gradientAt's units) is its length times gradientOpacityEntries.
uniform vec4 gradientOpacityFactors[kGradientOpacityEntryCount / 4];
uniform float gradientOpacityEntries;

// Compile-time switches: render::VolumeRenderer builds one program per combination
// (render::RayMarchVariant), defining each VOXSCOPE_ macro. Not uniforms, because llvmpipe runs the straight-line code of an `if`
// for every pixel whichever way it goes: a uniform `shading` that is off still paid for six
// gradient fetches per sample (foot.raw, unshaded DVR: 2930 -> 700 CPU ms per frame).
const bool shading = VOXSCOPE_SHADING != 0;
const int mode = VOXSCOPE_MODE;  // kModeDvr, kModeMip, kModeMinip, kModeAverage, kModeIso
const int compositing = VOXSCOPE_COMPOSITING;  // kCompositingFrontToBack or ...BackToFront
const bool skipping = VOXSCOPE_SKIPPING != 0;  // leap over bricks that cannot change the picture
const bool gradientsPrecomputed = VOXSCOPE_PRECOMPUTED_GRADIENTS != 0;
const bool gradientOpacity = VOXSCOPE_GRADIENT_OPACITY != 0;  // DVR only

struct Ray {
    vec3 origin;
    vec3 direction;
};

// Slab test against the crop box, then the clip plane's half-space (core::cutSpan): entry and
// exit parameters, entry >= exit where nothing on the ray is rendered.
vec2 intersectBox(Ray ray) {
    vec3 inverse = 1.0 / ray.direction;
    vec3 t0 = (cropLow - ray.origin) * inverse;
    vec3 t1 = (cropHigh - ray.origin) * inverse;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    vec2 span = vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
    if (clipEnabled) {
        float along = dot(clipPlane.xyz, ray.direction);
        float margin = dot(clipPlane.xyz, ray.origin) - clipPlane.w;
        if (along > 0.0) {
            span.x = max(span.x, -margin / along);
        } else if (along < 0.0) {
            span.y = min(span.y, -margin / along);
        } else if (margin < 0.0) {
            span.y = span.x;  // parallel, on the cut side
        }
    }
    return span;
}

// Texture coordinate local / extent + 0.5 spans whole voxels: voxel i's centre is (i + 0.5) / X.
vec3 textureFromLocal(vec3 local) { return local / extent + 0.5; }

float sampleTexture(vec3 texel) { return texture(volumeTexture, texel).r * valueScale; }

float sampleVolume(vec3 local) { return sampleTexture(textureFromLocal(local)); }

// Entry position 0..255, then the half-texel mapping into [1/512, 1 - 1/512] for linear filtering.
vec4 classify(float value) {
    float position = (value - valueDomain.x) / (valueDomain.y - valueDomain.x) * kLastTransferEntry;
    position = clamp(position, 0.0, kLastTransferEntry);
    return texture(transferTexture, (position + 0.5) / kTransferEntries);
}

float correctOpacity(float alpha) { return 1.0 - pow(1.0 - alpha, stepVoxels); }

// core::decodeGradient: direction in rgb, square root of the length in a.
vec3 decodeGradient(vec4 texel) { return (texel.rgb * 2.0 - 1.0) * (texel.a * texel.a); }

vec3 gradientAt(vec3 local) {
    vec3 texel = textureFromLocal(local);
    if (gradientsPrecomputed) {
        return decodeGradient(texture(gradientTexture, texel)) * gradientScale;
    }
    float h = gradientStepVoxels;
    vec3 gradient;
    for (int axis = 0; axis < 3; ++axis) {
        vec3 offset = vec3(0.0);
        offset[axis] = h / dims[axis];
        float difference = sampleTexture(texel + offset) - sampleTexture(texel - offset);
        gradient[axis] = difference / (2.0 * h * spacingInMinSpacings[axis]);
    }
    return gradient / (valueDomain.y - valueDomain.x);
}

// Phong with a white headlight, two-sided.
vec3 shade(vec3 colour, vec3 gradient, vec3 rayDirection) {
    float len = length(gradient);
    if (len < kMinGradientLength) {
        return colour;
    }
    float cosine = abs(dot(gradient / len, -rayDirection));
    float highlight = pow(max(2.0 * cosine * cosine - 1.0, 0.0), phong.w);
    vec3 lit = colour * (phong.x + phong.y * cosine) + vec3(phong.z * highlight);
    return min(lit, vec3(1.0));
}

float gradientOpacityEntry(int index) { return gradientOpacityFactors[index / 4][index % 4]; }

// core::GradientOpacity::factorAtEntry: linear between entries, clamped at the ends.
float gradientOpacityFactor(vec3 gradient) {
    float position = clamp(length(gradient) * gradientOpacityEntries, 0.0,
                           kLastGradientOpacityEntry);
    int low = min(int(position), kGradientOpacityEntryCount - 2);
    float a = gradientOpacityEntry(low);
    return a + (position - float(low)) * (gradientOpacityEntry(low + 1) - a);
}

// Gradient opacity scales the per-voxel opacity before the step correction.
vec4 sampleColour(vec3 local, vec3 direction) {
    vec4 rgba = classify(sampleVolume(local));
    vec3 gradient = vec3(0.0);
    if (gradientOpacity && rgba.a > 0.0) {
        gradient = gradientAt(local);
        rgba.a *= gradientOpacityFactor(gradient);
    }
    float alpha = correctOpacity(rgba.a);
    if (alpha <= 0.0) {
        return vec4(0.0);
    }
    vec3 colour = rgba.rgb;
    if (shading) {
        colour = shade(colour, gradientOpacity ? gradient : gradientAt(local), direction);
    }
    return vec4(colour, alpha);
}

void compositeFrontToBack(inout vec4 accumulated, vec4 samp) {
    float weight = (1.0 - accumulated.a) * samp.a;
    accumulated += vec4(weight * samp.rgb, weight);
}

void compositeBackToFront(inout vec4 accumulated, vec4 samp) {
    accumulated = accumulated * (1.0 - samp.a) + vec4(samp.a * samp.rgb, samp.a);
}

int sampleCount(vec2 span) { return max(0, int(floor((span.y - span.x) / stepLocal + 0.5))); }

int firstSampleFrom(float t, vec2 span, float offset) {
    return int(ceil((t - span.x) / stepLocal - offset));
}

// Brick b spans texture coordinates [8b / X, (8b + 8) / X) (core::BrickGrid).
ivec3 brickAt(vec3 local) {
    ivec3 brick = ivec3(floor(textureFromLocal(local) * dims / kBrickVoxels));
    return clamp(brick, ivec3(0), brickCount - 1);
}

vec3 brickCorner(ivec3 brick) { return (vec3(brick) * kBrickVoxels / dims - 0.5) * extent; }

float brickExit(Ray ray, ivec3 brick) {
    vec3 t = (mix(brickCorner(brick), brickCorner(brick + 1), step(0.0, ray.direction)) -
              ray.origin) / ray.direction;
    return min(min(t.x, t.y), t.z);
}

// Where the ray leaves (or, going backwards, enters) the cube of bricks within `radius` of
// `brick` on each axis: all of them empty when radius is the brick's empty distance - 1.
float emptyCubeExit(Ray ray, ivec3 brick, int radius) {
    vec3 t = (mix(brickCorner(brick - radius), brickCorner(brick + radius + 1),
                  step(0.0, ray.direction)) - ray.origin) / ray.direction;
    return min(min(t.x, t.y), t.z);
}

float emptyCubeEntry(Ray ray, ivec3 brick, int radius) {
    vec3 t = (mix(brickCorner(brick + radius + 1), brickCorner(brick - radius),
                  step(0.0, ray.direction)) - ray.origin) / ray.direction;
    return max(max(t.x, t.y), t.z);
}

float brickEntry(Ray ray, ivec3 brick) {
    vec3 t = (mix(brickCorner(brick + 1), brickCorner(brick), step(0.0, ray.direction)) -
              ray.origin) / ray.direction;
    return max(max(t.x, t.y), t.z);
}

// The plain loops: the fastest where there is nothing to skip (llvmpipe pays for every
// instruction of the skipping loops on every sample).
vec4 marchDvrPlain(Ray ray, vec2 span, float offset) {
    int count = sampleCount(span);
    vec4 accumulated = vec4(0.0);
    if (compositing == kCompositingFrontToBack) {
        for (int k = 0; k < count && accumulated.a < kTerminationAlpha; ++k) {
            vec3 local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
            compositeFrontToBack(accumulated, sampleColour(local, ray.direction));
        }
    } else {
        for (int k = count - 1; k >= 0; --k) {
            vec3 local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
            compositeBackToFront(accumulated, sampleColour(local, ray.direction));
        }
    }
    return accumulated;
}

// The skipping loops walk the ray brick by brick: one brick-texture fetch per brick, then either
// a leap (DVR: out of the whole cube of empty bricks around it; MIP: to the brick's far side)
// or a plain inner loop over the samples inside it. A sample on a
// brick border may be taken with the brick before it; taking a sample is always exact, only
// leaping needs the brick's own verdict.
//
// Skipped samples lie inside bricks the transfer function makes transparent: opacity 0, so
// neither compositing order would have changed by them.
vec4 marchDvrSkipping(Ray ray, vec2 span, float offset) {
    int count = sampleCount(span);
    vec4 accumulated = vec4(0.0);
    if (compositing == kCompositingFrontToBack) {
        for (int k = 0; k < count && accumulated.a < kTerminationAlpha;) {
            vec3 local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
            ivec3 brick = brickAt(local);
            int emptyDistance = int(texelFetch(occupancyTexture, brick, 0).r);
            if (emptyDistance > 0) {
                float leap = emptyCubeExit(ray, brick, emptyDistance - 1);
                k = max(k + 1, firstSampleFrom(leap, span, offset));
                continue;
            }
            int beyond = min(count, max(k + 1, firstSampleFrom(brickExit(ray, brick), span, offset)));
            for (; k < beyond && accumulated.a < kTerminationAlpha; ++k) {
                local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
                compositeFrontToBack(accumulated, sampleColour(local, ray.direction));
            }
        }
    } else {
        for (int k = count - 1; k >= 0;) {
            vec3 local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
            ivec3 brick = brickAt(local);
            int emptyDistance = int(texelFetch(occupancyTexture, brick, 0).r);
            if (emptyDistance > 0) {
                float leap = emptyCubeEntry(ray, brick, emptyDistance - 1);
                k = min(k - 1, firstSampleFrom(leap, span, offset) - 1);
                continue;
            }
            int first = max(0, min(k, firstSampleFrom(brickEntry(ray, brick), span, offset)));
            for (; k >= first; --k) {
                local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
                compositeBackToFront(accumulated, sampleColour(local, ray.direction));
            }
        }
    }
    return accumulated;
}

// A brick whose largest value does not beat the maximum so far cannot change it. Ends early
// once the maximum reaches the volume's largest value, which nothing can beat (the CPU
// reference reads on to the end and finds the same maximum).
vec4 marchMip(Ray ray, vec2 span, float offset) {
    int count = sampleCount(span);
    if (count == 0) {
        return vec4(0.0);
    }
    float maximum = -1.0;
    if (!skipping) {
        for (int k = 0; k < count && maximum < mipStopValue; ++k) {
            float t = span.x + (float(k) + offset) * stepLocal;
            maximum = max(maximum, sampleVolume(ray.origin + t * ray.direction));
        }
    } else {
        for (int k = 0; k < count && maximum < mipStopValue;) {
            vec3 local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
            ivec3 brick = brickAt(local);
            int beyond = min(count, max(k + 1, firstSampleFrom(brickExit(ray, brick), span, offset)));
            if (texelFetch(brickRangeTexture, brick, 0).g <= maximum) {
                k = beyond;
                continue;
            }
            for (; k < beyond && maximum < mipStopValue; ++k) {
                local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
                maximum = max(maximum, sampleVolume(local));
            }
        }
    }
    vec4 rgba = classify(maximum);
    return vec4(rgba.rgb * rgba.a, rgba.a);
}

// The smallest value along the ray, then its colour, premultiplied. Every sample is read (no
// leaps: the bricks keep no smallest value), as in the CPU reference.
vec4 marchMinip(Ray ray, vec2 span, float offset) {
    int count = sampleCount(span);
    if (count == 0) {
        return vec4(0.0);
    }
    float minimum = 1e30;
    for (int k = 0; k < count; ++k) {
        float t = span.x + (float(k) + offset) * stepLocal;
        minimum = min(minimum, sampleVolume(ray.origin + t * ray.direction));
    }
    vec4 rgba = classify(minimum);
    return vec4(rgba.rgb * rgba.a, rgba.a);
}

// The mean of the ray's samples inside the volume (an X-ray-like picture), then its colour,
// premultiplied.
vec4 marchAverage(Ray ray, vec2 span, float offset) {
    int count = sampleCount(span);
    if (count == 0) {
        return vec4(0.0);
    }
    float sum = 0.0;
    for (int k = 0; k < count; ++k) {
        float t = span.x + (float(k) + offset) * stepLocal;
        sum += sampleVolume(ray.origin + t * ray.direction);
    }
    vec4 rgba = classify(sum / float(count));
    return vec4(rgba.rgb * rgba.a, rgba.a);
}

// core::crossesIso, isoFraction and brickHoldsIso.
bool crossesIso(float before, float after) { return (before >= isoValue) != (after >= isoValue); }

float isoFraction(float before, float after) { return (isoValue - before) / (after - before); }

bool brickHoldsIso(vec2 range) { return range.x < isoValue && range.y >= isoValue; }

float sampleAt(Ray ray, vec2 span, float offset, int k) {
    return sampleVolume(ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction);
}

// Whether the ray crosses the iso value, and the ray parameter t of the first crossing (the
// reference's isoCrossing). Skipping walks brick by brick: a brick that holds no crossing is leapt over
// after testing the step into it; the sample before a brick that holds one is read again.
bool isoCrossing(Ray ray, vec2 span, float offset, out float t) {
    int count = sampleCount(span);
    bool known = false;  // whether `previous` is sample k - 1's value
    float previous = 0.0;
    for (int k = 0; k < count;) {
        int beyond = count;
        if (skipping) {
            vec3 local = ray.origin + (span.x + (float(k) + offset) * stepLocal) * ray.direction;
            ivec3 brick = brickAt(local);
            beyond = min(count, max(k + 1, firstSampleFrom(brickExit(ray, brick), span, offset)));
            if (!brickHoldsIso(texelFetch(brickRangeTexture, brick, 0).rg)) {
                if (known) {
                    float value = sampleVolume(local);
                    if (crossesIso(previous, value)) {
                        t = span.x + (float(k - 1) + offset + isoFraction(previous, value)) *
                                         stepLocal;
                        return true;
                    }
                    known = false;
                }
                k = beyond;
                continue;
            }
            if (!known && k > 0) {
                previous = sampleAt(ray, span, offset, k - 1);
                known = true;
            }
        }
        for (; k < beyond; ++k) {
            float value = sampleAt(ray, span, offset, k);
            if (known && crossesIso(previous, value)) {
                t = span.x + (float(k - 1) + offset + isoFraction(previous, value)) * stepLocal;
                return true;
            }
            previous = value;
            known = true;
        }
    }
    t = 0.0;
    return false;
}

// Opaque, in the transfer function's colour at the iso value, shaded at the crossing.
vec4 marchIso(Ray ray, vec2 span, float offset) {
    float t;
    if (!isoCrossing(ray, span, offset, t)) {
        return vec4(0.0);
    }
    vec3 colour = classify(isoValue).rgb;
    if (shading) {
        colour = shade(colour, gradientAt(ray.origin + t * ray.direction), ray.direction);
    }
    return vec4(colour, 1.0);
}

vec4 march(Ray ray, vec2 span, float offset) {
    if (mode == kModeIso) {
        return marchIso(ray, span, offset);
    }
    if (mode == kModeMip) {
        return marchMip(ray, span, offset);
    }
    if (mode == kModeMinip) {
        return marchMinip(ray, span, offset);
    }
    if (mode == kModeAverage) {
        return marchAverage(ray, span, offset);
    }
    return skipping ? marchDvrSkipping(ray, span, offset) : marchDvrPlain(ray, span, offset);
}
