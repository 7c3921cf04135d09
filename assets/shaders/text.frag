#version 330 core
// text.frag: text: the colour times the glyph atlas coverage
in vec2 vUv;
uniform sampler2D uAtlas;
uniform vec4 uColour;
out vec4 fragColour;
void main() {
  float coverage = texture(uAtlas, vUv).r;
  if (coverage <= 0.0) discard;
  fragColour = vec4(uColour.rgb, uColour.a * coverage);
}
