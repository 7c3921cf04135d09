// Reference 3D Green Coordinates by direct numerical quadrature of the paper's integrals (eq. 8).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "core/cage.h"

namespace gc::test {

/// Gauss-Kronrod 7-15 on [-1, 1]: Kronrod nodes x >= 0 (x[7] = 0), Kronrod weights, and the Gauss
/// weights of the 7-point rule on the odd-indexed nodes 1, 3, 5, 7.
struct GaussKronrod15 {
  static constexpr double x[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                  0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                  0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                  0.207784955007898467600689403773245, 0.0};
  static constexpr double wk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                   0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                   0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                   0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  static constexpr double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                   0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
};

/// N integrands at once.
template <int N>
using QuadValue = std::array<double, N>;

/// Kronrod estimate and |Kronrod - Gauss| (max over components) of f on [a, b]; magnitude (optional):
/// the rule applied to |f|, max over components (the scale of the rounding noise).
template <int N>
QuadValue<N> gaussKronrod15(const std::function<QuadValue<N>(double)>& f, double a, double b, double* error,
                            double* magnitude = nullptr) {
  using R = GaussKronrod15;
  const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
  QuadValue<N> k{}, g{}, m{};
  for (int i = 0; i < 8; ++i) {
    const int nodes = i == 7 ? 1 : 2;
    for (int sgn = 0; sgn < nodes; ++sgn) {
      const QuadValue<N> v = f(c + (sgn ? -1.0 : 1.0) * hw * R::x[i]);
      for (int n = 0; n < N; ++n) {
        k[n] += R::wk[i] * v[n];
        m[n] += R::wk[i] * std::abs(v[n]);
        if (i % 2 == 1) g[n] += R::wg[i / 2] * v[n];
      }
    }
  }
  double err = 0.0, mag = 0.0;
  for (int n = 0; n < N; ++n) {
    k[n] *= hw;
    g[n] *= hw;
    err = std::max(err, std::abs(k[n] - g[n]));
    mag = std::max(mag, std::abs(hw) * m[n]);
  }
  *error = err;
  if (magnitude) *magnitude = mag;
  return k;
}

/// Adaptive bisection with the 7-15 rule until the error estimate on each piece is below
/// tol * (piece length) / (b0 - a0) or below 1e-12 of the piece's integral of |f| (the rounding floor), or
/// depth 50.
template <int N>
QuadValue<N> adaptiveGaussKronrod(const std::function<QuadValue<N>(double)>& f, double a, double b, double tol,
                                  int depth = 0) {
  double err = 0.0, size = 0.0;
  const QuadValue<N> whole = gaussKronrod15<N>(f, a, b, &err, &size);
  if (err <= tol || err <= 1e-12 * size || depth >= 50) return whole;
  const double m = 0.5 * (a + b);
  const QuadValue<N> left = adaptiveGaussKronrod<N>(f, a, m, 0.5 * tol, depth + 1);
  const QuadValue<N> right = adaptiveGaussKronrod<N>(f, m, b, 0.5 * tol, depth + 1);
  QuadValue<N> sum;
  for (int n = 0; n < N; ++n) sum[n] = left[n] + right[n];
  return sum;
}

/// For triangle (p0, p1, p2) with unit normal n and a point eta: returns
///   { int Gamma_0 n.(xi-eta)/r^3, int Gamma_1 n.(xi-eta)/r^3, int Gamma_2 n.(xi-eta)/r^3, int 1/r }
/// over the triangle (r = |xi - eta|, Gamma_k the barycentric coordinates). The triangle is split into
/// three signed sub-triangles with apex at the projection eta' of eta; each is mapped from the unit
/// square by xi = eta' + tau (x(s) - eta'), x(s) on the opposite edge (Duffy), the s integral is
/// adaptive Gauss-Kronrod, the tau integral composite Kronrod in u with tau = |h| sinh(u) / R, which
/// resolves the peak of width |h| at the apex. A height |h| <= planarTol is taken as 0 (the principal
/// value: the double layer of the own plane vanishes).
inline QuadValue<4> triangleIntegralsByQuadrature(const glm::dvec3& p0, const glm::dvec3& p1,
                                                  const glm::dvec3& p2, const glm::dvec3& eta,
                                                  double planarTol, double tol) {
  const glm::dvec3 cr = glm::cross(p1 - p0, p2 - p0);
  const double twoArea = glm::length(cr);
  const glm::dvec3 n = cr / twoArea;
  double h = glm::dot(n, p0 - eta);  // n.(xi - eta) for every xi in the plane
  if (std::abs(h) <= planarTol) h = 0.0;
  const glm::dvec3 foot = eta + h * n;
  const glm::dvec3 p[3] = {p0, p1, p2};
  auto bary = [&](const glm::dvec3& xi, int k) {
    return glm::dot(n, glm::cross(p[(k + 1) % 3] - xi, p[(k + 2) % 3] - xi)) / twoArea;
  };
  auto kernel = [&](const glm::dvec3& xi) {
    const glm::dvec3 w = xi - eta;
    const double r = std::sqrt(glm::dot(w, w));
    const double dl = h / (r * r * r);
    return QuadValue<4>{bary(xi, 0) * dl, bary(xi, 1) * dl, bary(xi, 2) * dl, 1.0 / r};
  };
  QuadValue<4> total{};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec3 a = p[e], b = p[(e + 1) % 3];
    const double signedTwoArea = glm::dot(n, glm::cross(a - foot, b - foot));
    if (signedTwoArea == 0.0) continue;
    const double rMax = std::max(glm::length(a - foot), glm::length(b - foot));
    const double uPanelsMax = h == 0.0 ? 0.0 : std::asinh(rMax / std::abs(h));
    auto inner = [&](double s) {
      const glm::dvec3 x = a + s * (b - a);
      const double len = glm::length(x - foot);
      QuadValue<4> acc{};
      auto addPanel = [&](auto&& g, double lo, double hi) {
        double err = 0.0;
        const QuadValue<4> v = gaussKronrod15<4>(g, lo, hi, &err);
        for (int k = 0; k < 4; ++k) acc[k] += v[k];
      };
      if (h == 0.0) {
        std::function<QuadValue<4>(double)> g = [&](double tau) {
          QuadValue<4> v = kernel(foot + tau * (x - foot));
          for (auto& c : v) c *= tau;
          return v;
        };
        addPanel(g, 0.0, 1.0);
      } else {
        const double ah = std::abs(h);
        const double uMax = std::asinh(len / ah);
        std::function<QuadValue<4>(double)> g = [&](double u) {
          const double tau = ah * std::sinh(u) / len, dTau = ah * std::cosh(u) / len;
          QuadValue<4> v = kernel(foot + tau * (x - foot));
          for (auto& c : v) c *= tau * dTau;
          return v;
        };
        // A panel count fixed per sub-triangle keeps the s integrand smooth.
        const int panels = std::max(1, int(std::ceil(uPanelsMax / 2.0)));
        for (int i = 0; i < panels; ++i) addPanel(g, uMax * i / panels, uMax * (i + 1) / panels);
      }
      for (auto& c : acc) c *= signedTwoArea;
      return acc;
    };
    std::function<QuadValue<4>(double)> outer = inner;
    // Split the edge at the foot of the perpendicular from eta', where the integrand peaks.
    const glm::dvec3 ed = b - a;
    const double s0 = glm::dot(foot - a, ed) / glm::dot(ed, ed);
    std::vector<double> cuts = {0.0};
    if (s0 > 1e-3 && s0 < 1.0 - 1e-3) cuts.push_back(s0);
    cuts.push_back(1.0);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const QuadValue<4> v = adaptiveGaussKronrod<4>(outer, cuts[i], cuts[i + 1], tol * (cuts[i + 1] - cuts[i]));
      for (int k = 0; k < 4; ++k) total[k] += v[k];
    }
  }
  return total;
}

/// Green Coordinates of eta by quadrature: phi_0..phi_{nv-1}, psi_0..psi_{nf-1} (nv + nf values),
/// phi_i = sum_t (1/4pi) int_t Gamma_i n.(xi-eta)/r^3, psi_j = (1/4pi) int_{t_j} 1/r. Points within
/// kOnCageRelativeTolerance * diameter of a face plane get that face's principal value.
inline std::vector<double> greenCoordinatesByQuadrature3D(const Cage3& cage, const glm::dvec3& eta,
                                                         double tol = 1e-13) {
  const double kPi = 3.14159265358979323846;
  const std::size_t nv = cage.numVertices();
  std::vector<double> coeffs(nv + cage.numFaces(), 0.0);
  const double planarTol = kOnCageRelativeTolerance * cageDiameter(cage);
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const auto& f = cage.faces[j];
    const QuadValue<4> v = triangleIntegralsByQuadrature(cage.vertices[f[0]], cage.vertices[f[1]],
                                                         cage.vertices[f[2]], eta, planarTol, tol);
    for (int k = 0; k < 3; ++k) coeffs[f[k]] += v[k] / (4 * kPi);
    coeffs[nv + j] = v[3] / (4 * kPi);
  }
  return coeffs;
}

}  // namespace gc::test
