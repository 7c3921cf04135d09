// Harmonic Coordinates as a deformation method: weights times cage vertices, inside the cage only.
#pragma once

#include "core/deform/deformation_method.h"

namespace gc {

/// The Harmonic Coordinates deformation (Joshi et al. 2007) on a finite-element mesh of the cage
/// interior of relative size MethodOptions::meshSize. Points outside the cage stay at rest.
template <int D>
class HarmonicMethod final : public DeformationMethod<D> {
 public:
  using Vec = typename DeformationMethod<D>::Vec;
  static const MethodInfo& staticInfo();
  /// options.meshSize in [kMinMeshSize, kMaxMeshSize] (makeDeformationMethod checks it).
  explicit HarmonicMethod(const MethodOptions& options);
  const MethodInfo& info() const override { return staticInfo(); }
  std::unique_ptr<CoordinateKernel<D>> makeKernel(const Cage<D>& rest,
                                                  const KernelSetup& setup) const override;
  /// nv + D: phi_0..phi_{nv-1}, then the point's own coordinates where it lies outside.
  std::size_t numCoefficients(const Cage<D>& rest) const override { return rest.numVertices() + D; }
  /// The deformed vertices, then the D unit vectors (outside points keep their rest position).
  void cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                        std::vector<Vec>& C) const override;

  double meshSize() const { return meshSize_; }
  /// "harmonic" and the mesh size (to the last digit).
  std::string kernelKey() const override;

 private:
  double meshSize_;
};

}  // namespace gc
