// Green Coordinates of 2D polygon cages (Lipman, Levin, Cohen-Or 2008): closed form with gradients.
#pragma once

#include <vector>

#include "core/geometry/cage.h"
#include "core/coordinates/coordinate_kernel.h"

namespace gc {

/// 2D Green Coordinates of one rest cage (any number of loops: outer loops counter-clockwise,
/// holes clockwise; faces are directed edges a->b with outward normal (b - a) rotated by -90 deg).
///
/// Coefficients: phi_0..phi_{nv-1}, then psi_0..psi_{nf-1}. With G = log|xi - eta| / (2 pi):
///   phi_i(eta) = sum over the edges at v_i of  integral Gamma_i(xi) dG/dn(xi, eta) ds(xi),
///   psi_j(eta) = - integral over edge j of G(xi, eta) ds(xi)          (paper eqs. 5-6),
/// so that inside  sum phi_i v_i + sum psi_j n_j = eta and sum phi_i = 1, outside both are 0
/// (sum phi_i is the winding number), and on the cage the principal value holds: the factor is
/// 1/2 on an edge and (interior angle) / (2 pi) at a vertex.
///
/// Per edge, with p_a = v_a - eta, p_b = v_b - eta, unit tangent t, unit outward normal n, length
/// l, u = -p_a.t (foot point along the edge), d = p_a.n (distance, > 0 inside), theta the signed
/// angle from p_a to p_b and L = log r_b - log r_a, the integrals are exactly
///   phi_b += (u theta + d L) / (2 pi l),   phi_a += theta / (2 pi) - (that),
///   psi_j  = -(l log r_b - u L - l + d theta) / (2 pi),
/// an equivalent, better-conditioned form of the paper's closed form with its signs fixed (no 0/0
/// on an edge's line, no SRT; the tests compare the two). theta uses the cross product of the
/// shorter of p_a, p_b with v_b - v_a, and beyond 4 diameters L comes from log1p: the values keep
/// ~1e-16 absolute accuracy from next to an edge out to 1e6 diameters and beyond. On the cage
/// (principal value) the edge through eta has no double layer and u log r_a -> 0. Gradients, exact
/// derivatives (perp(x, y) = (-y, x)):
///   grad psi_j = (t L + n theta) / (2 pi),
///   grad phi_b += (t theta + u grad theta - n L + d grad L) / (2 pi l),
///   grad theta = perp(p_a) / r_a^2 - perp(p_b) / r_b^2,   grad L = p_a / r_a^2 - p_b / r_b^2.
class GreenCoordinates2D final : public CoordinateKernel<2> {
 public:
  /// Precomputes per-edge frames. Throws InvalidInput when a face refers to a missing vertex.
  explicit GreenCoordinates2D(const Cage2& cage);

  /// nv + nf.
  int numCoefficients() const override;

  /// coeffs: nv + nf values (phi then psi); grads (optional): 2 (nv + nf) values,
  /// grads[c * 2 + k] = d coeff_c / d eta_k. Returns true when eta lies within
  /// kOnCageRelativeTolerance * diameter of an edge or vertex; the coefficients are then the
  /// principal value (sum phi = 1/2 on an edge, the interior angle fraction at a vertex).
  bool evaluate(const Vec& eta, double* coeffs, double* grads) const override;

  /// count points at once (CoordinateKernel::evaluateMany's layout): where the CPU has AVX-512, 8
  /// points per vector over the edges, gradients in the same pass (the same formulas as evaluate(),
  /// with vectorised logs and angles: within 1e-13 in the tests); points on or near the cage, far
  /// away or beyond the double range come from evaluate().
  void evaluateMany(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage) const override;
  /// evaluateMany() with the gradients rounded to float straight into their tiles.
  void evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                  std::array<GradientMatrix<float>, 2>& gradients, std::size_t firstRow,
                                  bool* onCage) const override;

 private:
  struct Edge {
    int a = 0, b = 0;       // vertex indices
    int face = 0;           // index of the face in the cage (psi coefficient nv + face)
    bool chained = false;   // a equals the previous entry's b: p_a and log r_a carry over
    double tx = 0, ty = 0;  // unit tangent (b - a) / l; outward normal is (ty, -tx)
    double dx = 0, dy = 0;  // v_b - v_a
    double len = 0, invLen = 0;
  };

  /// One pass over the edges. kOnCage: apply the principal-value rules (second pass, only when the
  /// first found eta on the cage); kFar: cancellation-free log ratio for eta far outside.
  template <typename Real, bool kOnCage, bool kGrad, bool kFar>
  bool accumulate(const Vec& eta, double* coeffs, double* grads) const;
  template <typename Real>
  bool dispatch(const Vec& eta, double* coeffs, double* grads) const;
  /// The common case (double, eta not far), with or without gradients: the angles (and their
  /// gradients) of a block of edges in one vectorisable loop, then logs and sums per edge. Returns
  /// false, leaving coeffs and grads unspecified, when eta may be on the cage (the caller then runs
  /// accumulate).
  template <bool kGrad>
  bool fastPath(const Vec& eta, double* coeffs, double* grads) const;
  /// The AVX-512 batches of evaluateMany(): gradients (when Gradients) into grads' columns, or
  /// when tiles is not null rounded to float into rows firstRow.. of *tiles (firstRow a multiple of 8).
  template <bool Gradients>
  void evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads,
                          std::array<GradientMatrix<float>, 2>* tiles, std::size_t firstRow, bool* onCage) const;

  /// Edges per block of fastPath; the edge arrays below are padded to a multiple of it.
  static constexpr int kBlock = 32;
  /// Structure-of-arrays copy of edges_ for the vectorised loop (padding: zero-length edges).
  struct EdgeArrays {
    std::vector<double> ax, ay, bx, by, tx, ty, dx, dy, len, invLen;
  };

  std::vector<Vec> vertices_;
  std::vector<Edge> edges_;  // in loop order (chained runs)
  EdgeArrays soa_;
  int numVertices_ = 0;
  int numFaces_ = 0;
  Vec centre_{0.0};  // bounding-box centre
  double diameter_ = 0;
  double tol_ = 0;         // on-cage distance
  double wideLimit_ = 0;   // |eta| beyond which the extended-range path is used
  bool wideCage_ = false;  // cage coordinates need the extended-range path
};

}  // namespace gc
