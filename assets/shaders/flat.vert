#version 330 core
// flat.vert: flat-coloured triangles in pixel space (legend, histogram, labels, overlays)
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColour;
uniform mat4 uMatrix;
uniform vec4 uTint;
out vec4 vColour;
void main() {
  vColour = aColour * uTint;
  gl_Position = uMatrix * vec4(aPosition, 1.0);
}
