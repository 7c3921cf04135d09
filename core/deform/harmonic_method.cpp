// Harmonic Coordinates deformation method.
#include "core/deform/harmonic_method.h"

#include <cstdio>

#include "core/coordinates/harmonic_coordinates.h"

namespace gc {

template <int D>
const MethodInfo& HarmonicMethod<D>::staticInfo() {
  static const MethodInfo info = [] {
    MethodInfo i;
    i.name = "harmonic";
    i.label = "Harmonic Coordinates";
    i.shortLabel = "HC";
    i.description =
        "Harmonic interpolation of the cage (finite elements on a mesh of its interior): smooth "
        "and positive inside, undefined outside.";
    i.colour = {0.85f, 0.45f, 0.10f};
    i.coordinateColumns =
        "phi_0..phi_{nv-1} then eta_x, eta_y(, eta_z): the point's own coordinates where it lies "
        "outside the cage, 0 inside";
    i.definedOutside = false;
    i.outsideNote =
        "harmonic coordinates are not defined outside the cage; they stay at their rest position";
    i.supportsMeshSize = true;
    // Measured on the reference machine (2 cores; `bench --cage l20.cage2 --mesh` of 100K points,
    // 2026-12-22): the pass over the points binds about 57 million point-faces per second and
    // thread for a 20-vertex cage (doubled here, as for the others, for the editor drawing
    // meanwhile), gradients cost 2.2 times that; the 2D setup (mesh, factorisation, solves) of a
    // 20-vertex cage at the default mesh size takes about 0.08 s. The 3D setup at the default
    // size 0.02 (mostly Gmsh's meshing; 2026-12-22, machine otherwise idle): 5.2 s for the
    // 110 / 216 ellipsoid cage of `bench` (154K tetrahedra, 3.9 s of it meshing), 1.7 s for its
    // 16 / 28 Raptor cage (86K); `coords` of 500 points in the L-shaped prism 4.6 s in all.
    i.cost.secondsPerPointFace = 35e-9;
    i.cost.gradientFactor = 2.5;
    i.cost.setupSeconds2d = 0.08;
    i.cost.setupSeconds3d = 5.0;
    i.defaultMeshSize2d = 0.02;
    i.defaultMeshSize3d = 0.02;
    return i;
  }();
  return info;
}

template <int D>
HarmonicMethod<D>::HarmonicMethod(const MethodOptions& options)
    : meshSize_(options.meshSize.value_or(staticInfo().defaultMeshSize(D))) {}

template <int D>
std::unique_ptr<CoordinateKernel<D>> HarmonicMethod<D>::makeKernel(const Cage<D>& rest,
                                                                   const KernelSetup& setup) const {
  HarmonicCoordinatesOptions options;
  options.meshSize = meshSize_;
  options.cancel = setup.cancel;
  options.threads = setup.threads;
  options.progress = setup.progress;
  return std::make_unique<HarmonicCoordinates<D>>(rest, options);
}

template <int D>
std::string HarmonicMethod<D>::kernelKey() const {
  char text[64];
  std::snprintf(text, sizeof text, "harmonic %.17g", meshSize_);
  return text;
}

template <int D>
void HarmonicMethod<D>::cageCoefficients(const Cage<D>&, const Cage<D>& deformed,
                                         std::vector<Vec>& C) const {
  C = deformed.vertices;
  for (int k = 0; k < D; ++k) {
    Vec e(0.0);
    e[k] = 1.0;
    C.push_back(e);
  }
}

template class HarmonicMethod<2>;
template class HarmonicMethod<3>;

}  // namespace gc
