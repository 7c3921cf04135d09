// Green Coordinates deformation method.
#include "core/deform/green_method.h"

#include <cmath>

#include "core/util/errors.h"
#include "core/coordinates/exit_face_extension.h"
#include "core/coordinates/green_coordinates_2d.h"
#include "core/coordinates/green_coordinates_3d.h"
#include "core/deform/stretch_factors.h"

namespace gc {

template <int D>
const MethodInfo& GreenMethod<D>::staticInfo() {
  static const MethodInfo info = [] {
    MethodInfo i;
    i.name = "green";
    i.label = "Green Coordinates";
    i.shortLabel = "Green";
    i.description =
        "Shape-preserving: conformal in 2D, quasi-conformal in 3D (vertices plus stretched face "
        "normals).";
    i.colour = {0.10f, 0.58f, 0.30f};
    i.coordinateColumns = "phi_0..phi_{nv-1} then psi_0..psi_{nf-1}";
    i.supportsScaleBlend = true;
    i.supportsExitFaces = true;
    i.outsideNeedsExitFaces = true;
    i.outsideNote = "without exit faces Green sends them towards 0";
    return i;
  }();
  return info;
}

template <int D>
GreenMethod<D>::GreenMethod(const MethodOptions& options)
    : scaleBlend_(options.scaleBlend.value_or(1.0)), exitFaces_(options.exitFaces) {
  if (!(scaleBlend_ >= 0.0 && scaleBlend_ <= 1.0))
    throw InvalidInput("--scale-blend must lie in [0, 1]");
}

template <int D>
std::unique_ptr<CoordinateKernel<D>> GreenMethod<D>::makeKernel(const Cage<D>& rest) const {
  std::unique_ptr<CoordinateKernel<D>> base;
  if constexpr (D == 2)
    base = std::make_unique<GreenCoordinates2D>(rest);
  else
    base = std::make_unique<GreenCoordinates3D>(rest);
  if (exitFaces_.empty()) return base;
  return std::make_unique<ExitFaceExtension<D>>(std::move(base), rest, exitFaces_);
}

template <int D>
void GreenMethod<D>::cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                                      std::vector<Vec>& C) const {
  const std::size_t nv = rest.numVertices(), nf = rest.numFaces();
  C.resize(nv + nf);
  for (std::size_t i = 0; i < nv; ++i) C[i] = deformed.vertices[i];
  const std::vector<double> s = blendedStretchFactors(rest, deformed, scaleBlend_);
  for (std::size_t j = 0; j < nf; ++j) C[nv + j] = s[j] * faceNormal(deformed, j);
}

template class GreenMethod<2>;
template class GreenMethod<3>;

}  // namespace gc
