// The 2D interior mesher: conforming to the cage, graded toward corners, input checks, cancel.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "core/geometry/cage_validation.h"
#include "core/geometry/point_face_distance.h"
#include "core/harmonic/harmonic_solve.h"
#include "core/harmonic/interior_mesh.h"
#include "core/util/errors.h"
#include "support/harmonic_cages.h"

using namespace gc;

namespace {

InteriorMeshOptions sized(double relativeSize) {
  InteriorMeshOptions o;
  o.relativeSize = relativeSize;
  return o;
}

double area(const SimplexMesh<2>& m, std::size_t c) {
  const auto& t = m.cells[c];
  const glm::dvec2 a = m.nodes[std::size_t(t[0])], b = m.nodes[std::size_t(t[1])],
                   d = m.nodes[std::size_t(t[2])];
  return 0.5 * std::abs((b - a).x * (d - a).y - (b - a).y * (d - a).x);
}

double polygonArea(const Cage2& c) {
  double s = 0;
  for (const auto& f : c.faces) {
    const glm::dvec2 a = c.vertices[std::size_t(f[0])], b = c.vertices[std::size_t(f[1])];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * s;
}

/// Every boundary facet lies on a cage edge, and every cage edge is covered by them.
void checkConforms(const Cage2& cage, const SimplexMesh<2>& mesh) {
  const double tol = 1e-12 * cageDiameter(cage);
  for (std::size_t i = 0; i < cage.numVertices(); ++i) CHECK(mesh.nodes[i] == cage.vertices[i]);
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.cells)
    for (int k = 0; k < 3; ++k) {
      const int a = t[std::size_t(k)], b = t[std::size_t(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<double> covered(cage.numFaces(), 0.0);
  for (const auto& [edge, n] : uses) {
    if (n != 1) continue;
    const glm::dvec2 a = mesh.nodes[std::size_t(edge.first)],
                     b = mesh.nodes[std::size_t(edge.second)];
    bool onCage = false;
    for (std::size_t j = 0; j < cage.numFaces() && !onCage; ++j)
      if (pointFaceDistance(cage, j, a) <= tol && pointFaceDistance(cage, j, b) <= tol) {
        covered[j] += glm::length(b - a);
        onCage = true;
      }
    CHECK(onCage);
  }
  for (std::size_t j = 0; j < cage.numFaces(); ++j)
    CHECK(covered[j] == Approx(faceMeasure(cage, j)).epsilon(1e-12));
}

}  // namespace

TEST_CASE("the 2D interior mesh conforms to convex, concave, holed and two-part cages",
          "[harmonic]") {
  for (const Cage2& cage : {test::regularPolygonCage(7), test::lPolygon20Cage(),
                            test::squareWithHoleCage(), test::twoSquaresCage()}) {
    const SimplexMesh<2> mesh = meshCageInterior(cage, sized(0.05));
    checkConforms(cage, mesh);
    double total = 0;
    for (std::size_t c = 0; c < mesh.numCells(); ++c) {
      CHECK(area(mesh, c) > 0.0);
      total += area(mesh, c);
    }
    CHECK(total == Approx(polygonArea(cage)).epsilon(1e-12));
    // Every cell lies inside the cage (its centroid has winding number 1).
    for (const auto& t : mesh.cells) {
      const glm::dvec2 g = (mesh.nodes[std::size_t(t[0])] + mesh.nodes[std::size_t(t[1])] +
                            mesh.nodes[std::size_t(t[2])]) /
                           3.0;
      CHECK(windingNumber(cage, g) == Approx(1.0).margin(1e-9));
    }
  }
}

TEST_CASE("the 2D mesh is graded: finest at the reentrant corner, near the bound far away",
          "[harmonic]") {
  const Cage2 cage = test::lPolygon20Cage();
  const double size = 0.04, hMax = size * cageDiameter(cage);
  const SimplexMesh<2> mesh = meshCageInterior(cage, sized(size));
  double longest = 0, nearCorner = 1e300, nearConvex = 1e300;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    const auto& t = mesh.cells[c];
    double l = 0;
    bool atCorner = false, atConvex = false;
    for (int k = 0; k < 3; ++k) {
      l = std::max(l, glm::length(mesh.nodes[std::size_t(t[std::size_t(k)])] -
                                  mesh.nodes[std::size_t(t[std::size_t(k + 1) % 3])]));
      atCorner = atCorner || t[std::size_t(k)] == 10;  // (1, 1)
      atConvex = atConvex || t[std::size_t(k)] == 0;   // (0, 0)
    }
    longest = std::max(longest, l);
    if (atCorner) nearCorner = std::min(nearCorner, l);
    if (atConvex) nearConvex = std::min(nearConvex, l);
  }
  CHECK(longest <= hMax * (1 + 1e-9));
  CHECK(longest > 0.5 * hMax);
  CHECK(nearConvex < 0.2 * hMax);
  CHECK(nearCorner < 0.1 * nearConvex);
  // Refining the size gives more cells.
  CHECK(meshCageInterior(cage, sized(size / 2)).numCells() > 3 * mesh.numCells() / 2);
}

TEST_CASE("the 2D mesher names crossing or touching cage edges", "[harmonic]") {
  Cage2 bowtie;
  bowtie.vertices = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  test::closeLoops(bowtie, {4});
  CHECK_THROWS_WITH(meshCageInterior(bowtie, sized(0.1)),
                    Catch::Contains("edges 0 and 2") && Catch::Contains("cross or touch"));
  // Two squares sharing a corner point.
  Cage2 touching;
  touching.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 1}, {2, 1}, {2, 2}, {1, 2}};
  test::closeLoops(touching, {4, 4});
  CHECK_THROWS_AS(meshCageInterior(touching, sized(0.1)), InvalidInput);
  CHECK_THROWS_WITH(meshCageInterior(touching, sized(0.1)),
                    Catch::Contains("do not cross or touch"));
  // A hole poking through its outer loop.
  Cage2 poking = test::squareWithHoleCage();
  poking.vertices[6] = {5, 3};
  CHECK_THROWS_WITH(meshCageInterior(poking, sized(0.1)), Catch::Contains("cross or touch"));
  // A spike folding back onto its own edge.
  Cage2 spike;
  spike.vertices = {{0, 0}, {2, 0}, {1, 0}, {1, 1}};
  test::closeLoops(spike, {4});
  CHECK_THROWS_WITH(meshCageInterior(spike, sized(0.1)), Catch::Contains("overlap"));
  CHECK_NOTHROW(meshCageInterior(test::squareWithHoleCage(), sized(0.1)));
}

TEST_CASE("a set cancel flag stops the 2D mesher", "[harmonic]") {
  std::atomic<bool> cancel{true};
  InteriorMeshOptions o = sized(0.01);
  o.cancel = &cancel;
  CHECK_THROWS_AS(meshCageInterior(test::lPolygon20Cage(), o), Cancelled);
}

TEST_CASE("boundary nodes are the nodes of facets in one cell, and carry the hat data",
          "[harmonic]") {
  const Cage2 cage = test::squareWithHoleCage();
  const SimplexMesh<2> mesh = meshCageInterior(cage, sized(0.1));
  const std::vector<int> boundary = meshBoundaryNodes(mesh);
  const double tol = 1e-12 * cageDiameter(cage);
  std::set<int> set(boundary.begin(), boundary.end());
  for (std::size_t v = 0; v < mesh.numNodes(); ++v) {
    double d = 1e300;
    for (std::size_t j = 0; j < cage.numFaces(); ++j)
      d = std::min(d, pointFaceDistance(cage, j, mesh.nodes[v]));
    CHECK((d <= tol) == (set.count(int(v)) == 1));
  }
  const std::vector<double> hats = cageHatValues(mesh, boundary, cage);
  const std::size_t nv = cage.numVertices();
  for (std::size_t b = 0; b < boundary.size(); ++b) {
    glm::dvec2 x(0.0);
    double sum = 0;
    for (std::size_t i = 0; i < nv; ++i) {
      CHECK(hats[b * nv + i] >= 0.0);
      sum += hats[b * nv + i];
      x += hats[b * nv + i] * cage.vertices[i];
    }
    CHECK(sum == Approx(1.0).margin(1e-14));
    CHECK(glm::length(x - mesh.nodes[std::size_t(boundary[b])]) <= 1e-14 * 8);
  }
}
