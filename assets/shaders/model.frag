#version 330 core
// model.frag: the model lit, coloured per vertex, textured (a picture) or in distortion colours (viridis)
in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vColour;
in vec2 vTexcoord;
in float vMapT;
uniform int uColourMode;
uniform int uTextureAlpha;
uniform int uLit;
uniform int uScreenNormals;
uniform vec3 uMaterial;
uniform vec3 uFillDirection;
uniform vec3 uMap[9];
uniform sampler2D uTexture;
out vec4 fragColour;
vec3 colourMap(float t) {
  float x = clamp(t, 0.0, 1.0) * 8.0;
  int i = min(int(x), 7);
  return mix(uMap[i], uMap[i + 1], x - float(i));
}
void main() {
  vec4 base = vec4(uMaterial, 1.0);
  if (uColourMode == 1) {
    base.rgb = vColour;
  } else if (uColourMode == 2) {
    base = texture(uTexture, vTexcoord);
  } else if (uColourMode == 3) {
    base.rgb = vMapT < 0.0 ? vec3(0.5) : colourMap(vMapT);
    if (uTextureAlpha == 1) base *= texture(uTexture, vTexcoord).a;
  }
  if (base.a < 0.002) discard;
  if (uLit == 1) {
    vec3 n = uScreenNormals == 1 ? cross(dFdx(vViewPosition), dFdy(vViewPosition)) : vNormal;
    float len = length(n);
    n = len > 1e-30 ? n / len : vec3(0.0, 0.0, 1.0);
    vec3 toEye = normalize(-vViewPosition);
    if (dot(n, toEye) < 0.0) n = -n;
    float head = max(dot(n, toEye), 0.0);
    float fill = max(dot(n, uFillDirection), 0.0);
    float specular = pow(head, 40.0);
    // Distortion colours keep closer to the legend (more ambient, a little less contrast), yet
    // shaded enough for the shape to read.
    if (uColourMode == 3) {
      // Viridis' low end is dark, so the shape reads by a light rim and highlight in white too.
      float rim = pow(1.0 - head, 3.0);
      base.rgb = base.rgb * (0.30 + 0.70 * head + 0.20 * fill) +
                 vec3(0.10 * specular + 0.22 * rim) * base.a;
    }
    else
      base.rgb = base.rgb * (0.26 + 0.62 * head + 0.24 * fill) + vec3(0.12 * specular) * base.a;
  }
  fragColour = base;
}
