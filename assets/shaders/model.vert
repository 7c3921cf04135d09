#version 330 core
// model.vert: the model to eye space, with normals, colours, texture coordinates, distortion map value
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;
layout(location = 3) in vec2 aTexcoord;
layout(location = 4) in float aDistortion;
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uLogMax;
out vec3 vViewPosition;
out vec3 vNormal;
out vec3 vColour;
out vec2 vTexcoord;
out float vMapT;
void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  vViewPosition = p.xyz;
  vNormal = mat3(uView) * aNormal;
  vColour = aColour;
  vTexcoord = aTexcoord;
  vMapT = aDistortion < 0.0 ? -1.0 : log(max(aDistortion, 1.0)) / uLogMax;
  gl_Position = uProjection * p;
}
