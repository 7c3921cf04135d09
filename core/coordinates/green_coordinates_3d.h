// 3D Green Coordinates (Lipman et al. 2008, section 3.2) in closed form, via per-face solid angles.
#pragma once

#include <array>
#include <vector>

#include "core/coordinates/coordinate_kernel.h"

namespace gc {

/// Green Coordinates of points with respect to a closed, consistently outward-oriented triangle cage
/// (any number of components, any genus). Per point eta and face t_j (unit outward normal n_j):
///   phi_i = sum_{t_j around v_i} integral_{t_j} Gamma_i(xi) dG/dn(xi, eta) dA   (paper eq. 8)
///   psi_j = - integral_{t_j} G(xi, eta) dA                                        (paper eq. 8)
/// with G = -1/(4 pi |xi - eta|) and Gamma_i the linear hat of v_i. Each face integral is evaluated
/// exactly through the signed solid angle Omega_j of t_j seen from eta and one 1/r line integral
/// per edge:
///   phi_i += (Gamma_i(eta') Omega_j - h_j sum_e (beta_i . m_e) I_e) / (4 pi)
///   psi_j  = (sum_e d_e I_e - h_j Omega_j) / (4 pi)
/// (h_j signed height of the face above eta, eta' the projection of eta on the face plane, beta_i
/// the in-plane gradient of Gamma_i, m_e the in-plane outward edge normal, d_e = m_e . (a_e - eta),
/// I_e = integral_e 1/r ds). Inside: sum phi_i v_i + sum psi_j n_j = eta and sum phi_i = 1; outside
/// both 0; on the cage the principal value (own face's solid angle taken as 0).
class GreenCoordinates3D final : public CoordinateKernel<3> {
 public:
  /// Precomputes the per-face, per-edge data of cage (copied; the kernel does not keep a reference).
  explicit GreenCoordinates3D(const Cage3& cage);

  /// nv + nf: phi_0..phi_{nv-1} then psi_0..psi_{nf-1}.
  int numCoefficients() const override { return nv_ + nf_; }

  /// coeffs: nv + nf values; grads (optional): 3 (nv + nf) values, grads[c * 3 + k] = d coeff_c /
  /// d eta_k (closed form). Returns true when eta is within kOnCageRelativeTolerance * diameter of
  /// the cage: then the principal value at the closest cage point (own faces' solid angles dropped:
  /// sum phi = 1/2 on a face, the interior solid-angle fraction on an edge or vertex; gradients
  /// finite). Beyond 1e3 diameters from the cage centre a 7-point rule per face (exact to rounding
  /// there) replaces the closed form, whose phi loses ~1e-8 relative to cancellation that far out.
  bool evaluate(const Vec& eta, double* coeffs, double* grads) const override;

  /// count points at once: coeffs is count x (nv + nf) row-major, grads (optional) count x 3 (nv +
  /// nf), onCage[i] as evaluate() returns. Vectorised over 8 points at a time where the CPU has
  /// AVX-512, gradients in the same pass (the same values as evaluate() to about 1e-14).
  void evaluateMany(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage) const override;

  /// evaluateMany() for a bind of single precision: the gradients in float arithmetic, 16 points
  /// at a time, stored straight into their 16-point tiles (within a few float ulps of the row's
  /// largest gradient; lanes near an edge, on the cage or far away come from evaluate()).
  void evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                  std::array<GradientMatrix<float>, 3>& gradients, std::size_t firstRow,
                                  bool* onCage) const override;

 private:
  /// Per-face constants, corners k = 0, 1, 2; face edge k runs from corner k to corner k + 1.
  struct FaceData {
    std::array<int, 3> corner;     // vertex indices
    std::array<int, 3> edge;       // undirected edge index of face edge k
    std::array<double, 3> edgeDir;  // +1 when face edge k runs as the stored edge (lower -> higher)
    glm::dvec3 n;                  // unit outward normal (zero when degenerate)
    double twoArea;                // |cross|, 0 when degenerate
    std::array<glm::dvec3, 3> m;   // in-plane outward normal of face edge k
    std::array<glm::dvec3, 3> beta;  // in-plane gradient of the hat of corner k
    double c[3][3];                // c[k][e] = beta_k . m_e
    glm::dvec3 centroid;
    double area;
  };

  bool evaluateFarField(const Vec& eta, double* coeffs, double* grads) const;
  /// Squared distance from eta to face `face`, and its closest point (optional).
  double faceDistance2(const Vec& eta, int face, Vec* closest = nullptr) const;
  /// True when eta is within onCageTol_ of the cage; snapped: the closest cage point.
  bool snapToCage(const Vec& eta, Vec* snapped) const;
  /// Solid angle of face f for eta close to its edge k (corner k -> k + 1), from the perpendicular
  /// offset W = A - (A.u) u derived from x = A x B (face orientation), without the cancellation of
  /// the van Oosterom-Strackee denominator there.
  double solidAngleNearEdge(const FaceData& f, int k, const glm::dvec3& x, const Vec& eta) const;
  /// What one AVX-512 batch of 8 points computes besides the coefficients: nothing, the gradients
  /// in double, or the inputs of the float gradient pass (into one half of its 16 lanes).
  enum class BatchMode { Coefficients, DoubleGradients, FloatInputs };
  struct BatchLanes;  // the batches' lane arrays (green_coordinates_3d.cpp)
  /// Points first..first + 7 of etas[0..count) (beyond count: the last point again, not stored):
  /// coefficient rows into coeffs, double gradients into grads' columns of count values, or float
  /// inputs into half `half`. Returns the lanes the scalar path must redo (far, near an edge, on the cage).
  template <BatchMode Mode>
  unsigned batch8(const Vec* etas, int count, int first, double* coeffs, double* grads, const BatchLanes& lanes,
                  int half) const;
  /// The float gradient pass over 16 points from batch8's float inputs: coefficient c's gradient
  /// along axis k into columns[k] + c * stride, the lanes of mask. The grad phi lanes are 0 on
  /// entry and left 0.
  void floatGradients16(const BatchLanes& lanes, float* const* columns, std::size_t stride,
                        unsigned short mask) const;
  /// The AVX-512 batches of evaluateMany(), with or without gradients (grads ignored without).
  template <bool Gradients>
  void evaluateManyAvx512(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage) const;
  /// The AVX-512 batches of evaluateManyFloatGradients() (firstRow a multiple of 16).
  void evaluateManyFloatAvx512(const Vec* etas, int count, double* coeffs,
                               std::array<GradientMatrix<float>, 3>& gradients, std::size_t firstRow,
                               bool* onCage) const;

  int nv_ = 0, nf_ = 0, ne_ = 0;
  std::vector<glm::dvec3> verts_;
  std::vector<std::array<int, 2>> edgeVerts_;  // undirected edges, lower vertex index first
  std::vector<double> edgeLen_;
  std::vector<glm::dvec3> edgeVec_;  // verts_[b] - verts_[a]
  std::vector<FaceData> faces_;
  /// Float copies of the face and edge constants the float gradient pass uses.
  struct FaceFloats {
    float n[3], m[3][3], beta[2][3], c[2][3], edgeDir[3];
  };
  struct EdgeFloats {
    float vec[3], length;
  };
  std::vector<FaceFloats> facesF_;
  std::vector<EdgeFloats> edgesF_;
  glm::dvec3 centre_{0.0};
  double diameter_ = 0.0;
  double onCageTol_ = 0.0;  // kOnCageRelativeTolerance * diameter
  double farRadius_ = 0.0;  // beyond it: face quadrature
};

}  // namespace gc
