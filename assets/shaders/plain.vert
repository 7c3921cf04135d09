#version 330 core
// plain.vert: positions only, to clip space (the plain draw that frame times are measured against)
layout(location = 0) in vec3 aPosition;
uniform mat4 uMatrix;
void main() { gl_Position = uMatrix * vec4(aPosition, 1.0); }
