// Independent reference for 2D Green Coordinates: graded Gauss-Legendre quadrature.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry/cage.h"

namespace gc::test {

namespace quadrature2d {

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton iteration on the Legendre recurrence).
struct GaussLegendreRule {
  std::vector<double> nodes, weights;
};

inline GaussLegendreRule gaussLegendre(int n) {
  const double kPi = 3.14159265358979323846;
  GaussLegendreRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1, p1 = x;  // P_0, P_1
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);  // P_n'(x)
      const double step = p1 / dp;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2 / ((1 - x * x) * dp * dp);
  }
  return rule;
}

}  // namespace quadrature2d

/// phi_0..phi_{nv-1}, psi_0..psi_{nf-1} at eta, by integrating
///   phi_i = sum_edges int Gamma_i dG/dn ds,  psi_j = -int_{t_j} G ds,  G = log r / (2 pi)
/// with a Gauss-Legendre rule on sub-intervals graded geometrically (ratio 2) toward the foot point
/// of eta on each edge, so near-singular integrands (eta close to an edge) are resolved. An edge
/// within onEdgeRelative of its length from eta contributes no double layer (principal value).
inline std::vector<double> greenByQuadrature2D(const Cage2& cage, const glm::dvec2& eta,
                                               int order = 20, double onEdgeRelative = 1e-13) {
  const double kPi = 3.14159265358979323846;
  static const quadrature2d::GaussLegendreRule rule = quadrature2d::gaussLegendre(20);
  const quadrature2d::GaussLegendreRule local =
      order == 20 ? rule : quadrature2d::gaussLegendre(order);
  const std::size_t nv = cage.numVertices();
  std::vector<double> out(nv + cage.numFaces(), 0.0);
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const int ia = cage.faces[j][0], ib = cage.faces[j][1];
    const glm::dvec2 va = cage.vertices[ia], vb = cage.vertices[ib];
    const double len = glm::length(vb - va);
    if (!(len > 0)) continue;
    const glm::dvec2 t = (vb - va) / len, n(t.y, -t.x);
    // Parametrise from the end point nearer to eta's projection, xi = base + tau dir, so that the
    // position of the near singularity relative to the edge is as accurate as base - eta.
    const bool fromA = glm::dot(eta - va, t) <= 0.5 * len;
    const glm::dvec2 base = fromA ? va : vb, dir = fromA ? t : -t, q = base - eta;
    const double along = -glm::dot(q, dir), foot = std::clamp(along, 0.0, len);
    const double d = glm::dot(q, n);  // signed distance, > 0 on the inner side
    const double dist = std::sqrt(d * d + (foot - along) * (foot - along));
    const double kernelD = dist <= onEdgeRelative * len ? 0.0 : d;  // principal value on the edge
    // Break points as offsets from the foot point: 0, then +- h 2^k, clipped to the edge.
    std::vector<double> cuts = {-foot, 0.0, len - foot};
    const double h0 = std::max(dist, 1e-22 * len) / 2;
    for (double h = h0; h < len; h *= 2) {
      if (h < len - foot) cuts.push_back(h);
      if (h < foot) cuts.push_back(-h);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double mid = 0.5 * (cuts[k] + cuts[k + 1]), half = 0.5 * (cuts[k + 1] - cuts[k]);
      if (!(half > 0)) continue;
      for (std::size_t i = 0; i < local.nodes.size(); ++i) {
        const double sigma = mid + half * local.nodes[i], w = half * local.weights[i];
        const double tau = foot + sigma, s = fromA ? tau : len - tau;  // s: arc length from va
        const double tangential = (foot - along) + sigma;              // (xi - eta) . dir
        const double r2 = tangential * tangential + d * d;
        const double kernel = kernelD / (2 * kPi * r2);  // dG/dn = (xi - eta).n / (2 pi r^2)
        out[ia] += w * (1 - s / len) * kernel;
        out[ib] += w * (s / len) * kernel;
        out[nv + j] -= w * std::log(r2) / (4 * kPi);
      }
    }
  }
  return out;
}

}  // namespace gc::test
