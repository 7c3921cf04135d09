#version 330 core
// gpu_deform.vert: GPU deformation (transform feedback): one model point = its coordinates times the cage coefficients
uniform samplerBuffer weights;  // numPoints x numCoefficients floats, row-major
uniform samplerBuffer cage;     // numCoefficients vec3: vertices, then s_j n_j (Green)
uniform int numCoefficients;
out vec3 deformed;
void main() {
  int base = gl_VertexID * numCoefficients;
  vec3 p = vec3(0.0);
  for (int c = 0; c < numCoefficients; ++c)
    p += texelFetch(weights, base + c).r * texelFetch(cage, c).xyz;
  deformed = p;
}
