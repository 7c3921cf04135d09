#version 330 core
// line.geom: cage edges: each segment widened to an antialiased quad of constant pixel width
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 uViewportSize;
uniform float uHalfWidth;
out float gDistance;
void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;
  vec2 s0 = p0.xy / p0.w * 0.5 * uViewportSize;
  vec2 s1 = p1.xy / p1.w * 0.5 * uViewportSize;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x);
  float h = uHalfWidth + 1.0;
  vec2 toNdc = 2.0 / uViewportSize;
  vec2 a = (-dir * uHalfWidth + side * h) * toNdc;
  vec2 b = (-dir * uHalfWidth - side * h) * toNdc;
  vec2 c = (dir * uHalfWidth + side * h) * toNdc;
  vec2 e = (dir * uHalfWidth - side * h) * toNdc;
  gl_Position = vec4(p0.xy + a * p0.w, p0.zw); gDistance = h; EmitVertex();
  gl_Position = vec4(p0.xy + b * p0.w, p0.zw); gDistance = -h; EmitVertex();
  gl_Position = vec4(p1.xy + c * p1.w, p1.zw); gDistance = h; EmitVertex();
  gl_Position = vec4(p1.xy + e * p1.w, p1.zw); gDistance = -h; EmitVertex();
  EndPrimitive();
}
