// Connected parts: union-find over indices, and the parts of a triangle mesh by shared vertices.
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace gc {

/// Disjoint sets over 0..n-1 (path halving).
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t size() const { return parent_.size(); }
  /// The representative of i's set.
  int find(int i) {
    while (parent_[std::size_t(i)] != i) i = parent_[std::size_t(i)] = parent_[std::size_t(parent_[std::size_t(i)])];
    return i;
  }
  /// Joins the sets of a and b (b's representative becomes a's).
  void unite(int a, int b) { parent_[std::size_t(find(b))] = find(a); }
  /// The number of sets.
  std::size_t count() {
    std::size_t c = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) c += find(int(i)) == int(i) ? 1 : 0;
    return c;
  }

 private:
  std::vector<int> parent_;
};

/// The vertices 0..numVertices-1 joined through the triangles that use them (each triangle: three
/// vertex indices, in range): the connected parts of a triangle mesh; unused vertices stay alone.
template <typename Triangles>
UnionFind vertexComponents(std::size_t numVertices, const Triangles& triangles) {
  UnionFind parts(numVertices);
  for (const auto& t : triangles) {
    parts.unite(int(t[0]), int(t[1]));
    parts.unite(int(t[0]), int(t[2]));
  }
  return parts;
}

}  // namespace gc
