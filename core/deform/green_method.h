// Green Coordinates as a deformation method: vertices plus stretched face normals.
#pragma once

#include "core/deform/deformation_method.h"

namespace gc {

/// The Green deformation (paper eq. 11 / 12) with stretch blend t and optional exit faces.
template <int D>
class GreenMethod final : public DeformationMethod<D> {
 public:
  using Vec = typename DeformationMethod<D>::Vec;
  static const MethodInfo& staticInfo();
  explicit GreenMethod(const MethodOptions& options);
  const MethodInfo& info() const override { return staticInfo(); }
  std::unique_ptr<CoordinateKernel<D>> makeKernel(const Cage<D>& rest,
                                                  const KernelSetup& setup) const override;
  std::size_t numCoefficients(const Cage<D>& rest) const override {
    return rest.numVertices() + rest.numFaces();
  }
  void cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                        std::vector<Vec>& C) const override;
  /// The double layer (phi) jumps by (1 - w) times the vertex hats at eta, w = sum phi the
  /// principal value's winding fraction; the single layer (psi) is continuous.
  void toInteriorLimit(const Cage<D>& rest, const Vec& eta, double* coeffs) const override;
  /// Without exit faces the sum of phi is the winding number (paper section 3; MATH_NOTES).
  bool windingFromCoordinates(const double* coeffs, std::size_t numVertices,
                              double& winding) const override {
    if (!exitFaces_.empty()) return false;
    winding = 0.0;
    for (std::size_t i = 0; i < numVertices; ++i) winding += coeffs[i];
    return true;
  }

 private:
  double scaleBlend_;
  std::vector<int> exitFaces_;
};

}  // namespace gc
