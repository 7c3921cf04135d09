#version 330 core
// point.vert: cage vertices: positions to clip space, point size in pixels
layout(location = 0) in vec3 aPosition;
uniform mat4 uMatrix;
uniform float uPointSize;
void main() {
  gl_Position = uMatrix * vec4(aPosition, 1.0);
  gl_PointSize = uPointSize;
}
