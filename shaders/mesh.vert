#version 330 core
// A primitive's mesh; lighting happens in view space, where the headlight sits at the eye.
layout(location = 0) in vec3 positionLocal;
layout(location = 1) in vec3 normalLocal;
uniform mat4 clipFromLocal;
uniform mat4 viewFromLocal;
uniform mat3 normalViewFromLocal;  // inverse transpose of viewFromLocal's upper 3x3
out vec3 positionView;
out vec3 normalView;

void main() {
    positionView = (viewFromLocal * vec4(positionLocal, 1.0)).xyz;
    normalView = normalViewFromLocal * normalLocal;
    gl_Position = clipFromLocal * vec4(positionLocal, 1.0);
}
