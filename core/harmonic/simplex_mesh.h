// A conforming simplicial mesh of a cage's interior (triangles in 2D, tetrahedra in 3D), the
// domain of the finite-element harmonic coordinates.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace gc {

/// Nodes and cells (D + 1 node indices each, any orientation). The mesh conforms to the cage it
/// was made for: every cage vertex is a node, and every cage face (2D edge, 3D triangle) is the
/// union of boundary facets of the mesh (facets that belong to exactly one cell).
template <int D>
struct SimplexMesh {
  using Vec = glm::vec<D, double, glm::defaultp>;
  using Cell = std::array<int, D + 1>;
  std::vector<Vec> nodes;
  std::vector<Cell> cells;

  std::size_t numNodes() const { return nodes.size(); }
  std::size_t numCells() const { return cells.size(); }
};

}  // namespace gc
