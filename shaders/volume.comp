#version 430 core
#include "ray_march_constants.glsl"
#include "jitter_fraction.glsl"
#include "ray_march.glsl"
#include "ray_setup.glsl"

// The compute pipeline: one invocation per pixel of the viewport, blending like the fragment
// pipeline's ONE, ONE_MINUS_SRC_ALPHA into the target image. On GPUs with few fragment units
// (data-centre parts) this reaches all the shader cores.

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba8) uniform image2D target;  // on image unit kTargetImageUnit

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(viewport.zw)))) {
        return;
    }
    ivec2 window = ivec2(viewport.xy) + pixel;
    vec4 colour;
    if (!marchPixel(vec2(window) + 0.5, colour)) {
        return;
    }
    vec4 below = imageLoad(target, window);
    imageStore(target, window, colour + (1.0 - colour.a) * below);
}
