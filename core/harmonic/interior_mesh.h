// Meshing a cage's interior for harmonic coordinates: CGAL's constrained Delaunay mesher in 2D,
// Gmsh in 3D, graded toward the cage vertices (3D: and edges, reflex edges most).
#pragma once

#include <atomic>

#include "core/geometry/cage.h"
#include "core/harmonic/simplex_mesh.h"

namespace gc {

struct InteriorMeshOptions {
  /// Target edge length of the cells away from the cage vertices, relative to the cage diameter.
  double relativeSize = 0.02;
  /// Set to stop; the mesher then throws Cancelled at its next check.
  const std::atomic<bool>* cancel = nullptr;
};

/// A conforming mesh of the interior of a validated 2D cage (several loops and holes allowed),
/// graded toward the cage vertices. Throws InvalidInput naming the problem for cages the mesher
/// cannot handle (self-intersecting or touching edges).
SimplexMesh<2> meshCageInterior(const Cage2& cage, const InteriorMeshOptions& options);

/// The same for a validated closed, oriented 3D cage (any genus, several components).
SimplexMesh<3> meshCageInterior(const Cage3& cage, const InteriorMeshOptions& options);

}  // namespace gc
