// Linear finite elements for harmonic functions on a simplex mesh: the cotangent (P1 stiffness)
// Laplacian, factored once, solved for many Dirichlet data; the cage's hat-function data; nodal
// gradients (cell gradients averaged to the nodes).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/cage.h"
#include "core/harmonic/simplex_mesh.h"

namespace gc {

/// The nodes of the mesh's boundary: nodes of facets that belong to exactly one cell, ascending.
template <int D>
std::vector<int> meshBoundaryNodes(const SimplexMesh<D>& mesh);

/// The Dirichlet data of the harmonic coordinates: for each boundary node (in `boundaryNodes`
/// order), the hat functions of the cage vertices there, i.e. its barycentric coordinates on the
/// nearest cage face (2D edge, 3D triangle; clamped to the face). Shape: #boundaryNodes by nv,
/// row-major.
template <int D>
std::vector<double> cageHatValues(const SimplexMesh<D>& mesh, const std::vector<int>& boundaryNodes,
                                  const Cage<D>& cage);

/// Per-cell constant gradients of the P1 functions `values` (#nodes by columns, row-major),
/// averaged to the nodes with the cells' volumes as weights. Shape: #nodes by columns by D,
/// grads[(node * columns + c) * D + k] = d values_c / d x_k.
template <int D>
std::vector<double> nodalGradients(const SimplexMesh<D>& mesh, const std::vector<double>& values,
                                   std::size_t columns);

/// The P1 Laplacian of a mesh with its boundary nodes fixed: assembled and factored once, then
/// solved for any number of Dirichlet data. 2D: Eigen's simplicial LDL^T (AMD ordering), columns
/// solved in parallel; 3D: CHOLMOD's supernodal LL^T when built with it (libsuitesparse-dev),
/// batches of columns in parallel (each thread with its own CHOLMOD workspace), else the
/// simplicial LDL^T.
template <int D>
class HarmonicSolver {
 public:
  /// Assembles and factors; throws InvalidInput when the mesh has no interior node structure to
  /// solve (no cells) or the matrix is singular (a degenerate mesh).
  explicit HarmonicSolver(const SimplexMesh<D>& mesh);
  ~HarmonicSolver();
  HarmonicSolver(const HarmonicSolver&) = delete;
  HarmonicSolver& operator=(const HarmonicSolver&) = delete;

  const std::vector<int>& boundaryNodes() const { return boundary_; }
  std::size_t numInteriorNodes() const;

  /// The discrete harmonic functions with the given boundary values (#boundaryNodes by columns,
  /// row-major, in boundaryNodes() order): #nodes by columns, row-major, solved on `threads`
  /// threads (0: every hardware thread). Checks *cancel between columns or batches of them
  /// (throws Cancelled); progress(fraction) after each.
  std::vector<double> solve(const std::vector<double>& boundaryValues, std::size_t columns,
                            int threads = 0, const std::atomic<bool>* cancel = nullptr,
                            const std::function<void(double)>& progress = {}) const;

  double assemblySeconds() const { return assemblySeconds_; }
  double factorisationSeconds() const { return factorSeconds_; }
  /// Bytes of the factor (its non-zeros and their indices).
  std::size_t factorBytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t numNodes_ = 0;
  std::vector<int> boundary_;
  double assemblySeconds_ = 0.0, factorSeconds_ = 0.0;
};

}  // namespace gc
