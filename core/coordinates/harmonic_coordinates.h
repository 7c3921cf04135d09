// Harmonic Coordinates (Joshi, Meyer, DeRose, Green, Sanocki 2007) from linear finite elements on
// a conforming mesh of the cage interior, in 2D and 3D.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/coordinates/coordinate_kernel.h"
#include "core/harmonic/simplex_mesh.h"

namespace gc {

template <int D>
class SimplexLocator;
template <int D>
class BoxGrid;

/// How the kernel is set up: the interior mesh's size, its threads, a cancel flag and a progress
/// report.
struct HarmonicCoordinatesOptions {
  /// Target element size away from the cage vertices, relative to the cage diameter.
  double meshSize = 0.02;
  /// Threads of the solves (0: every hardware thread).
  int threads = 0;
  /// Set to stop; the setup then throws Cancelled at its next check.
  const std::atomic<bool>* cancel = nullptr;
  /// Each setup phase ("meshing", "factorisation", "solves", "gradients") with the fraction of
  /// the whole setup done (non-decreasing; serialised calls, from any thread).
  std::function<void(const std::string& phase, double fraction)> progress;
};

/// phi_i is the discrete harmonic function (P1 elements on a mesh of the cage interior that
/// conforms to the cage) whose boundary values are the hat function of cage vertex i. Linear
/// functions are reproduced exactly: sum phi_i = 1 and sum phi_i v_i = eta inside, to rounding.
/// Coefficients: nv + D per point, phi_0..phi_{nv-1}, then eta's own coordinates where eta lies
/// outside the cage (HC are not defined there; with the unit vectors as their cage coefficients
/// such points stay at their rest position) and 0 inside.
template <int D>
class HarmonicCoordinates final : public CoordinateKernel<D> {
 public:
  using Vec = typename CoordinateKernel<D>::Vec;

  /// Meshes the interior of the validated cage (meshCageInterior), factors its Laplacian and
  /// solves for the nv hat data. Throws InvalidInput for cages the mesher cannot handle,
  /// Cancelled when options.cancel is set.
  HarmonicCoordinates(const Cage<D>& cage, const HarmonicCoordinatesOptions& options);
  /// The same on a given mesh that conforms to the cage.
  HarmonicCoordinates(const Cage<D>& cage, SimplexMesh<D> mesh,
                      const HarmonicCoordinatesOptions& options);
  ~HarmonicCoordinates() override;
  HarmonicCoordinates(const HarmonicCoordinates&) = delete;
  HarmonicCoordinates& operator=(const HarmonicCoordinates&) = delete;

  /// nv + D.
  int numCoefficients() const override;

  /// Inside: the barycentric interpolation of the nodal phi in eta's cell; gradients the
  /// interpolation of the nodal gradients (cell gradients averaged to the nodes with volume
  /// weights, so they are continuous). Outside the mesh: phi = 0, the last D coefficients eta and
  /// their gradients the identity. Returns true within kOnCageRelativeTolerance * diameter of the
  /// cage; phi are then the hat functions of the nearest face.
  bool evaluate(const Vec& eta, double* coeffs, double* grads) const override;

  /// "mesh nodes", "mesh cells", "meshing seconds", "factorisation seconds", "solve seconds",
  /// "gradient seconds", "bytes".
  std::vector<std::pair<std::string, double>> setupFigures() const override { return figures_; }

  const SimplexMesh<D>& mesh() const { return mesh_; }
  /// The nodal phi: #nodes by nv, row-major.
  const std::vector<double>& nodalValues() const { return values_; }

 private:
  void setUp(const HarmonicCoordinatesOptions& options, double meshingSeconds);

  Cage<D> cage_;
  std::size_t nv_ = 0;
  double onCageTolerance_ = 0.0;
  SimplexMesh<D> mesh_;
  std::vector<double> values_, grads_;
  std::unique_ptr<SimplexLocator<D>> locator_;
  std::unique_ptr<BoxGrid<D>> faceGrid_;
  std::vector<std::pair<std::string, double>> figures_;
};

}  // namespace gc
