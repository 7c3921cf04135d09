// Tests of 3D Mean Value Coordinates: properties, boundary cases, gradients, reference values.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/coordinates/mean_value_coordinates_3d.h"
#include "support/cage_family.h"

using namespace gc;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct NamedCage {
  std::string name;
  Cage3 cage;
};

std::vector<NamedCage> family() {
  return {{"tetrahedron", test::tetrahedronCage()},
          {"cube", test::cubeCage()},
          {"L-prism", test::lPrismCage()},
          {"torus", test::torusCage()}};
}

std::vector<double> lambdas(const MeanValueCoordinates3D& k, const glm::dvec3& p,
                            bool* onCage = nullptr, std::vector<double>* grads = nullptr) {
  std::vector<double> l(k.numCoefficients());
  if (grads) grads->assign(3 * l.size(), 0.0);
  const bool on = k.evaluate(p, l.data(), grads ? grads->data() : nullptr);
  if (onCage) *onCage = on;
  return l;
}

void bounds(const Cage3& c, glm::dvec3& lo, glm::dvec3& hi) {
  lo = hi = c.vertices[0];
  for (const auto& v : c.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
}

/// Winding number of the cage around p: the sum of signed solid angles (van Oosterom & Strackee).
double windingNumber(const Cage3& c, const glm::dvec3& p) {
  double sum = 0;
  for (const auto& f : c.faces) {
    const glm::dvec3 a = c.vertices[f[0]] - p, b = c.vertices[f[1]] - p, d = c.vertices[f[2]] - p;
    const double la = glm::length(a), lb = glm::length(b), ld = glm::length(d);
    const double num = glm::dot(a, glm::cross(b, d));
    const double den =
        la * lb * ld + glm::dot(a, b) * ld + glm::dot(a, d) * lb + glm::dot(b, d) * la;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * kPi);
}

/// Distance from p to the triangle (a, b, c): the plane if the projection is inside, else the
/// edges.
double triangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                        const glm::dvec3& c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const glm::dvec3 q = p - glm::dot(p - a, n) * n;
  const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0 &&
                      glm::dot(glm::cross(c - b, q - b), n) >= 0 &&
                      glm::dot(glm::cross(a - c, q - c), n) >= 0;
  if (inside) return std::abs(glm::dot(p - a, n));
  auto seg = [&](const glm::dvec3& u, const glm::dvec3& v) {
    const double t = std::clamp(glm::dot(p - u, v - u) / glm::dot(v - u, v - u), 0.0, 1.0);
    return glm::length(p - (u + t * (v - u)));
  };
  return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

double cageDistance(const Cage3& c, const glm::dvec3& p) {
  double d = 1e300;
  for (const auto& f : c.faces)
    d = std::min(d, triangleDistance(p, c.vertices[f[0]], c.vertices[f[1]], c.vertices[f[2]]));
  return d;
}

/// Independent reference 1: Ju, Schaefer & Warren's scalar form (their pseudocode: edge angles
/// theta_i, dihedral cosines c_i, sines s_i) in long double. Valid away from the face planes (|s_i|
/// not tiny); sets ok = false when a face is too close to coplanar for it.
std::vector<double> juScalarForm(const Cage3& c, const glm::dvec3& p, bool& ok) {
  using L = long double;
  const int nv = int(c.vertices.size());
  std::vector<L> w(nv, 0), d(nv);
  std::vector<std::array<L, 3>> u(nv);
  for (int i = 0; i < nv; ++i) {
    const L r[3] = {L(c.vertices[i].x) - L(p.x), L(c.vertices[i].y) - L(p.y),
                    L(c.vertices[i].z) - L(p.z)};
    d[i] = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (int k = 0; k < 3; ++k) u[i][k] = r[k] / d[i];
  }
  ok = true;
  for (const auto& f : c.faces) {
    L theta[3], cs[3], sn[3];
    for (int i = 0; i < 3; ++i) {
      const auto &a = u[f[(i + 1) % 3]], &b = u[f[(i + 2) % 3]];
      const L l = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                            (a[2] - b[2]) * (a[2] - b[2]));
      theta[i] = 2 * std::asin(l / 2);
    }
    const L h = (theta[0] + theta[1] + theta[2]) / 2;
    const auto &u0 = u[f[0]], &u1 = u[f[1]], &u2 = u[f[2]];
    const L det = u0[0] * (u1[1] * u2[2] - u1[2] * u2[1]) -
                  u0[1] * (u1[0] * u2[2] - u1[2] * u2[0]) + u0[2] * (u1[0] * u2[1] - u1[1] * u2[0]);
    for (int i = 0; i < 3; ++i) {
      cs[i] = 2 * std::sin(h) * std::sin(h - theta[i]) /
                  (std::sin(theta[(i + 1) % 3]) * std::sin(theta[(i + 2) % 3])) -
              1;
      sn[i] = (det < 0 ? -1 : 1) * std::sqrt(std::max(L(0), 1 - cs[i] * cs[i]));
      if (std::abs(sn[i]) < 1e-4L) ok = false;
    }
    for (int i = 0; i < 3; ++i) {
      const int ip = (i + 1) % 3, im = (i + 2) % 3;
      w[f[i]] += (theta[i] - cs[ip] * theta[im] - cs[im] * theta[ip]) /
                 (d[f[i]] * std::sin(theta[ip]) * sn[im]);
    }
  }
  L sum = 0;
  for (L x : w) sum += x;
  std::vector<double> l(nv);
  for (int i = 0; i < nv; ++i) l[i] = double(w[i] / sum);
  return l;
}

/// Independent reference 2: the definition itself, w_i = integral over the cage of Gamma_i(xi) /
/// |xi - eta| against the signed solid angle, i.e. sum over faces of integral_t Gamma_i (n . (xi -
/// eta)) / |xi - eta|^4 dA, by Gauss-Legendre quadrature (5 x 5, collapsed square) on each face
/// split 4^levels times.
std::vector<double> quadratureReference(const Cage3& c, const glm::dvec3& p, int levels) {
  const double x5[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double w5[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                        0.4786286704993665, 0.2369268850561891};
  std::vector<double> w(c.vertices.size(), 0.0);
  struct Sub {
    glm::dvec3 b[3];  // corners in the face's barycentric coordinates
  };
  for (const auto& f : c.faces) {
    const glm::dvec3 a = c.vertices[f[0]], b = c.vertices[f[1]], d = c.vertices[f[2]];
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
    std::vector<Sub> subs = {{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}};
    for (int l = 0; l < levels; ++l) {
      std::vector<Sub> next;
      for (const Sub& s : subs) {
        const glm::dvec3 m01 = 0.5 * (s.b[0] + s.b[1]), m12 = 0.5 * (s.b[1] + s.b[2]),
                         m20 = 0.5 * (s.b[2] + s.b[0]);
        next.push_back({{s.b[0], m01, m20}});
        next.push_back({{m01, s.b[1], m12}});
        next.push_back({{m20, m12, s.b[2]}});
        next.push_back({{m01, m12, m20}});
      }
      subs.swap(next);
    }
    const double area = 0.5 * glm::length(glm::cross(b - a, d - a)) / double(subs.size());
    for (const Sub& s : subs)
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
          const double xi = 0.5 * (1 + x5[i]), et = 0.5 * (1 + x5[j]);
          const glm::dvec3 bc = (1 - xi) * s.b[0] + xi * (1 - et) * s.b[1] + xi * et * s.b[2];
          const glm::dvec3 q = bc.x * a + bc.y * b + bc.z * d;
          const double r = glm::length(q - p);
          const double weight =
              0.25 * w5[i] * w5[j] * 2 * area * xi * glm::dot(n, q - p) / (r * r * r * r);
          w[f[0]] += weight * bc.x, w[f[1]] += weight * bc.y, w[f[2]] += weight * bc.z;
        }
  }
  double sum = 0;
  for (double x : w) sum += x;
  for (double& x : w) x /= sum;
  return w;
}

/// Independent reference 3, for gradients: the formula of the kernel (w_{k+2} += (N_k . m) / (2 det
/// R) per face, N_k = r_k x r_{k+1}, m = sum_k atan2(|N_k|, r_k . r_{k+1}) N_k / |N_k|, det R = r_0
/// . (r_1 x r_2)) in long double with forward-mode derivatives, no special cases: valid away from
/// the cage. Its rounding is about 2000 times smaller than double's, so it measures the error of
/// either double path (the formula's conditioning).
struct LongDual {
  long double v, d[3];
};
LongDual ld(long double v) {
  return {v, {0, 0, 0}};
}
LongDual operator+(const LongDual& a, const LongDual& b) {
  return {a.v + b.v, {a.d[0] + b.d[0], a.d[1] + b.d[1], a.d[2] + b.d[2]}};
}
LongDual operator-(const LongDual& a, const LongDual& b) {
  return {a.v - b.v, {a.d[0] - b.d[0], a.d[1] - b.d[1], a.d[2] - b.d[2]}};
}
LongDual operator*(const LongDual& a, const LongDual& b) {
  LongDual r{a.v * b.v, {}};
  for (int k = 0; k < 3; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
LongDual operator/(const LongDual& a, const LongDual& b) {
  LongDual r{a.v / b.v, {}};
  for (int k = 0; k < 3; ++k) r.d[k] = (a.d[k] - r.v * b.d[k]) / b.v;
  return r;
}
LongDual sqrtOf(const LongDual& a) {
  LongDual r{std::sqrt(a.v), {}};
  for (int k = 0; k < 3; ++k) r.d[k] = a.d[k] / (2 * r.v);
  return r;
}
LongDual atan2Of(const LongDual& y, const LongDual& x) {
  const long double r2 = x.v * x.v + y.v * y.v;
  LongDual r{std::atan2(y.v, x.v), {}};
  for (int k = 0; k < 3; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) / r2;
  return r;
}
using LongVec = std::array<LongDual, 3>;
LongVec crossOf(const LongVec& a, const LongVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
LongDual dotOf(const LongVec& a, const LongVec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Gradients (3 nv, as evaluate() writes them) of the long-double reference at p.
std::vector<double> longDoubleGradients(const Cage3& c, const glm::dvec3& p) {
  const LongVec x = {LongDual{p.x, {1, 0, 0}}, LongDual{p.y, {0, 1, 0}}, LongDual{p.z, {0, 0, 1}}};
  std::vector<LongDual> w(c.numVertices(), ld(0));
  for (const auto& f : c.faces) {
    LongVec r[3], n[3];
    LongDual q[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& v = c.vertices[f[k]];
      r[k] = {ld(v.x) - x[0], ld(v.y) - x[1], ld(v.z) - x[2]};
    }
    for (int k = 0; k < 3; ++k) {
      n[k] = crossOf(r[k], r[(k + 1) % 3]);
      const LongDual s = sqrtOf(dotOf(n[k], n[k]));
      q[k] = atan2Of(s, dotOf(r[k], r[(k + 1) % 3])) / s;
    }
    LongVec m;
    for (int i = 0; i < 3; ++i) m[i] = q[0] * n[0][i] + q[1] * n[1][i] + q[2] * n[2][i];
    const LongDual twoDet = ld(2) * dotOf(r[0], crossOf(r[1], r[2]));
    for (int k = 0; k < 3; ++k) w[f[(k + 2) % 3]] = w[f[(k + 2) % 3]] + dotOf(n[k], m) / twoDet;
  }
  LongDual sum = ld(0);
  for (const LongDual& x : w) sum = sum + x;
  std::vector<double> g;
  for (const LongDual& x : w) {
    const LongDual lambda = x / sum;
    for (int k = 0; k < 3; ++k) g.push_back(double(lambda.d[k]));
  }
  return g;
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

double maxAbs(const std::vector<double>& a) {
  double m = 0;
  for (double x : a) m = std::max(m, std::abs(x));
  return m;
}

bool allFinite(const std::vector<double>& a) {
  return std::all_of(a.begin(), a.end(), [](double x) { return std::isfinite(x); });
}

/// |sum lambda - 1| and |sum lambda_i v_i - p| / diameter.
void reproduction(const Cage3& c, const std::vector<double>& l, const glm::dvec3& p, double& unity,
                  double& linear) {
  double s = 0;
  glm::dvec3 q(0.0);
  for (std::size_t i = 0; i < l.size(); ++i) {
    s += l[i];
    q += l[i] * c.vertices[i];
  }
  unity = std::abs(s - 1);
  linear = glm::length(q - p) / cageDiameter(c);
}

/// The coefficient vector of the face f's barycentric coordinates (b0, b1, b2).
std::vector<double> barycentricVector(int nv, const Cage3::Face& f, double b0, double b1,
                                      double b2) {
  std::vector<double> e(nv, 0.0);
  e[f[0]] += b0, e[f[1]] += b1, e[f[2]] += b2;
  return e;
}

}  // namespace

TEST_CASE("MVC 3D: partition of unity, linear precision and the no-cage flag inside", "[mvc3d]") {
  std::mt19937 rng(11);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    REQUIRE(k.numCoefficients() == int(c.numVertices()));
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    int inside = 0;
    for (const glm::dvec3& p : test::randomPointsInBox<3>(rng(), 400, lo, hi)) {
      if (windingNumber(c, p) < 0.5) continue;
      ++inside;
      bool on = true;
      const auto l = lambdas(k, p, &on);
      double unity, linear;
      reproduction(c, l, p, unity, linear);
      CHECK_FALSE(on);
      CHECK(unity < 1e-12);
      CHECK(linear < 1e-10);
    }
    CHECK(inside > 50);
  }
}

TEST_CASE("MVC 3D: positive inside convex cages", "[mvc3d]") {
  std::mt19937 rng(12);
  for (const Cage3& c : {test::tetrahedronCage(), test::cubeCage()}) {
    const MeanValueCoordinates3D k(c);
    for (const glm::dvec3& p : test::randomPointsInBox<3>(rng(), 300, {0, 0, 0}, {1, 1, 1})) {
      if (windingNumber(c, p) < 0.5) continue;
      for (double x : lambdas(k, p)) CHECK(x > 0.0);
    }
  }
}

TEST_CASE("MVC 3D: interpolation on faces, edges and vertices", "[mvc3d]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    const int nv = int(c.numVertices());
    std::vector<double> g;
    for (int t = 0; t < 60; ++t) {
      const auto& f = c.faces[rng() % c.numFaces()];
      const glm::dvec3 a = c.vertices[f[0]], b = c.vertices[f[1]], d = c.vertices[f[2]];
      double s = u(rng), r = u(rng);
      if (s + r > 1) s = 1 - s, r = 1 - r;
      bool on = false;
      // Inside the face: its barycentric coordinates.
      auto l = lambdas(k, a + s * (b - a) + r * (d - a), &on, &g);
      CHECK(on);
      CHECK(maxAbsDiff(l, barycentricVector(nv, f, 1 - s - r, s, r)) < 1e-12);
      CHECK(allFinite(g));
      // On an edge: linear along it.
      on = false;
      l = lambdas(k, a + s * (b - a), &on, &g);
      CHECK(on);
      CHECK(maxAbsDiff(l, barycentricVector(nv, f, 1 - s, s, 0)) < 1e-12);
      CHECK(allFinite(g));
    }
    for (int i = 0; i < nv; ++i) {
      bool on = false;
      const auto l = lambdas(k, c.vertices[i], &on, &g);
      CHECK(on);
      std::vector<double> delta(nv, 0.0);
      delta[i] = 1;
      CHECK(maxAbsDiff(l, delta) == 0.0);
      CHECK(allFinite(g));
    }
  }
}

TEST_CASE("MVC 3D: near a face the values tend to its barycentric coordinates and stay accurate",
          "[mvc3d]") {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.05, 0.9);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    const double diameter = cageDiameter(c);
    const int nv = int(c.numVertices());
    for (int t = 0; t < 40; ++t) {
      const auto& f = c.faces[rng() % c.numFaces()];
      const glm::dvec3 a = c.vertices[f[0]], b = c.vertices[f[1]], d = c.vertices[f[2]];
      const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
      double s = u(rng), r = u(rng);
      if (s + r > 0.95) s = 0.95 - s, r = 0.95 - r;
      if (s < 0.02 || r < 0.02) continue;
      const auto bary = barycentricVector(nv, f, 1 - s - r, s, r);
      const glm::dvec3 foot = a + s * (b - a) + r * (d - a);
      for (double offset : {1e-5, 1e-9, 1e-11})
        for (double side : {-1.0, 1.0}) {
          const glm::dvec3 p = foot + side * offset * diameter * n;
          bool on = true;
          const auto l = lambdas(k, p, &on);
          INFO("offset " << offset << " side " << side);
          CHECK_FALSE(on);
          // The deviation from the face's interpolant is O(offset) (about 11 offset on the torus).
          CHECK(maxAbsDiff(l, bary) < 50 * offset);
          double unity, linear;
          reproduction(c, l, p, unity, linear);
          CHECK(unity < 1e-12);
          CHECK(linear < 1e-10);
        }
      // Accurate, not just close to the limit: against the long-double form at 1e-5 (valid there).
      bool ok = false;
      const glm::dvec3 p = foot - 1e-5 * diameter * n;
      const auto ref = juScalarForm(c, p, ok);
      if (ok) CHECK(maxAbsDiff(lambdas(k, p), ref) < 1e-10);
    }
  }
}

TEST_CASE("MVC 3D: near a face's plane outside the face (inside a concave cage)", "[mvc3d]") {
  // The L-prism's faces on x = 1 (y in [1, 2]) and y = 1 (x in [1, 2]) have planes crossing the
  // interior.
  const Cage3 c = test::lPrismCage();
  const MeanValueCoordinates3D k(c);
  const double diameter = cageDiameter(c);
  for (const glm::dvec3& base :
       {glm::dvec3(1, 0.4, 0.3), glm::dvec3(0.3, 1, 0.7), glm::dvec3(1, 0.8, 0.5)}) {
    const glm::dvec3 dir = base.x == 1 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    std::vector<double> g;
    const auto atPlane = lambdas(k, base, nullptr, &g);
    CHECK(allFinite(atPlane));
    for (double offset : {1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13}) {
      INFO("base " << base.x << " " << base.y << " " << base.z << " offset " << offset);
      const double t = offset * diameter;
      const auto plus = lambdas(k, base + t * dir), minus = lambdas(k, base - t * dir);
      double unity, linear;
      reproduction(c, plus, base + t * dir, unity, linear);
      CHECK(unity < 1e-12);
      CHECK(linear < 1e-10);
      // Smooth across the plane: the central difference matches the gradient at the plane.
      double worst = 0;
      for (std::size_t i = 0; i < plus.size(); ++i) {
        const double slope = g[i * 3] * dir.x + g[i * 3 + 1] * dir.y + g[i * 3 + 2] * dir.z;
        worst = std::max(worst, std::abs(plus[i] - minus[i] - 2 * t * slope));
      }
      CHECK(worst < 1e-11 + 10 * offset * offset);
      // Against the independent long-double form where that one is valid (not too close to
      // coplanar).
      bool ok = false;
      const auto ref = juScalarForm(c, base + t * dir, ok);
      if (ok) CHECK(maxAbsDiff(plus, ref) < 1e-11);
    }
  }
}

TEST_CASE("MVC 3D: invariant under rotation, uniform scale and translation", "[mvc3d]") {
  std::mt19937 rng(15);
  // A rotation from a unit quaternion, scale 3.7, translation (10, -5, 2).
  const glm::dvec4 qv = glm::normalize(glm::dvec4(0.3, -0.5, 0.7, 0.4));
  const double w = qv.w, x = qv.x, y = qv.y, z = qv.z;
  const glm::dmat3 rot(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                       2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                       2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
  auto map = [&](const glm::dvec3& p) { return 3.7 * (rot * p) + glm::dvec3(10, -5, 2); };
  for (const auto& [name, c] : family()) {
    INFO(name);
    Cage3 moved = c;
    for (auto& v : moved.vertices) v = map(v);
    const MeanValueCoordinates3D k(c), km(moved);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi), span = hi - lo;
    for (const glm::dvec3& p :
         test::randomPointsInBox<3>(rng(), 100, centre - span, centre + span)) {
      const auto l = lambdas(k, p), lm = lambdas(km, map(p));
      CHECK(maxAbsDiff(l, lm) < 1e-10 * std::max(1.0, maxAbs(l)));
    }
  }
}

TEST_CASE("MVC 3D: outside the cage finite, with partition of unity and linear precision",
          "[mvc3d]") {
  std::mt19937 rng(16);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double diameter = cageDiameter(c);
    for (double radius : {0.8, 1.5, 3.0, 10.0}) {
      for (int t = 0; t < 60; ++t) {
        const glm::dvec3 p =
            centre +
            radius * diameter * glm::normalize(glm::dvec3(gauss(rng), gauss(rng), gauss(rng)));
        if (windingNumber(c, p) > 0.5 || cageDistance(c, p) < 1e-3 * diameter) continue;
        bool on = true;
        const auto l = lambdas(k, p, &on);
        INFO("radius " << radius);
        CHECK_FALSE(on);
        REQUIRE(allFinite(l));
        double unity, linear;
        reproduction(c, l, p, unity, linear);
        CHECK(unity < 1e-12 * std::max(1.0, maxAbs(l)));
        CHECK(linear < 1e-10 * std::max(1.0, maxAbs(l)));
      }
    }
    for (double radius : {1e6, 1e12, 1e200}) {
      const glm::dvec3 p = centre + radius * diameter * glm::normalize(glm::dvec3(0.3, -0.8, 0.5));
      std::vector<double> g;
      CHECK(allFinite(lambdas(k, p, nullptr, &g)));
      CHECK(allFinite(g));
    }
  }
}

TEST_CASE("MVC 3D: no NaN on faces, edges, vertices, face planes and edge lines", "[mvc3d]") {
  const Cage3 cube = test::cubeCage();
  const MeanValueCoordinates3D k(cube);
  // Coplanar with faces but outside them, on the extension of edges, and on the cage.
  const std::vector<glm::dvec3> points = {
      {1.5, 0.5, 0.0},         {2.0, 2.0, 0.0}, {-1.0, 0.5, 1.0},        {2.0, 0.0, 0.0},
      {0.0, 0.0, -3.0},        {3.0, 3.0, 3.0}, {0.5, 0.5, 0.0},         {0.5, 0.0, 0.0},
      {1.0, 1.0, 1.0},         {0.5, 0.5, 1.5}, {0.5, 0.5, 1.0 + 1e-13}, {0.5, 0.5, 1.0 + 3e-12},
      {1.0 + 1e-13, 0.5, 0.5}, {0.5, 0.5, 0.5}};
  std::vector<double> many(points.size() * 8);
  std::vector<char> onMany(points.size());
  k.evaluateMany(points.data(), int(points.size()), many.data(), nullptr,
                 reinterpret_cast<bool*>(onMany.data()));
  CHECK(allFinite(many));
  for (std::size_t i = 0; i < points.size(); ++i) {
    INFO("point " << i);
    std::vector<double> g;
    bool on = false;
    const auto l = lambdas(k, points[i], &on, &g);
    CHECK(allFinite(l));
    CHECK(allFinite(g));
    CHECK(on == bool(onMany[i]));
    double unity, linear;
    reproduction(cube, l, points[i], unity, linear);
    CHECK(unity < 1e-12 * std::max(1.0, maxAbs(l)));
    CHECK(linear < 1e-10 * std::max(1.0, maxAbs(l)));
  }
}

TEST_CASE("MVC 3D: gradients match central differences inside and outside", "[mvc3d]") {
  std::mt19937 rng(17);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi), span = hi - lo;
    const double diameter = cageDiameter(c);
    int tested = 0;
    for (const glm::dvec3& p :
         test::randomPointsInBox<3>(rng(), 40, centre - span, centre + span)) {
      if (cageDistance(c, p) < 0.05 * diameter) continue;
      ++tested;
      std::vector<double> g;
      const auto l = lambdas(k, p, nullptr, &g);
      double scale = 1.0 / diameter;
      for (double x : g) scale = std::max(scale, std::abs(x));
      const double step = 1e-4 * diameter;
      for (int axis = 0; axis < 3; ++axis) {
        auto at = [&](double s) {
          glm::dvec3 q = p;
          q[axis] += s * step;
          return lambdas(k, q);
        };
        const auto p1 = at(1), m1 = at(-1), p2 = at(2), m2 = at(-2);
        for (std::size_t i = 0; i < l.size(); ++i) {
          const double fd = (8 * (p1[i] - m1[i]) - (p2[i] - m2[i])) / (12 * step);  // fourth order
          CHECK(std::abs(fd - g[i * 3 + axis]) < 1e-6 * scale);
        }
      }
    }
    CHECK(tested > 10);
  }
}

/// The points evaluateMany is checked at: random ones in twice the cage's box (inside and
/// outside), then per draw a point on a face, one 1e-7 off it, one 1e-9 off a face's plane outside
/// the face and a vertex.
std::vector<glm::dvec3> manyTestPoints(const Cage3& c, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int nv = int(c.numVertices());
  glm::dvec3 lo, hi;
  bounds(c, lo, hi);
  const glm::dvec3 centre = 0.5 * (lo + hi), span = hi - lo;
  std::vector<glm::dvec3> points =
      test::randomPointsInBox<3>(rng(), 61, centre - 2.0 * span, centre + 2.0 * span);
  for (int t = 0; t < 40; ++t) {  // on faces, near faces, in face planes
    const auto& f = c.faces[rng() % c.numFaces()];
    const glm::dvec3 a = c.vertices[f[0]], b = c.vertices[f[1]], d = c.vertices[f[2]];
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
    const double s = 0.5 * u(rng), r = 0.5 * u(rng);
    points.push_back(a + s * (b - a) + r * (d - a));
    points.push_back(a + s * (b - a) + r * (d - a) + 1e-7 * n);
    points.push_back(a + (3 * s - 1) * (b - a) + (3 * r + 1) * (d - a) + 1e-9 * n);
    points.push_back(c.vertices[rng() % nv]);
  }
  return points;
}

TEST_CASE("MVC 3D: evaluateMany agrees with evaluate", "[mvc3d]") {
  std::mt19937 rng(18);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    const int nv = int(c.numVertices());
    const std::vector<glm::dvec3> points = manyTestPoints(c, rng);
    std::vector<double> many(points.size() * nv);
    std::vector<char> onMany(points.size());
    k.evaluateMany(points.data(), int(points.size()), many.data(), nullptr,
                   reinterpret_cast<bool*>(onMany.data()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      bool on = false;
      const auto l = lambdas(k, points[i], &on);
      const std::vector<double> row(many.begin() + i * nv, many.begin() + (i + 1) * nv);
      INFO("point " << i << " difference " << maxAbsDiff(l, row) << " max " << maxAbs(l));
      CHECK(on == bool(onMany[i]));
      // Rounding differs between the paths; outside, the formula's conditioning amplifies it.
      const double tol = windingNumber(c, points[i]) > 0.25 ? 1e-12 : 1e-9;
      CHECK(maxAbsDiff(l, row) < tol * std::max(1.0, maxAbs(l)));
    }
  }
}

/// evaluateMany over all points at once (coefficients and gradients), split into rows (the
/// gradients come as columns of n values).
struct ManyResult {
  std::vector<std::vector<double>> coeffs, grads;
  std::vector<bool> onCage;
};

ManyResult evaluateManyWithGradients(const MeanValueCoordinates3D& k,
                                     const std::vector<glm::dvec3>& points) {
  const std::size_t nc = std::size_t(k.numCoefficients()), n = points.size();
  std::vector<double> coeffs(n * nc), grads(n * 3 * nc);
  std::unique_ptr<bool[]> on(new bool[n]);
  k.evaluateMany(points.data(), int(n), coeffs.data(), grads.data(), on.get());
  ManyResult r;
  for (std::size_t i = 0; i < n; ++i) {
    r.coeffs.emplace_back(coeffs.begin() + i * nc, coeffs.begin() + (i + 1) * nc);
    std::vector<double> row(3 * nc);
    for (std::size_t j = 0; j < 3 * nc; ++j) row[j] = grads[j * n + i];
    r.grads.push_back(row);
    r.onCage.push_back(on[i]);
  }
  return r;
}

TEST_CASE("MVC 3D: evaluateMany's gradients agree with evaluate's dual numbers", "[mvc3d]") {
  std::mt19937 rng(20);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    const double diameter = cageDiameter(c);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    std::vector<glm::dvec3> points = manyTestPoints(c, rng);
    if (name == "L-prism")  // at and near the planes of faces that cross the interior
      for (const glm::dvec3& base :
           {glm::dvec3(1, 0.4, 0.3), glm::dvec3(0.3, 1, 0.7), glm::dvec3(1, 0.8, 0.5)}) {
        const glm::dvec3 dir = base.x == 1 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        points.push_back(base);
        for (double offset : {1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13})
          for (double side : {-1.0, 1.0}) points.push_back(base + side * offset * diameter * dir);
      }
    for (double radius : {5.0, 1e6})  // the far-field rule (scalar in both)
      points.push_back(centre + radius * diameter * glm::normalize(glm::dvec3(0.3, -0.8, 0.5)));
    const ManyResult many = evaluateManyWithGradients(k, points);
    int compared = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      bool on = false;
      std::vector<double> g;
      const auto l = lambdas(k, points[i], &on, &g);
      const bool inside = windingNumber(c, points[i]) > 0.25;
      const double dist = cageDistance(c, points[i]) / diameter;
      // Gradients in units of 1 / diameter.
      const double gDiff = maxAbsDiff(g, many.grads[i]) * diameter, gMax = maxAbs(g) * diameter;
      INFO("point " << i << " inside " << inside << " distance " << dist
                    << " coefficient difference " << maxAbsDiff(l, many.coeffs[i])
                    << " gradient difference " << gDiff << " max " << gMax);
      CHECK(on == many.onCage[i]);
      CHECK(allFinite(many.grads[i]));
      CHECK(maxAbsDiff(l, many.coeffs[i]) < (inside ? 1e-12 : 1e-9) * std::max(1.0, maxAbs(l)));
      const glm::dvec3 off = glm::abs(points[i] - centre) / diameter;
      if (on || std::max({off.x, off.y, off.z}) > 4.0) {
        // Redone by the scalar path: the same numbers.
        CHECK(gDiff == 0.0);
        continue;
      }
      ++compared;
      // Rounding differs between the closed form and the dual numbers, and the formula amplifies
      // it in two places:
      //  - near the cage (relative distance dist) the nearest face's weights grow like 1 / dist
      //    and their gradients like 1 / dist^2, and (grad w_i - lambda_i grad W) / W cancels
      //    them down to O(1 / diameter): a relative error of about eps / dist (measured: at most
      //    0.1 eps / dist, at points 1e-7 off a face and 1e-9 off a coplanar neighbour);
      //  - outside, where sum w cancels (the winding number is 0): the coefficients agree to 1e-9
      //    only (above), and each path's gradients are off by up to about 7e-8 from a long-double
      //    evaluation of the same formula within 2 diameters of the centre (the next test; 2000
      //    points per cage, torus worst, with and without FMA contraction).
      const double tol = (inside ? 1e-10 : 2e-7) + 1e-15 / dist;
      CHECK(gDiff < tol * std::max(1.0, gMax));
    }
    CHECK(compared > 120);
  }
}

TEST_CASE("MVC 3D: gradients against a long-double evaluation of the formula", "[mvc3d]") {
  // Inside, both paths keep about 1e-12 of max(1, |grad| diameter) (measured 8e-13 at worst over
  // 2000 points per cage); outside (here up to 2 diameters from the centre) the formula loses more
  // digits (up to about 7e-8 on the torus), the closed form and the dual numbers alike.
  if (std::numeric_limits<long double>::digits < 64) {
    WARN("long double is no wider than double here: no reference");
    return;
  }
  std::mt19937 rng(22);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    const double diameter = cageDiameter(c);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi), span = hi - lo;
    std::vector<glm::dvec3> points;
    for (double extent : {0.5, 2.0})  // the cage's box (mostly inside), a box 4 times as wide
      for (const glm::dvec3& p :
           test::randomPointsInBox<3>(rng(), 100, centre - extent * span, centre + extent * span))
        if (cageDistance(c, p) >= 1e-3 * diameter) points.push_back(p);
    const ManyResult many = evaluateManyWithGradients(k, points);
    int inside = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::vector<double> ref = longDoubleGradients(c, points[i]);
      std::vector<double> g;
      lambdas(k, points[i], nullptr, &g);
      const bool in = windingNumber(c, points[i]) > 0.25;
      inside += in ? 1 : 0;
      const double scale = std::max(1.0, maxAbs(ref) * diameter);
      INFO("point " << i << " inside " << in);
      CHECK(maxAbsDiff(many.grads[i], ref) * diameter < (in ? 1e-11 : 2e-7) * scale);
      CHECK(maxAbsDiff(g, ref) * diameter < (in ? 1e-11 : 2e-7) * scale);
    }
    CHECK(inside > 10);
  }
}

TEST_CASE("MVC 3D: evaluateMany's gradients match central differences", "[mvc3d]") {
  std::mt19937 rng(21);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi), span = hi - lo;
    const double diameter = cageDiameter(c), step = 1e-4 * diameter;
    std::vector<glm::dvec3> points;
    for (const glm::dvec3& p : test::randomPointsInBox<3>(rng(), 40, centre - span, centre + span))
      if (cageDistance(c, p) >= 0.05 * diameter) points.push_back(p);
    REQUIRE(points.size() > 10);
    // Each point, then its 12 neighbours at +-1 and +-2 steps along each axis.
    std::vector<glm::dvec3> all;
    for (const glm::dvec3& p : points) {
      all.push_back(p);
      for (int axis = 0; axis < 3; ++axis)
        for (double s : {1.0, -1.0, 2.0, -2.0}) {
          glm::dvec3 q = p;
          q[axis] += s * step;
          all.push_back(q);
        }
    }
    const ManyResult many = evaluateManyWithGradients(k, all);
    for (std::size_t t = 0; t < points.size(); ++t) {
      const std::size_t base = t * 13;
      const std::vector<double>& g = many.grads[base];
      double scale = 1.0 / diameter;
      for (double x : g) scale = std::max(scale, std::abs(x));
      for (int axis = 0; axis < 3; ++axis) {
        const auto& p1 = many.coeffs[base + 1 + 4 * axis];
        const auto& m1 = many.coeffs[base + 2 + 4 * axis];
        const auto& p2 = many.coeffs[base + 3 + 4 * axis];
        const auto& m2 = many.coeffs[base + 4 + 4 * axis];
        for (std::size_t i = 0; i < p1.size(); ++i) {
          const double fd = (8 * (p1[i] - m1[i]) - (p2[i] - m2[i])) / (12 * step);  // fourth order
          CHECK(std::abs(fd - g[i * 3 + axis]) < 1e-6 * scale);
        }
      }
    }
  }
}

TEST_CASE("MVC 3D: agrees with Ju et al.'s scalar form (long double)", "[mvc3d]") {
  std::mt19937 rng(19);
  for (const auto& [name, c] : family()) {
    INFO(name);
    const MeanValueCoordinates3D k(c);
    glm::dvec3 lo, hi;
    bounds(c, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi), span = hi - lo;
    int compared = 0;
    for (const glm::dvec3& p :
         test::randomPointsInBox<3>(rng(), 150, centre - span, centre + span)) {
      bool ok = false;
      const auto ref = juScalarForm(c, p, ok);
      if (!ok || cageDistance(c, p) < 1e-3 * cageDiameter(c)) continue;
      ++compared;
      const auto l = lambdas(k, p);
      CHECK(maxAbsDiff(l, ref) < 1e-10 * std::max(1.0, maxAbs(ref)));
    }
    CHECK(compared > 100);
  }
}

TEST_CASE("MVC 3D: agrees with quadrature of the definition", "[mvc3d]") {
  struct Probe {
    Cage3 cage;
    glm::dvec3 p;
  };
  const std::vector<Probe> probes = {
      {test::cubeCage(), {0.5, 0.5, 0.5}},         {test::cubeCage(), {0.3, 0.4, 0.7}},
      {test::cubeCage(), {1.8, 0.3, 0.4}},         {test::tetrahedronCage(), {0.2, 0.25, 0.2}},
      {test::tetrahedronCage(), {-0.7, 0.6, 0.5}}, {test::lPrismCage(), {0.5, 1.5, 0.5}},
      {test::lPrismCage(), {1.5, 0.5, 0.4}},       {test::lPrismCage(), {0.5, 0.5, 0.5}},
      {test::lPrismCage(), {1.7, 1.7, 0.5}},       {test::torusCage(), {2.0, 0.0, 0.0}},
      {test::torusCage(), {0.0, 0.0, 0.0}},        {test::torusCage(), {-1.0, 1.2, 1.3}}};
  for (const Probe& probe : probes) {
    INFO("point " << probe.p.x << " " << probe.p.y << " " << probe.p.z);
    const MeanValueCoordinates3D k(probe.cage);
    const auto ref = quadratureReference(probe.cage, probe.p, 4);
    CHECK(maxAbsDiff(lambdas(k, probe.p), ref) < 1e-10);
  }
}

TEST_CASE("MVC 3D: a face referring to a missing vertex is rejected", "[mvc3d]") {
  Cage3 c = test::tetrahedronCage();
  c.faces[2][1] = 4;
  CHECK_THROWS_AS(MeanValueCoordinates3D(c), InvalidInput);
  c.faces[2][1] = -1;
  CHECK_THROWS_AS(MeanValueCoordinates3D(c), InvalidInput);
}
