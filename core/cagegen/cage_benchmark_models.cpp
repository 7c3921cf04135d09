// The cage-generation benchmark models, made from the procedural shapes of core/geometry.
#include "core/cagegen/cage_benchmark_models.h"

#include <cmath>

#include "core/geometry/procedural_shapes.h"

namespace gc {
namespace {

BenchmarkModel fromCage(const std::string& name, const Cage3& cage) {
  BenchmarkModel m;
  m.name = name;
  m.points = cage.vertices;
  m.triangles.assign(cage.faces.begin(), cage.faces.end());
  return m;
}

/// Appends `part` to `model` (its own vertices; parts may overlap, as in a triangle soup).
void append(BenchmarkModel& model, const BenchmarkModel& part) {
  const int base = int(model.points.size());
  model.points.insert(model.points.end(), part.points.begin(), part.points.end());
  for (auto t : part.triangles) model.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

}  // namespace

BenchmarkModel makeCapsule(const glm::dvec3& a, const glm::dvec3& b, double r, int rings, int segments) {
  // A sphere with no ring on its equator, each half moved to its end: the equatorial band of
  // faces becomes the cylinder.
  const Cage3 sphere = makeUvSphereCage(rings, segments, glm::dvec3(r));
  const glm::dvec3 axis = glm::normalize(b - a);
  const glm::dvec3 helper = std::abs(axis.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, axis)), v = glm::cross(axis, u);
  BenchmarkModel m = fromCage("capsule", sphere);
  for (glm::dvec3& p : m.points) {
    // The sphere's poles are on z: its z becomes the capsule's axis.
    const glm::dvec3 local = p.x * u + p.y * v + p.z * axis;
    p = (p.z > 0 ? b : a) + local;
  }
  return m;
}

BenchmarkModel makeTorus(double R, double r, int rings, int segments) {
  BenchmarkModel m;
  m.name = "torus";
  m.genus = 1;
  const double twoPi = 2.0 * M_PI;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double u = twoPi * i / rings, w = twoPi * j / segments;
      m.points.push_back({(R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)});
    }
  auto id = [&](int i, int j) { return ((i + rings) % rings) * segments + (j + segments) % segments; };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

BenchmarkModel makeCapsuleAnimal(int rings, int segments) {
  // Body along x, four legs down, a neck and head, a thin tail.
  BenchmarkModel animal;
  animal.name = "animal";
  animal.genus = -1;
  append(animal, makeCapsule({-0.8, 0, 0}, {0.8, 0, 0}, 0.35, rings, segments));
  for (double x : {-0.65, 0.65})
    for (double z : {-0.22, 0.22}) append(animal, makeCapsule({x, -0.1, z}, {x, -1.1, z}, 0.11, rings, segments));
  append(animal, makeCapsule({0.9, 0.2, 0}, {1.3, 0.8, 0}, 0.16, rings, segments));
  append(animal, makeCapsule({1.3, 0.85, 0}, {1.65, 0.85, 0}, 0.2, rings, segments));
  append(animal, makeCapsule({-1.1, 0.05, 0}, {-1.8, 0.4, 0}, 0.05, rings, segments));
  return animal;
}

std::vector<BenchmarkModel> cageBenchmarkModels() {
  std::vector<BenchmarkModel> models;
  models.push_back(fromCage("sphere", makeUvSphereCage(32, 64, glm::dvec3(1.0))));

  models.push_back(makeCapsuleAnimal(16, 24));

  models.push_back(makeTorus(1.0, 0.3, 64, 24));
  models.push_back(fromCage("plate", makeBoxCage({-1.0, -0.02, -0.6}, {1.0, 0.02, 0.6}, {20, 1, 12})));

  BenchmarkModel boxes = fromCage("two-boxes", makeBoxCage({-1.25, -0.5, -0.5}, {-0.25, 0.5, 0.5}, {4, 4, 4}));
  append(boxes, fromCage("", makeBoxCage({0.25, -0.5, -0.5}, {1.25, 0.5, 0.5}, {4, 4, 4})));
  boxes.parts = 2;
  models.push_back(boxes);
  return models;
}

}  // namespace gc
