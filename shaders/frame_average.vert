#version 330 core
// One triangle over the whole target (vertex ids 0, 1, 2, no vertex buffer): the frame-average
// pass covers every pixel once.
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
