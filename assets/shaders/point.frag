#version 330 core
// point.frag: cage vertices as antialiased discs with an outline ring
uniform float uPointSize;
uniform float uOutlineWidth;
uniform vec4 uFill;
uniform vec4 uOutline;
out vec4 fragColour;
void main() {
  float r = length(gl_PointCoord - vec2(0.5)) * uPointSize;
  float radius = 0.5 * uPointSize - 0.5;
  float coverage = clamp(radius + 0.5 - r, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float ring = clamp(r - (radius - uOutlineWidth) + 0.5, 0.0, 1.0);
  vec4 c = mix(uFill, uOutline, ring);
  fragColour = vec4(c.rgb, c.a * coverage);
}
