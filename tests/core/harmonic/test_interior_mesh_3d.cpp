// The tetrahedral interior mesh of 3D cages (Gmsh): conformity to the cage (every cage
// vertex a node, every boundary facet on one cage face, the faces covered), volumes, grading toward
// the cage's vertices, determinism, bad cages and cancel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "core/geometry/procedural_shapes.h"
#include "core/geometry/winding_number.h"
#include "core/harmonic/interior_mesh.h"
#include "core/io/cage_loading.h"
#include "core/util/errors.h"
#include "support/cage_family.h"
#include "support/error_message.h"

using namespace gc;

namespace {

Cage3 merged(const Cage3& a, const Cage3& b) {
  Cage3 c = a;
  const int n = int(a.numVertices());
  for (const auto& v : b.vertices) c.vertices.push_back(v);
  for (const auto& f : b.faces) c.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  return c;
}

Cage3 translated(Cage3 c, const glm::dvec3& d) {
  for (auto& v : c.vertices) v += d;
  return c;
}

/// A square frame (genus 1): [0,3]^2 less the hole [1,2]^2, extruded over z in [0,1].
Cage3 frameCage() {
  const double outer[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  const double inner[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  Cage3 c;
  // Vertex o(i, z) = outer i at height z; n(i, z) = inner i.
  for (int z = 0; z < 2; ++z) {
    for (auto& p : outer) c.vertices.push_back({p[0], p[1], double(z)});
    for (auto& p : inner) c.vertices.push_back({p[0], p[1], double(z)});
  }
  auto o = [](int i, int z) { return z * 8 + (i % 4); };
  auto n = [](int i, int z) { return z * 8 + 4 + (i % 4); };
  for (int i = 0; i < 4; ++i) {
    // Top (z = 1, normal +z, counter-clockwise from above) and bottom (reversed): the annulus
    // quad between outer edge i and inner edge i.
    c.faces.push_back({o(i, 1), o(i + 1, 1), n(i + 1, 1)});
    c.faces.push_back({o(i, 1), n(i + 1, 1), n(i, 1)});
    c.faces.push_back({o(i, 0), n(i + 1, 0), o(i + 1, 0)});
    c.faces.push_back({o(i, 0), n(i, 0), n(i + 1, 0)});
    // Outer wall (normal away from the centre) and the hole's wall (normal toward the centre).
    c.faces.push_back({o(i, 0), o(i + 1, 0), o(i + 1, 1)});
    c.faces.push_back({o(i, 0), o(i + 1, 1), o(i, 1)});
    c.faces.push_back({n(i, 0), n(i + 1, 1), n(i + 1, 0)});
    c.faces.push_back({n(i, 0), n(i, 1), n(i + 1, 1)});
  }
  return c;
}

double tetVolume(const SimplexMesh<3>& m, const SimplexMesh<3>::Cell& c) {
  const glm::dvec3 a = m.nodes[std::size_t(c[0])];
  return glm::dot(m.nodes[std::size_t(c[1])] - a,
                  glm::cross(m.nodes[std::size_t(c[2])] - a, m.nodes[std::size_t(c[3])] - a)) /
         6.0;
}

double distanceToTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                          const glm::dvec3& c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const double h = glm::dot(p - a, n);
  const glm::dvec3 q = p - h * n;
  // Inside the triangle (all edge tests on the same side): the plane distance.
  const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0 &&
                      glm::dot(glm::cross(c - b, q - b), n) >= 0 &&
                      glm::dot(glm::cross(a - c, q - c), n) >= 0;
  if (inside) return std::abs(h);
  auto seg = [&](const glm::dvec3& u, const glm::dvec3& v) {
    const double t = std::clamp(glm::dot(p - u, v - u) / glm::dot(v - u, v - u), 0.0, 1.0);
    return glm::length(p - (u + t * (v - u)));
  };
  return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

struct Conformity {
  double worstFacetDistance = 0;  // the largest distance of a boundary facet's node to its face
  std::size_t facetsOffTheCage = 0;  // boundary facets with no face holding their three nodes
  std::size_t missingVertices = 0;   // cage vertices that are not nodes
  std::size_t overfullFacets = 0;    // facets of more than two cells
  double worstFaceAreaError = 0;     // max over faces |covered area - face area| / face area
  double volumeError = 0;            // |sum of cell volumes - cage volume| / cage volume
  double areaError = 0;              // |sum of boundary facet areas - cage area| / cage area
  double minVolume = 0;              // the smallest |cell volume|, over diameter^3
};

Conformity conformity(const Cage3& cage, const SimplexMesh<3>& m) {
  Conformity r;
  const double diam = cageDiameter(cage);
  const double tol = 1e-9 * diam;
  for (const auto& v : cage.vertices) {
    bool found = false;
    for (const auto& p : m.nodes)
      if (glm::length(p - v) <= 1e-12 * diam) found = true;
    if (!found) ++r.missingVertices;
  }
  std::map<std::array<int, 3>, int> facets;
  double volume = 0;
  r.minVolume = std::numeric_limits<double>::max();
  for (const auto& c : m.cells) {
    const double v = std::abs(tetVolume(m, c));
    volume += v;
    r.minVolume = std::min(r.minVolume, v / (diam * diam * diam));
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) f[std::size_t(k++)] = c[std::size_t(i)];
      std::sort(f.begin(), f.end());
      ++facets[f];
    }
  }
  std::vector<double> covered(cage.numFaces(), 0.0);
  double boundaryArea = 0;
  for (const auto& [f, count] : facets) {
    if (count > 2) ++r.overfullFacets;
    if (count != 1) continue;
    const glm::dvec3 a = m.nodes[std::size_t(f[0])], b = m.nodes[std::size_t(f[1])],
                     c = m.nodes[std::size_t(f[2])];
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    boundaryArea += area;
    bool onFace = false;
    for (std::size_t j = 0; j < cage.numFaces() && !onFace; ++j) {
      const auto& t = cage.faces[j];
      const glm::dvec3 &p = cage.vertices[std::size_t(t[0])], &q = cage.vertices[std::size_t(t[1])],
                       &s = cage.vertices[std::size_t(t[2])];
      const double d = std::max({distanceToTriangle(a, p, q, s), distanceToTriangle(b, p, q, s),
                                 distanceToTriangle(c, p, q, s)});
      if (d <= tol) {
        onFace = true;
        r.worstFacetDistance = std::max(r.worstFacetDistance, d);
        covered[j] += area;
      }
    }
    if (!onFace) ++r.facetsOffTheCage;
  }
  double cageArea = 0;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const double a = faceMeasure(cage, j);
    cageArea += a;
    r.worstFaceAreaError = std::max(r.worstFaceAreaError, std::abs(covered[j] - a) / a);
  }
  const double cageVolume = signedMeasure(cage);
  r.volumeError = std::abs(volume - cageVolume) / cageVolume;
  r.areaError = std::abs(boundaryArea - cageArea) / cageArea;
  return r;
}

void checkConforms(const Cage3& cage, const SimplexMesh<3>& m) {
  const Conformity r = conformity(cage, m);
  INFO("cells " << m.numCells() << ", nodes " << m.numNodes() << ", worst facet distance "
                << r.worstFacetDistance << ", face area error " << r.worstFaceAreaError
                << ", volume error " << r.volumeError << ", area error " << r.areaError
                << ", smallest volume " << r.minVolume);
  CHECK(m.numCells() > 0);
  CHECK(r.missingVertices == 0);
  CHECK(r.facetsOffTheCage == 0);
  CHECK(r.overfullFacets == 0);
  CHECK(r.worstFaceAreaError < 1e-9);
  CHECK(r.areaError < 1e-9);
  CHECK(r.volumeError < 1e-9);
  CHECK(r.minVolume > 1e-14);
  for (const auto& c : m.cells)
    for (int i : c) REQUIRE((i >= 0 && std::size_t(i) < m.numNodes()));
}

SimplexMesh<3> mesh(const Cage3& cage, double relativeSize) {
  InteriorMeshOptions o;
  o.relativeSize = relativeSize;
  return meshCageInterior(cage, o);
}

}  // namespace

TEST_CASE("the interior mesh of a cube conforms to it", "[harmonic][mesh3d]") {
  const Cage3 cube = test::cubeCage();
  checkConforms(cube, mesh(cube, 0.1));
}

TEST_CASE("the interior mesh of a concave L prism conforms to it", "[harmonic][mesh3d]") {
  const Cage3 l = test::lPrismCage();
  checkConforms(l, mesh(l, 0.1));
}

TEST_CASE("the interior mesh of a cage with a hole through it (genus 1) conforms to it",
          "[harmonic][mesh3d]") {
  const Cage3 frame = frameCage();
  REQUIRE(signedMeasure(frame) == Approx(8.0));
  checkConforms(frame, mesh(frame, 0.11));
}

TEST_CASE("the interior mesh of two separate cubes conforms to both", "[harmonic][mesh3d]") {
  const Cage3 two = merged(test::cubeCage(), translated(test::cubeCage(), {1.5, 0.2, 0.1}));
  checkConforms(two, mesh(two, 0.08));
}

TEST_CASE("the interior mesh of a curved cage (torus) conforms to it", "[harmonic][mesh3d]") {
  const Cage3 torus = test::torusCage(8, 6);
  checkConforms(torus, mesh(torus, 0.1));
}

TEST_CASE("the interior mesh of a cube with a cubic cavity conforms to it (the cavity empty)",
          "[harmonic][mesh3d]") {
  // The inner cube's faces reversed (pointing into the cavity) and scaled about the centre.
  Cage3 inner = test::cubeCage();
  for (auto& v : inner.vertices) v = glm::dvec3(0.5) + 0.4 * (v - glm::dvec3(0.5));
  for (auto& f : inner.faces) std::swap(f[1], f[2]);
  const Cage3 hollow = merged(test::cubeCage(), inner);
  REQUIRE(signedMeasure(hollow) == Approx(1.0 - 0.064));
  checkConforms(hollow, mesh(hollow, 0.08));
}

TEST_CASE("the interior mesh of bench's 16-vertex Raptor cage conforms at size 0.02",
          "[harmonic][mesh3d]") {
  // CGAL Mesh_3 left a flat cell here ("cell 1786 is flat").
  const Cage3 raptor = makeUvSphereCage(2, 7, glm::dvec3(1.0, 0.7, 1.6));
  checkConforms(raptor, mesh(raptor, 0.02));
}

TEST_CASE("the interior mesh is graded: cells at the cage vertices are smaller than far ones",
          "[harmonic][mesh3d]") {
  const Cage3 cube = test::cubeCage();
  const double rel = 0.08;
  const SimplexMesh<3> m = mesh(cube, rel);
  const double h = rel * cageDiameter(cube);
  double nearSum = 0, farSum = 0;
  int nearCount = 0, farCount = 0;
  for (const auto& c : m.cells) {
    glm::dvec3 centre(0.0);
    double longest = 0;
    for (int i = 0; i < 4; ++i) {
      centre += m.nodes[std::size_t(c[std::size_t(i)])] / 4.0;
      for (int k = i + 1; k < 4; ++k)
        longest = std::max(longest, glm::length(m.nodes[std::size_t(c[std::size_t(i)])] -
                                                m.nodes[std::size_t(c[std::size_t(k)])]));
    }
    double toVertex = 1e300;
    for (const auto& v : cube.vertices) toVertex = std::min(toVertex, glm::length(centre - v));
    const double toSurface =
        std::min({centre.x, centre.y, centre.z, 1 - centre.x, 1 - centre.y, 1 - centre.z});
    if (toVertex < 0.5 * h) {
      nearSum += longest;
      ++nearCount;
    } else if (toSurface > 2.0 * h) {
      farSum += longest;
      ++farCount;
    }
  }
  REQUIRE(nearCount > 0);
  REQUIRE(farCount > 0);
  const double nearMean = nearSum / nearCount, farMean = farSum / farCount;
  INFO("longest edge near the vertices " << nearMean << ", far " << farMean << ", target " << h);
  CHECK(nearMean < 0.6 * farMean);
  // Away from the cage the cells have about the target size.
  CHECK(farMean > 0.7 * h);
  CHECK(farMean < 2.0 * h);
}

TEST_CASE("the interior mesh is the same on every run", "[harmonic][mesh3d]") {
  const Cage3 l = test::lPrismCage();
  const SimplexMesh<3> a = mesh(l, 0.15), b = mesh(l, 0.15);
  REQUIRE(a.numNodes() == b.numNodes());
  REQUIRE(a.numCells() == b.numCells());
  CHECK(a.nodes == b.nodes);
  CHECK(a.cells == b.cells);
}

TEST_CASE("a self-intersecting cage is refused, its crossing faces named", "[harmonic][mesh3d]") {
  // Two overlapping cubes.
  const Cage3 overlap = merged(test::cubeCage(), translated(test::cubeCage(), {0.5, 0.5, 0.5}));
  const std::string msg = test::invalidInputMessage([&] { mesh(overlap, 0.2); });
  INFO(msg);
  CHECK(msg.find("the cage's faces ") == 0);
  CHECK(msg.find(" intersect") != std::string::npos);
  // A vertex of the cube pushed through the opposite face.
  Cage3 folded = test::cubeCage();
  folded.vertices[7] = {0.3, 0.4, -0.5};
  CHECK(test::invalidInputMessage([&] { mesh(folded, 0.2); }).find(" intersect") !=
        std::string::npos);
}

TEST_CASE("bad sizes and open cages are refused", "[harmonic][mesh3d]") {
  const Cage3 cube = test::cubeCage();
  CHECK(test::invalidInputMessage([&] { mesh(cube, 0.0); }).find("size") != std::string::npos);
  CHECK(test::invalidInputMessage([&] { mesh(cube, std::nan("")); }).find("size") !=
        std::string::npos);
  Cage3 open = cube;
  open.faces.pop_back();
  CHECK(test::invalidInputMessage([&] { mesh(open, 0.2); }).find("not closed") !=
        std::string::npos);
}

TEST_CASE("a cancelled interior mesh throws Cancelled", "[harmonic][mesh3d]") {
  const Cage3 cube = test::cubeCage();
  std::atomic<bool> cancel{true};
  InteriorMeshOptions o;
  o.relativeSize = 0.1;
  o.cancel = &cancel;
  CHECK_THROWS_AS(meshCageInterior(cube, o), Cancelled);

  // Cancelled during the refinement of a mesh that would take long: it stops soon.
  cancel = false;
  o.relativeSize = 0.004;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(meshCageInterior(cube, o), Cancelled);
  stopper.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(seconds < 2.0);
}

// Not run by default: `core_tests "[.mesh3d-bench]"` prints the meshing time and size of the
// Armadillo-sized cage of `greencage bench` (110 vertices / 216 faces) against the mesh size.
TEST_CASE("interior mesh of the 110/216 ellipsoid cage: time and size", "[.mesh3d-bench]") {
  const Cage3 cage = makeUvSphereCage(9, 12, glm::dvec3(1.0, 0.7, 1.6));
  for (double rel : {0.04, 0.03, 0.025, 0.022, 0.02}) {
    const auto t0 = std::chrono::steady_clock::now();
    const SimplexMesh<3> m = mesh(cage, rel);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Conformity r = conformity(cage, m);
    // A digest of the mesh, to compare runs in separate processes (FNV-1a over the bytes).
    std::uint64_t digest = 1469598103934665603ull;
    auto mix = [&](const void* data, std::size_t n) {
      for (std::size_t i = 0; i < n; ++i)
        digest = (digest ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ull;
    };
    mix(m.nodes.data(), m.nodes.size() * sizeof(m.nodes[0]));
    mix(m.cells.data(), m.cells.size() * sizeof(m.cells[0]));
    std::printf("relativeSize %.4f: %zu cells, %zu nodes, %.3f s; facet distance %.2e, face area "
                "%.2e, area %.2e, volume %.2e, smallest volume %.2e, missing %zu, off %zu, "
                "digest %016llx\n",
                rel, m.numCells(), m.numNodes(), seconds, r.worstFacetDistance,
                r.worstFaceAreaError, r.areaError, r.volumeError, r.minVolume, r.missingVertices,
                r.facetsOffTheCage, static_cast<unsigned long long>(digest));
    std::fflush(stdout);
  }
}

// Real cages of ../shared/data/cages (skipped where it is absent; `core_tests "[mesh3d-shared]"`
// alone): each conforms (its size, time and conformity printed); the bunny's cage intersects
// itself and must be refused, its faces named. CGAL Mesh_3 refused the first four (size 0.04).
TEST_CASE("interior meshes of the shared real cages", "[harmonic][mesh3d][mesh3d-shared]") {
  const std::string root = std::string(GREENCAGE_SHARED_DATA) + "/cages/";
  if (!std::filesystem::exists(root + "cylinder_pgc_cage.obj")) {
    WARN("skipped: " << root << " is absent");
    return;
  }
  for (const char* name : {"cylinder_pgc_cage.obj", "armadillo_junyu_cage77.obj",
                           "horse_pgc_cage.obj", "hand_pgc_cage.obj", "bunny_junyu_cage.obj"}) {
    INFO(name);
    std::vector<std::string> warnings;
    const Cage3 cage = loadCage(root + name, warnings).cage3;
    if (std::string(name) == "bunny_junyu_cage.obj") {
      const std::string msg = test::invalidInputMessage([&] { mesh(cage, 0.04); });
      std::printf("%s (%zu/%zu): %s\n", name, cage.numVertices(), cage.numFaces(), msg.c_str());
      CHECK(msg.find("the cage's faces ") == 0);
      CHECK(msg.find(" intersect") != std::string::npos);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const SimplexMesh<3> m = mesh(cage, 0.04);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Conformity r = conformity(cage, m);
    std::printf("%s (%zu/%zu): %zu cells, %.3f s; facet distance %.2e, face area %.2e, volume "
                "%.2e, smallest volume %.2e, missing %zu, off %zu\n",
                name, cage.numVertices(), cage.numFaces(), m.numCells(), seconds,
                r.worstFacetDistance, r.worstFaceAreaError, r.volumeError, r.minVolume,
                r.missingVertices, r.facetsOffTheCage);
    std::fflush(stdout);
    checkConforms(cage, m);
  }
}
