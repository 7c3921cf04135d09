// Edge-edge intersection test of a 2D cage (sort and sweep, CGAL's exact predicates).
#include "core/harmonic/cage_edge_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "core/util/errors.h"

namespace gc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

[[noreturn]] void fail(std::size_t a, std::size_t b, const glm::dvec2& at, const char* how) {
  char where[96];
  std::snprintf(where, sizeof where, "(%.6g, %.6g)", at.x, at.y);
  throw InvalidInput("the cage's edges " + std::to_string(a) + " and " + std::to_string(b) + " " +
                     how + " near " + where +
                     ": harmonic coordinates need a cage whose edges do not cross or touch");
}

}  // namespace

void checkCageEdgesDisjoint(const Cage2& cage) {
  const std::size_t n = cage.numFaces();
  std::vector<Segment> seg(n);
  std::vector<double> xlo(n), xhi(n);
  for (std::size_t j = 0; j < n; ++j) {
    const glm::dvec2 a = cage.vertices[std::size_t(cage.faces[j][0])];
    const glm::dvec2 b = cage.vertices[std::size_t(cage.faces[j][1])];
    seg[j] = Segment(Point(a.x, a.y), Point(b.x, b.y));
    xlo[j] = std::min(a.x, b.x);
    xhi[j] = std::max(a.x, b.x);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return xlo[a] < xlo[b] || (xlo[a] == xlo[b] && a < b);
  });
  std::vector<std::size_t> active;
  for (const std::size_t j : order) {
    // Drop the edges that end left of this one.
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](std::size_t k) { return xhi[k] < xlo[j]; }),
                 active.end());
    const auto& fj = cage.faces[j];
    for (const std::size_t k : active) {
      const auto& fk = cage.faces[k];
      const int shared = fj[0] == fk[1] ? fj[0] : fj[1] == fk[0] ? fj[1] : -1;
      const glm::dvec2 mid =
          0.5 * (cage.vertices[std::size_t(fj[0])] + cage.vertices[std::size_t(fj[1])]);
      if (shared >= 0 && !(fj[0] == fk[1] && fj[1] == fk[0])) {
        // Neighbours meet at their shared vertex; they overlap only when collinear and folding
        // back.
        const Point& s = shared == fj[0] ? seg[j].source() : seg[j].target();
        const Point& p = shared == fj[0] ? seg[j].target() : seg[j].source();
        const Point& q = shared == fk[0] ? seg[k].target() : seg[k].source();
        if (CGAL::orientation(p, s, q) == CGAL::COLLINEAR && CGAL::angle(p, s, q) == CGAL::ACUTE)
          fail(std::min(j, k), std::max(j, k), cage.vertices[std::size_t(shared)], "overlap");
        continue;
      }
      if (CGAL::do_intersect(seg[j], seg[k])) {
        glm::dvec2 at = mid;
        const auto hit = CGAL::intersection(seg[j], seg[k]);
        if (hit)
          if (const Point* p = boost::get<Point>(&*hit)) at = glm::dvec2(p->x(), p->y());
        fail(std::min(j, k), std::max(j, k), at, "cross or touch");
      }
    }
    active.push_back(j);
  }
}

}  // namespace gc
