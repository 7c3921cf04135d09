// Mean Value Coordinates as a deformation method: weights times cage vertices.
#pragma once

#include "core/deform/deformation_method.h"

namespace gc {

/// The Mean Value deformation (Hormann-Floater in 2D, Ju-Schaefer-Warren in 3D).
template <int D>
class MeanValueMethod final : public DeformationMethod<D> {
 public:
  using Vec = typename DeformationMethod<D>::Vec;
  static const MethodInfo& staticInfo();
  /// MVC has no parameters; the registry rejects options it does not support before this.
  explicit MeanValueMethod(const MethodOptions&) {}
  const MethodInfo& info() const override { return staticInfo(); }
  std::unique_ptr<CoordinateKernel<D>> makeKernel(const Cage<D>& rest,
                                                  const KernelSetup& setup) const override;
  std::size_t numCoefficients(const Cage<D>& rest) const override {
    return rest.numVertices();
  }
  void cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                        std::vector<Vec>& C) const override;
};

}  // namespace gc
