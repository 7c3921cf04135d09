#version 330 core
// model.frag: the model lit, coloured per vertex, textured (a picture) or in distortion colours (viridis).
// Variants (#defines the renderer puts after the version line; the defaults below otherwise):
//   COLOUR_MODE     0 material, 1 per-vertex colours, 2 the picture, 3 distortion colours
//   TEXTURE_ALPHA   1: distortion colours keep the picture's alpha (a picture's clipped outline)
//   LIT             1: shaded (3D), 0: flat colours (2D)
//   SCREEN_NORMALS  1: normals from the screen-space derivatives of the position (GPU deformation)
// Each variant does only its own work: a software rasteriser runs both sides of a branch on a
// uniform for every pixel.
#ifndef COLOUR_MODE
#define COLOUR_MODE 0
#endif
#ifndef TEXTURE_ALPHA
#define TEXTURE_ALPHA 0
#endif
#ifndef LIT
#define LIT 1
#endif
#ifndef SCREEN_NORMALS
#define SCREEN_NORMALS 0
#endif
#if LIT == 1
in vec3 vViewPosition;
#if SCREEN_NORMALS == 0
in vec3 vNormal;
#endif
#endif
#if COLOUR_MODE == 1
in vec3 vColour;
#endif
#if COLOUR_MODE == 2 || TEXTURE_ALPHA == 1
in vec2 vTexcoord;
#endif
#if COLOUR_MODE == 3
in float vMapT;
#endif
uniform vec3 uMaterial;
uniform vec3 uFillDirection;
uniform vec3 uMap[9];
uniform sampler2D uTexture;
out vec4 fragColour;
#if COLOUR_MODE == 3
vec3 colourMap(float t) {
  float x = clamp(t, 0.0, 1.0) * 8.0;
  int i = min(int(x), 7);
  return mix(uMap[i], uMap[i + 1], x - float(i));
}
#endif
void main() {
  vec4 base = vec4(uMaterial, 1.0);
#if COLOUR_MODE == 1
  base.rgb = vColour;
#elif COLOUR_MODE == 2
  base = texture(uTexture, vTexcoord);
#elif COLOUR_MODE == 3
  base.rgb = vMapT < 0.0 ? vec3(0.5) : colourMap(vMapT);
#if TEXTURE_ALPHA == 1
  base *= texture(uTexture, vTexcoord).a;
#endif
#endif
#if COLOUR_MODE == 2 || TEXTURE_ALPHA == 1
  if (base.a < 0.002) discard;
#endif
#if LIT == 1
#if SCREEN_NORMALS == 1
  vec3 n = cross(dFdx(vViewPosition), dFdy(vViewPosition));
#else
  vec3 n = vNormal;
#endif
  float len = length(n);
  n = len > 1e-30 ? n / len : vec3(0.0, 0.0, 1.0);
  vec3 toEye = normalize(-vViewPosition);
  if (dot(n, toEye) < 0.0) n = -n;
  float head = max(dot(n, toEye), 0.0);
  float fill = max(dot(n, uFillDirection), 0.0);
  float specular = pow(head, 40.0);
#if COLOUR_MODE == 3
  // Distortion colours keep closer to the legend (more ambient, a little less contrast), yet
  // shaded enough for the shape to read. Viridis' low end is dark, so the shape reads by a light
  // rim and highlight in white too.
  float rim = pow(1.0 - head, 3.0);
  base.rgb = base.rgb * (0.30 + 0.70 * head + 0.20 * fill) + vec3(0.10 * specular + 0.22 * rim) * base.a;
#else
  base.rgb = base.rgb * (0.26 + 0.62 * head + 0.24 * fill) + vec3(0.12 * specular) * base.a;
#endif
#endif
  fragColour = base;
}
