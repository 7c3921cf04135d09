#version 330 core
// text.vert: text: glyph quads in pixel space
layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec2 aUv;
uniform vec2 uFrameSize;
out vec2 vUv;
void main() {
  vUv = aUv;
  gl_Position = vec4(aPixel.x / uFrameSize.x * 2.0 - 1.0, 1.0 - aPixel.y / uFrameSize.y * 2.0, 0.0, 1.0);
}
