// Mean Value Coordinates of arbitrary 2D polygons (Hormann & Floater 2006), with exact gradients.
#pragma once

#include <vector>

#include "core/geometry/cage.h"
#include "core/coordinates/coordinate_kernel.h"

namespace gc {

/// 2D Mean Value Coordinates for arbitrary polygons with any number of loops (holes included),
/// using signed angles (Hormann & Floater 2006, eq. 11):
///   w_i = (tan(alpha_{i-1} / 2) + tan(alpha_i / 2)) / r_i,   lambda_i = w_i / sum_k w_k,
/// where alpha_{i-1}, alpha_i are the signed angles at eta of the incoming and outgoing edges of
/// v_i (from the edge list, so each loop closes on itself) and r_i = |v_i - eta|. tan(alpha/2) is
/// cross / (r_a r_b + dot) when dot >= 0 and (r_a r_b - dot) / cross otherwise (both exact, each
/// stable on its side; the cross product is taken with v_b - v_a).
/// Defined everywhere off the cage (sum w_k is never 0 there): inside, outside and in holes, with
/// sum lambda = 1 and sum lambda_i v_i = eta. On an edge: linear interpolation of its end points;
/// at a vertex: the Kronecker delta. Beyond 4 diameters the weight sum, which cancels to
/// ~ area / distance^3, is taken in a cancellation-free form (farWeightSum), so lambda keeps a
/// relative accuracy of a few ulps far away (absolute ~1e-10 at 1e6 diameters, |lambda| ~ 1e6).
/// Gradients: grad tan(alpha/2) = (1 + tan^2) / 2 grad alpha, grad(1/r) = p / r^3, then the
/// quotient rule on lambda = w / sum w.
class MeanValueCoordinates2D final : public CoordinateKernel<2> {
 public:
  /// Precomputes the edge loops. Throws InvalidInput when a face refers to a missing vertex.
  explicit MeanValueCoordinates2D(const Cage2& cage);

  /// nv.
  int numCoefficients() const override;

  /// coeffs: nv values lambda_i; grads (optional): 2 nv values,
  /// grads[i * 2 + k] = d lambda_i / d eta_k (exact derivative of the formula). Returns true when
  /// eta lies within kOnCageRelativeTolerance * diameter of an edge or vertex; the coefficients are
  /// then the boundary interpolant and the gradients its derivative along the edge (zero at a
  /// vertex).
  bool evaluate(const Vec& eta, double* coeffs, double* grads) const override;

  /// count points at once (CoordinateKernel::evaluateMany's layout): where the CPU has AVX-512, 8
  /// points per vector over the edges, gradients in the same pass (the same formulas as
  /// evaluate()); points on or near the cage, far away, beyond the double range or with an
  /// unusable weight sum come from evaluate().
  void evaluateMany(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage) const override;
  /// evaluateMany() with the gradients rounded to float straight into their tiles.
  void evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                  std::array<GradientMatrix<float>, 2>& gradients, std::size_t firstRow,
                                  bool* onCage) const override;

 private:
  struct Edge {
    int a = 0, b = 0;       // vertex indices
    bool chained = false;   // a equals the previous entry's b: p_a and r_a carry over
    double dx = 0, dy = 0;  // v_b - v_a
    double tolLen = 0;      // on-cage tolerance times the edge length (bound on |p_a x p_b|)
  };

  /// Unnormalised weights w (nv) and their gradients g (2 nv); true when eta is on the cage.
  template <typename Real, bool kGrad>
  bool weights(const Vec& eta, Real* w, Real* g) const;
  /// sum_i w_i without cancellation, for eta far outside the cage.
  template <typename Real>
  Real farWeightSum(const Vec& eta) const;
  /// Weights, then normalisation; false when the weight sum is not usable (0 or not finite).
  template <typename Real>
  bool normalised(const Vec& eta, double* coeffs, double* grads, bool& onCage) const;
  /// The boundary interpolant of the nearest vertex (within tolerance) or edge.
  void boundary(const Vec& eta, double* coeffs, double* grads) const;
  /// The AVX-512 batches of evaluateMany(): gradients (when Gradients) into grads' columns, or
  /// when tiles is not null rounded to float into rows firstRow.. of *tiles (firstRow a multiple of 8).
  template <bool Gradients>
  void evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads,
                          std::array<GradientMatrix<float>, 2>* tiles, std::size_t firstRow, bool* onCage) const;

  std::vector<Vec> vertices_;
  std::vector<Edge> edges_;  // in loop order (chained runs)
  int numVertices_ = 0;
  Vec centre_{0.0};  // bounding-box centre
  double diameter_ = 0;
  double tol_ = 0;         // on-cage distance
  double wideLimit_ = 0;   // |eta| beyond which the extended-range path is used
  bool wideCage_ = false;  // cage coordinates need the extended-range path
};

}  // namespace gc
