#version 330 core
// The new frame's pixel, to be blended into the running average with weight 1 / (frames + 1)
// (render/frame_average.cpp sets the blend constant).
uniform sampler2D frame;
out vec4 colour;

void main() { colour = texelFetch(frame, ivec2(gl_FragCoord.xy), 0); }
