// Whether a triangle mesh is a closed, consistently oriented surface, and which way it faces:
// the renderer culls the back faces of such models (half a software rasteriser's work).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/vertex_triangles.h"

namespace gc {

/// True when every directed edge (a, b) of the triangles occurs exactly once and its reverse
/// (b, a) exactly once: a closed, edge-manifold surface whose triangles agree in orientation.
/// False for open or non-manifold meshes, inconsistent windings, degenerate triangles (a repeated
/// vertex) and an empty list. Indices must be valid for numVertices. Runs on every hardware thread.
bool isClosedOrientedSurface(const std::vector<std::array<int, 3>>& triangles,
                             std::size_t numVertices);
/// The same with the triangles' vertex incidence already built (VertexNormals has one).
bool isClosedOrientedSurface(const std::vector<std::array<int, 3>>& triangles,
                             const VertexTriangles& incidence);

/// The signed volume enclosed by the triangles (positive when they wind counter-clockwise seen
/// from outside, so their normals point out); meaningful for closed oriented surfaces.
double signedVolume(const std::vector<glm::dvec3>& points,
                    const std::vector<std::array<int, 3>>& triangles);

}  // namespace gc
