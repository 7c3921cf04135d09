// The 2D mesher's input check: cage edges that cross, overlap or touch.
#pragma once

#include "core/geometry/cage.h"

namespace gc {

/// Throws InvalidInput naming two edges of the cage (and about where they meet) when two edges
/// that are not neighbours in a loop intersect, or two neighbours overlap beyond their shared
/// vertex (findSelfIntersections: exact predicates over the edges' boxes; the first pair is
/// named, with the count when there are more).
void checkCageEdgesDisjoint(const Cage2& cage);

}  // namespace gc
