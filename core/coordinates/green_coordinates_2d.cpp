// 2D Green Coordinates: closed-form edge integrals of the double and single layer, and gradients.
#include "core/coordinates/green_coordinates_2d.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/coordinates/avx512_batch.h"
#include "core/coordinates/lane_buffer.h"
#include "core/geometry/cage_2d_topology.h"

#if GC_AVX512_BATCHES && defined(__GLIBC__)
#if __GLIBC_PREREQ(2, 35)
#define GC_GREEN2D_AVX512 1  // (libmvec's log and atan2)
#endif
#endif

namespace gc {

namespace {

constexpr double kInv2Pi = 0.15915494309189533576888376337251436;
// Beyond these magnitudes squared distances could leave the double range: use long double.
constexpr double kWideEta = 1e140;
constexpr double kWideCageMax = 1e100;
constexpr double kWideCageMin = 1e-100;
// Beyond this many diameters from the bounding-box centre, log(r_b / r_a) is taken from log1p.
constexpr double kFarDiameters = 4;

#if defined(__GNUC__)
#define GC_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define GC_ALWAYS_INLINE inline
#endif

/// atan2(y, x) to within 1 ulp of pi, branch-free and vectorisable: reduction to |w| <= tan(pi/16)
/// around 0, tan(pi/8) or 1, then the Taylor series of atan to w^23 (truncation below 1e-19),
/// evaluated by Estrin's scheme. atan2(0, 0) = 0, and atan2(+-0, x < 0) = +-pi.
GC_ALWAYS_INLINE double signedAngle(double y, double x) {
  constexpr double kPi = 3.141592653589793, kHalfPi = 1.5707963267948966;
  constexpr double kQuarterPi = 0.7853981633974483;
  constexpr double kTanPi16 = 0.19891236737965800691, kTan3Pi16 = 0.66817863791929891999;
  constexpr double kTanPi8 = 0.41421356237309503, kAtanTanPi8 = 0.39269908169872414;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double num = steep ? ax : ay, den = steep ? ay : ax;  // num / den in [0, 1]
  // (Selects, not bool-to-double conversions: this keeps the function vectorisable.)
  const double high = num > kTan3Pi16 * den ? 1.0 : 0.0;
  const double middle = (num > kTanPi16 * den ? 1.0 : 0.0) - high;
  const double c = high + middle * kTanPi8, base = high * kQuarterPi + middle * kAtanTanPi8;
  // w = tan(atan(num / den) - atan(c)); the added 1 only guards 0 / 0.
  const double w = (num - c * den) / ((den + c * num) + (den == 0 ? 1.0 : 0.0));
  // atan(w) = w + w^3 P(w^2), P(z) = sum_k (-1)^(k+1) z^k / (2k + 3), k = 0..10.
  const double z = w * w, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double q0 = -1.0 / 3 + z * (1.0 / 5), q1 = -1.0 / 7 + z * (1.0 / 9);
  const double q2 = -1.0 / 11 + z * (1.0 / 13), q3 = -1.0 / 15 + z * (1.0 / 17);
  const double q4 = -1.0 / 19 + z * (1.0 / 21);
  const double r0 = q0 + z2 * q1, r1 = q2 + z2 * q3, r2 = q4 - z2 * (1.0 / 23);
  const double poly = (r0 + z4 * r1) + z8 * r2;
  double r = base + (w + w * z * poly);
  r += (steep ? 1.0 : 0.0) * (kHalfPi - 2 * r);
  r += (x < 0 ? 1.0 : 0.0) * (kPi - 2 * r);
  return std::copysign(r, y);
}
inline long double signedAngle(long double y, long double x) {
  return std::atan2(y, x);
}
#undef GC_ALWAYS_INLINE

}  // namespace

GreenCoordinates2D::GreenCoordinates2D(const Cage2& cage)
    : vertices_(cage.vertices),
      numVertices_(int(cage.numVertices())),
      numFaces_(int(cage.numFaces())) {
  checkFaceIndices(cage, "GreenCoordinates2D");
  const std::vector<int> order = chainOrder(cage);
  edges_.reserve(order.size());
  for (const int j : order) {
    Edge e;
    e.a = cage.faces[j][0];
    e.b = cage.faces[j][1];
    e.face = j;
    e.chained = !edges_.empty() && edges_.back().b == e.a;
    const glm::dvec2 d = vertices_[e.b] - vertices_[e.a];
    e.dx = d.x;
    e.dy = d.y;
    e.len = glm::length(d);
    if (e.len > 0) {
      e.invLen = 1.0 / e.len;
      e.tx = d.x * e.invLen;
      e.ty = d.y * e.invLen;
    }
    edges_.push_back(e);
  }
  const std::size_t padded = (edges_.size() + kBlock - 1) / kBlock * kBlock;
  for (std::vector<double>* a :
       {&soa_.ax, &soa_.ay, &soa_.bx, &soa_.by, &soa_.tx, &soa_.ty, &soa_.dx, &soa_.dy, &soa_.len, &soa_.invLen})
    a->assign(padded, 0.0);
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const Edge& e = edges_[i];
    soa_.ax[i] = vertices_[e.a].x;
    soa_.ay[i] = vertices_[e.a].y;
    soa_.bx[i] = vertices_[e.b].x;
    soa_.by[i] = vertices_[e.b].y;
    soa_.tx[i] = e.tx;
    soa_.ty[i] = e.ty;
    soa_.dx[i] = e.dx;
    soa_.dy[i] = e.dy;
    soa_.len[i] = e.len;
    soa_.invLen[i] = e.invLen;
  }
  const double diameter = cageDiameter(cage);
  diameter_ = diameter;
  tol_ = kOnCageRelativeTolerance * diameter;
  centre_ = cageCenter(cage);
  double maxAbs = 0;
  for (const Vec& v : vertices_) maxAbs = std::max({maxAbs, std::fabs(v.x), std::fabs(v.y)});
  wideCage_ = maxAbs > kWideCageMax || (diameter > 0 && diameter < kWideCageMin);
  wideLimit_ = kWideEta;
}

int GreenCoordinates2D::numCoefficients() const {
  return numVertices_ + numFaces_;
}

template <typename Real, bool kOnCage, bool kGrad, bool kFar>
bool GreenCoordinates2D::accumulate(const Vec& eta, double* coeffs, double* grads) const {
  using std::fabs;
  using std::log;
  using std::log1p;
  const int nv = numVertices_;
  std::fill(coeffs, coeffs + nv + numFaces_, 0.0);
  if (kGrad) std::fill(grads, grads + 2 * (nv + numFaces_), 0.0);
  const Real ex = eta.x, ey = eta.y, tol = tol_, tol2 = tol * tol, inv2Pi = kInv2Pi;
  Real pax = 0, pay = 0, r2a = 1, lra = 0, ira = 0;
  bool onCage = false;
  for (const Edge& e : edges_) {
    if (!e.chained) {
      pax = Real(vertices_[e.a].x) - ex;
      pay = Real(vertices_[e.a].y) - ey;
      r2a = pax * pax + pay * pay;
      lra = Real(0.5) * log(r2a);
      if (kGrad) ira = Real(1) / r2a;
    }
    const Real pbx = Real(vertices_[e.b].x) - ex, pby = Real(vertices_[e.b].y) - ey;
    const Real r2b = pbx * pbx + pby * pby, lrb = Real(0.5) * log(r2b);
    const Real irb = kGrad ? Real(1) / r2b : Real(0);
    if (e.len > 0) {
      const Real tx = e.tx, ty = e.ty, l = e.len;
      const Real u = -(pax * tx + pay * ty);  // foot point along the edge, 0 at a, l at b
      Real d = pax * ty - pay * tx;           // p_a . n: distance, positive on the inner side
      // p_a x p_b = p_a x (v_b - v_a) = p_b x (v_b - v_a): with the shorter of p_a, p_b the
      // rounding is at most twice that of p_a x p_b near the edge, and nothing cancels far away.
      const bool aNearer = r2a <= r2b;
      const Real qx = aNearer ? pax : pbx, qy = aNearer ? pay : pby;
      Real theta = signedAngle(qx * Real(e.dy) - qy * Real(e.dx), pax * pbx + pay * pby);
      Real la = lra, lb = lrb, ia = ira, ib = irb;
      const bool near = (fabs(d) <= tol) & (u >= -tol) & (u <= l + tol);
      if (!kOnCage) {
        onCage |= near;
      } else if (near) {
        // Principal value: the edge through eta contributes no double layer; u log r_a -> 0 at a.
        onCage = true;
        theta = 0;
        d = 0;
        if (r2a <= tol2) la = ia = 0;
        if (r2b <= tol2) lb = ib = 0;
      }
      // L = log r_b - log r_a; far away from log1p, with r_b^2 - r_a^2 = (v_b - v_a).(p_a + p_b).
      const Real lba =
          kFar ? Real(0.5) * log1p((Real(e.dx) * (pax + pbx) + Real(e.dy) * (pay + pby)) / r2a)
               : lb - la;
      const Real c = inv2Pi * Real(e.invLen);
      const Real phiB = c * (u * theta + d * lba);
      coeffs[e.b] += double(phiB);
      coeffs[e.a] += double(inv2Pi * theta - phiB);
      // (l - u) log r_b + u log r_a, without the cancellation of two ~ u log r terms far away.
      coeffs[nv + e.face] = double(-inv2Pi * (l * lb - u * lba - l + d * theta));
      if (kGrad) {
        const Real nx = ty, ny = -tx;
        const Real gtx = pby * ib - pay * ia, gty = pax * ia - pbx * ib;  // grad theta
        const Real glx = pax * ia - pbx * ib,
                   gly = pay * ia - pby * ib;  // grad (log r_b - log r_a)
        const Real gbx = c * (tx * theta + u * gtx - nx * lba + d * glx);
        const Real gby = c * (ty * theta + u * gty - ny * lba + d * gly);
        grads[2 * e.b] += double(gbx);
        grads[2 * e.b + 1] += double(gby);
        grads[2 * e.a] += double(inv2Pi * gtx - gbx);
        grads[2 * e.a + 1] += double(inv2Pi * gty - gby);
        grads[2 * (nv + e.face)] = double(inv2Pi * (tx * lba + nx * theta));
        grads[2 * (nv + e.face) + 1] = double(inv2Pi * (ty * lba + ny * theta));
      }
    }
    pax = pbx;
    pay = pby;
    r2a = r2b;
    lra = lrb;
    ira = irb;
  }
  return onCage;
}

template <bool kGrad>
bool GreenCoordinates2D::fastPath(const Vec& eta, double* coeffs, double* grads) const {
  const int nv = numVertices_, ne = int(edges_.size());
  std::fill(coeffs, coeffs + nv + numFaces_, 0.0);
  if constexpr (kGrad) std::fill(grads, grads + 2 * std::size_t(nv + numFaces_), 0.0);
  const double ex = eta.x, ey = eta.y, tol = tol_;
  double lra = 0;
  for (int start = 0; start < ne; start += kBlock) {
    // Angles, foot points and distances of kBlock edges; no calls, no branches: vectorises.
    double theta[kBlock], along[kBlock], dist[kBlock], r2aBlock[kBlock], r2bBlock[kBlock];
    // With gradients: each edge's gradient terms but those of log r_b - log r_a (L, from the
    // scalar logs below): grad phi_b = gb - c n L, grad phi_a = ga + c n L, grad psi = gf + t L / (2 pi).
    constexpr int kGradBlock = kGrad ? kBlock : 1;
    double gbxBlock[kGradBlock], gbyBlock[kGradBlock], gaxBlock[kGradBlock], gayBlock[kGradBlock],
        gfxBlock[kGradBlock], gfyBlock[kGradBlock];
    int near = 0;
    // (__restrict: the block arrays do not alias the edge data, which lets GCC vectorise at -O2.)
    const double* __restrict ax = &soa_.ax[start];
    const double* __restrict ay = &soa_.ay[start];
    const double* __restrict bx = &soa_.bx[start];
    const double* __restrict by = &soa_.by[start];
    const double* __restrict tx = &soa_.tx[start];
    const double* __restrict ty = &soa_.ty[start];
    const double* __restrict dx = &soa_.dx[start];
    const double* __restrict dy = &soa_.dy[start];
    const double* __restrict len = &soa_.len[start];
    const double* __restrict invLen = &soa_.invLen[start];
    for (int k = 0; k < kBlock; ++k) {
      const double pax = ax[k] - ex, pay = ay[k] - ey, pbx = bx[k] - ex, pby = by[k] - ey;
      const double r2a = pax * pax + pay * pay, r2b = pbx * pbx + pby * pby;
      const double u = -(pax * tx[k] + pay * ty[k]), d = pax * ty[k] - pay * tx[k];
      const bool aNearer = r2a <= r2b;
      const double qx = aNearer ? pax : pbx, qy = aNearer ? pay : pby;
      theta[k] = signedAngle(qx * dy[k] - qy * dx[k], pax * pbx + pay * pby);
      along[k] = u;
      dist[k] = d;
      r2aBlock[k] = r2a;
      r2bBlock[k] = r2b;
      near |= int((std::fabs(d) <= tol) & (u >= -tol) & (u <= len[k] + tol) & (len[k] > 0));
      if constexpr (kGrad) {
        // (Infinite at a vertex on eta, or a padding edge at eta: such values are never used,
        // since the point is then near an edge and the block returns false, or the edge is padding.)
        const double ia = 1.0 / r2a, ib = 1.0 / r2b;
        const double gtx = pby * ib - pay * ia, gty = pax * ia - pbx * ib;  // grad theta
        const double glx = pax * ia - pbx * ib, gly = pay * ia - pby * ib;  // grad L
        const double c = kInv2Pi * invLen[k];
        gbxBlock[k] = c * (tx[k] * theta[k] + u * gtx + d * glx);
        gbyBlock[k] = c * (ty[k] * theta[k] + u * gty + d * gly);
        gaxBlock[k] = kInv2Pi * gtx - gbxBlock[k];
        gayBlock[k] = kInv2Pi * gty - gbyBlock[k];
        gfxBlock[k] = kInv2Pi * ty[k] * theta[k];  // n = (t_y, -t_x)
        gfyBlock[k] = -kInv2Pi * tx[k] * theta[k];
      }
    }
    if (near) return false;
    const int count = std::min(kBlock, ne - start);
    for (int k = 0; k < count; ++k) {
      const Edge& e = edges_[start + k];
      if (!e.chained) lra = 0.5 * std::log(r2aBlock[k]);
      const double lrb = 0.5 * std::log(r2bBlock[k]);
      if (e.len > 0) {
        const double u = along[k], d = dist[k], l = e.len, lba = lrb - lra;
        const double c = kInv2Pi * e.invLen;
        const double phiB = c * (u * theta[k] + d * lba);
        coeffs[e.b] += phiB;
        coeffs[e.a] += kInv2Pi * theta[k] - phiB;
        coeffs[nv + e.face] = -kInv2Pi * (l * lrb - u * lba - l + d * theta[k]);
        if constexpr (kGrad) {
          // The gradients of accumulate(), from the block's terms and L.
          const double cnx = c * e.ty, cny = -c * e.tx;  // c n
          grads[2 * e.b] += gbxBlock[k] - cnx * lba;
          grads[2 * e.b + 1] += gbyBlock[k] - cny * lba;
          grads[2 * e.a] += gaxBlock[k] + cnx * lba;
          grads[2 * e.a + 1] += gayBlock[k] + cny * lba;
          grads[2 * (nv + e.face)] = gfxBlock[k] + kInv2Pi * e.tx * lba;
          grads[2 * (nv + e.face) + 1] = gfyBlock[k] + kInv2Pi * e.ty * lba;
        }
      }
      lra = lrb;
    }
  }
  return true;
}

template <typename Real>
bool GreenCoordinates2D::dispatch(const Vec& eta, double* coeffs, double* grads) const {
  const glm::dvec2 fromCenter = eta - centre_;
  const double farDistance = kFarDiameters * diameter_;
  if (diameter_ > 0 && glm::dot(fromCenter, fromCenter) > farDistance * farDistance) {
    if (grads) return accumulate<Real, false, true, true>(eta, coeffs, grads);
    return accumulate<Real, false, false, true>(eta, coeffs, grads);
  }
  if (grads) {
    if constexpr (std::is_same_v<Real, double>) {
      if (fastPath<true>(eta, coeffs, grads)) return false;
    } else {
      if (!accumulate<Real, false, true, false>(eta, coeffs, grads)) return false;
    }
    return accumulate<Real, true, true, false>(eta, coeffs, grads);
  }
  if constexpr (std::is_same_v<Real, double>) {
    if (fastPath<false>(eta, coeffs, nullptr)) return false;
  } else {
    if (!accumulate<Real, false, false, false>(eta, coeffs, grads)) return false;
  }
  return accumulate<Real, true, false, false>(eta, coeffs, grads);
}

bool GreenCoordinates2D::evaluate(const Vec& eta, double* coeffs, double* grads) const {
  const bool wide = wideCage_ || !(std::fabs(eta.x) < wideLimit_ && std::fabs(eta.y) < wideLimit_);
  return wide ? dispatch<long double>(eta, coeffs, grads) : dispatch<double>(eta, coeffs, grads);
}

void GreenCoordinates2D::evaluateMany(const Vec* etas, int count, double* coeffs, double* grads,
                                      bool* onCage) const {
  if (count <= 0) return;
#if GC_GREEN2D_AVX512
  if (hasAvx512() && !wideCage_ && diameter_ > 0) {
    if (grads)
      evaluateManyAvx512<true>(etas, count, coeffs, grads, nullptr, 0, onCage);
    else
      evaluateManyAvx512<false>(etas, count, coeffs, nullptr, nullptr, 0, onCage);
    return;
  }
#endif
  CoordinateKernel<2>::evaluateMany(etas, count, coeffs, grads, onCage);
}

void GreenCoordinates2D::evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                                    std::array<GradientMatrix<float>, 2>& gradients,
                                                    std::size_t firstRow, bool* onCage) const {
  if (count <= 0) return;
#if GC_GREEN2D_AVX512
  if (hasAvx512() && !wideCage_ && diameter_ > 0 && firstRow % 8 == 0) {
    evaluateManyAvx512<true>(etas, count, coeffs, nullptr, &gradients, firstRow, onCage);
    return;
  }
#endif
  CoordinateKernel<2>::evaluateManyFloatGradients(etas, count, coeffs, gradients, firstRow, onCage);
}

#if GC_GREEN2D_AVX512
#pragma GCC push_options
#pragma GCC target("avx512f")

// glibc libmvec (>= 2.35), AVX-512 variants: 8 doubles per call, a few ulp.
extern "C" __m512d _ZGVeN8v_log(__m512d);
extern "C" __m512d _ZGVeN8vv_atan2(__m512d, __m512d);

template <bool Gradients>
void GreenCoordinates2D::evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads,
                                            std::array<GradientMatrix<float>, 2>* tiles, std::size_t firstRow,
                                            bool* onCage) const {
  // (Sizes and pointers in locals: __m512d may alias anything.)
  const int nv = numVertices_, nf = numFaces_;
  const std::size_t nc = std::size_t(nv) + std::size_t(nf), n = std::size_t(count);
  const Vec* const verts = vertices_.data();
  const Edge* const edges = edges_.data();
  const int ne = int(edges_.size());
  // Per vertex, 8 points wide: p = v - eta (x, y), r^2, log r and phi; with gradients also 1 / r^2
  // and grad phi (x, y). Per edge theta (the library calls run in loops of their own, so that the
  // arithmetic keeps its values in registers).
  const std::size_t perVertex = Gradients ? 8 : 5;
  __m512d* const px =
      reinterpret_cast<__m512d*>(threadLaneBuffer(8 * (perVertex * std::size_t(nv) + std::size_t(ne))));
  __m512d *const py = px + nv, *const r2 = py + nv, *const lr = r2 + nv, *const phi = lr + nv;
  __m512d* const angle = phi + nv;
  __m512d *const ir = angle + ne, *const gx = ir + nv, *const gy = gx + nv;  // (with gradients)
  const double farDistance = kFarDiameters * diameter_, far2 = farDistance * farDistance;
  const __m512d tol = _mm512_set1_pd(tol_), tol2 = _mm512_set1_pd(tol_ * tol_);
  const __m512d zero = _mm512_setzero_pd(), half = _mm512_set1_pd(0.5), inv2Pi = _mm512_set1_pd(kInv2Pi);
  BatchGradients<2> out(grads, n, tiles, firstRow);
  for (int first = 0; first < count; first += 8) {
    const int lanes = std::min(8, count - first);
    const auto grad = out.batch(first, lanes, Gradients ? nc : 0);
    auto storeCoefficient = [&](std::size_t c, __m512d v) { storeCoefficientLanes(coeffs, nc, first, lanes, c, v); };
    // Lanes far away, beyond the double range or not finite: redone by evaluate().
    __m512d x, y;
    unsigned redo = loadPointLanes(etas, first, lanes, centre_, wideLimit_, far2, x, y);
    for (int v = 0; v < nv; ++v) {
      const __m512d pvx = _mm512_set1_pd(verts[v].x) - x, pvy = _mm512_set1_pd(verts[v].y) - y;
      const __m512d rr = pvx * pvx + pvy * pvy;
      redo |= _mm512_cmp_pd_mask(rr, tol2, _CMP_LE_OQ);  // at a vertex
      px[v] = pvx;
      py[v] = pvy;
      r2[v] = rr;
      phi[v] = zero;
      if constexpr (Gradients) {
        // (1 / r^2 = inf at a vertex: such lanes are redone.)
        ir[v] = _mm512_div_pd(_mm512_set1_pd(1.0), rr);
        gx[v] = gy[v] = zero;
      }
    }
    for (int v = 0; v < nv; ++v) lr[v] = half * _ZGVeN8v_log(r2[v]);
    for (int k = 0; k < ne; ++k) {
      // theta from the cross product of the nearer of p_a, p_b with v_b - v_a (as accumulate()).
      const Edge& e = edges[k];
      const int a = e.a, b = e.b;
      const __mmask8 bNearer = _mm512_cmp_pd_mask(r2[b], r2[a], _CMP_LT_OQ);
      const __m512d qx = _mm512_mask_mov_pd(px[a], bNearer, px[b]), qy = _mm512_mask_mov_pd(py[a], bNearer, py[b]);
      angle[k] = _ZGVeN8vv_atan2(qx * _mm512_set1_pd(e.dy) - qy * _mm512_set1_pd(e.dx),
                                 px[a] * px[b] + py[a] * py[b]);
    }
    // The share of the chain's current vertex (the last edge's b) is held until the next edge,
    // whose a it is, adds its own: a vertex's lanes are then loaded and stored once per visit,
    // not loaded right after the previous edge stored them.
    int carried = -1;
    __m512d carryPhi = zero, carryGx = zero, carryGy = zero;
    auto flush = [&]() {
      if (carried < 0) return;
      phi[carried] += carryPhi;
      if constexpr (Gradients) {
        gx[carried] += carryGx;
        gy[carried] += carryGy;
      }
    };
    for (int k = 0; k < ne; ++k) {
      const Edge e = edges[k];
      const std::size_t face = std::size_t(nv + e.face);
      if (!(e.len > 0)) {  // no area to integrate over
        storeCoefficient(face, zero);
        if constexpr (Gradients) grad.store(face, zero, zero);
        continue;
      }
      const int a = e.a, b = e.b;
      const __m512d pax = px[a], pay = py[a], pbx = px[b], pby = py[b];
      const __m512d tx = _mm512_set1_pd(e.tx), ty = _mm512_set1_pd(e.ty), l = _mm512_set1_pd(e.len);
      const __m512d u = -(pax * tx + pay * ty), d = pax * ty - pay * tx;  // as in accumulate()
      redo |= _mm512_cmp_pd_mask(_mm512_abs_pd(d), tol, _CMP_LE_OQ) & _mm512_cmp_pd_mask(u, -tol, _CMP_GE_OQ) &
              _mm512_cmp_pd_mask(u, l + tol, _CMP_LE_OQ);  // on the edge
      const __m512d theta = angle[k];
      const __m512d lrb = lr[b], lba = lrb - lr[a];
      const __m512d c = _mm512_set1_pd(kInv2Pi * e.invLen);
      const __m512d phiB = c * (u * theta + d * lba);
      __m512d shareA = inv2Pi * theta - phiB, shareAx = zero, shareAy = zero, shareBx = zero, shareBy = zero;
      storeCoefficient(face, -inv2Pi * (l * lrb - u * lba - l + d * theta));
      if constexpr (Gradients) {
        const __m512d ia = ir[a], ib = ir[b];
        const __m512d gtx = pby * ib - pay * ia, gty = pax * ia - pbx * ib;  // grad theta
        const __m512d glx = pax * ia - pbx * ib, gly = pay * ia - pby * ib;  // grad L
        const __m512d nx = ty, ny = -tx;
        shareBx = c * (tx * theta + u * gtx - nx * lba + d * glx);
        shareBy = c * (ty * theta + u * gty - ny * lba + d * gly);
        shareAx = inv2Pi * gtx - shareBx;
        shareAy = inv2Pi * gty - shareBy;
        grad.store(face, inv2Pi * (tx * lba + nx * theta), inv2Pi * (ty * lba + ny * theta));
      }
      if (carried == a) {
        shareA += carryPhi;
        shareAx += carryGx;
        shareAy += carryGy;
      } else {
        flush();
      }
      phi[a] += shareA;
      if constexpr (Gradients) {
        gx[a] += shareAx;
        gy[a] += shareAy;
      }
      carried = b;
      carryPhi = phiB;
      carryGx = shareBx;
      carryGy = shareBy;
    }
    flush();
    for (int v = 0; v < nv; ++v) {
      storeCoefficient(std::size_t(v), phi[v]);
      if constexpr (Gradients) grad.store(std::size_t(v), gx[v], gy[v]);
    }
    for (int l = 0; l < lanes; ++l) {
      const int p = first + l;
      onCage[p] = false;
      if (!((redo >> l) & 1u)) continue;
      double* row = coeffs + std::size_t(p) * nc;
      if constexpr (Gradients) {
        thread_local std::vector<double> gradRow;
        gradRow.resize(2 * nc);
        onCage[p] = evaluate(etas[p], row, gradRow.data());
        out.storeRow(p, gradRow.data(), nc);
      } else {
        onCage[p] = evaluate(etas[p], row, nullptr);
      }
    }
  }
}

template void GreenCoordinates2D::evaluateManyAvx512<false>(const Vec*, int, double*, double*,
                                                            std::array<GradientMatrix<float>, 2>*, std::size_t,
                                                            bool*) const;
template void GreenCoordinates2D::evaluateManyAvx512<true>(const Vec*, int, double*, double*,
                                                           std::array<GradientMatrix<float>, 2>*, std::size_t,
                                                           bool*) const;

#pragma GCC pop_options
#endif

}  // namespace gc
