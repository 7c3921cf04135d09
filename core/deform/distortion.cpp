// Singular values of 2x2 and 3x3 Jacobians.
#include "core/deform/distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gc {

glm::dvec2 singularValues(const glm::dmat2& J) {
  // glm is column-major: J[col][row]. Rows: [[a, b], [c, d]].
  const double a = J[0][0], b = J[1][0], c = J[0][1], d = J[1][1];
  const double q = std::hypot(0.5 * (a + d), 0.5 * (c - b));
  const double r = std::hypot(0.5 * (a - d), 0.5 * (c + b));
  return {q + r, std::abs(q - r)};
}

glm::dvec3 singularValues(const glm::dmat3& J) {
  // One-sided Jacobi: rotate column pairs of A = J until they are orthogonal; the column norms are
  // then the singular values.
  glm::dvec3 col[3] = {J[0], J[1], J[2]};
  for (int sweep = 0; sweep < 30; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double alpha = glm::dot(col[p], col[p]), beta = glm::dot(col[q], col[q]);
        const double gamma = glm::dot(col[p], col[q]);
        if (gamma == 0.0) continue;
        off = std::max(off, std::abs(gamma) / std::sqrt(alpha * beta));
        const double zeta = (beta - alpha) / (2.0 * gamma);
        const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
        const double cs = 1.0 / std::sqrt(1.0 + t * t), sn = cs * t;
        const glm::dvec3 cp = col[p], cq = col[q];
        col[p] = cs * cp - sn * cq;
        col[q] = sn * cp + cs * cq;
      }
    if (!(off > 1e-15)) break;
  }
  double s[3] = {glm::length(col[0]), glm::length(col[1]), glm::length(col[2])};
  std::sort(s, s + 3, [](double x, double y) { return x > y; });
  return {s[0], s[1], s[2]};
}

namespace {
template <typename V>
double ratio(const V& s) {
  const double smin = s[V::length() - 1];
  if (!(smin > 0.0)) return std::numeric_limits<double>::infinity();
  return s[0] / smin;
}
}  // namespace

double distortionRatio(const glm::dmat2& J) { return ratio(singularValues(J)); }
double distortionRatio(const glm::dmat3& J) { return ratio(singularValues(J)); }

double conformalityResidual(const glm::dmat2& J) {
  const double a = J[0][0], b = J[1][0], c = J[0][1], d = J[1][1];
  const double norm = std::sqrt(a * a + b * b + c * c + d * d);
  if (!(norm > 0.0)) return 0.0;
  return (std::abs(a - d) + std::abs(b + c)) / norm;
}

}  // namespace gc
