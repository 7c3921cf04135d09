// Mean Value Coordinates deformation method.
#include "core/deform/mean_value_method.h"

#include "core/coordinates/mean_value_coordinates_2d.h"
#include "core/coordinates/mean_value_coordinates_3d.h"

namespace gc {

template <int D>
const MethodInfo& MeanValueMethod<D>::staticInfo() {
  static const MethodInfo info = [] {
    MethodInfo i;
    i.name = "mvc";
    i.label = "Mean Value Coordinates";
    i.shortLabel = "MVC";
    i.description =
        "Interpolating barycentric coordinates (weights times cage vertices); shears where Green "
        "stays conformal.";
    i.colour = {0.62f, 0.25f, 0.75f};
    i.coordinateColumns = "lambda_0..lambda_{nv-1}";
    // Measured 4.4 ns per pair and thread in 3D and 2.1 in 2D, gradients 1.4 (2D) to 1.85 (3D)
    // times that (README).
    i.cost.secondsPerPointFace = 6e-9;
    i.cost.gradientFactor = 1.9;
    return i;
  }();
  return info;
}

template <int D>
std::unique_ptr<CoordinateKernel<D>> MeanValueMethod<D>::makeKernel(const Cage<D>& rest,
                                                                 const KernelSetup&) const {
  if constexpr (D == 2)
    return std::make_unique<MeanValueCoordinates2D>(rest);
  else
    return std::make_unique<MeanValueCoordinates3D>(rest);
}

template <int D>
void MeanValueMethod<D>::cageCoefficients(const Cage<D>&, const Cage<D>& deformed,
                                          std::vector<Vec>& C) const {
  C = deformed.vertices;
}

template class MeanValueMethod<2>;
template class MeanValueMethod<3>;

}  // namespace gc
