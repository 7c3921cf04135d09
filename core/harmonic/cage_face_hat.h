// The hat functions of a cage face at a point: its barycentric coordinates on the face, clamped;
// and the grid that finds the faces near a point.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/geometry/cage.h"
#include "core/harmonic/box_grid.h"

namespace gc {

/// A bucket grid over the cage faces' bounding boxes, each padded by `pad`, so that a point
/// within `pad` of face j finds j among its candidates.
template <int D>
BoxGrid<D> cageFaceGrid(const Cage<D>& cage, double pad) {
  using Vec = typename Cage<D>::Vec;
  const std::size_t nf = cage.numFaces();
  std::vector<Vec> lo(nf), hi(nf);
  for (std::size_t j = 0; j < nf; ++j) {
    lo[j] = hi[j] = cage.vertices[std::size_t(cage.faces[j][0])];
    for (int k = 1; k < D; ++k) {
      lo[j] = glm::min(lo[j], cage.vertices[std::size_t(cage.faces[j][std::size_t(k)])]);
      hi[j] = glm::max(hi[j], cage.vertices[std::size_t(cage.faces[j][std::size_t(k)])]);
    }
    lo[j] -= Vec(pad);
    hi[j] += Vec(pad);
  }
  return BoxGrid<D>(lo, hi, 4.0);
}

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
