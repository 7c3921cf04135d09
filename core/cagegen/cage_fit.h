// How a cage encloses a model: winding numbers at the model's vertices, model edges crossing
// cage faces, and the one-sided distance from the cage to the model.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/cage.h"

namespace gc {

/// How well a cage fits its model: enclosure and tightness (measured, not assumed).
struct CageFit {
  double minWinding = 0.0;        ///< the smallest winding number of the cage at a model vertex
  double maxWinding = 0.0;        ///< the largest (1 for a cage that does not overlap itself)
  std::size_t verticesOutside = 0;  ///< model vertices with winding number under 0.5
  std::size_t edgeCrossings = 0;  ///< model edges that meet a cage face
  double maxDistance = 0.0;       ///< one-sided distance cage -> model, largest, / diagonal
  double meanDistance = 0.0;      ///< the same, mean over points spread on the cage's faces
  bool encloses() const { return verticesOutside == 0 && edgeCrossings == 0; }
};

/// Measures how `cage` encloses the model: model edges crossing cage faces, winding numbers at
/// every model vertex used by a triangle (exactly: when no edge crosses, at one vertex of each
/// connected part, which all its vertices share), and the one-sided distance from the cage to the
/// model over points spread on the cage's faces (relative to the model's bounding-box diagonal).
CageFit measureCageFit(const Cage3& cage, const std::vector<glm::dvec3>& points,
                       const std::vector<std::array<int, 3>>& triangles);

}  // namespace gc
