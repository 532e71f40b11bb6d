// The ray through one window pixel, shared by the fragment pipeline (volume.frag) and the
// compute pipeline (volume.comp) so both march exactly the same rays. Needs ray_march.glsl and
// jitter_fraction.glsl.
//
// One ray per pixel, made by unprojecting the pixel centre on the near and far planes (as
// rayThroughPixel does on the CPU), so perspective, orthographic, any node transform and a
// camera inside the box all work the same way.
uniform mat4 worldFromClip;
uniform mat4 localFromWorld;
uniform vec4 viewport;          // x, y, width, height in window pixels
uniform bool jitter;
uniform uint jitterFrame;        // which frame of an accumulation
uniform bool hasSceneDepth;
uniform sampler2D sceneDepth;   // window-sized depth of the opaque scene, when hasSceneDepth

vec3 unproject(vec2 ndc, float depth) {
    vec4 point = worldFromClip * vec4(ndc, depth, 1.0);
    return point.xyz / point.w;
}

// The premultiplied colour the volume gives the window pixel whose centre is windowCentre
// (gl_FragCoord.xy in a fragment shader); false where the ray misses the volume.
bool marchPixel(vec2 windowCentre, out vec4 colour) {
    colour = vec4(0.0);
    vec2 pixel = windowCentre - viewport.xy;  // pixel centres at .5
    vec2 ndc = 2.0 * pixel / viewport.zw - 1.0;
    vec3 nearWorld = unproject(ndc, -1.0);
    vec3 farWorld = unproject(ndc, 1.0);
    vec3 directionWorld = normalize(farWorld - nearWorld);

    Ray ray;
    ray.origin = (localFromWorld * vec4(nearWorld, 1.0)).xyz;
    ray.direction = normalize(mat3(localFromWorld) * directionWorld);
    vec2 span = intersectBox(ray);
    span.x = max(span.x, 0.0);  // a camera inside the box starts at the near plane

    if (hasSceneDepth) {
        // Opaque geometry ends the ray where it lies: the world point at the stored depth,
        // measured along the ray in local units.
        float depth = texelFetch(sceneDepth, ivec2(windowCentre), 0).r;
        vec3 surfaceLocal = (localFromWorld * vec4(unproject(ndc, 2.0 * depth - 1.0), 1.0)).xyz;
        span.y = min(span.y, dot(surfaceLocal - ray.origin, ray.direction));
    }
    if (span.x >= span.y) {
        return false;
    }
    uint column = uint(pixel.x);
    uint row = uint(viewport.w) - 1u - uint(pixel.y);  // the CPU counts rows from the top
    float offset = jitter ? jitterFraction(column, row, jitterFrame) : 0.5;
    colour = march(ray, span, offset);
    return true;
}
