// Point location in a simplex mesh: the cell holding a point and its barycentric coordinates,
// through a uniform grid over the cells' bounding boxes.
#pragma once

#include <array>

#include "core/harmonic/box_grid.h"
#include "core/harmonic/simplex_mesh.h"

namespace gc {

template <int D>
class SimplexLocator {
 public:
  using Vec = typename SimplexMesh<D>::Vec;
  using Bary = std::array<double, D + 1>;

  /// Indexes the cells of `mesh` (kept by reference: it must outlive the locator). Points up to
  /// `tolerance` (a length) outside the mesh still find their nearest cell.
  SimplexLocator(const SimplexMesh<D>& mesh, double tolerance);

  /// The cell holding p and p's barycentric coordinates in it (in cell-node order); for a point
  /// outside every cell but within the tolerance of one, that cell and its barycentrics clamped
  /// to it (non-negative, summing to 1); -1 otherwise.
  int locate(const Vec& p, Bary& bary) const;

  std::size_t bytes() const { return grid_.bytes(); }

 private:
  const SimplexMesh<D>& mesh_;
  double tolerance_;
  BoxGrid<D> grid_;
};

}  // namespace gc
