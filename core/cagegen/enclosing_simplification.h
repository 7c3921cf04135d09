// Simplifying polygon loops to a vertex budget while the region they bound keeps a set of pixel
// cells inside and the loops stay simple and apart (decided by CGAL's exact predicates).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/cagegen/pixel_region.h"

namespace gc {

/// What simplifyEnclosing made.
struct EnclosingSimplification {
  /// The loops, each with the region on its left as given (holes whose loop was dropped are gone;
  /// a loop keeps at least 3 vertices). Coordinates in the grid of `keep`.
  std::vector<std::vector<glm::dvec2>> loops;
  std::vector<char> isHole;     ///< per loop: a hole (clockwise)
  std::size_t vertices = 0;     ///< over all loops
  int holesDropped = 0;         ///< hole loops given up (their area joined the region)
};

/// Simplifies `loops` (simple, pairwise disjoint closed loops of grid points, each with the
/// region on its left: outer loops counter-clockwise, holes clockwise; the region they bound holds
/// every cell of `keep` as a closed square) by the cheapest of these steps, greedily:
/// - removing a vertex (the triangle it spans with its neighbours joins or leaves the region);
/// - replacing an edge and its two ends by the point where the neighbouring edges' lines meet
///   outside (the triangle between joins the region);
/// - dropping a hole loop of 3 vertices (it joins the region),
/// where a step's cost is the area it adds (or minus the area it removes), until at most
/// `targetVertices` are left and the cheapest step costs more than `freeArea` (steps up to that
/// area, e.g. half a pixel of staircase, are taken even under the budget), or no step is left.
/// A step is taken only when, decided with exact predicates, no cell of `keep` meets the interior
/// of what leaves the region, no other vertex lies in the closed triangles that change and no new
/// edge meets another edge beyond their shared end: so the region holds every cell of `keep`, the
/// loops stay simple and pairwise disjoint (not touching), and none gets nested in another.
EnclosingSimplification simplifyEnclosing(const std::vector<std::vector<glm::ivec2>>& loops,
                                          const PixelRegion& keep, std::size_t targetVertices,
                                          double freeArea = 0.5);

}  // namespace gc
