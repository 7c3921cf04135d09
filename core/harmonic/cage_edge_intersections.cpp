// Edge-edge intersection test of a 2D cage: the first intersecting pair of edges
// (findSelfIntersections), worded for the mesher with about where the two edges meet.
#include "core/harmonic/cage_edge_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <string>

#include "core/geometry/cage_self_intersections.h"
#include "core/util/errors.h"

namespace gc {

void checkCageEdgesDisjoint(const Cage2& cage) {
  const SelfIntersections found = findSelfIntersections(cage, 1);
  if (!found.any()) return;
  const auto [j, k] = found.pairs.front();
  const auto& fj = cage.faces[std::size_t(j)];
  const auto& fk = cage.faces[std::size_t(k)];
  const auto vertex = [&](int v) { return cage.vertices[std::size_t(v)]; };
  // Neighbours meet beyond their shared vertex only by overlapping there; other edges cross or
  // touch, at the point their segments share (or, where they overlap, about the first's middle).
  const int shared = fj[0] == fk[0] || fj[0] == fk[1]   ? fj[0]
                     : fj[1] == fk[0] || fj[1] == fk[1] ? fj[1]
                                                        : -1;
  glm::dvec2 at = shared >= 0 ? vertex(shared) : 0.5 * (vertex(fj[0]) + vertex(fj[1]));
  if (shared < 0) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    const auto segment = [&](const Cage2::Face& f) {
      return Kernel::Segment_2(Kernel::Point_2(vertex(f[0]).x, vertex(f[0]).y),
                               Kernel::Point_2(vertex(f[1]).x, vertex(f[1]).y));
    };
    const Kernel::Segment_2 a = segment(fj), b = segment(fk);
    if (!a.is_degenerate() && !b.is_degenerate())
      if (const auto hit = CGAL::intersection(a, b))
        if (const Kernel::Point_2* p = boost::get<Kernel::Point_2>(&*hit))
          at = glm::dvec2(p->x(), p->y());
  }
  char where[96];
  std::snprintf(where, sizeof where, "(%.6g, %.6g)", at.x, at.y);
  throw InvalidInput("the cage's edges " + std::to_string(j) + " and " + std::to_string(k) + " " +
                     (shared >= 0 ? "overlap" : "cross or touch") + " near " + where +
                     (found.count > 1 ? " (" + std::to_string(found.count) + " intersecting pairs)"
                                      : std::string()) +
                     ": harmonic coordinates need a cage whose edges do not cross or touch");
}

}  // namespace gc
