// The exterior extension of Green Coordinates through exit faces (paper section 4): a kernel
// decorator that adds, for points outside the cage, the affine coordinates of the nearest exit
// face.
#pragma once

#include <memory>
#include <vector>

#include "core/coordinates/coordinate_kernel.h"

namespace gc {

/// Wraps a Green kernel (coefficients phi_0..phi_{nv-1}, psi_0..psi_{nf-1}). A point whose winding
/// number sum(phi) is below 1/2 takes the extension through the listed exit face nearest to it
/// (Euclidean distance to the rest face; ties to the lowest index): with the rest face's vertices
/// v_ik and unit normal n_l, solve sum_k alpha_k v_ik + beta n_l = eta, sum_k alpha_k = 1, then
/// phi_ik += alpha_k, psi_l += beta. A point on the cage takes half of it (the boundary rule).
template <int D>
class ExitFaceExtension final : public CoordinateKernel<D> {
 public:
  using Vec = typename CoordinateKernel<D>::Vec;
  /// exitFaces: zero-based face indices; throws InvalidInput when one is out of range or repeated.
  ExitFaceExtension(std::unique_ptr<CoordinateKernel<D>> green, const Cage<D>& rest,
                    std::vector<int> exitFaces);

  int numCoefficients() const override { return base_->numCoefficients(); }
  bool evaluate(const Vec& eta, double* coeffs, double* grads) const override;

  /// The exit face nearest to eta (index into the cage's faces; always one of the listed faces, or
  /// -1 when none is listed). Distances are measured in a frame centred on the cage and scaled by
  /// its diameter, so they never overflow; beyond kSupportDiameters diameters, where double
  /// distances no longer tell the faces apart, the nearest face is the one reaching farthest toward
  /// eta (the limit of the distance order: |eta - q| = |eta - c| - u.(q - c) + O(diameter^2 / |eta
  /// - c|), u the direction of eta). Ties go to the lowest index.
  int nearestExitFace(const Vec& eta) const;

  /// Where nearestExitFace() switches from distances to the support order, in cage diameters.
  static constexpr double kSupportDiameters = 1e8;

 private:
  struct ExitFace {
    int face;
    glm::mat<D, D, double, glm::defaultp>
        inverse;  // maps eta - v_0 to (alpha_1..alpha_{D-1}, beta)
  };
  std::unique_ptr<CoordinateKernel<D>> base_;
  Cage<D> rest_;
  Cage<D> unit_;  // rest_ translated by -centre_ and scaled by 1 / scale_
  Vec centre_;    // the centre of the rest cage's bounding box
  double scale_;  // the rest cage's diameter
  std::vector<ExitFace> exits_;
};

}  // namespace gc
