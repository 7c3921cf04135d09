// 3D Green Coordinates: closed-form solid-angle evaluation, scalar with gradients and AVX-512 batches.
#include "core/coordinates/green_coordinates_3d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "core/coordinates/avx512_batch.h"
#include "core/coordinates/lane_buffer.h"

#if GC_AVX512_BATCHES && defined(__GLIBC__)
#if __GLIBC_PREREQ(2, 35)
#define GC_GREEN3D_AVX512 1  // (libmvec's log1p and atan2)
#endif
#endif

namespace gc {

namespace {

constexpr double kInv4Pi = 0.079577471545947667884;  // 1 / (4 pi)
/// I_e is set to 0 (its multipliers d_e and h vanish there) when L (s + L) / q would exceed 1e300.
constexpr double kTinyRatio = 1e-300;
/// Beyond this many diameters from the cage centre a 7-point face quadrature replaces the closed form.
constexpr double kFarFieldDiameters = 1e3;
/// An edge counts as near eta when q = |A||B| + A.B < kNearEdge |A||B| (angle AB within ~1.4e-3 of pi):
/// then the solid angles of its faces take the stable near-edge form (the plain form loses about
/// eps / sqrt(kNearEdge) there, 1e-13).
constexpr double kNearEdge = 1e-6;

/// Euclidean length without overflow for any finite w.
double safeLength(const glm::dvec3& w) {
  const double s = std::max({std::abs(w.x), std::abs(w.y), std::abs(w.z)});
  if (!(s > 0.0)) return 0.0;
  return s * glm::length(w / s);
}

/// Per-point scratch of the scalar path (one per thread; evaluate() stays const and thread-safe).
struct Scratch {
  std::vector<glm::dvec3> a, unitA;                   // per vertex: A = v - eta, A / |A|
  std::vector<double> len;                            // per vertex: |A|
  std::vector<double> integral, dot, nearness;        // per edge: I_e, A.B, q / (|A||B|)
  std::vector<glm::dvec3> cross, gradI, gradOmega;    // per edge: A x B, grad I_e, Biot-Savart term
};

}  // namespace

GreenCoordinates3D::GreenCoordinates3D(const Cage3& cage)
    : nv_(int(cage.numVertices())), nf_(int(cage.numFaces())), verts_(cage.vertices) {
  diameter_ = cageDiameter(cage);
  onCageTol_ = kOnCageRelativeTolerance * diameter_;
  farRadius_ = kFarFieldDiameters * diameter_;
  if (nv_ > 0) {
    glm::dvec3 lo = verts_[0], hi = verts_[0];
    for (const auto& v : verts_) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    centre_ = 0.5 * (lo + hi);
  }

  // Undirected edges: sort (lower, higher, face, k) and merge equal pairs.
  struct HalfEdge {
    int lo, hi, face, k;
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * std::size_t(nf_));
  for (int j = 0; j < nf_; ++j)
    for (int k = 0; k < 3; ++k) {
      const int a = cage.faces[j][k], b = cage.faces[j][(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), j, k});
    }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  faces_.resize(nf_);
  for (std::size_t i = 0; i < half.size(); ++i) {
    if (i == 0 || half[i].lo != half[i - 1].lo || half[i].hi != half[i - 1].hi) {
      edgeVerts_.push_back({half[i].lo, half[i].hi});
      edgeVec_.push_back(verts_[half[i].hi] - verts_[half[i].lo]);
      edgeLen_.push_back(glm::length(edgeVec_.back()));
    }
    FaceData& f = faces_[half[i].face];
    f.edge[half[i].k] = int(edgeVerts_.size()) - 1;
    f.edgeDir[half[i].k] = cage.faces[half[i].face][half[i].k] == half[i].lo ? 1.0 : -1.0;
  }
  ne_ = int(edgeVerts_.size());
  // Edges renumbered in order of first use by the faces: the face loops then find a face's edges
  // near those of the faces before it (for large cages the per-edge lanes outgrow the cache).
  std::vector<int> renumber(edgeVerts_.size(), -1);
  int next = 0;
  for (FaceData& f : faces_)
    for (int& e : f.edge) {
      if (renumber[std::size_t(e)] < 0) renumber[std::size_t(e)] = next++;
      e = renumber[std::size_t(e)];
    }
  std::vector<std::array<int, 2>> verts(edgeVerts_.size());
  std::vector<glm::dvec3> vecs(edgeVerts_.size());
  std::vector<double> lens(edgeVerts_.size());
  for (std::size_t e = 0; e < renumber.size(); ++e) {
    verts[std::size_t(renumber[e])] = edgeVerts_[e];
    vecs[std::size_t(renumber[e])] = edgeVec_[e];
    lens[std::size_t(renumber[e])] = edgeLen_[e];
  }
  edgeVerts_ = std::move(verts);
  edgeVec_ = std::move(vecs);
  edgeLen_ = std::move(lens);

  for (int j = 0; j < nf_; ++j) {
    FaceData& f = faces_[j];
    glm::dvec3 p[3];
    for (int k = 0; k < 3; ++k) {
      f.corner[k] = cage.faces[j][k];
      p[k] = verts_[f.corner[k]];
    }
    const glm::dvec3 cr = glm::cross(p[1] - p[0], p[2] - p[0]);
    f.twoArea = glm::length(cr);
    f.area = 0.5 * f.twoArea;
    f.centroid = (p[0] + p[1] + p[2]) / 3.0;
    const bool ok = f.twoArea > 0.0;
    f.n = ok ? cr / f.twoArea : glm::dvec3(0.0);
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 e = p[(k + 1) % 3] - p[k];
      const glm::dvec3 eNext = p[(k + 2) % 3] - p[(k + 1) % 3];
      const double len = glm::length(e);
      f.m[k] = ok && len > 0.0 ? glm::cross(e, f.n) / len : glm::dvec3(0.0);
      f.beta[k] = ok ? glm::cross(f.n, eNext) / f.twoArea : glm::dvec3(0.0);
    }
    for (int k = 0; k < 3; ++k)
      for (int e = 0; e < 3; ++e) f.c[k][e] = glm::dot(f.beta[k], f.m[e]);
  }

  // Float copies for the float gradient pass (broadcast straight from memory there).
  facesF_.resize(nf_);
  for (int j = 0; j < nf_; ++j) {
    const FaceData& f = faces_[j];
    FaceFloats& c = facesF_[j];
    for (int d = 0; d < 3; ++d) {
      c.n[d] = float(f.n[d]);
      c.edgeDir[d] = float(f.edgeDir[d]);
      for (int e = 0; e < 3; ++e) c.m[e][d] = float(f.m[e][d]);
      for (int k = 0; k < 2; ++k) {
        c.beta[k][d] = float(f.beta[k][d]);
        c.c[k][d] = float(f.c[k][d]);
      }
    }
  }
  edgesF_.resize(ne_);
  for (int e = 0; e < ne_; ++e)
    edgesF_[e] = {{float(edgeVec_[e].x), float(edgeVec_[e].y), float(edgeVec_[e].z)}, float(edgeLen_[e])};
}

double GreenCoordinates3D::faceDistance2(const Vec& eta, int face, Vec* closest) const {
  const FaceData& f = faces_[face];
  if (f.twoArea > 0.0) {
    const double h = glm::dot(f.n, eta - verts_[f.corner[0]]);
    const glm::dvec3 q = eta - h * f.n;
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) inside = glm::dot(f.m[k], q - verts_[f.corner[k]]) <= 0.0;
    if (inside) {
      if (closest) *closest = q;
      return h * h;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& a = verts_[f.corner[k]];
    const glm::dvec3 e = verts_[f.corner[(k + 1) % 3]] - a;
    const double ee = glm::dot(e, e);
    const double t = ee > 0.0 ? std::clamp(glm::dot(eta - a, e) / ee, 0.0, 1.0) : 0.0;
    const glm::dvec3 c = a + t * e;
    const double d2 = glm::dot(eta - c, eta - c);
    if (d2 < best) {
      best = d2;
      if (closest) *closest = c;
    }
  }
  return best;
}

bool GreenCoordinates3D::snapToCage(const Vec& eta, Vec* snapped) const {
  double best = onCageTol_ * onCageTol_;
  bool found = false;
  for (int j = 0; j < nf_; ++j) {
    const FaceData& f = faces_[j];
    if (std::abs(glm::dot(f.n, eta - verts_[f.corner[0]])) > onCageTol_) continue;
    Vec c;
    const double d2 = faceDistance2(eta, j, &c);
    if (d2 <= best) {
      best = d2;
      *snapped = c;
      found = true;
    }
  }
  return found;
}

double GreenCoordinates3D::solidAngleNearEdge(const FaceData& f, int k, const glm::dvec3& x, const Vec& eta) const {
  // A = alpha_a u + W, B = alpha_b u + W (u the unit edge direction, W perpendicular, |W| = rho), so
  // |A||B| + A.B = |x|^2 / (|A||B| - A.B), |B| A + |A| B = (|B| alpha_a + |A| alpha_b) u + (|A| + |B|) W
  // and h = n.W: every small quantity of the denominator comes from W, itself from x.
  const glm::dvec3& pa = verts_[f.corner[k]];
  const glm::dvec3& pb = verts_[f.corner[(k + 1) % 3]];
  const glm::dvec3& pc = verts_[f.corner[(k + 2) % 3]];
  const glm::dvec3 a = pa - eta, b = pb - eta, c = pc - eta;
  const glm::dvec3 e = pb - pa;
  const double len2 = glm::dot(e, e);
  const glm::dvec3 u = e / std::sqrt(len2);
  const glm::dvec3 w = glm::cross(e, x) / len2;
  const double alphaA = glm::dot(a, u), alphaB = glm::dot(b, u);
  const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  const double mix = alphaA < 0.0 && alphaB > 0.0
                         ? glm::dot(w, w) * (alphaB - alphaA) * (alphaB + alphaA) / (la * alphaB - lb * alphaA)
                         : lb * alphaA + la * alphaB;
  const double q = glm::dot(x, x) / (la * lb - glm::dot(a, b));
  const double den = lc * q + mix * glm::dot(u, c) + (la + lb) * glm::dot(w, c);
  return 2.0 * std::atan2(f.twoArea * glm::dot(f.n, w), den);
}

bool GreenCoordinates3D::evaluateFarField(const Vec& eta, double* coeffs, double* grads) const {
  // Radon's 7-point degree-5 rule on each face (the integrands are smooth this far away: relative
  // error ~0.3 (size / distance)^6 <= 1e-18 beyond 1e3 diameters, where the closed form's own
  // cancellation is ~1e-8 relative). Lengths come from 1 / r so nothing overflows for finite eta.
  static const double kA = (6.0 - std::sqrt(15.0)) / 21.0, kB = (6.0 + std::sqrt(15.0)) / 21.0;
  static const double kWa = (155.0 - std::sqrt(15.0)) / 1200.0, kWb = (155.0 + std::sqrt(15.0)) / 1200.0;
  static const double kBary[7][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {kA, kA, 1 - 2 * kA}, {kA, 1 - 2 * kA, kA},
                                     {1 - 2 * kA, kA, kA},         {kB, kB, 1 - 2 * kB}, {kB, 1 - 2 * kB, kB},
                                     {1 - 2 * kB, kB, kB}};
  static const double kWeight[7] = {0.225, kWa, kWa, kWa, kWb, kWb, kWb};
  const int nc = nv_ + nf_;
  std::fill(coeffs, coeffs + nv_, 0.0);
  if (grads) std::fill(grads, grads + 3 * std::size_t(nc), 0.0);
  for (int j = 0; j < nf_; ++j) {
    const FaceData& f = faces_[j];
    const glm::dvec3& p0 = verts_[f.corner[0]];
    const glm::dvec3& p1 = verts_[f.corner[1]];
    const glm::dvec3& p2 = verts_[f.corner[2]];
    double psi = 0.0, phi[3] = {0.0, 0.0, 0.0};
    glm::dvec3 gPsi(0.0), gPhi[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    for (int q = 0; q < 7; ++q) {
      const double* b = kBary[q];
      const glm::dvec3 w = (b[0] * p0 + b[1] * p1 + b[2] * p2) - eta;  // xi - eta
      const double invR = 1.0 / safeLength(w);
      const glm::dvec3 u = w * invR;
      const double nu = glm::dot(f.n, u);
      const double wq = kWeight[q] * f.area * kInv4Pi;
      psi += wq * invR;
      const double dl = wq * nu * invR * invR;  // n.(xi - eta) / r^3
      for (int k = 0; k < 3; ++k) phi[k] += b[k] * dl;
      if (grads) {
        gPsi += (wq * invR * invR) * u;                                  // grad_eta 1/r
        const glm::dvec3 gDl = (wq * invR * invR * invR) * (3.0 * nu * u - f.n);  // grad_eta n.w/r^3
        for (int k = 0; k < 3; ++k) gPhi[k] += b[k] * gDl;
      }
    }
    coeffs[nv_ + j] = psi;
    for (int k = 0; k < 3; ++k) coeffs[f.corner[k]] += phi[k];
    if (grads) {
      for (int d = 0; d < 3; ++d) grads[(std::size_t(nv_) + j) * 3 + d] = gPsi[d];
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) grads[std::size_t(f.corner[k]) * 3 + d] += gPhi[k][d];
    }
  }
  return false;
}

bool GreenCoordinates3D::evaluate(const Vec& etaIn, double* coeffs, double* grads) const {
  const glm::dvec3 off = etaIn - centre_;
  if (!(glm::dot(off, off) <= farRadius_ * farRadius_)) return evaluateFarField(etaIn, coeffs, grads);
  // On the cage: the principal value at the closest cage point.
  Vec eta = etaIn;
  const bool onCage = snapToCage(etaIn, &eta);

  thread_local Scratch s;
  s.a.resize(nv_);
  s.len.resize(nv_);
  s.integral.resize(ne_);
  s.dot.resize(ne_);
  s.cross.resize(ne_);
  s.nearness.resize(ne_);
  if (grads) {
    s.unitA.resize(nv_);
    s.gradI.resize(ne_);
    s.gradOmega.resize(ne_);
  }

  for (int v = 0; v < nv_; ++v) {
    s.a[v] = verts_[v] - eta;
    s.len[v] = glm::length(s.a[v]);
    if (grads) s.unitA[v] = s.len[v] > 0.0 ? s.a[v] / s.len[v] : glm::dvec3(0.0);
  }
  for (int e = 0; e < ne_; ++e) {
    const int ia = edgeVerts_[e][0], ib = edgeVerts_[e][1];
    const glm::dvec3 &a = s.a[ia], &b = s.a[ib];
    const double la = s.len[ia], lb = s.len[ib], len = edgeLen_[e];
    const double dot = glm::dot(a, b), ll = la * lb;
    const glm::dvec3 axb = glm::cross(a, edgeVec_[e]);  // = a x b
    // q = |a||b| + a.b, without cancellation when a and b point apart (eta near the segment).
    const double q = dot < 0.0 ? glm::dot(axb, axb) / (ll - dot) : ll + dot;
    s.nearness[e] = ll > 0.0 ? q / ll : 1.0;
    s.cross[e] = axb;
    const double t = len * (la + lb + len);
    const bool ok = q > kTinyRatio * t;
    s.dot[e] = dot;
    // I_e = log((s + L) / (s - L)) = log1p(L (s + L) / q), s = |a| + |b|.
    s.integral[e] = ok ? std::log1p(t / q) : 0.0;
    if (grads) {
      s.gradI[e] = ok ? (len / q) * (s.unitA[ia] + s.unitA[ib]) : glm::dvec3(0.0);
      const double denom = ll * q;
      s.gradOmega[e] = ok && denom > 0.0 ? ((la + lb) / denom) * axb : glm::dvec3(0.0);
    }
  }

  const int nc = nv_ + nf_;
  std::fill(coeffs, coeffs + nv_, 0.0);
  if (grads) std::fill(grads, grads + 3 * std::size_t(nc), 0.0);
  for (int j = 0; j < nf_; ++j) {
    const FaceData& f = faces_[j];
    const int i0 = f.corner[0], i1 = f.corner[1], i2 = f.corner[2];
    const glm::dvec3 &a0 = s.a[i0], &a1 = s.a[i1], &a2 = s.a[i2];
    const double l0 = s.len[i0], l1 = s.len[i1], l2 = s.len[i2];
    // h from the nearest corner: its error is eps times that corner's distance, not the face's size.
    const double h = glm::dot(f.n, l0 <= l1 && l0 <= l2 ? a0 : l1 <= l2 ? a1 : a2);
    // The principal value drops the face's own solid angle only when eta lies on the face (within
    // the tolerance); a point merely close to its plane keeps it.
    double omega = 0.0;
    const bool onFace = onCage && std::abs(h) <= onCageTol_ && faceDistance2(eta, j) <= onCageTol_ * onCageTol_;
    if (!onFace) {
      int nearest = 0;
      for (int k = 1; k < 3; ++k)
        if (s.nearness[f.edge[k]] < s.nearness[f.edge[nearest]]) nearest = k;
      if (s.nearness[f.edge[nearest]] < kNearEdge) {
        omega = solidAngleNearEdge(f, nearest, f.edgeDir[nearest] * s.cross[f.edge[nearest]], eta);
      } else {
        // van Oosterom-Strackee: det[a0 a1 a2] = twoArea * h.
        const double den = l0 * l1 * l2 + s.dot[f.edge[0]] * l2 + s.dot[f.edge[1]] * l0 + s.dot[f.edge[2]] * l1;
        omega = 2.0 * std::atan2(f.twoArea * h, den);
      }
    }
    const double ie[3] = {s.integral[f.edge[0]], s.integral[f.edge[1]], s.integral[f.edge[2]]};
    const double d[3] = {glm::dot(f.m[0], a0), glm::dot(f.m[1], a1), glm::dot(f.m[2], a2)};
    coeffs[nv_ + j] = kInv4Pi * (d[0] * ie[0] + d[1] * ie[1] + d[2] * ie[2] - h * omega);
    const glm::dvec3* ak[3] = {&a1, &a2, &a0};  // a vertex on the edge opposite corner k
    double gamma[3], sum[3];
    for (int k = 0; k < 3; ++k) {
      gamma[k] = -glm::dot(f.beta[k], *ak[k]);
      sum[k] = f.c[k][0] * ie[0] + f.c[k][1] * ie[1] + f.c[k][2] * ie[2];
      coeffs[f.corner[k]] += kInv4Pi * (gamma[k] * omega - h * sum[k]);
    }
    if (grads) {
      glm::dvec3 gOmega(0.0);
      glm::dvec3 gI[3];
      for (int e = 0; e < 3; ++e) {
        gOmega += f.edgeDir[e] * s.gradOmega[f.edge[e]];
        gI[e] = s.gradI[f.edge[e]];
      }
      // grad h = -n, grad d_e = -m_e, grad Gamma_k = beta_k.
      glm::dvec3 gPsi = f.n * omega - h * gOmega;
      for (int e = 0; e < 3; ++e) gPsi += d[e] * gI[e] - ie[e] * f.m[e];
      for (int c = 0; c < 3; ++c) grads[(std::size_t(nv_) + j) * 3 + c] = kInv4Pi * gPsi[c];
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 gPhi = f.beta[k] * omega + gamma[k] * gOmega + f.n * sum[k] -
                                h * (f.c[k][0] * gI[0] + f.c[k][1] * gI[1] + f.c[k][2] * gI[2]);
        for (int c = 0; c < 3; ++c) grads[std::size_t(f.corner[k]) * 3 + c] += kInv4Pi * gPhi[c];
      }
    }
  }
  return onCage;
}

void GreenCoordinates3D::evaluateMany(const Vec* etas, int count, double* coeffs, double* grads,
                                          bool* onCage) const {
  if (count <= 0) return;
#if GC_GREEN3D_AVX512
  if (hasAvx512()) {
    if (grads)
      evaluateManyAvx512<true>(etas, count, coeffs, grads, onCage);
    else
      evaluateManyAvx512<false>(etas, count, coeffs, nullptr, onCage);
    return;
  }
#endif
  CoordinateKernel<3>::evaluateMany(etas, count, coeffs, grads, onCage);
}

void GreenCoordinates3D::evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                                    std::array<GradientMatrix<float>, 3>& gradients,
                                                    std::size_t firstRow, bool* onCage) const {
  if (count <= 0) return;
#if GC_GREEN3D_AVX512
  if (hasAvx512() && firstRow % 16 == 0) {
    evaluateManyFloatAvx512(etas, count, coeffs, gradients, firstRow, onCage);
    return;
  }
#endif
  CoordinateKernel<3>::evaluateManyFloatGradients(etas, count, coeffs, gradients, firstRow, onCage);
}

#if GC_GREEN3D_AVX512
#pragma GCC push_options
#pragma GCC target("avx512f")

// glibc libmvec (>= 2.35), AVX-512 variants: 8 doubles per call, a few ulp.
extern "C" __m512d _ZGVeN8v_log1p(__m512d);
extern "C" __m512d _ZGVeN8vv_atan2(__m512d, __m512d);

/// Lane arrays of one batch (64-byte aligned, from the thread's lane buffer; every array is
/// written before it is read in each batch). Double, 8 points: A (x, y, z, |A|) and phi per vertex,
/// I_e and A.B per edge, h and Omega per face; with double gradients also 1 / |A| and grad phi per
/// vertex, grad I_e and the Biot-Savart term grad Omega_e per edge. Float, 16 points (two batches
/// of 8, for the float gradient pass): A and |A| (then 1 / |A|) and grad phi per vertex; q (0 where
/// I_e is dropped; then the z of grad Omega_e), I_e, grad I_e and grad Omega_e per edge; h and
/// Omega per face.
struct GreenCoordinates3D::BatchLanes {
  __m512d *ax, *ay, *az, *al, *phi, *invL, *gPhiX, *gPhiY, *gPhiZ;
  __m512d *ie, *de, *gIx, *gIy, *gIz, *gOx, *gOy, *gOz;
  __m512d *faceH, *faceOmega;
  __m512 *fx, *fy, *fz, *fl, *fgx, *fgy, *fgz;
  __m512 *fq, *fi, *fIx, *fIy, *fIz, *fOx, *fOy, *fOz;
  __m512 *fh, *fOmega;

  /// Carves the arrays of `mode` for nv vertices, ne edges and nf faces out of the thread's buffer.
  BatchLanes(BatchMode mode, std::size_t nv, std::size_t ne, std::size_t nf) {
    const bool grads = mode == BatchMode::DoubleGradients, floats = mode == BatchMode::FloatInputs;
    const std::size_t total = (grads ? 9 : 5) * nv + (grads ? 8 : 2) * ne + 2 * nf +
                              (floats ? 7 * nv + 7 * ne + 2 * nf : 0);
    __m512d* next = reinterpret_cast<__m512d*>(threadLaneBuffer(8 * total));
    auto take = [&next](std::size_t count) {
      __m512d* p = next;
      next += count;
      return p;
    };
    ax = take(nv), ay = take(nv), az = take(nv), al = take(nv), phi = take(nv);
    ie = take(ne), de = take(ne);
    faceH = take(nf), faceOmega = take(nf);
    const std::size_t gv = grads ? nv : 0, ge = grads ? ne : 0;
    invL = take(gv), gPhiX = take(gv), gPhiY = take(gv), gPhiZ = take(gv);
    gIx = take(ge), gIy = take(ge), gIz = take(ge), gOx = take(ge), gOy = take(ge), gOz = take(ge);
    auto takeF = [&take](std::size_t count) { return reinterpret_cast<__m512*>(take(count)); };
    const std::size_t fv = floats ? nv : 0, fe = floats ? ne : 0, ff = floats ? nf : 0;
    fx = takeF(fv), fy = takeF(fv), fz = takeF(fv), fl = takeF(fv);
    fgx = takeF(fv), fgy = takeF(fv), fgz = takeF(fv);
    fi = takeF(fe), fIx = takeF(fe), fIy = takeF(fe), fIz = takeF(fe);
    fOx = takeF(fe), fOy = takeF(fe), fOz = takeF(fe);
    fq = fOz;  // read by the float pass's edge loop before it writes grad Omega_e
    fh = takeF(ff), fOmega = takeF(ff);
  }
};

namespace {

/// 1 / x for positive normal x, to about an ulp, without a division: the 14-bit estimate refined
/// by two Newton steps (faster than vdivpd, whose throughput bounded the gradient pass).
__m512d reciprocal(__m512d x) {
  const __m512d two = _mm512_set1_pd(2.0);
  __m512d y = _mm512_maskz_rcp14_pd(0xFF, x);
  y = y * _mm512_fnmadd_pd(x, y, two);
  y = y * _mm512_fnmadd_pd(x, y, two);
  return y;
}

/// 1 / x in float for positive normal x: the 14-bit estimate and one Newton step (~2 ulp).
__m512 reciprocal(__m512 x) {
  const __m512 y = _mm512_maskz_rcp14_ps(0xFFFF, x);
  return y * _mm512_fnmadd_ps(x, y, _mm512_set1_ps(2.0f));
}

/// Stores the 8 lanes of x, rounded to float, as half `half` (0: lanes 0-7, 1: lanes 8-15) of v.
void storeHalf(__m512* v, int half, __m512d x) {
  _mm256_store_ps(reinterpret_cast<float*>(v) + 8 * half, _mm512_maskz_cvtpd_ps(0xFF, x));
}

}  // namespace

template <GreenCoordinates3D::BatchMode Mode>
unsigned GreenCoordinates3D::batch8(const Vec* etas, int count, int first, double* coeffs, double* grads,
                                    const BatchLanes& L, int half) const {
  constexpr bool Gradients = Mode == BatchMode::DoubleGradients;
  constexpr bool Floats = Mode == BatchMode::FloatInputs;
  // (__m512d may alias anything: sizes and pointers are copied into locals, or every lane store
  // would make the loops load them again.)
  const int nv = nv_, ne = ne_, nf = nf_;
  const std::size_t nc = std::size_t(nv) + std::size_t(nf), n = std::size_t(count);
  const glm::dvec3* const verts = verts_.data();
  const std::array<int, 2>* const edgeVerts = edgeVerts_.data();
  const glm::dvec3* const edgeVec = edgeVec_.data();
  const double* const edgeLen = edgeLen_.data();
  const FaceData* const faces = faces_.data();
  __m512d *const ax = L.ax, *const ay = L.ay, *const az = L.az, *const al = L.al, *const phi = L.phi;
  __m512d *const ie = L.ie, *const de = L.de, *const faceH = L.faceH, *const faceOmega = L.faceOmega;
  __m512d *const invL = L.invL, *const gPhiX = L.gPhiX, *const gPhiY = L.gPhiY, *const gPhiZ = L.gPhiZ;
  __m512d *const gIx = L.gIx, *const gIy = L.gIy, *const gIz = L.gIz;
  __m512d *const gOx = L.gOx, *const gOy = L.gOy, *const gOz = L.gOz;
  __m512 *const fx = L.fx, *const fy = L.fy, *const fz = L.fz, *const fl = L.fl, *const fq = L.fq;
  __m512 *const fi = L.fi, *const fh = L.fh, *const fOmega = L.fOmega;
  const __m512d zero = _mm512_setzero_pd();
  const __m512d one = _mm512_set1_pd(1.0);
  const __m512d tol = _mm512_set1_pd(onCageTol_);
  const __m512d inv4Pi = _mm512_set1_pd(kInv4Pi);
  const __m512d tiny = _mm512_set1_pd(kTinyRatio);
  // lanes real points; the others repeat the last point of the call (keeps every lane finite).
  const int lanes = std::clamp(count - first, 0, 8);
  const auto grad = BatchGradients<3>(grads, n, nullptr, 0).batch(first, lanes);  // (double gradients)
  alignas(64) double px[8], py[8], pz[8];
  unsigned farMask = 0;
  for (int l = 0; l < 8; ++l) {
    const Vec& p = etas[std::min(first + l, count - 1)];
    px[l] = p.x;
    py[l] = p.y;
    pz[l] = p.z;
    const glm::dvec3 off = p - centre_;
    if (!(glm::dot(off, off) <= farRadius_ * farRadius_)) {
      farMask |= 1u << l;
      px[l] = centre_.x;  // keep the batch finite; the lane is redone by the far field
      py[l] = centre_.y;
      pz[l] = centre_.z;
    }
  }
  const __m512d ex = _mm512_load_pd(px), ey = _mm512_load_pd(py), ez = _mm512_load_pd(pz);
  unsigned redoMask = 0;  // lanes close to an edge or on the cage: redone by the scalar path
  for (int v = 0; v < nv; ++v) {
    const __m512d x = _mm512_set1_pd(verts[v].x) - ex;
    const __m512d y = _mm512_set1_pd(verts[v].y) - ey;
    const __m512d z = _mm512_set1_pd(verts[v].z) - ez;
    ax[v] = x;
    ay[v] = y;
    az[v] = z;
    al[v] = _mm512_maskz_sqrt_pd(0xFF, x * x + y * y + z * z);
    phi[v] = zero;
    if constexpr (Gradients) {
      const __mmask8 away = _mm512_cmp_pd_mask(al[v], zero, _CMP_GT_OQ);
      invL[v] = _mm512_maskz_mov_pd(away, reciprocal(_mm512_mask_mov_pd(one, away, al[v])));
      gPhiX[v] = gPhiY[v] = gPhiZ[v] = zero;
    }
    if constexpr (Floats) {
      storeHalf(fx + v, half, x);
      storeHalf(fy + v, half, y);
      storeHalf(fz + v, half, z);
      storeHalf(fl + v, half, al[v]);
    }
  }
  for (int e = 0; e < ne; ++e) {
    const int a = edgeVerts[e][0], b = edgeVerts[e][1];
    const __m512d dot = ax[a] * ax[b] + ay[a] * ay[b] + az[a] * az[b];
    const __m512d ll = al[a] * al[b];
    const __m512d gx = _mm512_set1_pd(edgeVec[e].x), gy = _mm512_set1_pd(edgeVec[e].y),
                  gz = _mm512_set1_pd(edgeVec[e].z);
    const __m512d cx = ay[a] * gz - az[a] * gy;
    const __m512d cy = az[a] * gx - ax[a] * gz;
    const __m512d cz = ax[a] * gy - ay[a] * gx;
    const __mmask8 apart = _mm512_cmp_pd_mask(dot, zero, _CMP_LT_OQ);
    const __m512d q = _mm512_mask_div_pd(ll + dot, apart, cx * cx + cy * cy + cz * cz, ll - dot);
    const __m512d len = _mm512_set1_pd(edgeLen[e]);
    const __m512d t = len * (al[a] + al[b] + len);
    const __mmask8 ok = _mm512_cmp_pd_mask(q, tiny * t, _CMP_GT_OQ);
    const __m512d safeQ = _mm512_mask_mov_pd(one, ok, q);
    // (The coefficients are the same bits with or without gradients: 1 / q for the gradients
    // does not replace the division.)
    const __m512d ratio = _mm512_maskz_div_pd(ok, t, safeQ);
    ie[e] = ratio;  // 0 where not ok: log1p below keeps it 0
    de[e] = dot;
    redoMask |= _mm512_cmp_pd_mask(q, _mm512_set1_pd(kNearEdge) * ll, _CMP_LT_OQ);
    if constexpr (Gradients) {
      // grad I_e = (L / q) (A / |A| + B / |B|); grad of the solid angle's edge term:
      // (|A| + |B|) / (|A||B| q) (A x B) (see evaluate()).
      const __m512d invQ = _mm512_maskz_mov_pd(ok, reciprocal(safeQ));
      const __m512d sI = len * invQ;
      gIx[e] = sI * (ax[a] * invL[a] + ax[b] * invL[b]);
      gIy[e] = sI * (ay[a] * invL[a] + ay[b] * invL[b]);
      gIz[e] = sI * (az[a] * invL[a] + az[b] * invL[b]);
      const __m512d sO = (al[a] + al[b]) * invQ * invL[a] * invL[b];
      gOx[e] = sO * cx;
      gOy[e] = sO * cy;
      gOz[e] = sO * cz;
    }
    if constexpr (Floats) storeHalf(fq + e, half, _mm512_maskz_mov_pd(ok, q));
  }
  for (int e = 0; e < ne; ++e) {
    ie[e] = _ZGVeN8v_log1p(ie[e]);
    if constexpr (Floats) storeHalf(fi + e, half, ie[e]);
  }
  for (int j = 0; j < nf; ++j) {
    const FaceData& f = faces[j];
    const int i0 = f.corner[0], i1 = f.corner[1], i2 = f.corner[2];
    const __m512d nx = _mm512_set1_pd(f.n.x), ny = _mm512_set1_pd(f.n.y), nz = _mm512_set1_pd(f.n.z);
    const __m512d l0 = al[i0], l1 = al[i1], l2 = al[i2];
    // h from the nearest corner (see evaluate()).
    const __mmask8 near1 = _mm512_cmp_pd_mask(l1, l0, _CMP_LT_OQ);
    const __m512d l01 = _mm512_mask_mov_pd(l0, near1, l1);
    const __mmask8 near2 = _mm512_cmp_pd_mask(l2, l01, _CMP_LT_OQ);
    __m512d hx = _mm512_mask_mov_pd(ax[i0], near1, ax[i1]), hy = _mm512_mask_mov_pd(ay[i0], near1, ay[i1]),
            hz = _mm512_mask_mov_pd(az[i0], near1, az[i1]);
    hx = _mm512_mask_mov_pd(hx, near2, ax[i2]);
    hy = _mm512_mask_mov_pd(hy, near2, ay[i2]);
    hz = _mm512_mask_mov_pd(hz, near2, az[i2]);
    const __m512d h = nx * hx + ny * hy + nz * hz;
    const __m512d den = l0 * l1 * l2 + de[f.edge[0]] * l2 + de[f.edge[1]] * l0 + de[f.edge[2]] * l1;
    const __m512d num = _mm512_set1_pd(f.twoArea) * h;
    const __mmask8 offPlane = _mm512_cmp_pd_mask(_mm512_abs_pd(h), tol, _CMP_GT_OQ);
    // Lanes on this face (on the cage) are redone by the scalar path, which snaps them.
    const unsigned planar = ~unsigned(offPlane) & ((1u << lanes) - 1u) & ~(farMask | redoMask);
    if (planar)
      for (int l = 0; l < lanes; ++l)
        if (((planar >> l) & 1u) && faceDistance2(etas[first + l], j) <= onCageTol_ * onCageTol_) redoMask |= 1u << l;
    faceH[j] = h;
    faceOmega[j] = _ZGVeN8vv_atan2(num, den) * _mm512_set1_pd(2.0);
    if constexpr (Floats) {
      storeHalf(fh + j, half, h);
      storeHalf(fOmega + j, half, faceOmega[j]);
    }
  }
  for (int j = 0; j < nf; ++j) {
    const FaceData& f = faces[j];
    const int i0 = f.corner[0], i1 = f.corner[1], i2 = f.corner[2];
    const __m512d nx = _mm512_set1_pd(f.n.x), ny = _mm512_set1_pd(f.n.y), nz = _mm512_set1_pd(f.n.z);
    const __m512d h = faceH[j], omega = faceOmega[j];
    const __m512d i[3] = {ie[f.edge[0]], ie[f.edge[1]], ie[f.edge[2]]};
    const int ic[3] = {i0, i1, i2};
    __m512d psi = -h * omega;
    for (int k = 0; k < 3; ++k) {
      const int v = ic[k];
      const __m512d d = _mm512_set1_pd(f.m[k].x) * ax[v] + _mm512_set1_pd(f.m[k].y) * ay[v] +
                        _mm512_set1_pd(f.m[k].z) * az[v];
      psi += d * i[k];
    }
    storeCoefficientLanes(coeffs, nc, first, lanes, std::size_t(nv + j), psi * inv4Pi);
    __m512d gamma[3], sum[3];
    for (int k = 0; k < 3; ++k) {
      const int v = ic[(k + 1) % 3];
      gamma[k] = -(_mm512_set1_pd(f.beta[k].x) * ax[v] + _mm512_set1_pd(f.beta[k].y) * ay[v] +
                   _mm512_set1_pd(f.beta[k].z) * az[v]);
      sum[k] = _mm512_set1_pd(f.c[k][0]) * i[0] + _mm512_set1_pd(f.c[k][1]) * i[1] +
               _mm512_set1_pd(f.c[k][2]) * i[2];
      phi[ic[k]] += gamma[k] * omega - h * sum[k];
    }
    if constexpr (Gradients) {
      // grad h = -n, grad d_e = -m_e, grad Gamma_k = beta_k (see evaluate()); in grad psi the
      // terms d_e grad I_e and -h grad Omega cancel: grad psi = (n Omega - sum_e I_e m_e) / (4 pi),
      // the tangential divergence theorem on the face.
      __m512d gox = zero, goy = zero, goz = zero;
      for (int e = 0; e < 3; ++e) {
        const __m512d sign = _mm512_set1_pd(f.edgeDir[e]);
        gox += sign * gOx[f.edge[e]];
        goy += sign * gOy[f.edge[e]];
        goz += sign * gOz[f.edge[e]];
      }
      __m512d qx = nx * omega, qy = ny * omega, qz = nz * omega;
      for (int e = 0; e < 3; ++e) {
        qx -= i[e] * _mm512_set1_pd(f.m[e].x);
        qy -= i[e] * _mm512_set1_pd(f.m[e].y);
        qz -= i[e] * _mm512_set1_pd(f.m[e].z);
      }
      grad.store(std::size_t(nv + j), qx * inv4Pi, qy * inv4Pi, qz * inv4Pi);
      // Corners 0 and 1 in full; corner 2 from them, since the hats sum to 1 (the gamma_k sum
      // to 1, the beta_k, c[k][e] and sum[k] to 0): the face's three gPhi sum to gOmega.
      const int e0 = f.edge[0], e1 = f.edge[1], e2 = f.edge[2];
      __m512d rx = gox, ry = goy, rz = goz;
      for (int k = 0; k < 2; ++k) {
        const __m512d c0 = _mm512_set1_pd(f.c[k][0]), c1 = _mm512_set1_pd(f.c[k][1]),
                      c2 = _mm512_set1_pd(f.c[k][2]);
        const __m512d sx = c0 * gIx[e0] + c1 * gIx[e1] + c2 * gIx[e2];
        const __m512d sy = c0 * gIy[e0] + c1 * gIy[e1] + c2 * gIy[e2];
        const __m512d sz = c0 * gIz[e0] + c1 * gIz[e1] + c2 * gIz[e2];
        const __m512d tx = _mm512_set1_pd(f.beta[k].x) * omega + gamma[k] * gox + nx * sum[k] - h * sx;
        const __m512d ty = _mm512_set1_pd(f.beta[k].y) * omega + gamma[k] * goy + ny * sum[k] - h * sy;
        const __m512d tz = _mm512_set1_pd(f.beta[k].z) * omega + gamma[k] * goz + nz * sum[k] - h * sz;
        gPhiX[ic[k]] += tx;
        gPhiY[ic[k]] += ty;
        gPhiZ[ic[k]] += tz;
        rx -= tx;
        ry -= ty;
        rz -= tz;
      }
      gPhiX[i2] += rx;
      gPhiY[i2] += ry;
      gPhiZ[i2] += rz;
    }
  }
  for (int v = 0; v < nv; ++v) {
    storeCoefficientLanes(coeffs, nc, first, lanes, std::size_t(v), phi[v] * inv4Pi);
    if constexpr (Gradients) grad.store(std::size_t(v), gPhiX[v] * inv4Pi, gPhiY[v] * inv4Pi, gPhiZ[v] * inv4Pi);
  }
  return (farMask | redoMask) & ((1u << lanes) - 1u);
}

void GreenCoordinates3D::floatGradients16(const BatchLanes& L, float* const* columns, std::size_t stride,
                                          unsigned short mask) const {
  // (__m512 may alias anything: the sizes, pointers and indices are copied into locals and each
  // face loads all it needs before it stores, or every store would make them be loaded again.)
  const int nv = nv_, ne = ne_, nf = nf_;
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m512 inv4Pi = _mm512_set1_ps(float(kInv4Pi));
  // A full tile's column is one cache line: streamed past the cache when aligned (the gradients
  // are not read back during the bind, and a plain store would first read the line from memory).
  bool stream = mask == 0xFFFF && stride == 16;
  for (int k = 0; k < 3; ++k) stream = stream && reinterpret_cast<std::uintptr_t>(columns[k]) % 64 == 0;
  float* const out[3] = {columns[0], columns[1], columns[2]};
  auto store = [&](std::size_t c, __m512 x, __m512 y, __m512 z) {
    const __m512 v[3] = {x * inv4Pi, y * inv4Pi, z * inv4Pi};
    for (int k = 0; k < 3; ++k)
      if (stream)
        _mm512_stream_ps(out[k] + c * stride, v[k]);
      else
        _mm512_mask_storeu_ps(out[k] + c * stride, mask, v[k]);
  };
  __m512 *const fx = L.fx, *const fy = L.fy, *const fz = L.fz, *const invL = L.fl;
  __m512 *const gx = L.fgx, *const gy = L.fgy, *const gz = L.fgz;
  __m512 *const fq = L.fq, *const fi = L.fi, *const fh = L.fh, *const fOmega = L.fOmega;
  __m512 *const gI[3] = {L.fIx, L.fIy, L.fIz}, *const gO[3] = {L.fOx, L.fOy, L.fOz};
  const std::array<int, 2>* const edgeVerts = edgeVerts_.data();
  const EdgeFloats* const edgesF = edgesF_.data();
  const FaceData* const faces = faces_.data();
  const FaceFloats* const facesF = facesF_.data();
  for (int v = 0; v < nv; ++v) {
    const __m512 l = invL[v];  // |A| -> 1 / |A|
    const __mmask16 away = _mm512_cmp_ps_mask(l, zero, _CMP_GT_OQ);
    invL[v] = _mm512_maskz_mov_ps(away, reciprocal(_mm512_mask_mov_ps(one, away, l)));
  }
  for (int e = 0; e < ne; ++e) {
    // As in batch8: grad I_e = (L / q) (A / |A| + B / |B|), grad Omega_e = (1 / |A| + 1 / |B|) / q (A x B).
    const int a = edgeVerts[e][0], b = edgeVerts[e][1];
    const EdgeFloats g = edgesF[e];
    const __m512 q = fq[e], ax = fx[a], ay = fy[a], az = fz[a], ia = invL[a], ib = invL[b];
    const __m512 ux = ax * ia + fx[b] * ib, uy = ay * ia + fy[b] * ib, uz = az * ia + fz[b] * ib;
    const __mmask16 ok = _mm512_cmp_ps_mask(q, zero, _CMP_GT_OQ);
    const __m512 invQ = _mm512_maskz_mov_ps(ok, reciprocal(_mm512_mask_mov_ps(one, ok, q)));
    const __m512 sI = _mm512_set1_ps(g.length) * invQ, sO = (ia + ib) * invQ;
    const __m512 ex = _mm512_set1_ps(g.vec[0]), ey = _mm512_set1_ps(g.vec[1]), ez = _mm512_set1_ps(g.vec[2]);
    gI[0][e] = sI * ux;
    gI[1][e] = sI * uy;
    gI[2][e] = sI * uz;
    gO[0][e] = sO * (ay * ez - az * ey);
    gO[1][e] = sO * (az * ex - ax * ez);
    gO[2][e] = sO * (ax * ey - ay * ex);
  }
  for (int j = 0; j < nf; ++j) {
    // As batch8's double gradients, from float inputs.
    const FaceData& f = faces[j];
    const FaceFloats c = facesF[j];
    const int edge[3] = {f.edge[0], f.edge[1], f.edge[2]};
    const int corner[3] = {f.corner[0], f.corner[1], f.corner[2]};
    const __m512 h = fh[j], omega = fOmega[j];
    const __m512 i[3] = {fi[edge[0]], fi[edge[1]], fi[edge[2]]};
    __m512 go[3], psi[3], acc[3][3], vert[2][3];
    for (int d = 0; d < 3; ++d) {
      go[d] = _mm512_set1_ps(c.edgeDir[0]) * gO[d][edge[0]] + _mm512_set1_ps(c.edgeDir[1]) * gO[d][edge[1]] +
              _mm512_set1_ps(c.edgeDir[2]) * gO[d][edge[2]];
      psi[d] = _mm512_set1_ps(c.n[d]) * omega -
               (i[0] * _mm512_set1_ps(c.m[0][d]) + i[1] * _mm512_set1_ps(c.m[1][d]) + i[2] * _mm512_set1_ps(c.m[2][d]));
    }
    for (int k = 0; k < 3; ++k) {
      acc[k][0] = gx[corner[k]];
      acc[k][1] = gy[corner[k]];
      acc[k][2] = gz[corner[k]];
    }
    for (int k = 0; k < 2; ++k) {
      vert[k][0] = fx[corner[k + 1]];
      vert[k][1] = fy[corner[k + 1]];
      vert[k][2] = fz[corner[k + 1]];
    }
    __m512 r[3] = {go[0], go[1], go[2]};
    for (int k = 0; k < 2; ++k) {
      const __m512 c0 = _mm512_set1_ps(c.c[k][0]), c1 = _mm512_set1_ps(c.c[k][1]), c2 = _mm512_set1_ps(c.c[k][2]);
      const __m512 gamma = -(_mm512_set1_ps(c.beta[k][0]) * vert[k][0] + _mm512_set1_ps(c.beta[k][1]) * vert[k][1] +
                             _mm512_set1_ps(c.beta[k][2]) * vert[k][2]);
      const __m512 sum = c0 * i[0] + c1 * i[1] + c2 * i[2];
      for (int d = 0; d < 3; ++d) {
        const __m512 t = _mm512_set1_ps(c.beta[k][d]) * omega + gamma * go[d] + _mm512_set1_ps(c.n[d]) * sum -
                         h * (c0 * gI[d][edge[0]] + c1 * gI[d][edge[1]] + c2 * gI[d][edge[2]]);
        acc[k][d] += t;
        r[d] -= t;
      }
    }
    for (int d = 0; d < 3; ++d) acc[2][d] += r[d];
    for (int k = 0; k < 3; ++k) {
      gx[corner[k]] = acc[k][0];
      gy[corner[k]] = acc[k][1];
      gz[corner[k]] = acc[k][2];
    }
    store(std::size_t(nv) + j, psi[0], psi[1], psi[2]);
  }
  for (int v = 0; v < nv; ++v) {
    store(std::size_t(v), gx[v], gy[v], gz[v]);
    gx[v] = gy[v] = gz[v] = zero;  // for the next pass (while the lines are at hand)
  }
}

template <bool Gradients>
void GreenCoordinates3D::evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads,
                                            bool* onCage) const {
  constexpr BatchMode mode = Gradients ? BatchMode::DoubleGradients : BatchMode::Coefficients;
  const std::size_t nc = std::size_t(nv_) + std::size_t(nf_), n = std::size_t(count);
  const BatchLanes lanes(mode, std::size_t(nv_), std::size_t(ne_), std::size_t(nf_));
  const BatchGradients<3> out(grads, n, nullptr, 0);
  for (int first = 0; first < count; first += 8) {
    const unsigned redo = batch8<mode>(etas, count, first, coeffs, grads, lanes, 0);
    for (int l = 0; l < std::min(8, count - first); ++l) {
      const int p = first + l;
      onCage[p] = false;
      if (!((redo >> l) & 1u)) continue;
      double* row = coeffs + std::size_t(p) * nc;
      if constexpr (Gradients) {
        thread_local std::vector<double> gradRow;
        gradRow.resize(3 * nc);
        onCage[p] = evaluate(etas[p], row, gradRow.data());
        out.storeRow(p, gradRow.data(), nc);
      } else {
        onCage[p] = evaluate(etas[p], row, nullptr);
      }
    }
  }
}

void GreenCoordinates3D::evaluateManyFloatAvx512(const Vec* etas, int count, double* coeffs,
                                                 std::array<GradientMatrix<float>, 3>& gradients,
                                                 std::size_t firstRow, bool* onCage) const {
  const std::size_t nc = std::size_t(nv_) + std::size_t(nf_);
  const BatchLanes lanes(BatchMode::FloatInputs, std::size_t(nv_), std::size_t(ne_), std::size_t(nf_));
  const BatchGradients<3> out(nullptr, std::size_t(count), &gradients, firstRow);  // (rows redone by evaluate())
  for (int v = 0; v < nv_; ++v) lanes.fgx[v] = lanes.fgy[v] = lanes.fgz[v] = _mm512_setzero_ps();  // (each pass zeroes them after)
  for (int first = 0; first < count; first += 16) {
    // Two batches of 8 in double (coefficients and the float pass's inputs), then the 16 points'
    // gradients in float, stored into their tile (firstRow + first starts one).
    const unsigned redo = batch8<BatchMode::FloatInputs>(etas, count, first, coeffs, nullptr, lanes, 0) |
                          batch8<BatchMode::FloatInputs>(etas, count, first + 8, coeffs, nullptr, lanes, 1) << 8;
    const int real = std::min(16, count - first);
    const std::size_t tile = (firstRow + std::size_t(first)) / 16;
    float* columns[3];
    for (int k = 0; k < 3; ++k) columns[k] = gradients[k].tileColumn(tile, 0);
    floatGradients16(lanes, columns, gradients[0].tileRows(tile), __mmask16((1u << real) - 1u));
    if (redo) _mm_sfence();  // the streamed lines written before a lane of them is overwritten
    for (int l = 0; l < real; ++l) {
      const int p = first + l;
      onCage[p] = false;
      if (!((redo >> l) & 1u)) continue;
      thread_local std::vector<double> gradRow;
      gradRow.resize(3 * nc);
      onCage[p] = evaluate(etas[p], coeffs + std::size_t(p) * nc, gradRow.data());
      out.storeRow(p, gradRow.data(), nc);
    }
  }
  _mm_sfence();  // the streamed stores, visible before the caller hands the rows on
}

#pragma GCC pop_options
#endif

}  // namespace gc
