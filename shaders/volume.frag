#version 330 core
#include "ray_march_constants.glsl"
#include "jitter_fraction.glsl"
#include "ray_march.glsl"
#include "ray_setup.glsl"

// The fragment pipeline: the box's faces are rasterised and each fragment marches its pixel.

out vec4 fragColour;            // premultiplied; blended with ONE, ONE_MINUS_SRC_ALPHA

void main() {
    if (!marchPixel(gl_FragCoord.xy, fragColour)) {
        discard;
    }
}
