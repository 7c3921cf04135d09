// Harmonic Coordinates in a background bind (BindJob): done with progress 1 and the outside
// points counted, cancelled during the setup, and a failed mesh reported with its message.
#include <catch2/catch.hpp>

#include "core/scene/bind_job.h"
#include "support/harmonic_cages.h"

using namespace gc;

namespace {

Scene lScene(const Cage2& cage) {
  Scene scene;
  scene.dim = 2;
  scene.restCage2 = scene.deformedCage2 = cage;
  for (const auto& p : test::pointsInside(test::lPolygon20Cage(), 8, 2000))
    scene.model.positions.emplace_back(p.x, p.y, 0.0);
  scene.model.positions.emplace_back(1.5, 1.5, 0.0);  // in the L's notch: outside
  return scene;
}

}  // namespace

TEST_CASE("a background harmonic bind finishes, counting the points outside", "[harmonic]") {
  const Scene scene = lScene(test::lPolygon20Cage());
  BindJob job(scene, "harmonic", true, 1);
  job.wait();
  REQUIRE(job.done());
  CHECK(job.error().empty());
  CHECK(job.progress() == Approx(1.0));
  CHECK(job.outsidePoints() == 1);
  REQUIRE(job.take() != nullptr);
}

TEST_CASE("a background harmonic bind cancels in its setup and reports a failed mesh",
          "[harmonic]") {
  {
    BindJob job(lScene(test::lPolygon20Cage()), "harmonic", false, 1);
    job.cancel();
    job.wait();
    CHECK(job.cancelled());
    CHECK(job.take() == nullptr);
  }
  Cage2 crossing = test::lPolygon20Cage();
  crossing.vertices[14] = {2.5, 0.5};
  BindJob job(lScene(crossing), "harmonic", false, 1);
  job.wait();
  CHECK_FALSE(job.cancelled());
  CHECK_THAT(job.error(), Catch::Contains("cross or touch"));
  CHECK(job.take() == nullptr);
  // The other methods keep working on the same scene.
  BindJob mvc(lScene(crossing), "mvc", false, 1);
  mvc.wait();
  CHECK(mvc.error().empty());
}
