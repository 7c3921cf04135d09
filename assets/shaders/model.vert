#version 330 core
// model.vert: the model to eye space, with normals, colours, texture coordinates, distortion map value.
// Compiled once per variant (the renderer puts #defines after the version line, model.frag
// explains them): a variant passes on only what its fragments use, since on a software
// rasteriser every varying is interpolated for every pixel.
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
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;
layout(location = 3) in vec2 aTexcoord;
layout(location = 4) in float aDistortion;
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uLogMax;
#if LIT == 1
out vec3 vViewPosition;
#if SCREEN_NORMALS == 0
out vec3 vNormal;
#endif
#endif
#if COLOUR_MODE == 1
out vec3 vColour;
#endif
#if COLOUR_MODE == 2 || TEXTURE_ALPHA == 1
out vec2 vTexcoord;
#endif
#if COLOUR_MODE == 3
out float vMapT;
#endif
void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
#if LIT == 1
  vViewPosition = p.xyz;
#if SCREEN_NORMALS == 0
  vNormal = mat3(uView) * aNormal;
#endif
#endif
#if COLOUR_MODE == 1
  vColour = aColour;
#endif
#if COLOUR_MODE == 2 || TEXTURE_ALPHA == 1
  vTexcoord = aTexcoord;
#endif
#if COLOUR_MODE == 3
  vMapT = aDistortion < 0.0 ? -1.0 : log(max(aDistortion, 1.0)) / uLogMax;
#endif
  gl_Position = uProjection * p;
}
