#version 330 core
// The volume node's box, [-extent / 2, extent / 2] in local space; the fragment shader makes
// each pixel's ray itself, so this only has to cover the pixels the box covers.
layout(location = 0) in vec3 positionLocal;
uniform mat4 clipFromLocal;

void main() { gl_Position = clipFromLocal * vec4(positionLocal, 1.0); }
