// The hat functions of a cage face at a point: its barycentric coordinates on the face, clamped.
#pragma once

#include <algorithm>
#include <cstddef>

#include "core/geometry/cage.h"

namespace gc {

/// Writes the D barycentric coordinates of p's projection onto face j (a 2D edge's (1 - t, t),
/// a 3D triangle's three), clamped to the face and summing to 1: the hat functions of the face's
/// vertices, in face-vertex order.
inline void cageFaceHat(const Cage2& cage, std::size_t j, const glm::dvec2& p, double* hat) {
  const glm::dvec2 a = cage.vertices[std::size_t(cage.faces[j][0])];
  const glm::dvec2 e = cage.vertices[std::size_t(cage.faces[j][1])] - a;
  const double len2 = glm::dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  hat[0] = 1.0 - t;
  hat[1] = t;
}

inline void cageFaceHat(const Cage3& cage, std::size_t j, const glm::dvec3& p, double* hat) {
  const auto& f = cage.faces[j];
  const glm::dvec3 a = cage.vertices[std::size_t(f[0])], b = cage.vertices[std::size_t(f[1])],
                   c = cage.vertices[std::size_t(f[2])];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (!(n2 > 0.0)) {
    hat[0] = 1.0;
    hat[1] = hat[2] = 0.0;
    return;
  }
  hat[1] = glm::dot(glm::cross(p - a, c - a), n) / n2;
  hat[2] = glm::dot(glm::cross(b - a, p - a), n) / n2;
  hat[0] = 1.0 - hat[1] - hat[2];
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) sum += (hat[k] = std::max(hat[k], 0.0));
  for (int k = 0; k < 3; ++k) hat[k] /= sum;
}

}  // namespace gc
