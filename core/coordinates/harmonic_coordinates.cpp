// Harmonic Coordinates: mesh, one factorisation, nv solves, then located interpolation per point.
#include "core/coordinates/harmonic_coordinates.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "core/geometry/point_face_distance.h"
#include "core/harmonic/box_grid.h"
#include "core/harmonic/cage_face_hat.h"
#include "core/harmonic/harmonic_solve.h"
#include "core/harmonic/interior_mesh.h"
#include "core/harmonic/simplex_locator.h"
#include "core/util/errors.h"

namespace gc {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void checkCancel(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

/// The setup's phases as fractions of it (measured on 2D cages at the default size: meshing
/// takes most).
constexpr double kMeshedFraction = 0.6, kFactoredFraction = 0.7, kSolvedFraction = 0.95;

template <int D>
SimplexMesh<D> meshFor(const Cage<D>& cage, const HarmonicCoordinatesOptions& options) {
  if (options.progress) options.progress("meshing", 0.0);
  InteriorMeshOptions mo;
  mo.relativeSize = options.meshSize;
  mo.cancel = options.cancel;
  return meshCageInterior(cage, mo);
}

}  // namespace

template <int D>
HarmonicCoordinates<D>::HarmonicCoordinates(const Cage<D>& cage,
                                            const HarmonicCoordinatesOptions& options)
    : cage_(cage) {
  const auto t0 = std::chrono::steady_clock::now();
  mesh_ = meshFor(cage, options);
  setUp(options, secondsSince(t0));
}

template <int D>
HarmonicCoordinates<D>::HarmonicCoordinates(const Cage<D>& cage, SimplexMesh<D> mesh,
                                            const HarmonicCoordinatesOptions& options)
    : cage_(cage), mesh_(std::move(mesh)) {
  setUp(options, 0.0);
}

template <int D>
HarmonicCoordinates<D>::~HarmonicCoordinates() = default;

template <int D>
void HarmonicCoordinates<D>::setUp(const HarmonicCoordinatesOptions& options,
                                   double meshingSeconds) {
  nv_ = cage_.numVertices();
  const double diameter = cageDiameter(cage_);
  onCageTolerance_ = kOnCageRelativeTolerance * diameter;
  checkCancel(options.cancel);
  if (options.progress) options.progress("factorisation", kMeshedFraction);
  const HarmonicSolver<D> solver(mesh_);
  checkCancel(options.cancel);
  if (options.progress) options.progress("solves", kFactoredFraction);
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<double> hats = cageHatValues(mesh_, solver.boundaryNodes(), cage_);
  values_ = solver.solve(hats, nv_, options.threads, options.cancel, [&](double f) {
    if (options.progress)
      options.progress("solves", kFactoredFraction + (kSolvedFraction - kFactoredFraction) * f);
  });
  const double solveSeconds = secondsSince(t1);
  checkCancel(options.cancel);
  if (options.progress) options.progress("gradients", kSolvedFraction);
  const auto t2 = std::chrono::steady_clock::now();
  grads_ = nodalGradients(mesh_, values_, nv_);
  locator_ = std::make_unique<SimplexLocator<D>>(mesh_, 1e-9 * diameter);
  faceGrid_ = std::make_unique<BoxGrid<D>>(cageFaceGrid(cage_, onCageTolerance_));
  const double gradientSeconds = secondsSince(t2);
  if (options.progress) options.progress("gradients", 1.0);
  const double bytes = double((values_.size() + grads_.size()) * sizeof(double)) +
                       double(mesh_.nodes.size() * sizeof(Vec) +
                              mesh_.cells.size() * sizeof(typename SimplexMesh<D>::Cell)) +
                       double(locator_->bytes() + faceGrid_->bytes());
  figures_ = {{"mesh nodes", double(mesh_.numNodes())},
              {"mesh cells", double(mesh_.numCells())},
              {"meshing seconds", meshingSeconds},
              {"factorisation seconds", solver.assemblySeconds() + solver.factorisationSeconds()},
              {"solve seconds", solveSeconds},
              {"gradient seconds", gradientSeconds},
              {"factor bytes", double(solver.factorBytes())},
              {"bytes", bytes}};
}

template <int D>
int HarmonicCoordinates<D>::numCoefficients() const {
  return int(nv_) + D;
}

template <int D>
bool HarmonicCoordinates<D>::evaluate(const Vec& eta, double* coeffs, double* grads) const {
  const std::size_t nc = nv_ + D;
  std::fill(coeffs, coeffs + nc, 0.0);
  if (grads) std::fill(grads, grads + nc * D, 0.0);
  // On the cage: the hat functions of the nearest face.
  std::size_t face = cage_.numFaces();
  double nearest = onCageTolerance_;
  const auto [first, last] = faceGrid_->candidates(eta);
  for (const int* j = first; j != last; ++j) {
    const double d = pointFaceDistance(cage_, std::size_t(*j), eta);
    if (d <= nearest) {
      nearest = d;
      face = std::size_t(*j);
    }
  }
  typename SimplexLocator<D>::Bary bary;
  const int cell = locator_->locate(eta, bary);
  if (face < cage_.numFaces()) {
    double hat[D];
    cageFaceHat(cage_, face, eta, hat);
    for (int k = 0; k < D; ++k) coeffs[std::size_t(cage_.faces[face][std::size_t(k)])] += hat[k];
  } else if (cell >= 0) {
    const auto& nodes = mesh_.cells[std::size_t(cell)];
    for (int a = 0; a <= D; ++a) {
      const double w = bary[std::size_t(a)];
      const double* v = values_.data() + std::size_t(nodes[std::size_t(a)]) * nv_;
      for (std::size_t i = 0; i < nv_; ++i) coeffs[i] += w * v[i];
    }
  } else {
    for (int k = 0; k < D; ++k) coeffs[nv_ + std::size_t(k)] = eta[k];
    if (grads)
      for (int k = 0; k < D; ++k) grads[(nv_ + std::size_t(k)) * D + std::size_t(k)] = 1.0;
    return false;
  }
  if (grads && cell >= 0) {
    const auto& nodes = mesh_.cells[std::size_t(cell)];
    for (int a = 0; a <= D; ++a) {
      const double w = bary[std::size_t(a)];
      const double* g = grads_.data() + std::size_t(nodes[std::size_t(a)]) * nv_ * D;
      for (std::size_t i = 0; i < nv_ * D; ++i) grads[i] += w * g[i];
    }
  }
  return face < cage_.numFaces();
}

template class HarmonicCoordinates<2>;
template class HarmonicCoordinates<3>;

}  // namespace gc
