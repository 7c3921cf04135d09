// Reference 3D Green Coordinates by direct numerical quadrature of the paper's integrals (eq. 8).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/geometry/cage.h"

namespace gc::test {

/// Gauss-Kronrod 7-15 on [-1, 1]: Kronrod nodes x >= 0 (x[7] = 0), Kronrod weights, and the Gauss
/// weights of the 7-point rule on the odd-indexed nodes 1, 3, 5, 7.
struct GaussKronrod15 {
  static constexpr long double x[8] = {
      0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
      0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
      0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
      0.207784955007898467600689403773245L, 0.0L};
  static constexpr long double wk[8] = {
      0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
      0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
      0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
      0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
  static constexpr long double wg[4] = {
      0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
      0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};
};

/// N integrands at once, in precision Real (double or long double).
template <int N, class Real = double>
using QuadValue = std::array<Real, N>;

template <int N, class Real>
using QuadIntegrand = std::function<QuadValue<N, Real>(Real)>;

/// Kronrod estimate of the integral of f on [a, b]; error: |Kronrod - Gauss| (max over components);
/// magnitude (optional): the rule applied to |f|, max over components (the scale of rounding noise).
template <int N, class Real>
QuadValue<N, Real> gaussKronrod15(const QuadIntegrand<N, Real>& f, Real a, Real b, Real* error,
                                  Real* magnitude = nullptr) {
  using R = GaussKronrod15;
  const Real c = (a + b) / 2, hw = (b - a) / 2;
  QuadValue<N, Real> k{}, g{}, m{};
  for (int i = 0; i < 8; ++i) {
    const int nodes = i == 7 ? 1 : 2;
    for (int side = 0; side < nodes; ++side) {
      const QuadValue<N, Real> v = f(c + (side ? -1 : 1) * hw * Real(R::x[i]));
      for (int n = 0; n < N; ++n) {
        k[n] += Real(R::wk[i]) * v[n];
        m[n] += Real(R::wk[i]) * std::abs(v[n]);
        if (i % 2 == 1) g[n] += Real(R::wg[i / 2]) * v[n];
      }
    }
  }
  Real err = 0, mag = 0;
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

/// Adaptive bisection with the 7-15 rule until the error estimate on each piece is below its share
/// of tol (proportional to its length), or below `floor` times the piece's integral of |f| (the
/// rounding noise of the integrand), or at depth 50, or once `budget` rule applications are spent.
template <int N, class Real>
QuadValue<N, Real> adaptiveGaussKronrod(const QuadIntegrand<N, Real>& f, Real a, Real b, Real tol, Real floor,
                                        long& budget, int depth = 0) {
  Real err = 0, size = 0;
  const QuadValue<N, Real> whole = gaussKronrod15<N, Real>(f, a, b, &err, &size);
  --budget;
  if (err <= tol || err <= floor * size || depth >= 50 || budget <= 0) return whole;
  const Real m = (a + b) / 2;
  const QuadValue<N, Real> left = adaptiveGaussKronrod<N, Real>(f, a, m, tol / 2, floor, budget, depth + 1);
  const QuadValue<N, Real> right = adaptiveGaussKronrod<N, Real>(f, m, b, tol / 2, floor, budget, depth + 1);
  QuadValue<N, Real> sum;
  for (int n = 0; n < N; ++n) sum[n] = left[n] + right[n];
  return sum;
}

/// For the triangle (p0, p1, p2) (unit normal n = normalize((p1 - p0) x (p2 - p0))) and a point eta,
///   { int Gamma_0 n.(xi-eta)/r^3, int Gamma_1 n.(xi-eta)/r^3, int Gamma_2 n.(xi-eta)/r^3, int 1/r }
/// over the triangle (r = |xi - eta|, Gamma_k the barycentric coordinates), by quadrature alone. The
/// triangle is split into three signed sub-triangles with apex at the projection eta' of eta; each
/// is the image of the unit square under xi = eta' + tau (x(s) - eta'), x(s) on the opposite edge
/// (a Duffy map); the s integral is adaptive Gauss-Kronrod in s - s0, split at the foot s0 of the
/// perpendicular;
/// the tau integral is composite Kronrod in u, tau = |h| sinh(u) / |x - eta'|, which resolves the
/// peak of width |h| at the apex. A height |h| <= planarTol counts as 0: the principal value (the
/// double layer of the own plane vanishes).
template <class Real = double>
QuadValue<4, Real> triangleIntegralsByQuadrature(const glm::dvec3& q0, const glm::dvec3& q1, const glm::dvec3& q2,
                                                 const glm::dvec3& etaIn, double planarTol, double tol) {
  using V = glm::vec<3, Real, glm::defaultp>;
  const V p[3] = {V(q0), V(q1), V(q2)};
  const V eta(etaIn);
  const V cr = glm::cross(p[1] - p[0], p[2] - p[0]);
  const Real twoArea = glm::length(cr);
  const V n = cr / twoArea;
  Real h = glm::dot(n, p[0] - eta);  // n.(xi - eta) for every xi in the plane
  if (std::abs(h) <= Real(planarTol)) h = 0;
  const V foot = eta + h * n;
  const Real floor = std::numeric_limits<Real>::epsilon() * 5000;
  auto bary = [&](const V& xi, int k) {
    return glm::dot(n, glm::cross(p[(k + 1) % 3] - xi, p[(k + 2) % 3] - xi)) / twoArea;
  };
  // xi - eta is formed as h n + tau (x - eta'), not as xi - eta, which would lose the digits of r near
  // the apex when |h| is tiny.
  auto kernel = [&](Real tau, const V& xRel) {  // xRel = x - eta'
    const V xi = foot + tau * xRel;
    const V w = h * n + tau * xRel;
    const Real r = std::sqrt(glm::dot(w, w));
    const Real dl = h / (r * r * r);
    return QuadValue<4, Real>{bary(xi, 0) * dl, bary(xi, 1) * dl, bary(xi, 2) * dl, 1 / r};
  };
  QuadValue<4, Real> total{};
  for (int e = 0; e < 3; ++e) {
    const V a = p[e], b = p[(e + 1) % 3];
    // x(t) - eta' = perp + t (b - a), t = s - s0 measured from the foot of the perpendicular, so that
    // the peak at t = 0 is resolved without cancellation in x - eta'.
    const V ed = b - a;
    const Real s0 = glm::dot(foot - a, ed) / glm::dot(ed, ed);
    const V perp = (a - foot) + s0 * ed;
    const Real signedTwoArea = glm::dot(n, glm::cross(perp, ed));
    if (signedTwoArea == 0) continue;
    const Real rMax = std::max(glm::length(a - foot), glm::length(b - foot));
    // A panel count fixed per sub-triangle (unit width in u at most) keeps the t integrand smooth.
    const int panels = h == 0 ? 1 : std::max(1, int(std::ceil(std::asinh(rMax / std::abs(h)))));
    const QuadIntegrand<4, Real> outer = [&](Real t) {
      const V xRel = perp + t * ed;
      const Real len = glm::length(xRel);
      QuadValue<4, Real> acc{};
      QuadIntegrand<4, Real> g;
      const Real ah = std::abs(h);
      Real uMax = 1;
      if (h == 0) {
        g = [&](Real tau) {
          QuadValue<4, Real> v = kernel(tau, xRel);
          for (auto& c : v) c *= tau;
          return v;
        };
      } else {
        uMax = std::asinh(len / ah);
        g = [&](Real u) {
          const Real tau = ah * std::sinh(u) / len, dTau = ah * std::cosh(u) / len;
          QuadValue<4, Real> v = kernel(tau, xRel);
          for (auto& c : v) c *= tau * dTau;
          return v;
        };
      }
      for (int i = 0; i < panels; ++i) {
        Real err = 0;
        const QuadValue<4, Real> v = gaussKronrod15<4, Real>(g, uMax * i / panels, uMax * (i + 1) / panels, &err);
        for (int k = 0; k < 4; ++k) acc[k] += v[k];
      }
      for (auto& c : acc) c *= signedTwoArea;
      return acc;
    };
    std::vector<Real> cuts = {-s0};
    if (s0 > 0 && s0 < 1) cuts.push_back(0);
    cuts.push_back(1 - s0);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      long budget = 20000;
      const QuadValue<4, Real> v = adaptiveGaussKronrod<4, Real>(outer, cuts[i], cuts[i + 1],
                                                                 Real(tol) * (cuts[i + 1] - cuts[i]), floor, budget);
      for (int k = 0; k < 4; ++k) total[k] += v[k];
    }
  }
  return total;
}

/// Green Coordinates of eta by quadrature, computed in precision Real and returned as doubles.
/// Meant for points near the cage: far away the signed sub-triangles cancel, so the absolute error
/// stays ~1e-16 but the relative error of the (small) phi grows (~1e-9 in double at 100 diameters).
///
/// phi_0..phi_{nv-1}, psi_0..psi_{nf-1} (nv + nf values), phi_i = sum_{t around v_i} (1/4pi) int_t
/// Gamma_i n.(xi-eta)/r^3, psi_j = (1/4pi) int_{t_j} 1/r. Points within kOnCageRelativeTolerance *
/// diameter of a face plane get that face's principal value. tol: absolute target per sub-triangle.
template <class Real = double>
std::vector<double> greenCoordinatesByQuadrature3D(const Cage3& cage, const glm::dvec3& eta, double tol = 1e-13) {
  const Real kPi = Real(3.141592653589793238462643383279503L);
  const std::size_t nv = cage.numVertices();
  std::vector<Real> acc(nv + cage.numFaces(), Real(0));
  const double planarTol = kOnCageRelativeTolerance * cageDiameter(cage);
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const auto& f = cage.faces[j];
    const QuadValue<4, Real> v = triangleIntegralsByQuadrature<Real>(cage.vertices[f[0]], cage.vertices[f[1]],
                                                                     cage.vertices[f[2]], eta, planarTol, tol);
    for (int k = 0; k < 3; ++k) acc[f[k]] += v[k] / (4 * kPi);
    acc[nv + j] = v[3] / (4 * kPi);
  }
  return std::vector<double>(acc.begin(), acc.end());
}

}  // namespace gc::test
