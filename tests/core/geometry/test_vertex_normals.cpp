// Parallel vertex normals: the same as the serial definition, whatever the threads.
#include <catch2/catch.hpp>
#include <random>

#include "core/geometry/procedural_shapes.h"
#include "core/geometry/vertex_normals.h"
#include "core/io/mesh.h"

namespace gc {
namespace {

TEST_CASE("vertex normals match computeVertexNormals, in any thread count", "[normals]") {
  Cage3 sphere = makeUvSphereCage(40, 80, glm::dvec3(1.0, 0.7, 1.6));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (auto& v : sphere.vertices) v += glm::dvec3(u(rng), u(rng), u(rng));
  // A vertex no triangle uses, and a degenerate triangle: zero normals there, no NaN.
  sphere.vertices.push_back(glm::dvec3(5.0));
  sphere.faces.push_back({0, 0, 1});
  const std::vector<glm::dvec3> expected = computeVertexNormals(sphere.vertices, sphere.faces);
  const VertexNormals normals(sphere.faces, sphere.vertices.size());
  for (int threads : {1, 2, 3}) {
    INFO("threads " << threads);
    std::vector<float> out(3 * sphere.vertices.size(), -7.0f);
    normals.compute(sphere.vertices, out.data(), threads);
    double worst = 0;
    for (std::size_t v = 0; v < expected.size(); ++v)
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(double(out[3 * v + k]) - expected[v][k]));
    CHECK(worst < 1e-6);  // float output of the same sums
    const std::size_t unused = sphere.vertices.size() - 1;
    CHECK(out[3 * unused] == 0.0f);
    CHECK(out[3 * unused + 1] == 0.0f);
    CHECK(out[3 * unused + 2] == 0.0f);
  }
}

}  // namespace
}  // namespace gc
