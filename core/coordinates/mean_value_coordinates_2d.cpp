// 2D Mean Value Coordinates: signed-angle weights with a stable half-angle tangent, and gradients.
#include "core/coordinates/mean_value_coordinates_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/coordinates/avx512_batch.h"
#include "core/coordinates/lane_buffer.h"
#include "core/geometry/cage_2d_topology.h"

namespace gc {

namespace {

// Beyond these magnitudes the weight sum (~ diameter^2 / distance^3) or squared distances could
// leave the double range: use long double.
constexpr double kWideEta = 1e100;
constexpr double kWideRelative = 1e30;
constexpr double kWideCageMax = 1e100;
constexpr double kWideCageMin = 1e-100;
// Beyond this many diameters from the bounding-box centre the weight sum is taken in its
// cancellation-free form (every edge then subtends less than pi/8).
constexpr double kFarDiameters = 4;

/// tan(alpha / 2) for the angle alpha from p_a to p_b, given cross = p_a x p_b, dot = p_a . p_b and
/// rr = |p_a| |p_b|: sin / (1 + cos) = cross / (rr + dot) when dot >= 0, else (1 - cos) / sin =
/// (rr - dot) / cross; each form is used on the side where it does not cancel.
template <typename Real>
inline Real halfAngleTangent(Real cross, Real dot, Real rr) {
  const bool front = dot >= 0;
  return (front ? cross : rr - dot) / (front ? rr + dot : cross);
}

}  // namespace

MeanValueCoordinates2D::MeanValueCoordinates2D(const Cage2& cage)
    : vertices_(cage.vertices), numVertices_(int(cage.numVertices())) {
  checkFaceIndices(cage, "MeanValueCoordinates2D");
  const double diameter = cageDiameter(cage);
  diameter_ = diameter;
  tol_ = kOnCageRelativeTolerance * diameter;
  centre_ = cageCenter(cage);
  for (const int j : chainOrder(cage)) {
    Edge e;
    e.a = cage.faces[j][0];
    e.b = cage.faces[j][1];
    e.chained = !edges_.empty() && edges_.back().b == e.a;
    const glm::dvec2 d = vertices_[e.b] - vertices_[e.a];
    e.dx = d.x;
    e.dy = d.y;
    e.tolLen = tol_ * glm::length(d);
    edges_.push_back(e);
  }
  double maxAbs = 0;
  for (const Vec& v : vertices_) maxAbs = std::max({maxAbs, std::fabs(v.x), std::fabs(v.y)});
  wideCage_ = maxAbs > kWideCageMax || (diameter > 0 && diameter < kWideCageMin);
  wideLimit_ = std::min(kWideEta, maxAbs + kWideRelative * diameter);
}

int MeanValueCoordinates2D::numCoefficients() const {
  return numVertices_;
}

template <typename Real, bool kGrad>
bool MeanValueCoordinates2D::weights(const Vec& eta, Real* w, Real* g) const {
  using std::fabs;
  using std::sqrt;
  const int nv = numVertices_;
  std::fill(w, w + nv, Real(0));
  if (kGrad) std::fill(g, g + 2 * nv, Real(0));
  const Real ex = eta.x, ey = eta.y, tol2 = Real(tol_) * Real(tol_);
  Real pax = 0, pay = 0, r2a = 1, ra = 1, ira = 0;
  bool onCage = false;
  for (const Edge& e : edges_) {
    if (!e.chained) {
      pax = Real(vertices_[e.a].x) - ex;
      pay = Real(vertices_[e.a].y) - ey;
      r2a = pax * pax + pay * pay;
      ra = sqrt(r2a);
      ira = Real(1) / ra;
      onCage = onCage || r2a <= tol2;
    }
    const Real pbx = Real(vertices_[e.b].x) - ex, pby = Real(vertices_[e.b].y) - ey;
    const Real r2b = pbx * pbx + pby * pby, rb = sqrt(r2b), irb = Real(1) / rb;
    // p_a x p_b = p_a x (v_b - v_a) = p_b x (v_b - v_a): with the shorter of p_a, p_b the rounding
    // is at most twice that of the direct product near the edge, and no cancellation far away.
    const bool aNearer = r2a <= r2b;
    const Real qx = aNearer ? pax : pbx, qy = aNearer ? pay : pby;
    const Real cross = qx * Real(e.dy) - qy * Real(e.dx), dot = pax * pbx + pay * pby;
    onCage = onCage || r2b <= tol2 || (fabs(cross) <= Real(e.tolLen) && dot <= tol2);
    const Real t = halfAngleTangent(cross, dot, ra * rb);
    w[e.a] += t * ira;
    w[e.b] += t * irb;
    if (kGrad) {
      const Real ia2 = ira * ira, ib2 = irb * irb;
      // grad alpha = perp(p_a) / r_a^2 - perp(p_b) / r_b^2 with perp(x, y) = (-y, x); p = v - eta.
      const Real s = Real(0.5) * (1 + t * t);
      const Real gtx = s * (pby * ib2 - pay * ia2), gty = s * (pax * ia2 - pbx * ib2);
      // grad (t / r) = grad t / r + t p / r^3.
      const Real ka = t * ia2 * ira, kb = t * ib2 * irb;
      g[2 * e.a] += gtx * ira + ka * pax;
      g[2 * e.a + 1] += gty * ira + ka * pay;
      g[2 * e.b] += gtx * irb + kb * pbx;
      g[2 * e.b + 1] += gty * irb + kb * pby;
    }
    pax = pbx;
    pay = pby;
    r2a = r2b;
    ra = rb;
    ira = irb;
  }
  return onCage;
}

template <typename Real>
Real MeanValueCoordinates2D::farWeightSum(const Vec& eta) const {
  // sum_i w_i = sum_e t_e (1/r_a + 1/r_b) cancels to ~ area / R^3 far away. With R = |c - eta| and
  // 1/r = 1/R + delta (delta from R^2 - r^2 = (c - v).(c + v - 2 eta), no cancellation) it is
  //   sum_e t_e (delta_a + delta_b) + (2/R) sum_e (t_e - atan t_e),
  // since sum_e atan t_e = sum_e alpha_e / 2 = pi * winding number = 0 outside the bounding circle.
  const Real ex = eta.x, ey = eta.y, cx = centre_.x, cy = centre_.y;
  const Real rcx = cx - ex, rcy = cy - ey, r0 = std::sqrt(rcx * rcx + rcy * rcy);
  auto delta = [&](int i, Real r) {
    const Real vx = vertices_[i].x, vy = vertices_[i].y;
    const Real diff = (cx - vx) * (cx + vx - 2 * ex) + (cy - vy) * (cy + vy - 2 * ey);  // R^2 - r^2
    return diff / (r * r0 * (r + r0));
  };
  Real near = 0, tail = 0;
  for (const Edge& e : edges_) {
    const Real pax = Real(vertices_[e.a].x) - ex, pay = Real(vertices_[e.a].y) - ey;
    const Real pbx = Real(vertices_[e.b].x) - ex, pby = Real(vertices_[e.b].y) - ey;
    const Real ra = std::sqrt(pax * pax + pay * pay), rb = std::sqrt(pbx * pbx + pby * pby);
    const bool aNearer = ra <= rb;
    const Real cross = (aNearer ? pax : pbx) * Real(e.dy) - (aNearer ? pay : pby) * Real(e.dx);
    const Real t = halfAngleTangent(cross, pax * pbx + pay * pby, ra * rb);
    near += t * (delta(e.a, ra) + delta(e.b, rb));
    // t - atan t = t^3 / 3 - t^5 / 5 + ... (|t| <= tan(pi/16) here: 11 terms reach 1e-22).
    const Real z = t * t;
    Real series = 0;
    for (int k = 10; k >= 0; --k) series = series * z + Real(k % 2 ? -1 : 1) / Real(2 * k + 3);
    tail += t * z * series;
  }
  return near + 2 * tail / r0;
}

template <typename Real>
bool MeanValueCoordinates2D::normalised(const Vec& eta, double* coeffs, double* grads,
                                         bool& onCage) const {
  const int nv = numVertices_;
  std::vector<Real> bufferW, bufferG;
  Real* w = nullptr;
  Real* g = nullptr;
  if constexpr (std::is_same_v<Real, double>) {
    w = coeffs;
    g = grads;
  } else {
    bufferW.resize(nv);
    w = bufferW.data();
    if (grads) {
      bufferG.resize(2 * nv);
      g = bufferG.data();
    }
  }
  onCage = grads ? weights<Real, true>(eta, w, g) : weights<Real, false>(eta, w, g);
  if (onCage) return true;
  Real sum = 0;
  const glm::dvec2 fromCenter = eta - centre_;
  const double farDistance = kFarDiameters * diameter_;
  const bool far = diameter_ > 0 && glm::dot(fromCenter, fromCenter) > farDistance * farDistance;
  if (far) {
    sum = farWeightSum<Real>(eta);
  } else {
    for (int i = 0; i < nv; ++i) sum += w[i];
  }
  const Real inv = Real(1) / sum;
  if (!(std::fabs(sum) > 0) || !std::isfinite(sum) || !std::isfinite(inv)) return false;
  Real gsx = 0, gsy = 0;
  if (grads) {
    for (int i = 0; i < nv; ++i) {
      gsx += g[2 * i];
      gsy += g[2 * i + 1];
    }
  }
  for (int i = 0; i < nv; ++i) {
    const Real lambda = w[i] * inv;
    coeffs[i] = double(lambda);
    if (grads) {
      grads[2 * i] = double((g[2 * i] - lambda * gsx) * inv);
      grads[2 * i + 1] = double((g[2 * i + 1] - lambda * gsy) * inv);
    }
  }
  return true;
}

void MeanValueCoordinates2D::boundary(const Vec& eta, double* coeffs, double* grads) const {
  const int nv = numVertices_;
  std::fill(coeffs, coeffs + nv, 0.0);
  if (grads) std::fill(grads, grads + 2 * nv, 0.0);
  int vertex = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nv; ++i) {
    const double r = glm::length(vertices_[i] - eta);
    if (r < best) {
      best = r;
      vertex = i;
    }
  }
  if (vertex < 0) return;
  if (best <= tol_ || edges_.empty()) {
    coeffs[vertex] = 1;
    return;
  }
  const Edge* nearest = nullptr;
  double nearestS = 0, nearestDist = std::numeric_limits<double>::infinity();
  for (const Edge& e : edges_) {
    const glm::dvec2 ab = vertices_[e.b] - vertices_[e.a];
    const double len2 = glm::dot(ab, ab);
    if (!(len2 > 0)) continue;
    const double s = std::clamp(glm::dot(eta - vertices_[e.a], ab) / len2, 0.0, 1.0);
    const double dist = glm::length(vertices_[e.a] + s * ab - eta);
    if (dist < nearestDist) {
      nearestDist = dist;
      nearestS = s;
      nearest = &e;
    }
  }
  if (!nearest || !(nearestDist < best)) {
    coeffs[vertex] = 1;
    return;
  }
  coeffs[nearest->a] += 1 - nearestS;
  coeffs[nearest->b] += nearestS;
  if (grads) {
    const glm::dvec2 ab = vertices_[nearest->b] - vertices_[nearest->a];
    const glm::dvec2 g = ab / glm::dot(ab, ab);  // d s / d eta along the edge
    grads[2 * nearest->a] -= g.x;
    grads[2 * nearest->a + 1] -= g.y;
    grads[2 * nearest->b] += g.x;
    grads[2 * nearest->b + 1] += g.y;
  }
}

bool MeanValueCoordinates2D::evaluate(const Vec& eta, double* coeffs, double* grads) const {
  bool onCage = false;
  const bool wide = wideCage_ || !(std::fabs(eta.x) < wideLimit_ && std::fabs(eta.y) < wideLimit_);
  if (!wide && normalised<double>(eta, coeffs, grads, onCage) && !onCage) return false;
  if (!onCage && normalised<long double>(eta, coeffs, grads, onCage) && !onCage) return false;
  // On the cage, or (degenerate cages only) a weight sum unusable even in long double: the
  // interpolant of the nearest vertex or edge, which is finite.
  boundary(eta, coeffs, grads);
  return onCage;
}

void MeanValueCoordinates2D::evaluateMany(const Vec* etas, int count, double* coeffs, double* grads,
                                          bool* onCage) const {
  if (count <= 0) return;
#if GC_AVX512_BATCHES
  if (hasAvx512() && !wideCage_ && diameter_ > 0 && numVertices_ > 0) {
    if (grads)
      evaluateManyAvx512<true>(etas, count, coeffs, grads, nullptr, 0, onCage);
    else
      evaluateManyAvx512<false>(etas, count, coeffs, nullptr, nullptr, 0, onCage);
    return;
  }
#endif
  CoordinateKernel<2>::evaluateMany(etas, count, coeffs, grads, onCage);
}

void MeanValueCoordinates2D::evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                                        std::array<GradientMatrix<float>, 2>& gradients,
                                                        std::size_t firstRow, bool* onCage) const {
  if (count <= 0) return;
#if GC_AVX512_BATCHES
  if (hasAvx512() && !wideCage_ && diameter_ > 0 && numVertices_ > 0 && firstRow % 8 == 0) {
    evaluateManyAvx512<true>(etas, count, coeffs, nullptr, &gradients, firstRow, onCage);
    return;
  }
#endif
  CoordinateKernel<2>::evaluateManyFloatGradients(etas, count, coeffs, gradients, firstRow, onCage);
}

#if GC_AVX512_BATCHES
#pragma GCC push_options
#pragma GCC target("avx512f")

template <bool Gradients>
void MeanValueCoordinates2D::evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads,
                                                std::array<GradientMatrix<float>, 2>* tiles, std::size_t firstRow,
                                                bool* onCage) const {
  // (Sizes and pointers in locals: __m512d may alias anything.)
  const int nv = numVertices_;
  const std::size_t nc = std::size_t(nv), n = std::size_t(count);
  const Vec* const verts = vertices_.data();
  const Edge* const edges = edges_.data();
  const int ne = int(edges_.size());
  // Per vertex, 8 points wide: p = v - eta (x, y), r^2, r, 1 / r and w; with gradients also grad
  // w (x, y).
  const std::size_t perVertex = Gradients ? 8 : 6;
  __m512d* const px = reinterpret_cast<__m512d*>(threadLaneBuffer(8 * perVertex * nc));
  __m512d *const py = px + nv, *const r2 = py + nv, *const r = r2 + nv, *const ir = r + nv, *const w = ir + nv;
  __m512d *const gx = w + nv, *const gy = gx + nv;  // (with gradients)
  const double farDistance = kFarDiameters * diameter_, far2 = farDistance * farDistance;
  const __m512d tol2 = _mm512_set1_pd(tol_ * tol_), zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d halfV = _mm512_set1_pd(0.5);
  BatchGradients<2> out(grads, n, tiles, firstRow);
  for (int first = 0; first < count; first += 8) {
    const int lanes = std::min(8, count - first);
    const auto grad = out.batch(first, lanes, Gradients ? nc : 0);
    // Lanes far away, beyond the double range or not finite: redone by evaluate().
    __m512d x, y;
    unsigned redo = loadPointLanes(etas, first, lanes, centre_, wideLimit_, far2, x, y);
    for (int v = 0; v < nv; ++v) {
      const __m512d pvx = _mm512_set1_pd(verts[v].x) - x, pvy = _mm512_set1_pd(verts[v].y) - y;
      const __m512d rr = pvx * pvx + pvy * pvy;
      redo |= _mm512_cmp_pd_mask(rr, tol2, _CMP_LE_OQ);  // at a vertex (1 / r below is then not used)
      px[v] = pvx;
      py[v] = pvy;
      r2[v] = rr;
      r[v] = _mm512_maskz_sqrt_pd(0xFF, rr);
      ir[v] = _mm512_div_pd(one, r[v]);
      w[v] = zero;
      if constexpr (Gradients) gx[v] = gy[v] = zero;
    }
    // As weights(); the share of the chain's current vertex (the last edge's b) is held until the
    // next edge, whose a it is, adds its own (not loaded right after the previous edge stored it).
    int carried = -1;
    __m512d carryW = zero, carryGx = zero, carryGy = zero;
    auto flush = [&]() {
      if (carried < 0) return;
      w[carried] += carryW;
      if constexpr (Gradients) {
        gx[carried] += carryGx;
        gy[carried] += carryGy;
      }
    };
    for (int k = 0; k < ne; ++k) {
      const Edge e = edges[k];
      const int a = e.a, b = e.b;
      const __m512d pax = px[a], pay = py[a], pbx = px[b], pby = py[b], ira = ir[a], irb = ir[b];
      const __mmask8 bNearer = _mm512_cmp_pd_mask(r2[b], r2[a], _CMP_LT_OQ);
      const __m512d qx = _mm512_mask_mov_pd(pax, bNearer, pbx), qy = _mm512_mask_mov_pd(pay, bNearer, pby);
      const __m512d cross = qx * _mm512_set1_pd(e.dy) - qy * _mm512_set1_pd(e.dx), dot = pax * pbx + pay * pby;
      redo |= _mm512_cmp_pd_mask(_mm512_abs_pd(cross), _mm512_set1_pd(e.tolLen), _CMP_LE_OQ) &
              _mm512_cmp_pd_mask(dot, tol2, _CMP_LE_OQ);  // on the edge
      // halfAngleTangent: cross / (rr + dot) in front, (rr - dot) / cross behind.
      const __m512d rr = r[a] * r[b];
      const __mmask8 front = _mm512_cmp_pd_mask(dot, zero, _CMP_GE_OQ);
      const __m512d t = _mm512_div_pd(_mm512_mask_mov_pd(rr - dot, front, cross), _mm512_mask_mov_pd(cross, front, rr + dot));
      __m512d shareA = t * ira, shareAx = zero, shareAy = zero, shareBx = zero, shareBy = zero;
      const __m512d shareB = t * irb;
      if constexpr (Gradients) {
        const __m512d ia2 = ira * ira, ib2 = irb * irb;
        const __m512d s = halfV * (one + t * t);
        const __m512d gtx = s * (pby * ib2 - pay * ia2), gty = s * (pax * ia2 - pbx * ib2);
        const __m512d ka = t * ia2 * ira, kb = t * ib2 * irb;
        shareAx = gtx * ira + ka * pax;
        shareAy = gty * ira + ka * pay;
        shareBx = gtx * irb + kb * pbx;
        shareBy = gty * irb + kb * pby;
      }
      if (carried == a) {
        shareA += carryW;
        shareAx += carryGx;
        shareAy += carryGy;
      } else {
        flush();
      }
      w[a] += shareA;
      if constexpr (Gradients) {
        gx[a] += shareAx;
        gy[a] += shareAy;
      }
      carried = b;
      carryW = shareB;
      carryGx = shareBx;
      carryGy = shareBy;
    }
    flush();
    __m512d sum = zero, gsx = zero, gsy = zero;
    for (int v = 0; v < nv; ++v) {
      sum += w[v];
      if constexpr (Gradients) {
        gsx += gx[v];
        gsy += gy[v];
      }
    }
    const __m512d inv = _mm512_div_pd(one, sum);
    // An unusable sum (0 or not finite, as normalised() checks): redone.
    redo |= ~unsigned(_mm512_cmp_pd_mask(_mm512_abs_pd(sum), zero, _CMP_GT_OQ) &
                      _mm512_cmp_pd_mask(_mm512_abs_pd(sum), _mm512_set1_pd(std::numeric_limits<double>::max()), _CMP_LE_OQ) &
                      _mm512_cmp_pd_mask(_mm512_abs_pd(inv), _mm512_set1_pd(std::numeric_limits<double>::max()), _CMP_LE_OQ)) & 0xFFu;
    for (int v = 0; v < nv; ++v) {
      const __m512d lambda = w[v] * inv;
      storeCoefficientLanes(coeffs, nc, first, lanes, std::size_t(v), lambda);
      if constexpr (Gradients) grad.store(std::size_t(v), (gx[v] - lambda * gsx) * inv, (gy[v] - lambda * gsy) * inv);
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

template void MeanValueCoordinates2D::evaluateManyAvx512<false>(const Vec*, int, double*, double*,
                                                                std::array<GradientMatrix<float>, 2>*, std::size_t,
                                                                bool*) const;
template void MeanValueCoordinates2D::evaluateManyAvx512<true>(const Vec*, int, double*, double*,
                                                               std::array<GradientMatrix<float>, 2>*, std::size_t,
                                                               bool*) const;

#pragma GCC pop_options
#endif

}  // namespace gc
