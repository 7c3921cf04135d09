// What is under the mouse: cage vertices (occlusion respected), triangles, 2D edges; pixel rays.
#pragma once

#include <array>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "render/camera.h"

namespace gc {

/// A camera as the editor shows it: its matrices and the viewport it is drawn into, in window
/// pixels (top-down, as projectToPixel returns them and mouse events report them).
struct PickView {
  ViewMatrices matrices;
  Viewport viewport;
};

/// A world ray; `direction` has unit length.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
};

/// The world ray through window pixel `mouse` (continuous pixels, top-down). Perspective: from the
/// eye; orthographic: from the near plane along the view direction. Throws InvalidInput for an
/// empty viewport.
Ray pixelRay(const PickView& view, glm::dvec2 mouse);

/// The camera's view direction (unit, from the eye into the scene).
glm::dvec3 viewDirection(const PickView& view);

/// An extra visibility test: vertex index, and its pixel (x, y) and window depth z.
using SeenTest = std::function<bool(int index, const glm::dvec3& pixel)>;

/// The nearest vertex (in pixels) whose projection lies within `radiusPx` of `mouse`, inside the
/// viewport, in front of the camera (window depth in [0, 1]) and visible. With `occluders` (3D cage
/// triangles, indices into `vertices`) a vertex is hidden when the segment from the eye
/// (perspective) / from the near plane (orthographic) to it crosses a triangle not incident to it
/// before reaching it (up to 1e-7 of the segment length; orthographic: of the vertices' extent).
/// Ties (within 0.5 px of the nearest): the nearer depth, then the lower index. Non-finite vertices
/// are never picked. Returns -1 when none. Throws InvalidInput for an occluder index out of range.
/// `seen`, when given, is asked too for each vertex that passes the other tests, with its pixel
/// (x, y) and window depth z: e.g. a test against the depth buffer of what was drawn.
int pickVertex(const std::vector<glm::dvec3>& vertices,
               const std::vector<std::array<int, 3>>* occluders, const PickView& view,
               glm::dvec2 mouse, double radiusPx, const SeenTest& seen = {});

/// Every visible vertex (pickVertex's rules) whose projection is inside the rectangle with corners
/// `a` and `b` (window pixels, any order, borders included), in ascending order.
std::vector<int> verticesInRect(const std::vector<glm::dvec3>& vertices,
                                const std::vector<std::array<int, 3>>* occluders,
                                const PickView& view, glm::dvec2 a, glm::dvec2 b,
                                const SeenTest& seen = {});

/// 3D: the triangle (indices into `vertices`, either side) hit first by the ray under `mouse`;
/// on equal distances the lower index. -1 when none or when `mouse` is outside the viewport.
/// Throws InvalidInput for a triangle index out of range.
int pickTriangle(const std::vector<glm::dvec3>& vertices,
                 const std::vector<std::array<int, 3>>& triangles, const PickView& view,
                 glm::dvec2 mouse);

/// Result of pickEdge: `edge` is the index into the edge list (-1: none); `t` in [0, 1] the world
/// parameter of the closest point along a -> b (equal to the on-screen one in an orthographic
/// view); `distancePx` the pixel distance from the mouse to the drawn segment.
struct EdgePick {
  int edge = -1;
  double t = 0.0;
  double distancePx = 0.0;
};

/// 2D (any camera): the edge a -> b whose drawn segment passes nearest to `mouse`, within
/// `radiusPx`; equal distances pick the lower index. Edges with an end behind the camera or not
/// finite are skipped; `mouse` outside the viewport picks nothing. Throws InvalidInput for an edge
/// index out of range.
EdgePick pickEdge(const std::vector<glm::dvec3>& vertices,
                  const std::vector<std::array<int, 2>>& edges, const PickView& view,
                  glm::dvec2 mouse, double radiusPx);

/// The world point under `mouse` on the plane through `point` parallel to the view plane
/// (in 2D: `mouse` in world units with z = point.z). Throws InvalidInput for an empty viewport.
glm::dvec3 unprojectAtDepthOf(const PickView& view, glm::dvec2 mouse, const glm::dvec3& point);

}  // namespace gc
