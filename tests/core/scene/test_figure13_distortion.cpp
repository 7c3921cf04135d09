// Paper figure 13 (demo:planes-circles and demo:planes-circles-2): under both cage manipulations
// the largest distortion sigma_max/sigma_min of Green coordinates stays small while that of MVC
// and harmonic coordinates exceeds 100. Harmonic uses a coarser interior mesh (0.06 of the cage
// diameter, default 0.03) to keep the test short; the claim holds at both sizes (README).
#include <catch2/catch.hpp>

#include <string>

#include "core/deform/distortion_summary.h"
#include "core/scene/demo_scenes.h"
#include "core/scene/scene_deformation.h"

using namespace gc;

namespace {

DistortionSummary sceneDistortion(const std::string& demo, const std::string& method) {
  Scene scene = makeDemoScene(demo);
  if (method == "harmonic") scene.meshSize = 0.06;
  SceneDeformation d(scene, method, true, BindOptions{});
  return summarizeDistortion(d.evaluate(scene).distortion);
}

}  // namespace

TEST_CASE("figure 13: Green's maximal distortion stays below 3.2, MVC's and HC's exceed 100",
          "[scene][demo][figure13]") {
  for (const std::string demo : {"planes-circles", "planes-circles-2"}) {
    const DistortionSummary green = sceneDistortion(demo, "green");
    const DistortionSummary mvc = sceneDistortion(demo, "mvc");
    const DistortionSummary harmonic = sceneDistortion(demo, "harmonic");
    INFO("demo:" << demo << "\n"
                 << distortionSummaryLine("green", green) << "\n"
                 << distortionSummaryLine("mvc", mvc) << "\n"
                 << distortionSummaryLine("harmonic", harmonic));
    CHECK(green.points == makeDemoScene(demo).model.positions.size());
    // Measured 2.03 (planes-circles) and 2.46 (planes-circles-2); the paper's bound is 3.2.
    CHECK(green.max < 3.2);
    CHECK(mvc.max > 100);
    CHECK(harmonic.max > 100);
    // Most of the model is mildly distorted by every method: the extremes are local.
    CHECK(green.median < 1.2);
    CHECK(mvc.median < 1.5);
    CHECK(harmonic.median < 1.5);
  }
}
