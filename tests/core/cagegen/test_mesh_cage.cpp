// Generated 3D cages: closed, manifold, outward, free of self-intersections, enclosing the model,
// near the vertex budget, keeping a torus's hole and separate parts apart, and following limbs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/cagegen/cage_benchmark_models.h"
#include "core/cagegen/cage_fit.h"
#include "core/cagegen/mesh_cage.h"
#include "core/coordinates/mean_value_coordinates_3d.h"
#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/closed_surface.h"
#include "core/geometry/procedural_shapes.h"
#include "core/geometry/winding_number.h"
#include "core/util/errors.h"

using namespace gc;

namespace {

const BenchmarkModel& benchmarkModel(const std::string& name) {
  static const std::vector<BenchmarkModel> models = cageBenchmarkModels();
  for (const BenchmarkModel& m : models)
    if (m.name == name) return m;
  FAIL("no benchmark model " << name);
  return models.front();
}

/// Every vertex's faces form one fan: around each vertex the "next" map of its faces' opposite
/// edges is a single cycle (with the closed, oriented edge test, a 2-manifold surface).
bool verticesAreManifold(const Cage3& cage) {
  std::vector<std::map<int, int>> next(cage.vertices.size());
  for (const auto& f : cage.faces)
    for (int k = 0; k < 3; ++k) next[f[k]][f[(k + 1) % 3]] = f[(k + 2) % 3];
  for (const auto& around : next) {
    if (around.empty()) return false;
    int start = around.begin()->first, v = start;
    std::size_t steps = 0;
    do {
      auto it = around.find(v);
      if (it == around.end()) return false;
      v = it->second;
      ++steps;
    } while (v != start && steps <= around.size());
    if (steps != around.size()) return false;
  }
  return true;
}

struct CageComponents {
  int count = 0;
  int genus = 0;
};

CageComponents componentsAndGenus(const Cage3& cage) {
  std::vector<int> parent(cage.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& f : cage.faces) {
    parent[root(f[1])] = root(f[0]);
    parent[root(f[2])] = root(f[0]);
  }
  CageComponents c;
  for (std::size_t v = 0; v < parent.size(); ++v) c.count += root(int(v)) == int(v);
  const long long V = (long long)cage.vertices.size(), F = (long long)cage.faces.size(), E = 3 * F / 2;
  c.genus = int((2 * c.count - (V - E + F)) / 2);
  return c;
}

/// Every guarantee of a generated cage, measured independently of the generator's report.
void checkGuarantees(const BenchmarkModel& model, const Cage3& cage, int budget) {
  INFO(model.name << ": " << cage.vertices.size() << " vertices for a budget of " << budget);
  REQUIRE(isClosedOrientedSurface(cage.faces, cage.vertices.size()));
  CHECK(verticesAreManifold(cage));
  CHECK(signedMeasure(cage) > 0.0);  // outward
  const SelfIntersections crossings = findSelfIntersections(cage);
  CHECK(crossings.count == 0);
  double minWinding = std::numeric_limits<double>::infinity(), maxWinding = -minWinding;
  std::vector<char> used(model.points.size(), 0);
  for (const auto& t : model.triangles)
    for (int v : t) used[v] = 1;
  for (std::size_t v = 0; v < model.points.size(); ++v) {
    if (!used[v]) continue;  // e.g. the points of an open sphere's removed cap
    const double w = windingNumber(cage, model.points[v]);
    minWinding = std::min(minWinding, w);
    maxWinding = std::max(maxWinding, w);
  }
  CHECK(minWinding == Approx(1.0).margin(1e-9));
  CHECK(maxWinding == Approx(1.0).margin(1e-9));
  const CageFit fit = measureCageFit(cage, model.points, model.triangles);
  CHECK(fit.edgeCrossings == 0);
  CHECK(fit.verticesOutside == 0);
  CHECK(int(cage.vertices.size()) <= budget + budget / 5 + 4);
  CHECK(int(cage.vertices.size()) >= std::min(budget, 8));
}

}  // namespace

TEST_CASE("generated cages of the benchmark models keep every guarantee", "[cagegen][mesh-cage]") {
  for (const char* name : {"sphere", "animal", "torus", "plate", "two-boxes"}) {
    const BenchmarkModel& model = benchmarkModel(name);
    MeshCageOptions options;
    MeshCageReport report;
    const Cage3 cage = generateMeshCage(model.points, model.triangles, options, &report);
    checkGuarantees(model, cage, options.vertices);
    const CageComponents c = componentsAndGenus(cage);
    if (model.genus >= 0) CHECK(c.genus == model.genus);
    CHECK(c.count == model.parts);
    // The report says what was measured.
    CHECK(report.vertices == cage.vertices.size());
    CHECK(report.faces == cage.faces.size());
    CHECK(report.genus == c.genus);
    CHECK(report.selfIntersections == 0);
    CHECK(report.fit.encloses());
    // Tight: the cage stays within a few offsets of the model everywhere.
    CHECK(report.fit.maxDistance < 0.08);
    CHECK(report.fit.meanDistance < 0.03);
    CHECK(report.fit.meanDistance >= 0.5 * kDefaultRelativeOffset);
  }
}

TEST_CASE("generated cages honour vertex budgets from 20 to 2000", "[cagegen][mesh-cage]") {
  const BenchmarkModel& animal = benchmarkModel("animal");
  for (int budget : {20, 60, 400}) {
    MeshCageOptions options;
    options.vertices = budget;
    const Cage3 cage = generateMeshCage(animal.points, animal.triangles, options);
    checkGuarantees(animal, cage, budget);
  }
  const BenchmarkModel& sphere = benchmarkModel("sphere");
  MeshCageOptions options;
  options.vertices = 2000;
  const Cage3 cage = generateMeshCage(sphere.points, sphere.triangles, options);
  checkGuarantees(sphere, cage, 2000);
  CHECK(cage.vertices.size() >= 1600);
}

TEST_CASE("a larger budget gives a tighter cage", "[cagegen][mesh-cage]") {
  const BenchmarkModel& animal = benchmarkModel("animal");
  MeshCageOptions coarse, fine;
  coarse.vertices = 30;
  fine.vertices = 300;
  MeshCageReport coarseReport, fineReport;
  generateMeshCage(animal.points, animal.triangles, coarse, &coarseReport);
  generateMeshCage(animal.points, animal.triangles, fine, &fineReport);
  CHECK(fineReport.fit.maxDistance < coarseReport.fit.maxDistance);
  CHECK(fineReport.fit.meanDistance < coarseReport.fit.meanDistance);
}

TEST_CASE("a given offset is kept: the cage is about that far from the model",
          "[cagegen][mesh-cage]") {
  const BenchmarkModel& sphere = benchmarkModel("sphere");  // radius 1, diagonal 2 sqrt 3
  MeshCageOptions options;
  options.offset = 0.1;
  MeshCageReport report;
  const Cage3 cage = generateMeshCage(sphere.points, sphere.triangles, options, &report);
  CHECK(report.offset == 0.1);
  double nearest = std::numeric_limits<double>::infinity();
  for (const glm::dvec3& v : cage.vertices) nearest = std::min(nearest, glm::length(v) - 1.0);
  CHECK(nearest > 0.02);  // every cage vertex stays clear of the sphere
  CHECK(report.fit.meanDistance * report.diagonal == Approx(0.1).epsilon(0.35));
}

TEST_CASE("open meshes, inward-facing pieces and non-manifold parts are enclosed",
          "[cagegen][mesh-cage]") {
  const BenchmarkModel& sphere = benchmarkModel("sphere");
  SECTION("a sphere with its top cap cut off (open)") {
    BenchmarkModel open = sphere;
    open.name = "open sphere";
    open.triangles.erase(std::remove_if(open.triangles.begin(), open.triangles.end(),
                                        [&](const std::array<int, 3>& t) {
                                          return open.points[t[0]].z > 0.6 || open.points[t[1]].z > 0.6 ||
                                                 open.points[t[2]].z > 0.6;
                                        }),
                         open.triangles.end());
    const Cage3 cage = generateMeshCage(open.points, open.triangles, {});
    checkGuarantees(open, cage, kDefaultCageVertices);
  }
  SECTION("half of the sphere's triangles wound inward") {
    BenchmarkModel mixed = sphere;
    mixed.name = "mixed windings";
    for (std::size_t t = 0; t < mixed.triangles.size(); t += 2) std::swap(mixed.triangles[t][1], mixed.triangles[t][2]);
    const Cage3 cage = generateMeshCage(mixed.points, mixed.triangles, {});
    checkGuarantees(mixed, cage, kDefaultCageVertices);
  }
  SECTION("two boxes sharing an edge (non-manifold) and a dangling triangle") {
    BenchmarkModel joined;
    joined.name = "joined boxes";
    const Cage3 a = makeBoxCage({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
    const Cage3 b = makeBoxCage({1, 1, 0}, {2, 2, 1}, {2, 2, 2});
    joined.points = a.vertices;
    joined.triangles.assign(a.faces.begin(), a.faces.end());
    const int base = int(joined.points.size());
    joined.points.insert(joined.points.end(), b.vertices.begin(), b.vertices.end());
    for (auto f : b.faces) joined.triangles.push_back({f[0] + base, f[1] + base, f[2] + base});
    joined.points.push_back({-0.5, 0.5, 0.5});
    joined.points.push_back({-0.5, 0.8, 0.5});
    joined.triangles.push_back({0, int(joined.points.size()) - 2, int(joined.points.size()) - 1});
    const Cage3 cage = generateMeshCage(joined.points, joined.triangles, {});
    checkGuarantees(joined, cage, kDefaultCageVertices);
  }
}

TEST_CASE("a cage vertex near a foot moves that foot and not the body", "[cagegen][mesh-cage]") {
  const BenchmarkModel& animal = benchmarkModel("animal");
  const Cage3 cage = generateMeshCage(animal.points, animal.triangles, {});
  const glm::dvec3 foot(0.65, -1.2, 0.22), body(0.0, 0.0, 0.0);
  int nearest = 0;
  for (std::size_t v = 0; v < cage.vertices.size(); ++v)
    if (glm::length(cage.vertices[v] - foot) < glm::length(cage.vertices[nearest] - foot)) nearest = int(v);
  CHECK(glm::length(cage.vertices[nearest] - foot) < 0.15);
  // MVC weights are the share of a vertex's displacement a point follows.
  const MeanValueCoordinates3D mvc(cage);
  std::vector<double> w(cage.vertices.size());
  auto weightAt = [&](const glm::dvec3& p) {
    mvc.evaluate(p, w.data(), nullptr);
    return w[nearest];
  };
  const glm::dvec3 footPoint(0.65, -1.15, 0.22), otherFootPoint(0.65, -1.15, -0.22);
  CHECK(weightAt(footPoint) > 0.15);
  CHECK(weightAt(body) < 0.01);
  CHECK(weightAt(otherFootPoint) < 0.5 * weightAt(footPoint));
}

TEST_CASE("the box method gives a closed box near the budget around the model", "[cagegen][mesh-cage]") {
  const BenchmarkModel& animal = benchmarkModel("animal");
  MeshCageOptions options;
  options.method = MeshCageMethod::Box;
  options.vertices = 100;
  MeshCageReport report;
  const Cage3 cage = generateMeshCage(animal.points, animal.triangles, options, &report);
  checkGuarantees(animal, cage, 100);
  CHECK(report.genus == 0);
  CHECK(meshCageMethodNamed("box") == MeshCageMethod::Box);
  CHECK(meshCageMethodNamed("wrap") == MeshCageMethod::Wrap);
  CHECK_THROWS_AS(meshCageMethodNamed("voxels"), InvalidInput);
}

TEST_CASE("cage generation refuses bad input with a message", "[cagegen][mesh-cage]") {
  const BenchmarkModel& sphere = benchmarkModel("sphere");
  auto message = [&](std::vector<glm::dvec3> points, std::vector<std::array<int, 3>> triangles,
                     MeshCageOptions options) -> std::string {
    try {
      generateMeshCage(points, triangles, options);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  };
  CHECK(message(sphere.points, {}, {}).find("no triangles") != std::string::npos);
  CHECK(message(sphere.points, {{0, 1, 99999}}, {}).find("does not exist") != std::string::npos);
  std::vector<glm::dvec3> nan = sphere.points;
  nan[3].y = std::nan("");
  CHECK(message(nan, sphere.triangles, {}).find("not finite") != std::string::npos);
  CHECK(message({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, {{0, 1, 2}}, {}).find("zero size") != std::string::npos);
  CHECK(message({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}, {}).find("degenerate") != std::string::npos);
  MeshCageOptions few;
  few.vertices = 3;
  CHECK(message(sphere.points, sphere.triangles, few).find("between") != std::string::npos);
  MeshCageOptions negative;
  negative.offset = -1.0;
  CHECK(message(sphere.points, sphere.triangles, negative).find("offset") != std::string::npos);
}

TEST_CASE("cage generation can be cancelled and reports its phases", "[cagegen][mesh-cage]") {
  const BenchmarkModel& sphere = benchmarkModel("sphere");
  std::atomic<bool> cancel{false};
  MeshCageOptions options;
  options.cancel = &cancel;
  std::set<std::string> phases;
  options.progress = [&](const std::string& phase, double fraction) {
    phases.insert(phase);
    CHECK(fraction >= 0.0);
    CHECK(fraction <= 1.0);
    if (phase == "simplifying") cancel = true;
  };
  CHECK_THROWS_AS(generateMeshCage(sphere.points, sphere.triangles, options), Cancelled);
  CHECK(phases.count("wrapping") == 1);
  CHECK(phases.count("simplifying") == 1);
}
