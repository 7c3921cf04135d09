// 3D Mean Value Coordinates: scalar evaluation templated on double / Dual<3>, and AVX-512 batches
// (coefficients, and their gradients in closed form in the same pass). (One file over 600 lines:
// the paths share the private per-vertex and per-edge states.)
#include "core/coordinates/mean_value_coordinates_3d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <unordered_map>

#include "core/coordinates/avx512_batch.h"
#include "core/coordinates/dual_number.h"
#include "core/coordinates/lane_buffer.h"
#include "core/util/errors.h"

#if GC_AVX512_BATCHES && defined(__GLIBC__)
#if __GLIBC_PREREQ(2, 35)
#define GC_MVC3D_AVX512 1  // (libmvec's atan2)
#endif
#endif

namespace gc {

namespace {

/// A face whose plane passes closer to eta than kNearPlane times the distance from eta to the face
/// (eta outside the face) is evaluated at that relative height and scaled (see the class comment).
constexpr double kNearPlane = 1e-3;
/// Weight sums smaller than this fraction of sum |w| count as zero.
constexpr double kZeroSum = 1e-250;
/// Points farther than this from the centre (in diameters, largest coordinate) take the far-field
/// rule: the cage lies within 1/2 of the centre, so every face is then at least 3.5 diameters away.
constexpr double kFarField = 4.0;
/// Gauss-Legendre points per direction of the far-field rule: the integrands are analytic with
/// their nearest singularity >= 7 half-lengths from each integration segment, so the rule's
/// relative error is below 14^-16 ~ 5e-19.
constexpr int kFarOrder = 8;

using std::atan2;
using std::sqrt;

double maxAbs(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

template <typename Real>
struct Vec3 {
  Real x, y, z;
};

template <typename Real>
Real dot(const Vec3<Real>& a, const Vec3<Real>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename Real>
Real dot(const glm::dvec3& a, const Vec3<Real>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename Real>
Vec3<Real> cross(const Vec3<Real>& a, const Vec3<Real>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename Real>
Vec3<Real> operator-(const glm::dvec3& a, const Vec3<Real>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename Real>
Vec3<Real> operator-(const Vec3<Real>& a, const Vec3<Real>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename Real>
Vec3<Real> operator+(const Vec3<Real>& a, const Vec3<Real>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename Real, typename S>
Vec3<Real> operator*(const S& s, const Vec3<Real>& a) {
  return {s * a.x, s * a.y, s * a.z};
}

/// Per point and vertex: r = v - eta and d = |r|.
template <typename Real>
struct VertexState {
  Vec3<Real> r;
  Real d;
};

/// Per point and undirected edge (a, b): N = r_a x r_b (= d_a d_b u_a x u_b, formed as r_a x (v_b -
/// v_a) so that it keeps its relative accuracy when eta is far) and q = theta / |N|, theta the
/// angle between r_a and r_b (q -> 1 / (d_a d_b) as theta -> 0).
template <typename Real>
struct EdgeState {
  Vec3<Real> n;
  Real q;
};

template <typename Real>
VertexState<Real> vertexState(const glm::dvec3& p, const Vec3<Real>& x) {
  VertexState<Real> s;
  s.r = p - x;
  s.d = sqrt(dot(s.r, s.r));
  return s;
}

template <typename Real>
EdgeState<Real> edgeState(const VertexState<Real>& a, const VertexState<Real>& b,
                          const glm::dvec3& ab) {
  EdgeState<Real> e;
  e.n = cross(a.r, Vec3<Real>{Real(ab.x), Real(ab.y), Real(ab.z)});
  const Real s = sqrt(dot(e.n, e.n));
  const Real c = dot(a.r, b.r);
  const Real theta = atan2(s, c);
  if (value(s) > 0.0)
    e.q = theta / s;
  else if (value(c) > 0.0)
    e.q = 1.0 / (a.d * b.d);
  else
    e.q = Real(0.0);
  return e;
}

/// The three weights beta_k / d_k of one face at height h = n . (v_a - eta) != 0, from the states
/// of its edges (edge k from corner k to k + 1, taken with sign[k]); out[k] belongs to corner k:
///   m = sum_k sign_k q_k N_k,   out[k + 2] = sign_k (N_k . m) / (4 A h).
template <typename Real>
void faceWeights(const std::array<double, 3>& sign, double inv4Area, const Real& h,
                 const EdgeState<Real>* e0, const EdgeState<Real>* e1, const EdgeState<Real>* e2,
                 Real out[3]) {
  const Real q0 = sign[0] * e0->q, q1 = sign[1] * e1->q, q2 = sign[2] * e2->q;
  const Vec3<Real> m = {q0 * e0->n.x + q1 * e1->n.x + q2 * e2->n.x,
                        q0 * e0->n.y + q1 * e1->n.y + q2 * e2->n.y,
                        q0 * e0->n.z + q1 * e1->n.z + q2 * e2->n.z};
  const Real f = inv4Area / h;
  out[2] = sign[0] * dot(e0->n, m) * f;
  out[0] = sign[1] * dot(e1->n, m) * f;
  out[1] = sign[2] * dot(e2->n, m) * f;
}

/// Closest point of the triangle (a, b, c) to p: its barycentric coordinates l and the squared
/// distance (region tests on the edge projections, as in Ericson, Real-Time Collision
/// Detection 5.1.5).
template <typename Real>
Real closestPoint(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                  const Vec3<Real>& p, Real l[3]) {
  const glm::dvec3 ab = b - a, ac = c - a;
  const Vec3<Real> ap = p - Vec3<Real>{Real(a.x), Real(a.y), Real(a.z)};
  const Real d1 = dot(ab, ap), d2 = dot(ac, ap);
  const double abab = glm::dot(ab, ab), abac = glm::dot(ab, ac), acac = glm::dot(ac, ac);
  // Edge projections from b and c: d3 = ab.(p - b), d4 = ac.(p - b), d5 = ab.(p - c), d6 = ac.(p -
  // c).
  const Real d3 = d1 - abab, d4 = d2 - abac, d5 = d1 - abac, d6 = d2 - acac;
  if (d1 <= 0.0 && d2 <= 0.0) {
    l[0] = 1.0, l[1] = 0.0, l[2] = 0.0;
  } else if (d3 >= 0.0 && d4 <= d3) {
    l[0] = 0.0, l[1] = 1.0, l[2] = 0.0;
  } else if (d6 >= 0.0 && d5 <= d6) {
    l[0] = 0.0, l[1] = 0.0, l[2] = 1.0;
  } else {
    const Real vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
      const Real t = d1 / (d1 - d3);
      l[0] = 1.0 - t, l[1] = t, l[2] = 0.0;
    } else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
      const Real t = d2 / (d2 - d6);
      l[0] = 1.0 - t, l[1] = 0.0, l[2] = t;
    } else if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
      const Real t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      l[0] = 0.0, l[1] = 1.0 - t, l[2] = t;
    } else {
      const Real inv = 1.0 / (va + vb + vc);
      l[1] = vb * inv, l[2] = vc * inv, l[0] = 1.0 - l[1] - l[2];
    }
  }
  const Vec3<Real> q = {l[0] * a.x + l[1] * b.x + l[2] * c.x, l[0] * a.y + l[1] * b.y + l[2] * c.y,
                        l[0] * a.z + l[1] * b.z + l[2] * c.z};
  const Vec3<Real> r = p - q;
  return dot(r, r);
}

/// The value v as a Real whose derivative with respect to eta_k is seed (none for double).
template <typename Real>
Real variable(double v, int k, double seed);
template <>
double variable<double>(double v, int, double) {
  return v;
}
template <>
Dual<3> variable<Dual<3>>(double v, int k, double seed) {
  Dual<3> r(v);
  r.d[k] = seed;
  return r;
}

inline void storeGradient(double, double*) {}
inline void storeGradient(const Dual<3>& a, double* g) {
  for (int k = 0; k < 3; ++k) g[k] = a.d[k];
}

/// Per-thread scratch of the scalar path (evaluate() stays const and thread-safe).
template <typename Real>
struct Scratch {
  std::vector<VertexState<Real>> vertex;
  std::vector<EdgeState<Real>> edge;
  std::vector<Real> w;
};

template <typename Real>
Scratch<Real>& scratch() {
  thread_local Scratch<Real> s;
  return s;
}

#if GC_MVC3D_AVX512
void edgeStatesAvx512(const VertexState<double>* vertex, const std::array<int, 2>* edges,
                      const glm::dvec3* edgeVec, int count, EdgeState<double>* out);
#endif

/// The states of count edges (vertex indices lower first, edgeVec their vectors).
template <typename Real>
void edgeStates(const VertexState<Real>* vertex, const std::array<int, 2>* edges,
                const glm::dvec3* edgeVec, int count, EdgeState<Real>* out) {
#if GC_MVC3D_AVX512
  if constexpr (std::is_same_v<Real, double>) {
    if (hasAvx512()) {
      edgeStatesAvx512(vertex, edges, edgeVec, count, out);
      return;
    }
  }
#endif
  for (int e = 0; e < count; ++e)
    out[e] = edgeState(vertex[edges[e][0]], vertex[edges[e][1]], edgeVec[e]);
}

/// Gauss-Legendre nodes and weights on [0, 1] (Newton's iteration on the Legendre polynomial).
struct GaussRule01 {
  std::array<double, kFarOrder> x, w;
};

const GaussRule01& gaussLegendre01() {
  static const GaussRule01 rule = [] {
    GaussRule01 r;
    const int n = kFarOrder;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < n; ++i) {
      double t = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-17) break;
      }
      r.x[i] = 0.5 * (1.0 - t);
      r.w[i] = 1.0 / ((1.0 - t * t) * dp * dp);  // 2 / ((1 - t^2) P_n'(t)^2), halved for [0, 1]
    }
    return r;
  }();
  return rule;
}

}  // namespace

MeanValueCoordinates3D::MeanValueCoordinates3D(const Cage3& cage) : nv_(int(cage.numVertices())) {
  for (std::size_t j = 0; j < cage.numFaces(); ++j)
    for (int k = 0; k < 3; ++k)
      if (cage.faces[j][k] < 0 || cage.faces[j][k] >= nv_)
        throw InvalidInput("mean value coordinates: face " + std::to_string(j) +
                           " refers to vertex " + std::to_string(cage.faces[j][k]) + " of " +
                           std::to_string(nv_));
  if (nv_ > 0) {
    glm::dvec3 lo = cage.vertices[0], hi = cage.vertices[0];
    for (const auto& v : cage.vertices) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    centre_ = 0.5 * (lo + hi);
    const double diameter = glm::length(hi - lo);
    if (diameter > 0.0 && std::isfinite(diameter)) scale_ = diameter;
  }
  tol_ = kOnCageRelativeTolerance;
  verts_.reserve(nv_);
  for (const auto& v : cage.vertices) verts_.push_back((v - centre_) / scale_);

  // Undirected edges, numbered in order of first use by the faces.
  std::unordered_map<std::uint64_t, int> edgeIndex;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    FaceData f;
    f.corner = cage.faces[j];
    const glm::dvec3 &a = verts_[f.corner[0]], &b = verts_[f.corner[1]], &c = verts_[f.corner[2]];
    const glm::dvec3 nScaled = glm::cross(b - a, c - a);
    const double twoArea = glm::length(nScaled);
    if (!(twoArea > 0.0)) continue;  // a degenerate face has no area to contribute
    f.n = nScaled / twoArea;
    f.inv4Area = 1.0 / (2.0 * twoArea);
    for (int k = 0; k < 3; ++k) {
      const int p = f.corner[k], q = f.corner[(k + 1) % 3];
      const int lo = std::min(p, q), hi = std::max(p, q);
      const std::uint64_t key = (std::uint64_t(unsigned(lo)) << 32) | unsigned(hi);
      auto it = edgeIndex.find(key);
      if (it == edgeIndex.end()) {
        it = edgeIndex.emplace(key, int(edgeVerts_.size())).first;
        edgeVerts_.push_back({lo, hi});
        edgeVec_.push_back(verts_[hi] - verts_[lo]);
      }
      f.edge[k] = it->second;
      f.edgeSign[k] = p == lo ? 1.0 : -1.0;
    }
    faces_.push_back(f);
  }
}

bool MeanValueCoordinates3D::evaluate(const Vec& eta, double* coeffs, double* grads) const {
  if (grads) return evaluateWith<Dual<3>>(eta, coeffs, grads);
  return evaluateWith<double>(eta, coeffs, nullptr);
}

template <typename Real>
bool MeanValueCoordinates3D::nearFace(const FaceData& f, const Real* xr, Real* out) const {
  const Vec3<Real> x = {xr[0], xr[1], xr[2]};
  const glm::dvec3 &a = verts_[f.corner[0]], &b = verts_[f.corner[1]], &c = verts_[f.corner[2]];
  const Vec3<Real> n = {Real(f.n.x), Real(f.n.y), Real(f.n.z)};
  // The face's own edges, from the same base vertex as the shared edge states (the same formula).
  auto faceAt = [&](const Vec3<Real>& p, const Real& h, Real* w) {
    const VertexState<Real> v[3] = {vertexState(a, p), vertexState(b, p), vertexState(c, p)};
    EdgeState<Real> e[3];
    for (int k = 0; k < 3; ++k) {
      const int p0 = k, p1 = (k + 1) % 3;
      const bool forward = f.edgeSign[k] > 0.0;
      e[k] = edgeState(v[forward ? p0 : p1], v[forward ? p1 : p0], edgeVec_[f.edge[k]]);
    }
    faceWeights(f.edgeSign, f.inv4Area, h, &e[0], &e[1], &e[2], w);
  };
  const Real h = dot(f.n, a - x);
  const double absH = std::abs(value(h));
  const Real dist2 = closestPoint(a, b, c, x, out);
  if (value(dist2) <= tol_ * tol_) return true;
  const Vec3<Real> foot = x + h * n;
  Real lf[3];
  const Real inPlane2 = closestPoint(a, b, c, foot, lf);
  if (absH > tol_ && !(absH < kNearPlane * std::sqrt(value(inPlane2)))) {
    faceAt(x, h, out);
    return false;
  }
  // In the plane outside the face (|h| <= tol) the contribution is 0; only its derivative remains.
  bool zeroValue = !(value(inPlane2) > 0.0);  // (foot point on the face: only by rounding here)
  if constexpr (std::is_same_v<Real, double>) zeroValue = zeroValue || absH <= tol_;
  if (zeroValue) {
    out[0] = out[1] = out[2] = Real(0.0);
    return false;
  }
  // w(h) / h = A + B h^2 + O(h^4) at fixed foot point: from the face seen at heights h0 and 2 h0
  // (Richardson), where the formula is accurate. For |h| <= tol: value 0, derivative A dh.
  const Real h0 = std::copysign(kNearPlane, value(h)) * sqrt(inPlane2);
  Real g[2][3];
  for (int level = 0; level < 2; ++level) {
    const Real hl = double(level + 1) * h0;
    faceAt(foot - hl * n, hl, g[level]);
  }
  const Real hUsed = absH > tol_ ? h : h - value(h);
  const Real t = (hUsed * hUsed) / (h0 * h0);
  for (int k = 0; k < 3; ++k) {
    const Real a0 = (4.0 * g[0][k] - 0.5 * g[1][k]) / (3.0 * h0),
               b0 = (0.5 * g[1][k] - g[0][k]) / (3.0 * h0);
    out[k] = hUsed * (a0 + b0 * t);
  }
  return false;
}

template <typename Real>
bool MeanValueCoordinates3D::evaluateWith(const Vec& eta, double* coeffs, double* grads) const {
  const int nv = nv_;
  if (nv == 0) return false;
  // Normalised point; far points take the far-field rule.
  const glm::dvec3 xn = (eta - centre_) / scale_;
  const double seed = 1.0 / scale_;
  const Vec3<Real> x = {variable<Real>(xn.x, 0, seed), variable<Real>(xn.y, 1, seed),
                        variable<Real>(xn.z, 2, seed)};
  if (!(maxAbs(xn) <= kFarField)) {
    const Real xr[3] = {x.x, x.y, x.z};
    farField(xr, coeffs, grads);
    return false;
  }

  Scratch<Real>& s = scratch<Real>();
  s.vertex.resize(nv);
  s.edge.resize(edgeVerts_.size());
  s.w.assign(nv, Real(0.0));

  auto writeBoundary = [&](const int* corner, const Real* l, int n) {
    std::fill(coeffs, coeffs + nv, 0.0);
    if (grads) std::fill(grads, grads + 3 * std::size_t(nv), 0.0);
    for (int k = 0; k < n; ++k) {
      coeffs[corner[k]] += value(l[k]);
      if (grads) {
        double g[3] = {0.0, 0.0, 0.0};
        storeGradient(l[k], g);
        for (int c = 0; c < 3; ++c) grads[std::size_t(corner[k]) * 3 + c] += g[c];
      }
    }
    return true;
  };

  for (int i = 0; i < nv; ++i) {
    s.vertex[i] = vertexState(verts_[i], x);
    if (value(s.vertex[i].d) <= tol_) {
      const Real one(1.0);
      return writeBoundary(&i, &one, 1);
    }
  }
  edgeStates(s.vertex.data(), edgeVerts_.data(), edgeVec_.data(), int(edgeVerts_.size()),
             s.edge.data());

  for (const FaceData& f : faces_) {
    const VertexState<Real>& va = s.vertex[f.corner[0]];
    const Real h = dot(f.n, va.r);
    const double dMin =
        std::min({value(va.d), value(s.vertex[f.corner[1]].d), value(s.vertex[f.corner[2]].d)});
    const double absH = std::abs(value(h));
    Real out[3];
    if (absH >= kNearPlane * dMin && absH > tol_) {
      faceWeights(f.edgeSign, f.inv4Area, h, &s.edge[f.edge[0]], &s.edge[f.edge[1]],
                  &s.edge[f.edge[2]], out);
    } else {
      const Real xr[3] = {x.x, x.y, x.z};
      if (nearFace(f, xr, out)) return writeBoundary(f.corner.data(), out, 3);
    }
    for (int k = 0; k < 3; ++k) s.w[f.corner[k]] += out[k];
  }

  Real sum(0.0);
  double sumAbs = 0.0;
  for (int i = 0; i < nv; ++i) {
    sum += s.w[i];
    sumAbs += std::abs(value(s.w[i]));
  }
  Real inv;
  if (std::abs(value(sum)) > kZeroSum * sumAbs)
    inv = 1.0 / sum;
  else if (sumAbs > 0.0)
    inv = Real(1.0 / sumAbs);
  else {
    for (int i = 0; i < nv; ++i) s.w[i] = Real(1.0);
    inv = Real(1.0 / nv);
  }
  for (int i = 0; i < nv; ++i) {
    const Real lambda = s.w[i] * inv;
    coeffs[i] = value(lambda);
    if (grads) storeGradient(lambda, grads + std::size_t(i) * 3);
  }
  return false;
}

template <typename Real>
void MeanValueCoordinates3D::farField(const Real* xr, double* coeffs, double* grads) const {
  // In units of M = max |x_k| (so that nothing overflows at any finite distance), with
  // rho = (y - x) / M for a cage point y:
  //   w_i = integral over the cage of hat_i(y) n.(y - x) / |y - x|^4 dA   (Ju et al.'s weights
  //         written on the faces: the solid angle element is n.(y - x) / |y - x|^3 dA)
  //       = M^-3 W_i,  W_i = integral of hat_i n.rho / |rho|^4 dA,
  //   sum_i w_i = - integral over the cage's volume of |y - x|^-4 dV   (divergence theorem; x is
  //         outside, and div(r / |r|^4) = -1 / |r|^4) = -M^-4 V,  V = integral of |rho|^-4 dV,
  // so lambda_i = -M W_i / V, with no cancellation in the denominator. The faces are integrated
  // in collapsed coordinates y = a + v (b - a) + v w (c - b) (Jacobian 2 A v, hats 1 - v,
  // v (1 - w), v w) and the volume as signed tetrahedra from the centre, y = u P(v, w) (Jacobian
  // u^2 v det[a, b, c]), both with a kFarOrder-point Gauss rule per direction.
  const int nv = nv_;
  const double M =
      std::max({std::abs(value(xr[0])), std::abs(value(xr[1])), std::abs(value(xr[2]))});
  const Vec3<Real> z = {xr[0] / M, xr[1] / M, xr[2] / M};
  Scratch<Real>& s = scratch<Real>();
  s.w.assign(nv, Real(0.0));
  Real volume(0.0);
  const GaussRule01& g = gaussLegendre01();
  auto inverseFourth = [&](const glm::dvec3& y) {  // |rho|^-4 and rho for the cage point y
    const Vec3<Real> rho = {y.x / M - z.x, y.y / M - z.y, y.z / M - z.z};
    const Real r2 = dot(rho, rho);
    return std::make_pair(Real(1.0) / (r2 * r2), rho);
  };
  for (const FaceData& f : faces_) {
    const glm::dvec3 &a = verts_[f.corner[0]], &b = verts_[f.corner[1]], &c = verts_[f.corner[2]];
    const double twoArea = 0.5 / f.inv4Area, det = glm::dot(a, glm::cross(b, c));
    Real wa(0.0), wb(0.0), wc(0.0), vol(0.0);
    for (int iv = 0; iv < kFarOrder; ++iv) {
      const double v = g.x[iv];
      for (int iw = 0; iw < kFarOrder; ++iw) {
        const double w = g.x[iw], weight = g.w[iv] * g.w[iw] * v;
        const glm::dvec3 P = a + v * (b - a) + (v * w) * (c - b);
        const auto [inv4, rho] = inverseFourth(P);
        const Real term = (weight * twoArea) * dot(f.n, rho) * inv4;
        wa += (1.0 - v) * term;
        wb += (v * (1.0 - w)) * term;
        wc += (v * w) * term;
        Real cone(0.0);
        for (int iu = 0; iu < kFarOrder; ++iu) {
          const double u = g.x[iu];
          cone += (g.w[iu] * u * u) * inverseFourth(u * P).first;
        }
        vol += weight * cone;
      }
    }
    s.w[f.corner[0]] += wa;
    s.w[f.corner[1]] += wb;
    s.w[f.corner[2]] += wc;
    volume += det * vol;
  }
  const Real inverseVolume = Real(1.0) / volume;
  for (int i = 0; i < nv; ++i) {
    const Real lambda = (s.w[i] * inverseVolume) * -M;  // in this order: M / V may overflow
    coeffs[i] = value(lambda);
    if (grads) storeGradient(lambda, grads + std::size_t(i) * 3);
  }
}

template void MeanValueCoordinates3D::farField<double>(const double*, double*, double*) const;
template void MeanValueCoordinates3D::farField<Dual<3>>(const Dual<3>*, double*, double*) const;
template bool MeanValueCoordinates3D::nearFace<double>(const FaceData&, const double*,
                                                        double*) const;
template bool MeanValueCoordinates3D::nearFace<Dual<3>>(const FaceData&, const Dual<3>*,
                                                         Dual<3>*) const;
template bool MeanValueCoordinates3D::evaluateWith<double>(const Vec&, double*, double*) const;
template bool MeanValueCoordinates3D::evaluateWith<Dual<3>>(const Vec&, double*, double*) const;

void MeanValueCoordinates3D::evaluateMany(const Vec* etas, int count, double* coeffs, double* grads,
                                          bool* onCage) const {
  if (count <= 0) return;
#if GC_MVC3D_AVX512
  if (hasAvx512() && nv_ > 0) {
    if (grads)
      evaluateManyAvx512<true>(etas, count, coeffs, grads, onCage);
    else
      evaluateManyAvx512<false>(etas, count, coeffs, nullptr, onCage);
    return;
  }
#endif
  if (grads) {
    // The coefficients as without gradients (the dual-number path rounds differently, and a bind
    // with gradients must store the same coordinates), then the gradients point by point.
    CoordinateKernel<3>::evaluateMany(etas, count, coeffs, nullptr, onCage);
    const std::size_t nc = std::size_t(nv_), n = std::size_t(count);
    std::vector<double> values(nc), row(3 * nc);
    for (std::size_t i = 0; i < n; ++i) {
      evaluate(etas[i], values.data(), row.data());
      for (std::size_t j = 0; j < 3 * nc; ++j) grads[j * n + i] = row[j];
    }
    return;
  }
  CoordinateKernel<3>::evaluateMany(etas, count, coeffs, nullptr, onCage);
}

void MeanValueCoordinates3D::evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                                        std::array<GradientMatrix<float>, 3>& gradients,
                                                        std::size_t firstRow, bool* onCage) const {
  if (count <= 0) return;
#if GC_MVC3D_AVX512
  if (hasAvx512() && nv_ > 0 && firstRow % 8 == 0) {
    evaluateManyAvx512<true>(etas, count, coeffs, nullptr, onCage, &gradients, firstRow);
    return;
  }
#endif
  CoordinateKernel<3>::evaluateManyFloatGradients(etas, count, coeffs, gradients, firstRow, onCage);
}

#if GC_MVC3D_AVX512
#pragma GCC push_options
#pragma GCC target("avx512f")

// glibc libmvec (>= 2.35), AVX-512 variant: 8 doubles per call, a few ulp.
extern "C" __m512d _ZGVeN8vv_atan2(__m512d, __m512d);

namespace {

/// The vectorised gradients redo lanes whose edge normal |N| (normalised units) is below this with
/// the scalar path: 1 / (|N|^2 (|N|^2 + (r_a . r_b)^2)) is then safe from underflow.
constexpr double kTinyNormal = 1e-60;

static_assert(sizeof(VertexState<double>) == 4 * sizeof(double),
              "VertexState<double> is r.x, r.y, r.z, d");
static_assert(sizeof(EdgeState<double>) == 4 * sizeof(double),
              "EdgeState<double> is n.x, n.y, n.z, q");

/// 64-byte aligned lanes of 8 doubles, reused by each thread.
__m512d* laneStorage(std::size_t lanes) { return reinterpret_cast<__m512d*>(threadLaneBuffer(8 * lanes)); }

/// Writes 8-lane column vectors as rows: lane l of the j-th vector put() goes to out[l * stride +
/// j] for the first `lanes` lanes, 8 columns at a time through an 8 x 8 transpose (contiguous
/// stores instead of a scatter per column).
class RowWriter {
 public:
  RowWriter(double* out, std::size_t stride, int lanes)
      : out_(out), stride_(stride), lanes_(lanes) {}
  void put(__m512d column) {
    block_[filled_++] = column;
    if (filled_ == 8) flush();
  }
  void finish() {
    if (filled_ > 0) flush();
  }

 private:
  void flush() {
    for (int j = filled_; j < 8; ++j) block_[j] = _mm512_setzero_pd();  // (not stored)
    // The maskz forms with a full mask: the plain ones start from _mm512_undefined_pd(), which
    // GCC 12 reports as maybe-uninitialized once inlined.
    __m512d t[8], u[8];
    // t[j]: lanes 0, 2, 4, 6 of columns j and j + 1 (j even); t[j + 1]: lanes 1, 3, 5, 7.
    for (int j = 0; j < 8; j += 2) {
      t[j] = _mm512_maskz_unpacklo_pd(0xFF, block_[j], block_[j + 1]);
      t[j + 1] = _mm512_maskz_unpackhi_pd(0xFF, block_[j], block_[j + 1]);
    }
    for (int j = 0; j < 8; j += 4)
      for (int k = 0; k < 2; ++k) {
        u[j + k] =
            _mm512_maskz_shuffle_f64x2(0xFF, t[j + k], t[j + k + 2], _MM_SHUFFLE(2, 0, 2, 0));
        u[j + k + 2] =
            _mm512_maskz_shuffle_f64x2(0xFF, t[j + k], t[j + k + 2], _MM_SHUFFLE(3, 1, 3, 1));
      }
    // u[0]: lanes 0, 4 of columns 0-3; u[1]: lanes 1, 5; u[2]: lanes 2, 6; u[3]: lanes 3, 7
    // (u[4..7] the same for columns 4-7).
    const __mmask8 mask = __mmask8((1u << filled_) - 1u);
    for (int k = 0; k < 4; ++k) {
      if (k < lanes_)
        _mm512_mask_storeu_pd(
            out_ + std::size_t(k) * stride_ + column_, mask,
            _mm512_maskz_shuffle_f64x2(0xFF, u[k], u[k + 4], _MM_SHUFFLE(2, 0, 2, 0)));
      if (k + 4 < lanes_)
        _mm512_mask_storeu_pd(
            out_ + std::size_t(k + 4) * stride_ + column_, mask,
            _mm512_maskz_shuffle_f64x2(0xFF, u[k], u[k + 4], _MM_SHUFFLE(3, 1, 3, 1)));
    }
    column_ += std::size_t(filled_);
    filled_ = 0;
  }

  double* out_;
  std::size_t stride_, column_ = 0;
  int lanes_, filled_ = 0;
  __m512d block_[8];
};

/// edgeState() for 8 edges at a time (one point): the same formula, libmvec's atan2.
void edgeStatesAvx512(const VertexState<double>* vertex, const std::array<int, 2>* edges,
                      const glm::dvec3* edgeVec, int count, EdgeState<double>* out) {
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  for (int first = 0; first < count; first += 8) {
    const int lanes = std::min(8, count - first);
    alignas(64) double in[10][8];  // r_a (x, y, z), r_b (x, y, z), edge vector (x, y, z), d_a d_b
    for (int l = 0; l < 8; ++l) {
      const int e = first + std::min(l, lanes - 1);
      const VertexState<double>& a = vertex[edges[e][0]];
      const VertexState<double>& b = vertex[edges[e][1]];
      in[0][l] = a.r.x, in[1][l] = a.r.y, in[2][l] = a.r.z;
      in[3][l] = b.r.x, in[4][l] = b.r.y, in[5][l] = b.r.z;
      in[6][l] = edgeVec[e].x, in[7][l] = edgeVec[e].y, in[8][l] = edgeVec[e].z;
      in[9][l] = a.d * b.d;
    }
    const __m512d ax = _mm512_load_pd(in[0]), ay = _mm512_load_pd(in[1]),
                  az = _mm512_load_pd(in[2]);
    const __m512d bx = _mm512_load_pd(in[3]), by = _mm512_load_pd(in[4]),
                  bz = _mm512_load_pd(in[5]);
    const __m512d ex = _mm512_load_pd(in[6]), ey = _mm512_load_pd(in[7]),
                  ez = _mm512_load_pd(in[8]);
    const __m512d cx = _mm512_fmsub_pd(ay, ez, _mm512_mul_pd(az, ey));
    const __m512d cy = _mm512_fmsub_pd(az, ex, _mm512_mul_pd(ax, ez));
    const __m512d cz = _mm512_fmsub_pd(ax, ey, _mm512_mul_pd(ay, ex));
    const __m512d sn = _mm512_maskz_sqrt_pd(
        0xFF, _mm512_fmadd_pd(cx, cx, _mm512_fmadd_pd(cy, cy, _mm512_mul_pd(cz, cz))));
    const __m512d cs = _mm512_fmadd_pd(ax, bx, _mm512_fmadd_pd(ay, by, _mm512_mul_pd(az, bz)));
    const __mmask8 degenerate = _mm512_cmp_pd_mask(sn, zero, _CMP_LE_OQ);
    const __mmask8 aligned = degenerate & _mm512_cmp_pd_mask(cs, zero, _CMP_GT_OQ);
    __m512d q = _mm512_maskz_div_pd(__mmask8(~degenerate), _ZGVeN8vv_atan2(sn, cs),
                                    _mm512_mask_blend_pd(degenerate, sn, one));
    q = _mm512_mask_div_pd(q, aligned, one, _mm512_load_pd(in[9]));
    alignas(64) double res[4][8];
    _mm512_store_pd(res[0], cx), _mm512_store_pd(res[1], cy), _mm512_store_pd(res[2], cz);
    _mm512_store_pd(res[3], q);
    for (int l = 0; l < lanes; ++l) {
      EdgeState<double>& o = out[first + l];
      o.n = {res[0][l], res[1][l], res[2][l]};
      o.q = res[3][l];
    }
  }
}

}  // namespace

template <bool Gradients>
void MeanValueCoordinates3D::evaluateManyAvx512(const Vec* etas, int count, double* coeffs,
                                                double* grads, bool* onCage,
                                                std::array<GradientMatrix<float>, 3>* tiles,
                                                std::size_t firstRow) const {
  // (Sizes and the cage's arrays in locals: __m512d may alias anything, so every lane store would
  // make the loops load them again.)
  const int nv = nv_, ne = int(edgeVerts_.size());
  const glm::dvec3* const verts = verts_.data();
  const std::array<int, 2>* const edgeVerts = edgeVerts_.data();
  const glm::dvec3* const edgeVec = edgeVec_.data();
  const FaceData* const faces = faces_.data();
  // Per vertex r (x, y, z), d and w; per edge N (x, y, z) and q; each 8 points wide. With
  // gradients also grad w per vertex, grad q (x, y, z, in normalised units) and |N|^2 per edge, and
  // 1 / h per face.
  const int nf = int(faces_.size());
  constexpr std::size_t vertexLanes = Gradients ? 8 : 5, edgeLanes = Gradients ? 8 : 4;
  __m512d* rx = laneStorage(vertexLanes * nv + edgeLanes * ne + (Gradients ? std::size_t(nf) : 0));
  __m512d* ry = rx + nv;
  __m512d* rz = ry + nv;
  __m512d* dist = rz + nv;
  __m512d* w = dist + nv;
  __m512d* nx = w + nv;
  __m512d* ny = nx + ne;
  __m512d* nz = ny + ne;
  __m512d* q = nz + ne;
  __m512d* gwx = Gradients ? q + ne : nullptr;
  __m512d* gwy = Gradients ? gwx + nv : nullptr;
  __m512d* gwz = Gradients ? gwy + nv : nullptr;
  __m512d* gqx = Gradients ? gwz + nv : nullptr;
  __m512d* gqy = Gradients ? gqx + ne : nullptr;
  __m512d* gqz = Gradients ? gqy + ne : nullptr;
  __m512d* nn = Gradients ? gqz + ne : nullptr;
  __m512d* invHeight = Gradients ? nn + ne : nullptr;  // per face 1 / h, 0 where near its plane
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d tol = _mm512_set1_pd(tol_), nearPlane = _mm512_set1_pd(kNearPlane);
  const __m512d zeroSum = _mm512_set1_pd(kZeroSum), tinyNormal = _mm512_set1_pd(kTinyNormal);
  const std::size_t gradRow = 3 * std::size_t(nv);
  thread_local std::vector<std::array<int, 2>> nearPairs;  // (lane, face) near the face's plane
  BatchGradients<3> out(grads, std::size_t(count), tiles, firstRow);  // (used with Gradients)

  for (int first = 0; first < count; first += 8) {
    const int lanes = std::min(8, count - first);
    alignas(64) double px[8], py[8], pz[8];
    __mmask8 special = 0;
    for (int l = 0; l < 8; ++l) {
      glm::dvec3 xn = (etas[first + std::min(l, lanes - 1)] - centre_) / scale_;
      if (!(maxAbs(xn) <= kFarField)) {  // redone by the scalar path; keep the lane finite
        special |= __mmask8(1u << l);
        xn = glm::dvec3(0.0);
      }
      px[l] = xn.x, py[l] = xn.y, pz[l] = xn.z;
    }
    const __m512d x = _mm512_load_pd(px), y = _mm512_load_pd(py), z = _mm512_load_pd(pz);

    for (int i = 0; i < nv; ++i) {
      const glm::dvec3& p = verts[i];
      const __m512d ax = _mm512_sub_pd(_mm512_set1_pd(p.x), x);
      const __m512d ay = _mm512_sub_pd(_mm512_set1_pd(p.y), y);
      const __m512d az = _mm512_sub_pd(_mm512_set1_pd(p.z), z);
      const __m512d d = _mm512_maskz_sqrt_pd(
          0xFF, _mm512_fmadd_pd(ax, ax, _mm512_fmadd_pd(ay, ay, _mm512_mul_pd(az, az))));
      special |= _mm512_cmp_pd_mask(d, tol, _CMP_LE_OQ);
      rx[i] = ax, ry[i] = ay, rz[i] = az, dist[i] = d, w[i] = zero;
      if constexpr (Gradients) gwx[i] = zero, gwy[i] = zero, gwz[i] = zero;
    }

    for (int e = 0; e < ne; ++e) {
      const int a = edgeVerts[e][0], b = edgeVerts[e][1];
      const glm::dvec3& ev = edgeVec[e];
      const __m512d ex = _mm512_set1_pd(ev.x), ey = _mm512_set1_pd(ev.y), ez = _mm512_set1_pd(ev.z);
      const __m512d cx = _mm512_fmsub_pd(ry[a], ez, _mm512_mul_pd(rz[a], ey));
      const __m512d cy = _mm512_fmsub_pd(rz[a], ex, _mm512_mul_pd(rx[a], ez));
      const __m512d cz = _mm512_fmsub_pd(rx[a], ey, _mm512_mul_pd(ry[a], ex));
      const __m512d s2 =
          _mm512_fmadd_pd(cx, cx, _mm512_fmadd_pd(cy, cy, _mm512_mul_pd(cz, cz)));  // |N|^2
      const __m512d sn = _mm512_maskz_sqrt_pd(0xFF, s2);
      const __m512d cs =
          _mm512_fmadd_pd(rx[a], rx[b], _mm512_fmadd_pd(ry[a], ry[b], _mm512_mul_pd(rz[a], rz[b])));
      const __mmask8 degenerate = _mm512_cmp_pd_mask(sn, zero, _CMP_LE_OQ);
      special |= degenerate;  // eta on the edge's line: the scalar path takes the limit
      const __m512d theta = _ZGVeN8vv_atan2(sn, cs);
      nx[e] = cx, ny[e] = cy, nz[e] = cz;
      if constexpr (!Gradients) {
        q[e] = _mm512_maskz_div_pd(__mmask8(~degenerate), theta,
                                   _mm512_mask_blend_pd(degenerate, sn, one));
      } else {
        // One division gives 1/s^2 and atan2's 1/(s^2 + c^2): t = 1 / (s^2 (s^2 + c^2)). Lanes
        // with s below kTinyNormal (s^4 could underflow) are redone by the scalar path.
        //   grad s = (N x g) / s,  grad c = -(r_a + r_b),
        //   grad theta = (c grad s + s (r_a + r_b)) / (s^2 + c^2),
        //   grad q = (grad theta - q grad s) / s = (N x g) (c / (s^2 + c^2) - q) / s^2
        //            + (r_a + r_b) / (s^2 + c^2).
        const __mmask8 tiny = degenerate | _mm512_cmp_pd_mask(sn, tinyNormal, _CMP_LT_OQ);
        special |= tiny;
        const __m512d r2 = _mm512_fmadd_pd(cs, cs, s2);
        nn[e] = s2;
        const __m512d t = _mm512_maskz_div_pd(
            __mmask8(~tiny), one, _mm512_mask_blend_pd(tiny, _mm512_mul_pd(s2, r2), one));
        const __m512d invS2 = _mm512_mul_pd(r2, t), invR2 = _mm512_mul_pd(s2, t);
        const __m512d qe = _mm512_mul_pd(theta, _mm512_mul_pd(sn, invS2));
        q[e] = qe;
        const __m512d alpha = _mm512_mul_pd(_mm512_fmsub_pd(cs, invR2, qe), invS2);
        const __m512d kx = _mm512_fmsub_pd(cy, ez, _mm512_mul_pd(cz, ey));
        const __m512d ky = _mm512_fmsub_pd(cz, ex, _mm512_mul_pd(cx, ez));
        const __m512d kz = _mm512_fmsub_pd(cx, ey, _mm512_mul_pd(cy, ex));
        gqx[e] = _mm512_fmadd_pd(alpha, kx, _mm512_mul_pd(invR2, _mm512_add_pd(rx[a], rx[b])));
        gqy[e] = _mm512_fmadd_pd(alpha, ky, _mm512_mul_pd(invR2, _mm512_add_pd(ry[a], ry[b])));
        gqz[e] = _mm512_fmadd_pd(alpha, kz, _mm512_mul_pd(invR2, _mm512_add_pd(rz[a], rz[b])));
      }
    }

    nearPairs.clear();
    // The height h = n . (v_a - eta) of face j and the lanes near its plane (noted in nearPairs).
    auto height = [&](int j, __mmask8& near) {
      const FaceData& f = faces[j];
      const int a = f.corner[0], b = f.corner[1], c = f.corner[2];
      const __m512d h =
          _mm512_fmadd_pd(_mm512_set1_pd(f.n.x), rx[a],
                          _mm512_fmadd_pd(_mm512_set1_pd(f.n.y), ry[a],
                                          _mm512_mul_pd(_mm512_set1_pd(f.n.z), rz[a])));
      const __m512d absH = _mm512_abs_pd(h);
      const __m512d dMin =
          _mm512_maskz_min_pd(0xFF, dist[a], _mm512_maskz_min_pd(0xFF, dist[b], dist[c]));
      near = _mm512_cmp_pd_mask(absH, _mm512_mul_pd(nearPlane, dMin), _CMP_LT_OQ) |
             _mm512_cmp_pd_mask(absH, tol, _CMP_LE_OQ);
      if (near)
        for (int l = 0; l < 8; ++l)
          if (near & (1u << l)) nearPairs.push_back({l, j});
      return _mm512_mask_blend_pd(near, h, one);  // 1 where near (masked out below)
    };
    if constexpr (Gradients) {
      // 1 / h of two faces from one division: 1 / (h_j h_{j+1}) (|h| lies between tol and 10).
      for (int j = 0; j < nf; j += 2) {
        __mmask8 near0 = 0, near1 = 0;
        const __m512d h0 = height(j, near0), h1 = j + 1 < nf ? height(j + 1, near1) : one;
        const __m512d inv = _mm512_div_pd(one, _mm512_mul_pd(h0, h1));
        invHeight[j] = _mm512_maskz_mul_pd(__mmask8(~near0), h1, inv);
        if (j + 1 < nf) invHeight[j + 1] = _mm512_maskz_mul_pd(__mmask8(~near1), h0, inv);
      }
    }
    for (int j = 0; j < nf; ++j) {
      const FaceData& f = faces[j];
      const int a = f.corner[0], b = f.corner[1], c = f.corner[2];
      const int e0 = f.edge[0], e1 = f.edge[1], e2 = f.edge[2];
      if constexpr (!Gradients) {
        __mmask8 near = 0;
        const __m512d h = height(j, near);
        const __m512d fac = _mm512_maskz_div_pd(__mmask8(~near), _mm512_set1_pd(f.inv4Area), h);
        const __m512d q0 = _mm512_mul_pd(_mm512_set1_pd(f.edgeSign[0]), q[e0]);
        const __m512d q1 = _mm512_mul_pd(_mm512_set1_pd(f.edgeSign[1]), q[e1]);
        const __m512d q2 = _mm512_mul_pd(_mm512_set1_pd(f.edgeSign[2]), q[e2]);
        const __m512d mx =
            _mm512_fmadd_pd(q0, nx[e0], _mm512_fmadd_pd(q1, nx[e1], _mm512_mul_pd(q2, nx[e2])));
        const __m512d my =
            _mm512_fmadd_pd(q0, ny[e0], _mm512_fmadd_pd(q1, ny[e1], _mm512_mul_pd(q2, ny[e2])));
        const __m512d mz =
            _mm512_fmadd_pd(q0, nz[e0], _mm512_fmadd_pd(q1, nz[e1], _mm512_mul_pd(q2, nz[e2])));
        auto project = [&](int e, double sign) {
          const __m512d dotNm =
              _mm512_fmadd_pd(nx[e], mx, _mm512_fmadd_pd(ny[e], my, _mm512_mul_pd(nz[e], mz)));
          return _mm512_mul_pd(dotNm, _mm512_mul_pd(_mm512_set1_pd(sign), fac));
        };
        w[c] = _mm512_add_pd(w[c], project(e0, f.edgeSign[0]));
        w[a] = _mm512_add_pd(w[a], project(e1, f.edgeSign[1]));
        w[b] = _mm512_add_pd(w[b], project(e2, f.edgeSign[2]));
      } else {
        // With the face's own edge k (corner k to k + 1): N'_k = sign_k N_k = r_k x r_{k+1} and
        // g_k = v_{k+1} - v_k, so dN'_k = g_k x d eta (d r = -d eta) and grad (u . N'_k) = u x g_k
        // for a fixed u. With m = sum_j q_j N'_j, P_kj = N'_k . N'_j and fac = 1 / (4 A h):
        //   w_{k+2} = (N'_k . m) fac = sum_j P_kj q_j fac,
        //   grad w_{k+2} = (m x g_k + N'_k x G + sum_j P_kj grad q_j) fac + w_{k+2} n / h,
        // G = sum_j q_j g_j (grad h = -n). (The sum of the first and last terms is also 2 W_t N'_k
        // fac, W_t = sum_k w_k, but W_t cancels far from the face: that form loses digits.)
        const __m512d invH = invHeight[j];
        const __m512d fac = _mm512_mul_pd(_mm512_set1_pd(f.inv4Area), invH);
        const __m512d hx = _mm512_mul_pd(_mm512_set1_pd(f.n.x), invH);
        const __m512d hy = _mm512_mul_pd(_mm512_set1_pd(f.n.y), invH);
        const __m512d hz = _mm512_mul_pd(_mm512_set1_pd(f.n.z), invH);
        const int edge[3] = {e0, e1, e2};
        __m512d Nx[3], Ny[3], Nz[3], qk[3];
        glm::dvec3 g[3];
        for (int k = 0; k < 3; ++k) {
          const __m512d sign = _mm512_set1_pd(f.edgeSign[k]);
          Nx[k] = _mm512_mul_pd(sign, nx[edge[k]]);
          Ny[k] = _mm512_mul_pd(sign, ny[edge[k]]);
          Nz[k] = _mm512_mul_pd(sign, nz[edge[k]]);
          qk[k] = _mm512_mul_pd(fac, q[edge[k]]);  // q_j fac
          g[k] = f.edgeSign[k] * edgeVec[edge[k]];
        }
        auto combine = [&](const __m512d* s, const __m512d* v) {
          return _mm512_fmadd_pd(s[0], v[0],
                                 _mm512_fmadd_pd(s[1], v[1], _mm512_mul_pd(s[2], v[2])));
        };
        auto combineConstants = [&](const __m512d* s, double c0, double c1, double c2) {
          return _mm512_fmadd_pd(
              s[0], _mm512_set1_pd(c0),
              _mm512_fmadd_pd(s[1], _mm512_set1_pd(c1), _mm512_mul_pd(s[2], _mm512_set1_pd(c2))));
        };
        // m fac and G fac.
        const __m512d mx = combine(qk, Nx), my = combine(qk, Ny), mz = combine(qk, Nz);
        const __m512d Gx = combineConstants(qk, g[0].x, g[1].x, g[2].x);
        const __m512d Gy = combineConstants(qk, g[0].y, g[1].y, g[2].y);
        const __m512d Gz = combineConstants(qk, g[0].z, g[1].z, g[2].z);
        auto dotN = [&](int i, int k) {
          return _mm512_fmadd_pd(Nx[i], Nx[k],
                                 _mm512_fmadd_pd(Ny[i], Ny[k], _mm512_mul_pd(Nz[i], Nz[k])));
        };
        // P fac (|N'_k|^2 = |N_k|^2 from the edge).
        const __m512d p01 = _mm512_mul_pd(fac, dotN(0, 1)), p02 = _mm512_mul_pd(fac, dotN(0, 2)),
                      p12 = _mm512_mul_pd(fac, dotN(1, 2));
        const __m512d gram[3][3] = {{_mm512_mul_pd(fac, nn[e0]), p01, p02},
                                    {p01, _mm512_mul_pd(fac, nn[e1]), p12},
                                    {p02, p12, _mm512_mul_pd(fac, nn[e2])}};
        // (Loaded before the sums are stored: the compiler cannot tell the lanes apart.)
        const __m512d gqxk[3] = {gqx[e0], gqx[e1], gqx[e2]};
        const __m512d gqyk[3] = {gqy[e0], gqy[e1], gqy[e2]};
        const __m512d gqzk[3] = {gqz[e0], gqz[e1], gqz[e2]};
        const int opposite[3] = {c, a, b};  // corner k + 2
        for (int k = 0; k < 3; ++k) {
          const int v = opposite[k];
          const __m512d* pk = gram[k];
          const __m512d wk =
              _mm512_fmadd_pd(Nx[k], mx, _mm512_fmadd_pd(Ny[k], my, _mm512_mul_pd(Nz[k], mz)));
          w[v] = _mm512_add_pd(w[v], wk);
          // One component of the gradient: (mb gc - mc gb) + (nb Gc - nc Gb) is that of the cross
          // products, na that of n / h; two short chains added to the sum once (the sums of
          // faces sharing a corner follow one another).
          auto component = [&](const __m512d& sum, const __m512d* gq, const __m512d& na,
                               const __m512d& mb, double gc, const __m512d& mc, double gb,
                               const __m512d& nb, const __m512d& Gc, const __m512d& nc,
                               const __m512d& Gb) {
            __m512d r0 = _mm512_fmadd_pd(
                pk[0], gq[0], _mm512_fmadd_pd(pk[1], gq[1], _mm512_mul_pd(pk[2], gq[2])));
            r0 = _mm512_fmadd_pd(wk, na, r0);
            __m512d r1 = _mm512_fmsub_pd(nb, Gc, _mm512_mul_pd(nc, Gb));
            r1 = _mm512_fmadd_pd(mb, _mm512_set1_pd(gc), r1);
            r1 = _mm512_fnmadd_pd(mc, _mm512_set1_pd(gb), r1);
            return _mm512_add_pd(sum, _mm512_add_pd(r0, r1));
          };
          gwx[v] = component(gwx[v], gqxk, hx, my, g[k].z, mz, g[k].y, Ny[k], Gz, Nz[k], Gy);
          gwy[v] = component(gwy[v], gqyk, hy, mz, g[k].x, mx, g[k].z, Nz[k], Gx, Nx[k], Gz);
          gwz[v] = component(gwz[v], gqzk, hz, mx, g[k].y, my, g[k].x, Nx[k], Gy, Ny[k], Gx);
        }
      }
    }

    // Faces near their plane: the scalar contribution, lane by lane (the vector one was masked to
    // 0); with gradients the dual-number one, seeded in normalised units like the lanes.
    for (const auto& pair : nearPairs) {
      const int l = pair[0];
      if (special & (1u << l)) continue;
      const FaceData& f = faces[pair[1]];
      if constexpr (!Gradients) {
        const double xl[3] = {px[l], py[l], pz[l]};
        double out[3];
        if (nearFace(f, xl, out)) {
          special |= __mmask8(1u << l);
          continue;
        }
        for (int k = 0; k < 3; ++k) reinterpret_cast<double*>(&w[f.corner[k]])[l] += out[k];
      } else {
        const Dual<3> xl[3] = {variable<Dual<3>>(px[l], 0, 1.0), variable<Dual<3>>(py[l], 1, 1.0),
                               variable<Dual<3>>(pz[l], 2, 1.0)};
        Dual<3> out[3];
        if (nearFace(f, xl, out)) {
          special |= __mmask8(1u << l);
          continue;
        }
        for (int k = 0; k < 3; ++k) {
          const int v = f.corner[k];
          reinterpret_cast<double*>(&w[v])[l] += out[k].v;
          reinterpret_cast<double*>(&gwx[v])[l] += out[k].d[0];
          reinterpret_cast<double*>(&gwy[v])[l] += out[k].d[1];
          reinterpret_cast<double*>(&gwz[v])[l] += out[k].d[2];
        }
      }
    }

    __m512d sum = zero, sumAbs = zero;
    for (int i = 0; i < nv; ++i) {
      sum = _mm512_add_pd(sum, w[i]);
      sumAbs = _mm512_add_pd(sumAbs, _mm512_abs_pd(w[i]));
    }
    special |= _mm512_cmp_pd_mask(_mm512_abs_pd(sum), _mm512_mul_pd(zeroSum, sumAbs), _CMP_LE_OQ);
    const __m512d inv =
        _mm512_maskz_div_pd(__mmask8(~special), one, _mm512_mask_blend_pd(special, sum, one));
    RowWriter coeffRows(coeffs + std::size_t(first) * nv, std::size_t(nv), lanes);
    if constexpr (!Gradients) {
      for (int i = 0; i < nv; ++i) coeffRows.put(_mm512_mul_pd(w[i], inv));
    } else {
      // grad lambda_i = (grad w_i - lambda_i grad W) / W, and d/d eta = (1 / scale) d/d x.
      __m512d sx = zero, sy = zero, sz = zero;
      for (int i = 0; i < nv; ++i) {
        sx = _mm512_add_pd(sx, gwx[i]);
        sy = _mm512_add_pd(sy, gwy[i]);
        sz = _mm512_add_pd(sz, gwz[i]);
      }
      const __m512d invScaled = _mm512_mul_pd(inv, _mm512_set1_pd(1.0 / scale_));
      const auto grad = out.batch(first, lanes);
      for (int i = 0; i < nv; ++i) {
        const __m512d lambda = _mm512_mul_pd(w[i], inv);
        coeffRows.put(lambda);
        grad.store(std::size_t(i), _mm512_mul_pd(_mm512_fnmadd_pd(lambda, sx, gwx[i]), invScaled),
                                   _mm512_mul_pd(_mm512_fnmadd_pd(lambda, sy, gwy[i]), invScaled),
                                   _mm512_mul_pd(_mm512_fnmadd_pd(lambda, sz, gwz[i]), invScaled));
      }
    }
    coeffRows.finish();
    for (int l = 0; l < lanes; ++l) {
      const std::size_t row = std::size_t(first + l);
      if (special & (1u << l)) {
        // The coefficients from the double path, as without gradients (the dual-number path
        // rounds differently); the gradients from the dual numbers, into their columns.
        onCage[row] = evaluateWith<double>(etas[row], coeffs + row * nv, nullptr);
        if constexpr (Gradients) {
          thread_local std::vector<double> values, gradRowValues;
          values.resize(std::size_t(nv));
          gradRowValues.resize(gradRow);
          evaluateWith<Dual<3>>(etas[row], values.data(), gradRowValues.data());
          out.storeRow(int(row), gradRowValues.data(), std::size_t(nv));
        }
      } else {
        onCage[row] = false;
      }
    }
  }
}

// Instantiated here, under the target pragma: an implicit instantiation (from evaluateMany above)
// would be compiled without AVX-512 where the build does not enable it globally.
template void MeanValueCoordinates3D::evaluateManyAvx512<false>(
    const Vec*, int, double*, double*, bool*, std::array<GradientMatrix<float>, 3>*, std::size_t) const;
template void MeanValueCoordinates3D::evaluateManyAvx512<true>(
    const Vec*, int, double*, double*, bool*, std::array<GradientMatrix<float>, 3>*, std::size_t) const;

#pragma GCC pop_options
#endif

}  // namespace gc
