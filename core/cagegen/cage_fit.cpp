// How a cage encloses a model: winding numbers at the model's vertices (parallel), model edges
// against an AABB tree of the cage's faces, and cage-face samples against one of the model's.
#include "core/cagegen/cage_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "core/geometry/winding_number.h"
#include "core/geometry/union_find.h"
#include "core/util/parallel_for.h"

namespace gc {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Tree = CGAL::AABB_tree<
    CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>>>;

Point toPoint(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

/// Samples per face side for the distance: (n+1)(n+2)/2 points on a barycentric grid per face.
constexpr int kDistanceSamplesPerSide = 4;

}  // namespace

CageFit measureCageFit(const Cage3& cage, const std::vector<glm::dvec3>& points,
                       const std::vector<std::array<int, 3>>& triangles) {
  CageFit fit;
  std::vector<char> used(points.size(), 0);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& t : triangles)
    for (int v : t) {
      used[v] = 1;
      lo = glm::min(lo, points[v]);
      hi = glm::max(hi, points[v]);
    }
  std::vector<int> modelVertices;
  for (std::size_t v = 0; v < points.size(); ++v)
    if (used[v]) modelVertices.push_back(int(v));
  if (modelVertices.empty() || cage.faces.empty()) return fit;
  std::vector<std::size_t> partSizes;  // model vertices per part, when winding is taken per part
  const double diagonal = glm::length(hi - lo);

  // Model edges (each once) against the cage's faces.
  std::vector<Triangle> cageTriangles;
  for (const auto& f : cage.faces) {
    const Triangle t(toPoint(cage.vertices[f[0]]), toPoint(cage.vertices[f[1]]), toPoint(cage.vertices[f[2]]));
    if (!t.is_degenerate()) cageTriangles.push_back(t);
  }
  Tree cageTree(cageTriangles.begin(), cageTriangles.end());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& e : edges) {
    if (e.first == e.second) continue;
    if (cageTree.do_intersect(K::Segment_3(toPoint(points[e.first]), toPoint(points[e.second]))))
      ++fit.edgeCrossings;
  }

  // Winding numbers at the model's vertices. The winding number is constant along a path that
  // meets no cage face, so when no model edge crosses the cage every vertex of a connected part
  // of the model has its part's winding number, and one vertex per part is enough.
  std::vector<int> windingAt = modelVertices;
  if (fit.edgeCrossings == 0) {
    UnionFind parts = vertexComponents(points.size(), triangles);
    auto root = [&](int v) { return parts.find(v); };
    windingAt.clear();
    std::vector<std::size_t> partSize(points.size(), 0);
    for (int v : modelVertices) ++partSize[root(v)];
    for (int v : modelVertices)
      if (root(v) == v) windingAt.push_back(v);
    partSizes.clear();
    for (int v : windingAt) partSizes.push_back(partSize[v]);
  }
  std::mutex mutex;
  fit.minWinding = std::numeric_limits<double>::infinity();
  fit.maxWinding = -std::numeric_limits<double>::infinity();
  parallelFor(windingAt.size(), 256, 0, [&](std::size_t begin, std::size_t end) {
    double wMin = std::numeric_limits<double>::infinity(), wMax = -wMin;
    std::size_t outside = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const double w = windingNumber(cage, points[windingAt[i]]);
      wMin = std::min(wMin, w);
      wMax = std::max(wMax, w);
      if (w < 0.5) outside += partSizes.empty() ? 1 : partSizes[i];
    }
    std::lock_guard<std::mutex> lock(mutex);
    fit.minWinding = std::min(fit.minWinding, wMin);
    fit.maxWinding = std::max(fit.maxWinding, wMax);
    fit.verticesOutside += outside;
  });

  // One-sided distance from the cage to the model, over points spread on each cage face.
  std::vector<Triangle> modelTriangles;
  for (const auto& t : triangles) {
    const Triangle tri(toPoint(points[t[0]]), toPoint(points[t[1]]), toPoint(points[t[2]]));
    if (!tri.is_degenerate()) modelTriangles.push_back(tri);
  }
  if (modelTriangles.empty() || !(diagonal > 0.0)) return fit;
  Tree modelTree(modelTriangles.begin(), modelTriangles.end());
  modelTree.accelerate_distance_queries();
  double sum = 0.0, largest = 0.0;
  std::size_t samples = 0;
  const int n = kDistanceSamplesPerSide;
  for (const auto& f : cage.faces)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double a = double(i) / n, b = double(j) / n;
        const glm::dvec3 p = cage.vertices[f[0]] * (1.0 - a - b) + cage.vertices[f[1]] * a + cage.vertices[f[2]] * b;
        const double d = std::sqrt(modelTree.squared_distance(toPoint(p)));
        sum += d;
        largest = std::max(largest, d);
        ++samples;
      }
  fit.maxDistance = largest / diagonal;
  fit.meanDistance = sum / double(samples) / diagonal;
  return fit;
}

}  // namespace gc
