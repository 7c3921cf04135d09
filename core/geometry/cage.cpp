// Face geometry of 2D and 3D cages.
#include "core/geometry/cage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gc {

glm::dvec2 faceNormalScaled(const Cage2& cage, std::size_t j) {
  const auto& f = cage.faces[j];
  const glm::dvec2 e = cage.vertices[f[1]] - cage.vertices[f[0]];
  return {e.y, -e.x};
}

glm::dvec3 faceNormalScaled(const Cage3& cage, std::size_t j) {
  const auto& f = cage.faces[j];
  const glm::dvec3& a = cage.vertices[f[0]];
  return glm::cross(cage.vertices[f[1]] - a, cage.vertices[f[2]] - a);
}

template <int D>
typename Cage<D>::Vec faceNormal(const Cage<D>& cage, std::size_t j) {
  const typename Cage<D>::Vec n = faceNormalScaled(cage, j);
  const double len = glm::length(n);
  if (!(len > 0.0)) return typename Cage<D>::Vec(0.0);
  return n / len;
}

template <int D>
double faceMeasure(const Cage<D>& cage, std::size_t j) {
  const double len = glm::length(faceNormalScaled(cage, j));
  return D == 2 ? len : 0.5 * len;
}

template <int D>
double cageDiameter(const Cage<D>& cage) {
  if (cage.vertices.empty()) return 0.0;
  typename Cage<D>::Vec lo = cage.vertices[0], hi = cage.vertices[0];
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  return glm::length(hi - lo);
}

template <int D>
typename Cage<D>::Vec cageCenter(const Cage<D>& cage) {
  if (cage.vertices.empty()) return typename Cage<D>::Vec(0.0);
  typename Cage<D>::Vec lo = cage.vertices[0], hi = cage.vertices[0];
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  return 0.5 * (lo + hi);
}

template glm::dvec2 faceNormal<2>(const Cage2&, std::size_t);
template glm::dvec3 faceNormal<3>(const Cage3&, std::size_t);
template double faceMeasure<2>(const Cage2&, std::size_t);
template double faceMeasure<3>(const Cage3&, std::size_t);
template double cageDiameter<2>(const Cage2&);
template double cageDiameter<3>(const Cage3&);
template glm::dvec2 cageCenter<2>(const Cage2&);
template glm::dvec3 cageCenter<3>(const Cage3&);

}  // namespace gc
