// The deformation-method contract (what a coordinate kind contributes) and the method registry.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/coordinate_kernel.h"

namespace gc {

/// What the UI and the command line need to know about a method, from the registry.
struct MethodInfo {
  std::string name;         ///< command-line name: "green", "mvc"
  std::string label;        ///< human-readable: "Green Coordinates"
  std::string description;  ///< one sentence
  bool supportsScaleBlend;  ///< accepts the s_j blend t (paper figure 7)
  bool supportsExitFaces;   ///< accepts exit faces (paper section 4)
};

/// Method parameters; unset means the default. Setting one the method does not support is an error.
struct MethodOptions {
  std::optional<double> scaleBlend;  ///< t in [0, 1], default 1
  std::vector<int> exitFaces;        ///< zero-based face indices
};

/// A space deformation f(eta) = sum_c coeff_c(eta) C_c, linear in cage-dependent vectors C_c.
template <int D>
class DeformationMethod {
 public:
  using Vec = typename Cage<D>::Vec;
  virtual ~DeformationMethod() = default;
  virtual const MethodInfo& info() const = 0;
  /// The per-point coordinate kernel for a validated rest cage.
  virtual std::unique_ptr<CoordinateKernel<D>> makeKernel(const Cage<D>& rest) const = 0;
  /// The vectors C_c (numCoefficients of them) for the deformed cage: MVC the vertices; Green the
  /// vertices then s_j n(t'_j) per face (eq. 11 / 12; a collapsed face contributes 0).
  virtual void cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                                std::vector<Vec>& C) const = 0;
};

/// Every registered method, in menu order.
const std::vector<MethodInfo>& deformationMethods();

/// Creates the named method; throws InvalidInput for an unknown name, an option the method does not
/// support ("--scale-blend is for green only"), or an option value out of range.
template <int D>
std::unique_ptr<DeformationMethod<D>> makeDeformationMethod(const std::string& name,
                                                            const MethodOptions& options);

}  // namespace gc
