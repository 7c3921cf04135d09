// SceneDeformation: partial updates and a new stretch blend give what a fresh bind and full
// deformation give.
#include <catch2/catch.hpp>

#include "core/scene/demo_scenes.h"
#include "core/util/errors.h"
#include "core/scene/scene_deformation.h"

namespace {

double maxDifference(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, glm::length(a[i] - b[i]));
  return d;
}

}  // namespace

TEST_CASE("partial evaluation matches a full one, in 2D and 3D", "[core][scene-deformation]") {
  for (const std::string name : {"l-checkerboard", "bar-twist"}) {
    gc::Scene scene = gc::makeDemoScene(name);
    gc::SceneDeformation d(scene, "green", true, gc::BindOptions{});
    gc::DeformedModel incremental;
    d.evaluateInto(scene, incremental, false);
    // Move one deformed-cage vertex, then another, updating partially.
    for (int step = 0; step < 2; ++step) {
      if (scene.dim == 2)
        scene.deformedCage2.vertices[step] += glm::dvec2(0.3, -0.2);
      else
        scene.deformedCage3.vertices[step] += glm::dvec3(0.1, 0.2, -0.1);
      d.evaluateInto(scene, incremental, true);
    }
    gc::SceneDeformation fresh(scene, "green", true, gc::BindOptions{});
    const gc::DeformedModel full = fresh.evaluate(scene);
    const double size =
        scene.dim == 2 ? gc::cageDiameter(scene.restCage2) : gc::cageDiameter(scene.restCage3);
    CHECK(maxDifference(incremental.positions, full.positions) < 1e-12 * size);
    REQUIRE(incremental.distortion.size() == full.distortion.size());
    for (std::size_t i = 0; i < full.distortion.size(); ++i)
      CHECK(incremental.distortion[i] == Approx(full.distortion[i]).epsilon(1e-5));
  }
}

TEST_CASE("a new stretch blend needs no new bind", "[core][scene-deformation]") {
  gc::Scene scene = gc::makeDemoScene("bar-twist");
  gc::SceneDeformation d(scene, "green", false, gc::BindOptions{});
  const gc::DeformedModel before = d.evaluate(scene);
  scene.scaleBlend = 0.0;
  CHECK(d.bindingMatches(scene));
  d.setScaleBlend(scene);
  CHECK(d.scaleBlend() == 0.0);
  const gc::DeformedModel after = d.evaluate(scene);
  const gc::DeformedModel fresh = gc::SceneDeformation(scene, "green", false, {}).evaluate(scene);
  CHECK(maxDifference(after.positions, fresh.positions) < 1e-12);
  CHECK(maxDifference(after.positions, before.positions) > 1e-3);  // the blend matters here
  scene.exitFaces = {0};
  CHECK_FALSE(d.bindingMatches(scene));
  CHECK_THROWS_AS(d.setScaleBlend(scene), gc::InvalidInput);
}
