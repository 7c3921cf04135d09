// Editing operations on the cage being edited (add a loop, split an edge, delete vertices, toggle
// exit faces; the 3D topology edits), on rest and deformed cages together; pure logic, no GL and
// no ImGui.
#pragma once

#include <vector>

#include "core/geometry/cage.h"
#include "core/geometry/cage_3d_edits.h"

namespace gc {

/// The cage in the editor: rest and deformed (same faces; deformed is where the user has moved the
/// vertices) and Green's exit faces (sorted indices into faces).
template <int D>
struct CagePair {
  Cage<D> rest, deformed;
  std::vector<int> exitFaces;

  bool operator==(const CagePair& o) const {
    return rest.vertices == o.rest.vertices && rest.faces == o.rest.faces &&
           deformed.vertices == o.deformed.vertices && deformed.faces == o.deformed.faces &&
           exitFaces == o.exitFaces;
  }
  bool operator!=(const CagePair& o) const { return !(*this == o); }
};
using CagePair2 = CagePair<2>;
using CagePair3 = CagePair<3>;

/// 2D: adds a closed loop (points in click order) at the same positions in rest and deformed.
/// Throws InvalidInput (and leaves the cage unchanged) for fewer than 3 points, a non-finite point,
/// a repeated consecutive point (the last and first included), a self-intersecting loop, a loop
/// that encloses no area, or a loop that crosses or touches an existing loop (rest positions).
/// The loop is oriented by nesting whatever the click order: counter-clockwise when inside an even
/// number of existing loops (an outer loop or an island), clockwise when inside an odd number (a
/// hole); existing loops that the new loop encloses are reversed so that every loop stays oriented
/// by nesting (validateCage then flips nothing). Existing vertices and edges keep their numbers;
/// the loop's vertices are appended in click order and its edges appended in loop order, starting
/// at its first point.
void addLoop(CagePair2& cage, const std::vector<glm::dvec2>& points);

/// 2D: splits edge `edge` (a -> b) at parameter t (clamped to [0.01, 0.99]), placing the new vertex
/// at the same parameter in rest and deformed; edge `edge` becomes (a, new) and the new edge
/// (new, b) is appended; an exit face stays one in both halves. Returns the new vertex index.
/// Throws InvalidInput for an edge out of range or a non-finite t.
int insertVertexOnEdge(CagePair2& cage, int edge, double t);

/// 2D: removes the vertices; the edges at a removed vertex join into one (the edge leaving the
/// last kept vertex before it stays, with its end moved on). A loop left with fewer than 3
/// vertices is removed whole, its other vertices too. Vertices and edges are renumbered keeping
/// their order; a joined edge is an exit face when all the edges it joins were. Loops whose
/// nesting changed (a loop around them removed) are reversed to stay oriented by nesting.
/// Returns newIndex: for every old vertex its new index or -1. Throws InvalidInput (and leaves
/// the cage unchanged) for a vertex out of range or when a joined edge would cross or touch the
/// cage (rest positions).
std::vector<int> deleteVertices(CagePair2& cage, const std::vector<int>& vertices);

/// The loops of a 2D cage as vertex lists in edge order (each loop starting at its lowest vertex,
/// loops ordered by that vertex); vertices on no edge are in no loop. Throws InvalidInput for an
/// index out of range, a vertex starting or ending two edges, or an open chain.
std::vector<std::vector<int>> cageLoops(const Cage2& cage);

/// 3D: takes `edit` (made on cage.rest by splitEdge, splitFace, collapseEdge, deleteVertex or
/// flipEdge): the rest cage becomes edit.cage, the deformed cage gets the same change
/// (applyCage3Edit: a new vertex at the same combination of the deformed vertices), and the exit
/// faces follow (mapExitFaces). InvalidInput, the pair unchanged, when the deformed cage does not
/// have the rest cage's vertex count.
void applyTopologyEdit(CagePair3& cage, const Cage3Edit& edit);

/// Adds or removes `face` in the exit faces (kept sorted); InvalidInput when out of range.
template <int D>
void toggleExitFace(CagePair<D>& cage, int face);

/// Whether a closed 2D loop (points in order, the last joined to the first) crosses or touches
/// itself: two non-adjacent segments within 1e-12 of the points' diameter of each other, or two
/// adjacent ones folding back onto each other (a repeated point counts). Fewer than 3 points: a
/// 2-point loop doubles back (true), fewer is false.
bool loopSelfIntersects(const std::vector<glm::dvec2>& points);

/// Whether segment pq crosses or touches any edge of `cage` (within 1e-12 of the diameter of the
/// cage and p, q); for the editor's live feedback while clicking a loop. InvalidInput for a face
/// index out of range.
bool segmentCrossesCage(const Cage2& cage, glm::dvec2 p, glm::dvec2 q);

}  // namespace gc
