// Background binds: a finished bind hands over a deformation, a cancelled one nothing, a failed
// one its message.
#include <catch2/catch.hpp>

#include <chrono>

#include "core/geometry/procedural_shapes.h"
#include "core/scene/bind_job.h"
#include "core/scene/demo_scenes.h"

TEST_CASE("a background bind finishes with a deformation that poses the model",
          "[scene][bind-job]") {
  const gc::Scene scene = gc::makeDemoScene("bar-twist");
  gc::BindJob job(scene, "green", false, 1);
  job.wait();
  REQUIRE(job.done());
  CHECK_FALSE(job.cancelled());
  CHECK(job.error().empty());
  CHECK(job.progress() == Approx(1.0));
  CHECK(job.outsidePoints() == 0);
  std::unique_ptr<gc::SceneDeformation> d = job.take();
  REQUIRE(d);
  // At rest the model stays where it is (float32 coordinates: 1e-5 of the bar's size).
  const gc::DeformedModel m = d->evaluate([&] {
    gc::Scene rest = scene;
    rest.deformedCage3 = rest.restCage3;
    return rest;
  }());
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    CHECK(glm::length(m.positions[i] - scene.model.positions[i]) < 1e-5 * 2.0);
}

TEST_CASE("a cancelled background bind hands over nothing", "[scene][bind-job]") {
  // A bind long enough to be caught running: 400K points in a 216-face cage.
  gc::Scene scene;
  scene.dim = 3;
  scene.restCage3 = scene.deformedCage3 = gc::makeUvSphereCage(9, 12, glm::dvec3(1.0));
  scene.model.positions = gc::samplePointsInEllipsoid(400000, glm::dvec3(0.8), 7);
  gc::BindJob job(scene, "green", true, 1);
  job.cancel();
  job.wait();
  CHECK(job.done());
  CHECK(job.cancelled());
  CHECK(job.error().empty());
  CHECK(job.take() == nullptr);
}

TEST_CASE("waiting for a bind a while returns when it is done, or when the while is over",
          "[scene][bind-job]") {
  gc::Scene scene;
  scene.dim = 3;
  scene.restCage3 = scene.deformedCage3 = gc::makeUvSphereCage(9, 12, glm::dvec3(1.0));
  scene.model.positions = gc::samplePointsInEllipsoid(400000, glm::dvec3(0.8), 7);
  {
    gc::BindJob job(scene, "green", true, 1);  // seconds on one thread
    const auto t0 = std::chrono::steady_clock::now();
    CHECK_FALSE(job.waitFor(0.01));
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 0.5);
    job.cancel();
  }
  const gc::Scene small = gc::makeDemoScene("bar-twist");
  gc::BindJob job(small, "green", false, 1);
  CHECK(job.waitFor(60.0));
  CHECK(job.done());
  CHECK(job.take() != nullptr);
}

TEST_CASE("a failed background bind says why", "[scene][bind-job]") {
  const gc::Scene scene = gc::makeDemoScene("bar-twist");
  gc::BindJob job(scene, "bogus", false, 1);  // no such method in the registry
  job.wait();
  CHECK(job.done());
  CHECK_FALSE(job.cancelled());
  CHECK_THAT(job.error(), Catch::Matchers::Contains("bogus"));
  CHECK(job.take() == nullptr);
}

TEST_CASE("Green without exit faces counts the model points outside the cage",
          "[scene][bind-job]") {
  gc::Scene scene;
  scene.dim = 3;
  scene.restCage3 = scene.deformedCage3 =
      gc::makeBoxCage(glm::dvec3(-1.0), glm::dvec3(1.0), {1, 1, 1});
  scene.model.positions = {glm::dvec3(0.0), glm::dvec3(0.5, 0.1, 0.2), glm::dvec3(3.0, 0.0, 0.0)};
  gc::BindJob green(scene, "green", false, 1);
  green.wait();
  CHECK(green.outsidePoints() == 1);
  gc::BindJob mvc(scene, "mvc", false, 1);
  mvc.wait();
  CHECK(mvc.outsidePoints() == 0);  // MVC is defined outside: nothing to warn about
}
