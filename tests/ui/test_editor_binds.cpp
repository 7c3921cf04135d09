// The editor's binds when a document opens: short ones are waited for, long ones start at the end
// of the first frame, once its drawing has finished (so that they do not share the cores with its
// shader compiles, uploads and rasterisation). Tagged
// [gl]: they open a headless GL context, so the leak-checked CI run leaves them out.
#include <catch2/catch.hpp>

#include "core/geometry/procedural_shapes.h"
#include "core/scene/demo_scenes.h"
#include "support/headless_gl.h"
#include "ui/editor.h"

using namespace gc;

namespace {

EditorOptions headlessOptions(const std::string& renderer) {
  EditorOptions o;
  o.glRenderer = renderer;
  o.autosaveSeconds = 0.0;
  o.deformOn = DeformOn::Cpu;
  return o;
}

}  // namespace

TEST_CASE("a new document's long bind starts when its first frame is drawn; a short one before it",
          "[ui][editor][binds][gl]") {
  std::string renderer;
  const auto ctx = test::headlessContextOrSkip(&renderer);
  if (!ctx) return;
  Editor editor(headlessOptions(renderer));

  // 400K points in a 216-face cage: estimated past the short-bind wait.
  Scene large;
  large.dim = 3;
  large.view = {"green"};
  large.restCage3 = large.deformedCage3 = makeUvSphereCage(9, 12, glm::dvec3(1.0));
  large.model.positions = samplePointsInEllipsoid(400000, glm::dvec3(0.8), 7);
  REQUIRE(editor.session().estimatedBindSeconds(large, false) >
          DeformationSession::kShortBindWaitSeconds);
  editor.openScene(large);
  editor.frame(320, 240);
  CHECK(editor.binding());
  CHECK_FALSE(editor.bindPending());
  // Bind now while it runs starts nothing new.
  editor.bindNow();
  CHECK_FALSE(editor.bindPending());
  editor.session().cancel();
  // Bind now after a cancel defers the bind to the end of the frame.
  editor.bindNow();
  CHECK(editor.bindPending());
  CHECK_FALSE(editor.binding());
  editor.startDeferredBinds();
  CHECK(editor.binding());
  editor.session().cancel();

  // A built-in picture scene binds in a few milliseconds: waited for, posed in the first frame.
  Scene small = makeDemoScene("l-checkerboard");
  small.view = {"green"};
  REQUIRE(editor.session().estimatedBindSeconds(small, false) <=
          DeformationSession::kShortBindWaitSeconds);
  editor.openScene(small);
  editor.frame(320, 240);
  CHECK_FALSE(editor.bindPending());
  CHECK(editor.session().usable(editor.session().slot("green"), editor.versions()));
}
