// Union-find and the connected parts of a triangle mesh by shared vertices.
#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "core/geometry/union_find.h"

using namespace gc;

TEST_CASE("union-find joins sets and counts them", "[geometry][union-find]") {
  UnionFind sets(6);
  CHECK(sets.count() == 6);
  sets.unite(0, 1);
  sets.unite(2, 3);
  sets.unite(1, 3);
  CHECK(sets.find(0) == sets.find(2));
  CHECK(sets.find(4) != sets.find(0));
  CHECK(sets.find(5) == 5);
  CHECK(sets.count() == 3);
  sets.unite(3, 0);  // already joined: nothing changes
  CHECK(sets.count() == 3);
}

TEST_CASE("the parts of a triangle mesh are joined through shared vertices only",
          "[geometry][union-find]") {
  // Two triangles sharing an edge, one apart, one touching the first pair at a vertex only, and
  // an unused vertex (8).
  const std::vector<std::array<int, 3>> triangles = {{0, 1, 2}, {2, 1, 3}, {4, 5, 6}, {3, 7, 7}};
  UnionFind parts = vertexComponents(9, triangles);
  CHECK(parts.find(0) == parts.find(3));
  CHECK(parts.find(7) == parts.find(0));  // through vertex 3 (a degenerate triangle still joins)
  CHECK(parts.find(4) == parts.find(6));
  CHECK(parts.find(4) != parts.find(0));
  CHECK(parts.find(8) == 8);
  CHECK(parts.count() == 3);
}
