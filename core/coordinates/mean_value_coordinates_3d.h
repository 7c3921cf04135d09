// 3D Mean Value Coordinates of closed triangle cages (Ju, Schaefer, Warren 2005), exact gradients.
#pragma once

#include <array>
#include <vector>

#include "core/geometry/cage.h"
#include "core/coordinates/coordinate_kernel.h"

namespace gc {

/// Mean Value Coordinates of points with respect to a closed, consistently outward-oriented
/// triangle cage (any number of components, any genus), after Ju, Schaefer & Warren 2005.
/// Per point eta, with d_i = |v_i - eta| and u_i = (v_i - eta) / d_i, each face t = (a, b, c)
/// contributes w_k += beta_k / d_k to its corners, where beta solves
///   sum_k beta_k u_k = m_t = 1/2 sum_{edges e = (i, j) of t} theta_e n_e
/// (m_t the integral of the unit normal over the face projected on the unit sphere around eta,
/// theta_e the angle between u_i and u_j, n_e = unit(u_i x u_j)); the coefficients are
///   lambda_i = w_i / sum_k w_k.
/// Evaluated as beta_k / d_k = (N_e . m_t) / (4 A h) with N_e = (v_i - eta) x (v_j - v_i) for the
/// edge e = (i, j) opposite corner k, m_t = sum_e (theta_e / |N_e|) N_e, A the face's area and h =
/// n . (v_a - eta) the height of eta below the face plane (det[u_a, u_b, u_c] = 2 A h / (d_a d_b
/// d_c) is never formed from the u_i). theta_e and N_e are computed once per undirected edge.
/// Robustness (the cage is normalised to unit diameter first; tol = kOnCageRelativeTolerance):
///  - at a vertex (closer than tol): the Kronecker delta; on a face or an edge (closer than tol):
///    the barycentric coordinates of the nearest point of the face (linear along an edge);
///  - a face whose plane passes within tol of eta, eta outside the face, contributes 0 (its exact
///    contribution is O(h));
///  - a face whose plane passes nearer eta than 1e-3 of the distance from eta's foot point in the
///    plane to the face (eta outside the face), where the formula cancels catastrophically: the
///    contribution is odd and smooth in h at a fixed foot point, w(h) = h (A + B h^2 + O(h^4)); A
///    and B come from the face seen at heights 1e-3 and 2e-3 of that distance (Richardson), which
///    leaves a relative error near 1e-12 of that (small) contribution.
/// Outside the cage the same formula holds (the weights change sign there): partition of unity and
/// linear precision hold wherever sum w is not 0, and the coefficients grow like the distance (far
/// away lambda ~ R / diameter, as linear precision demands). The formula's absolute accuracy
/// degrades like eps (R / face size)^3 (about 1e-11 at one diameter from the centre of the torus
/// test cage, 2e-9 at five), so beyond 4 diameters (largest coordinate from the centre) a far-field
/// rule takes over: the same weights written as integrals over the faces, with their sum from the
/// divergence theorem as a volume integral (no cancellation), both by Gauss quadrature (see
/// farField); there the coefficients are exact to a few ulps of max |lambda_i| at any finite
/// distance (sum lambda - 1 and sum lambda_i v_i - eta are then rounding of numbers ~ R). On the
/// surface where sum w vanishes (|sum w| <= 1e-250 sum |w|) the coefficients are w_i / sum |w|
/// instead: finite, without those properties.
class MeanValueCoordinates3D final : public CoordinateKernel<3> {
 public:
  /// Precomputes the undirected edges and per-face constants of cage (copied, not referenced).
  /// Throws InvalidInput when a face refers to a missing vertex.
  explicit MeanValueCoordinates3D(const Cage3& cage);

  /// nv: lambda_0..lambda_{nv-1}.
  int numCoefficients() const override { return nv_; }

  /// coeffs: nv values lambda_i; grads (optional): 3 nv values, grads[i * 3 + k] = d lambda_i /
  /// d eta_k, the exact derivative of the evaluated formula (forward-mode AD). Returns true when
  /// eta is within kOnCageRelativeTolerance * diameter of the cage; the coefficients are then the
  /// boundary interpolant and the gradients its in-plane derivative (zero at a vertex).
  bool evaluate(const Vec& eta, double* coeffs, double* grads) const override;

  /// Coefficients (and, when grads is not null, gradients) of count points: coeffs is count x nv
  /// row-major, grads count x 3 nv, each row as evaluate() writes it; onCage[i] as evaluate()
  /// returns. Vectorised over 8 points at a time where the CPU has AVX-512, the gradients in the
  /// same pass in closed form: the same formula as evaluate() (coefficients agreeing to about
  /// 1e-14 inside; outside, where the formula amplifies rounding, to about 1e-11 at a diameter;
  /// gradients, relative to max(1, |grad| diameter), to about 1e-13 inside and 1e-8 at a diameter
  /// outside, each path as far from a long-double evaluation). Faces near their plane are patched
  /// in by the scalar code (dual numbers for the gradients); points on the cage, at a vertex, on an
  /// edge's line or beyond 4 diameters are redone by evaluate().
  void evaluateMany(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage) const override;

  /// evaluateMany() for a bind of single precision: the same double arithmetic, the gradients
  /// rounded to float straight into their 16-point tiles (no buffer of doubles to copy from).
  void evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                  std::array<GradientMatrix<float>, 3>& gradients, std::size_t firstRow,
                                  bool* onCage) const override;

 private:
  /// Per-face constants; face edge k runs from corner k to corner k + 1, opposite corner k + 2.
  struct FaceData {
    std::array<int, 3> corner;       // vertex indices
    std::array<int, 3> edge;         // undirected edge index of face edge k
    std::array<double, 3> edgeSign;  // +1 when face edge k runs as the stored edge, -1 otherwise
    glm::dvec3 n;                    // unit outward normal
    double inv4Area;                 // 1 / (4 A)
  };

  /// The contribution of face f to the weights (out[k] for corner k) when eta = x (normalised) lies
  /// near its plane; true when x is on the face (out then holds the barycentric coordinates of the
  /// nearest point of the face).
  template <typename Real>
  bool nearFace(const FaceData& f, const Real* x, Real* out) const;
  template <typename Real>
  bool evaluateWith(const Vec& eta, double* coeffs, double* grads) const;
  /// Coefficients (and gradients) at the normalised point x, farther than 4 diameters: lambda_i =
  /// -M W_i / V with W_i the face integrals of hat_i n.rho / |rho|^4 and V the volume integral of
  /// |rho|^-4, rho = (y - x) / M, M = max |x_k| (so nothing overflows).
  template <typename Real>
  void farField(const Real* x, double* coeffs, double* grads) const;
  /// evaluateMany() on AVX-512; the gradients only when Gradients: into grads, or when tiles is
  /// not null into rows firstRow.. of *tiles (firstRow a multiple of 8).
  template <bool Gradients>
  void evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage,
                          std::array<GradientMatrix<float>, 3>* tiles = nullptr,
                          std::size_t firstRow = 0) const;

  int nv_ = 0;
  std::vector<glm::dvec3> verts_;              // normalised: (v - centre_) / scale_
  std::vector<std::array<int, 2>> edgeVerts_;  // undirected edges (lower index first)
  std::vector<glm::dvec3> edgeVec_;            // verts_[higher] - verts_[lower]
  std::vector<FaceData> faces_;                // non-degenerate faces only
  glm::dvec3 centre_{0.0};
  double scale_ = 1.0;  // cage diameter (1 for a degenerate cage)
  double tol_ = 0.0;    // on-cage distance in normalised units
};

}  // namespace gc
