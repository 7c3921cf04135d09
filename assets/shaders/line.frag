#version 330 core
// line.frag: cage edges: colour times edge coverage
in float gDistance;
uniform float uHalfWidth;
uniform vec4 uColour;
out vec4 fragColour;
void main() {
  float coverage = clamp(uHalfWidth + 0.5 - abs(gDistance), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  fragColour = vec4(uColour.rgb, uColour.a * coverage);
}
