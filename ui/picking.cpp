// Picking: pixel rays, ray-triangle tests, visible vertices near the mouse or in a box, edges.
#include "ui/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/util/errors.h"

namespace gc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool isFinite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool viewportEmpty(const Viewport& vp) {
  return vp.width <= 0 || vp.height <= 0;
}

bool insideViewport(const Viewport& vp, glm::dvec2 p) {
  return p.x >= vp.x && p.x <= vp.x + vp.width && p.y >= vp.y && p.y <= vp.y + vp.height;
}

/// The world point at window pixel `mouse` and normalised device depth `ndcZ` (-1 near, 1 far).
glm::dvec3 unprojectPixel(const glm::dmat4& inverseViewProjection, const Viewport& vp,
                          glm::dvec2 mouse, double ndcZ) {
  const double x = 2.0 * (mouse.x - vp.x) / vp.width - 1.0;
  const double y = 1.0 - 2.0 * (mouse.y - vp.y) / vp.height;
  const glm::dvec4 w = inverseViewProjection * glm::dvec4(x, y, ndcZ, 1.0);
  return glm::dvec3(w) / w.w;
}

/// Möller–Trumbore: the ray parameter where origin + s * dir meets triangle (a, b, c), borders
/// included, either side; +inf when it misses or runs parallel to it.
double rayTriangle(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& a,
                   const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(dir, e2);
  const double det = glm::dot(e1, p);
  const double scale = glm::length(e1) * glm::length(e2) * glm::length(dir);
  if (!(std::abs(det) > 1e-14 * scale)) return kInf;
  const double inv = 1.0 / det;
  const glm::dvec3 s = origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return kInf;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(dir, q) * inv;
  if (v < 0.0 || u + v > 1.0) return kInf;
  return glm::dot(e2, q) * inv;
}

void checkIndices(const std::vector<std::array<int, 3>>& triangles, std::size_t vertexCount,
                  const char* what) {
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int i : triangles[t])
      if (i < 0 || std::size_t(i) >= vertexCount)
        throw InvalidInput(std::string("picking: ") + what + " " + std::to_string(t) +
                           " has vertex index " + std::to_string(i) + ", outside 0.." +
                           std::to_string(int(vertexCount) - 1));
}

/// Decides which vertices the camera sees: in front, inside the viewport, not behind a triangle.
class VisibilityTest {
 public:
  VisibilityTest(const std::vector<glm::dvec3>& vertices,
                 const std::vector<std::array<int, 3>>* occluders, const PickView& view)
      : vertices_(vertices), occluders_(occluders), view_(view) {
    if (occluders_) checkIndices(*occluders_, vertices_.size(), "occluder triangle");
    const glm::dmat4 inverseView = glm::inverse(view.matrices.view);
    eye_ = glm::dvec3(inverseView[3]);
    forward_ = viewDirection(view);
    if (view.matrices.orthographic && occluders_) {
      glm::dvec3 lo(kInf), hi(-kInf);
      for (const glm::dvec3& p : vertices_)
        if (isFinite(p)) {
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
      const double extent = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
      orthoEpsilon_ = 1e-7 * (extent > 0.0 ? extent : 1.0);
    }
  }

  /// The vertex's pixel (x, y) and window depth z, or nothing when it cannot be seen.
  bool visible(int index, glm::dvec3* pixel) const {
    const glm::dvec3& p = vertices_[index];
    if (!isFinite(p)) return false;
    const glm::dvec3 px = projectToPixel(view_.matrices, view_.viewport, p);
    if (!(px.z >= 0.0 && px.z <= 1.0)) return false;
    if (!insideViewport(view_.viewport, glm::dvec2(px))) return false;
    if (occluded(index)) return false;
    *pixel = px;
    return true;
  }

 private:
  bool occluded(int index) const {
    if (!occluders_) return false;
    const glm::dvec3& p = vertices_[index];
    // Cast from the vertex back toward the viewer: any hit farther than epsilon and before the
    // eye (perspective) or anywhere (orthographic: the near plane is beyond every vertex) hides it.
    glm::dvec3 dir;
    double maxDistance, epsilon;
    if (view_.matrices.orthographic) {
      dir = -forward_;
      maxDistance = kInf;
      epsilon = orthoEpsilon_;
    } else {
      const glm::dvec3 toEye = eye_ - p;
      maxDistance = glm::length(toEye);
      if (!(maxDistance > 0.0)) return false;
      dir = toEye / maxDistance;
      epsilon = 1e-7 * maxDistance;
    }
    for (const std::array<int, 3>& t : *occluders_) {
      if (t[0] == index || t[1] == index || t[2] == index) continue;
      const glm::dvec3 &a = vertices_[t[0]], &b = vertices_[t[1]], &c = vertices_[t[2]];
      if (!isFinite(a) || !isFinite(b) || !isFinite(c)) continue;
      const double s = rayTriangle(p, dir, a, b, c);
      if (s > epsilon && s < maxDistance) return true;
    }
    return false;
  }

  const std::vector<glm::dvec3>& vertices_;
  const std::vector<std::array<int, 3>>* occluders_;
  const PickView& view_;
  glm::dvec3 eye_{0.0};
  glm::dvec3 forward_{0.0, 0.0, -1.0};
  double orthoEpsilon_ = 1e-7;
};

}  // namespace

glm::dvec3 viewDirection(const PickView& view) {
  const glm::dmat4 inverseView = glm::inverse(view.matrices.view);
  return glm::normalize(-glm::dvec3(inverseView[2]));
}

Ray pixelRay(const PickView& view, glm::dvec2 mouse) {
  if (viewportEmpty(view.viewport))
    throw InvalidInput("picking: the viewport is empty (" + std::to_string(view.viewport.width) +
                       " x " + std::to_string(view.viewport.height) + " pixels)");
  const glm::dmat4 inverse = glm::inverse(view.matrices.projection * view.matrices.view);
  const glm::dvec3 nearPoint = unprojectPixel(inverse, view.viewport, mouse, -1.0);
  Ray ray;
  if (view.matrices.orthographic) {
    const glm::dvec3 farPoint = unprojectPixel(inverse, view.viewport, mouse, 1.0);
    ray.origin = nearPoint;
    ray.direction = glm::normalize(farPoint - nearPoint);
  } else {
    ray.origin = glm::dvec3(glm::inverse(view.matrices.view)[3]);
    ray.direction = glm::normalize(nearPoint - ray.origin);
  }
  return ray;
}

int pickVertex(const std::vector<glm::dvec3>& vertices,
               const std::vector<std::array<int, 3>>* occluders, const PickView& view,
               glm::dvec2 mouse, double radiusPx, const SeenTest& seen) {
  if (viewportEmpty(view.viewport) || !(radiusPx >= 0.0)) return -1;
  const VisibilityTest test(vertices, occluders, view);
  struct Candidate {
    int index;
    double distance, depth;
  };
  std::vector<Candidate> candidates;
  double nearest = kInf;
  for (int i = 0; i < int(vertices.size()); ++i) {
    // The cheap pixel test first; the occlusion test only for vertices near the mouse.
    if (!isFinite(vertices[i])) continue;
    const glm::dvec3 guess = projectToPixel(view.matrices, view.viewport, vertices[i]);
    const double d = glm::length(glm::dvec2(guess) - mouse);
    if (!(d <= radiusPx)) continue;
    glm::dvec3 px;
    if (!test.visible(i, &px)) continue;
    if (seen && !seen(i, px)) continue;
    candidates.push_back({i, d, px.z});
    nearest = std::min(nearest, d);
  }
  int best = -1;
  double bestDepth = kInf;
  for (const Candidate& c : candidates)  // ascending index, so strict < keeps the lower one
    if (c.distance <= nearest + 0.5 && c.depth < bestDepth) {
      best = c.index;
      bestDepth = c.depth;
    }
  return best;
}

std::vector<int> verticesInRect(const std::vector<glm::dvec3>& vertices,
                                const std::vector<std::array<int, 3>>* occluders,
                                const PickView& view, glm::dvec2 a, glm::dvec2 b,
                                const SeenTest& seen) {
  std::vector<int> inside;
  if (viewportEmpty(view.viewport)) return inside;
  const glm::dvec2 lo = glm::min(a, b), hi = glm::max(a, b);
  const VisibilityTest test(vertices, occluders, view);
  for (int i = 0; i < int(vertices.size()); ++i) {
    if (!isFinite(vertices[i])) continue;
    const glm::dvec3 guess = projectToPixel(view.matrices, view.viewport, vertices[i]);
    if (!(guess.x >= lo.x && guess.x <= hi.x && guess.y >= lo.y && guess.y <= hi.y)) continue;
    glm::dvec3 px;
    if (test.visible(i, &px) && (!seen || seen(i, px))) inside.push_back(i);
  }
  return inside;
}

int pickTriangle(const std::vector<glm::dvec3>& vertices,
                 const std::vector<std::array<int, 3>>& triangles, const PickView& view,
                 glm::dvec2 mouse) {
  checkIndices(triangles, vertices.size(), "triangle");
  if (viewportEmpty(view.viewport) || !insideViewport(view.viewport, mouse)) return -1;
  const Ray ray = pixelRay(view, mouse);
  int best = -1;
  double bestDistance = kInf;
  for (int t = 0; t < int(triangles.size()); ++t) {
    const glm::dvec3 &a = vertices[triangles[t][0]], &b = vertices[triangles[t][1]],
                     &c = vertices[triangles[t][2]];
    if (!isFinite(a) || !isFinite(b) || !isFinite(c)) continue;
    const double s = rayTriangle(ray.origin, ray.direction, a, b, c);
    if (s >= 0.0 && s < bestDistance) {
      best = t;
      bestDistance = s;
    }
  }
  return best;
}

EdgePick pickEdge(const std::vector<glm::dvec3>& vertices,
                  const std::vector<std::array<int, 2>>& edges, const PickView& view,
                  glm::dvec2 mouse, double radiusPx) {
  for (std::size_t e = 0; e < edges.size(); ++e)
    for (int i : edges[e])
      if (i < 0 || std::size_t(i) >= vertices.size())
        throw InvalidInput("picking: edge " + std::to_string(e) + " has vertex index " +
                           std::to_string(i) + ", outside 0.." +
                           std::to_string(int(vertices.size()) - 1));
  EdgePick best;
  if (viewportEmpty(view.viewport) || !insideViewport(view.viewport, mouse) || !(radiusPx >= 0.0))
    return best;
  const glm::dmat4 viewProjection = view.matrices.projection * view.matrices.view;
  double bestDistance = kInf;
  for (int e = 0; e < int(edges.size()); ++e) {
    const glm::dvec3 &a = vertices[edges[e][0]], &b = vertices[edges[e][1]];
    if (!isFinite(a) || !isFinite(b)) continue;
    const glm::dvec3 pa = projectToPixel(view.matrices, view.viewport, a);
    const glm::dvec3 pb = projectToPixel(view.matrices, view.viewport, b);
    if (pa.z < 0.0 || pb.z < 0.0) continue;
    const glm::dvec2 sa(pa), sb(pb), ab = sb - sa;
    const double length2 = glm::dot(ab, ab);
    const double s = length2 > 0.0 ? std::clamp(glm::dot(mouse - sa, ab) / length2, 0.0, 1.0) : 0.0;
    const double d = glm::length(sa + s * ab - mouse);
    if (!(d <= radiusPx) || !(d < bestDistance)) continue;
    // The on-screen parameter s is linear in clip / w; back to the world parameter along a -> b.
    const double wa = (viewProjection * glm::dvec4(a, 1.0)).w;
    const double wb = (viewProjection * glm::dvec4(b, 1.0)).w;
    const double denominator = (1.0 - s) * wb + s * wa;
    best.edge = e;
    best.t = denominator > 0.0 ? std::clamp(s * wa / denominator, 0.0, 1.0) : s;
    best.distancePx = d;
    bestDistance = d;
  }
  return best;
}

glm::dvec3 unprojectAtDepthOf(const PickView& view, glm::dvec2 mouse, const glm::dvec3& point) {
  const Ray ray = pixelRay(view, mouse);
  const glm::dvec3 normal = viewDirection(view);
  const double along = glm::dot(ray.direction, normal);
  if (!(std::abs(along) > 0.0)) return point;
  return ray.origin + (glm::dot(point - ray.origin, normal) / along) * ray.direction;
}

}  // namespace gc
