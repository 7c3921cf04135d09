// Stretch factors of deformed cage faces.
#include "core/deform/stretch_factors.h"

#include <cmath>

namespace gc {

double stretchFactor(const Cage2& rest, const Cage2& deformed, std::size_t j) {
  return faceMeasure(deformed, j) / faceMeasure(rest, j);
}

double stretchFactor(const Cage3& rest, const Cage3& deformed, std::size_t j) {
  const auto& f = rest.faces[j];
  const glm::dvec3 u = rest.vertices[f[1]] - rest.vertices[f[0]];
  const glm::dvec3 v = rest.vertices[f[2]] - rest.vertices[f[0]];
  const glm::dvec3 up = deformed.vertices[f[1]] - deformed.vertices[f[0]];
  const glm::dvec3 vp = deformed.vertices[f[2]] - deformed.vertices[f[0]];
  const double q = glm::dot(up, up) * glm::dot(v, v) - 2.0 * glm::dot(up, vp) * glm::dot(u, v) +
                   glm::dot(vp, vp) * glm::dot(u, u);
  return std::sqrt(std::max(0.0, q)) / (std::sqrt(8.0) * faceMeasure(rest, j));
}

template <int D>
std::vector<double> blendedStretchFactors(const Cage<D>& rest, const Cage<D>& deformed, double t) {
  std::vector<double> s(rest.numFaces());
  for (std::size_t j = 0; j < s.size(); ++j) s[j] = t * stretchFactor(rest, deformed, j) + (1.0 - t);
  return s;
}

template std::vector<double> blendedStretchFactors<2>(const Cage2&, const Cage2&, double);
template std::vector<double> blendedStretchFactors<3>(const Cage3&, const Cage3&, double);

}  // namespace gc
