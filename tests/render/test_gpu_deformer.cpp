// GPU deformation (buffer texture + transform feedback) against the CPU reference.
#include <catch2/catch.hpp>

#include <random>

#include "core/deform/cage_deformer.h"
#include "core/geometry/procedural_shapes.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gpu_deformer.h"
#include "support/headless_gl.h"

using namespace gc;

namespace {

template <int D>
double gpuVersusCpu(const std::string& method, const Cage<D>& cage,
                    const std::vector<typename Cage<D>::Vec>& points, const Cage<D>& deformed,
                    const MethodOptions& options = {}) {
  CageDeformer<D> cpu(makeDeformationMethod<D>(method, options));
  cpu.bind(cage, points, {});
  std::vector<typename Cage<D>::Vec> expect(points.size());
  cpu.deform(deformed, expect.data());
  GpuDeformer gpu(cpu);
  unsigned buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * 3 * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
  gpu.deform(cpu, deformed, buffer);
  std::vector<float> got(points.size() * 3);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(got.size() * sizeof(float)), got.data());
  glDeleteBuffers(1, &buffer);
  REQUIRE(glGetError() == GL_NO_ERROR);
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < D; ++k) worst = std::max(worst, std::abs(double(got[i * 3 + k]) - expect[i][k]));
  return worst / cageDiameter(deformed);
}

}  // namespace

TEST_CASE("GPU-deformed positions match the CPU within 1e-5 of the cage size", "[render][gpu]") {
  const std::unique_ptr<GlContext> ctx = test::headlessContextOrSkip();
  if (!ctx) return;
  const glm::dvec3 radii(1.0, 0.7, 1.3);
  const Cage3 cage = makeUvSphereCage(5, 8, radii);
  const std::vector<glm::dvec3> pts = samplePointsInEllipsoid(3000, radii * 0.7, 3);
  Cage3 deformed = cage;
  twistAboutX(deformed.vertices, -1.0, 1.0, 0.2);
  for (auto& v : deformed.vertices) v *= glm::dvec3(1.3, 0.9, 1.0);
  for (const std::string method : {"green", "mvc"}) {
    INFO(method);
    CHECK(gpuVersusCpu<3>(method, cage, pts, deformed) < 1e-5);
  }
  // Harmonic's nv + 3 coefficients (the last three the unit vectors, for points outside), on a
  // coarse mesh, with points outside the cage too.
  MethodOptions coarse;
  coarse.meshSize = 0.15;
  std::vector<glm::dvec3> withOutside = pts;
  withOutside.push_back(glm::dvec3(3.0, 0.0, 0.0));
  CHECK(gpuVersusCpu<3>("harmonic", cage, withOutside, deformed, coarse) < 1e-5);
  Cage2 square;
  square.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  square.faces = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  Cage2 bent = square;
  bent.vertices[2] = {2.5, 2.3};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.05, 1.95);
  std::vector<glm::dvec2> pts2(500);
  for (auto& p : pts2) p = {u(rng), u(rng)};
  CHECK(gpuVersusCpu<2>("green", square, pts2, bent) < 1e-5);
  pts2.push_back({3.0, 3.0});
  CHECK(gpuVersusCpu<2>("harmonic", square, pts2, bent) < 1e-5);
  std::string why;
  CHECK_FALSE(GpuDeformer::fits(std::size_t(1) << 40, 100, &why));
  CHECK_THAT(why, Catch::Contains("limit"));
}
