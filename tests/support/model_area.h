// The signed area of a 2D model's triangles (counter-clockwise positive), for tests of models cut
// from pictures.
#pragma once

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace gc::test {

inline double modelArea(const SceneModel& m) {
  double a = 0.0;
  for (const auto& t : m.triangles) {
    const glm::dvec2 p(m.positions[std::size_t(t[0])]), q(m.positions[std::size_t(t[1])]),
        r(m.positions[std::size_t(t[2])]);
    a += 0.5 * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  return a;
}

}  // namespace gc::test
