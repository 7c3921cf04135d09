// The models `bench --cages` and the cage-generation tests make cages for, made in code: a sphere,
// a four-legged animal of capsules (a triangle soup of overlapping closed parts), a torus, a thin
// plate and two separate boxes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace gc {

/// A triangle mesh made in code, with what a generated cage must show for it.
struct BenchmarkModel {
  std::string name;
  std::vector<glm::dvec3> points;
  std::vector<std::array<int, 3>> triangles;
  /// The genus a cage of it keeps (a torus: 1); -1 where more than one is right (the animal: a
  /// wrap may leave a tunnel between close parts at the default offset).
  int genus = 0;
  int parts = 1;           ///< separate parts, each its own cage component at the default offset
};

/// A closed capsule (a cylinder of radius r between a and b with hemispherical ends), outward;
/// `rings` (even) latitude rings and `segments` vertices per ring.
BenchmarkModel makeCapsule(const glm::dvec3& a, const glm::dvec3& b, double r, int rings, int segments);

/// A torus about the z axis, tube centre at radius R, tube radius r, outward.
BenchmarkModel makeTorus(double R, double r, int rings, int segments);

/// A four-legged animal of 8 overlapping capsules (body, legs, neck, head, thin tail), each with
/// `rings` x `segments` vertices: 8 (2 + rings segments) vertices in all.
BenchmarkModel makeCapsuleAnimal(int rings, int segments);

/// The five models: "sphere", "animal", "torus", "plate", "two-boxes".
std::vector<BenchmarkModel> cageBenchmarkModels();

}  // namespace gc
