// The editor's deformation session without GL: one slot per registered method, binds of the shown
// methods only, automatic and forced binds, cancel, and the posed models handed to a frame.
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "core/deform/deformation_method.h"
#include "core/geometry/procedural_shapes.h"
#include "core/scene/demo_scenes.h"
#include "core/scene/scene_deformation.h"
#include "core/scene/scene_view.h"
#include "core/util/errors.h"
#include "ui/deformation_session.h"

using namespace gc;

namespace {

/// Updates until no bind runs (or 60 s pass).
void finishBinds(DeformationSession& session, const Scene& scene, const DocumentVersions& v) {
  const auto start = std::chrono::steady_clock::now();
  session.update(scene, v, true, false);
  while (session.binding() && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    session.update(scene, v, true, false);
  }
}

Scene cpuScene(const std::string& name, std::vector<std::string> view) {
  Scene s = makeDemoScene(name);
  s.view = std::move(view);
  s.display.distortion = false;
  s.display.histogram = false;
  return s;
}

}  // namespace

TEST_CASE("the session has one slot per registered method, in registry order", "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  REQUIRE(session.slots().size() == deformationMethods().size());
  for (std::size_t k = 0; k < session.slots().size(); ++k)
    CHECK(session.slots()[k].method == deformationMethods()[k].name);
  CHECK(&session.slot("mvc") == &session.slots()[1]);
  CHECK_THROWS_AS(session.slot("no-such-method"), InvalidInput);
}

TEST_CASE("only the shown methods bind, and their models pose as a direct bind does",
          "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  const Scene scene = cpuScene("l-checkerboard", {"mvc"});
  const DocumentVersions v;
  finishBinds(session, scene, v);
  CHECK_FALSE(session.slot("green").deformation);
  REQUIRE(session.slot("mvc").deformation);
  CHECK(session.current(session.slot("mvc"), scene, v));
  session.evaluate(scene, v, nullptr);

  FrameInput in;
  in.scene = &scene;
  CHECK_FALSE(session.fill(in, scene, false));  // CPU positions
  CHECK(in.methods.count("green") == 0);
  REQUIRE(in.methods.count("mvc") == 1);
  REQUIRE(in.of("mvc").positions);
  CHECK(in.of("mvc").distortion == nullptr);

  // The same positions as a bind of its own (the session binds in float32).
  BindOptions options;
  options.precision = Precision::Single;
  SceneDeformation direct(scene, "mvc", false, options);
  const DeformedModel expected = direct.evaluate(scene);
  const std::vector<glm::dvec3>& posed = *in.of("mvc").positions;
  REQUIRE(posed.size() == expected.positions.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < posed.size(); ++i)
    worst = std::max(worst, glm::length(posed[i] - expected.positions[i]));
  CHECK(worst == 0.0);

  // Compare two: the other binds too, and both frames are filled.
  const Scene both = cpuScene("l-checkerboard", sideBySideMethods());
  finishBinds(session, both, v);
  session.evaluate(both, v, nullptr);
  FrameInput in2;
  in2.scene = &both;
  session.fill(in2, both, false);
  CHECK(in2.methods.size() == 2);
  CHECK(in2.of("green").positions);
  CHECK(in2.of("mvc").positions);
}

TEST_CASE("distortion comes with a bind with gradients", "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  Scene scene = cpuScene("l-checkerboard", {"green"});
  scene.display.distortion = true;
  const DocumentVersions v;
  finishBinds(session, scene, v);
  REQUIRE(session.slot("green").deformation);
  CHECK(session.slot("green").boundGradients);
  session.evaluate(scene, v, nullptr);
  FrameInput in;
  in.scene = &scene;
  session.fill(in, scene, true);
  REQUIRE(in.of("green").distortion);
  CHECK(in.of("green").distortion->size() == scene.model.positions.size());
}

TEST_CASE("a changed rest cage needs a new bind; cancelled binds wait for a forced one",
          "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  const Scene scene = cpuScene("l-checkerboard", {"green"});
  DocumentVersions v;
  finishBinds(session, scene, v);
  REQUIRE(session.usable(session.slot("green"), v));
  v.rest = 2;  // the rest cage changed
  CHECK_FALSE(session.usable(session.slot("green"), v));
  session.update(scene, v, true, false);
  CHECK(session.binding());
  session.cancel();
  CHECK_FALSE(session.binding());
  session.update(scene, v, true, false);  // not restarted by itself for the cancelled cage
  CHECK_FALSE(session.binding());
  CHECK(session.slot("green").deformation);  // the previous binding is kept
  session.update(scene, v, true, true);      // Bind now
  CHECK(session.binding());
  finishBinds(session, scene, v);
  CHECK(session.usable(session.slot("green"), v));
}

TEST_CASE("a short bind is waited for; a long one is not", "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  const Scene small = cpuScene("l-checkerboard", {"green"});
  DocumentVersions v;
  session.update(small, v, true, false);
  REQUIRE(session.binding());
  REQUIRE(session.estimatedBindSeconds(small, false) <= DeformationSession::kShortBindWaitSeconds);
  session.waitForShortBinds(small, 30.0);  // returns once the bind is done
  session.update(small, v, false, false);
  CHECK_FALSE(session.binding());
  CHECK(session.usable(session.slot("green"), v));

  // 400K points in a 216-face cage with gradients: estimated past the limit, so no wait.
  Scene large;
  large.dim = 3;
  large.view = {"green"};
  large.restCage3 = large.deformedCage3 = makeUvSphereCage(9, 12, glm::dvec3(1.0));
  large.model.positions = samplePointsInEllipsoid(400000, glm::dvec3(0.8), 7);
  large.display.distortion = true;
  REQUIRE(session.estimatedBindSeconds(large, true) > DeformationSession::kShortBindWaitSeconds);
  v.model = 2;
  session.update(large, v, true, true);
  REQUIRE(session.binding());
  const auto t0 = std::chrono::steady_clock::now();
  session.waitForShortBinds(large, DeformationSession::kShortBindWaitSeconds);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 0.1);
  CHECK(session.binding());
  session.cancel();
}

TEST_CASE("automatic binds follow the setting and the estimate", "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  session.autoBind = false;
  const Scene scene = cpuScene("l-checkerboard", {"green"});
  const DocumentVersions v;
  session.update(scene, v, true, false);
  CHECK_FALSE(session.binding());
  session.update(scene, v, false, true);  // no bind may start (the rest cage is dragged)
  CHECK_FALSE(session.binding());
  session.update(scene, v, true, true);
  CHECK(session.binding());
  session.cancel();

  // The estimate: pairs x the registry's cost per thread, more with gradients, the costliest shown.
  const double plain = session.estimatedBindSeconds(scene, false);
  CHECK(plain > 0.0);
  CHECK(session.estimatedBindSeconds(scene, true) > plain);
  session.bindThreads = 2;
  CHECK(session.estimatedBindSeconds(scene, false) == Approx(plain / 2));
  const Scene both = cpuScene("l-checkerboard", sideBySideMethods());
  CHECK(session.estimatedBindSeconds(both, false) >= session.estimatedBindSeconds(scene, false));
}

TEST_CASE("the bind estimate learns from the last bind of the method", "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  // 1 million point-face pairs or more: worth learning from.
  Scene scene;
  scene.dim = 3;
  scene.restCage3 = scene.deformedCage3 = makeUvSphereCage(9, 12, glm::dvec3(1.0));
  scene.model.positions = samplePointsInEllipsoid(20000, glm::dvec3(0.8), 3);
  scene.view = {"mvc"};
  const double faces = double(scene.restCage3.numFaces());
  REQUIRE(faces * double(scene.model.positions.size()) >= 1e6);
  const double before = session.estimatedBindSeconds(scene, false);
  finishBinds(session, scene, DocumentVersions{});
  const MethodSlot& s = session.slot("mvc");
  REQUIRE(s.deformation);
  CHECK(session.estimatedBindSeconds(scene, false) == Approx(s.bindSeconds));
  CHECK(session.estimatedBindSeconds(scene, false) != before);
  // Green has not been bound: its estimate is still the registry's.
  Scene green = scene;
  green.view = {"green"};
  const BindCost& cost = methodInfo("green").cost;
  CHECK(session.estimatedBindSeconds(green, false) ==
        Approx(faces * double(green.model.positions.size()) * cost.secondsPerPointFace /
               session.bindThreads));
}

TEST_CASE("a shown method about to bind by itself is binding, not waiting for Bind now",
          "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  const Scene scene = cpuScene("l-checkerboard", {"mvc"});
  DocumentVersions v;
  const MethodSlot& mvc = session.slot("mvc");
  // Shown, not bound yet: automatic binding takes it at the next update (the panel is drawn
  // before that update when the view was changed from a menu or a panel).
  CHECK(session.status(mvc, scene, v, true) == BindStatus::Starting);
  CHECK(session.status(mvc, scene, v, false) == BindStatus::Paused);  // the rest cage is dragged
  session.update(scene, v, true, false);
  CHECK(session.status(mvc, scene, v, true) == BindStatus::Binding);
  finishBinds(session, scene, v);
  CHECK(session.status(mvc, scene, v, true) == BindStatus::Current);

  // A new rest cage: starting again; cancelled, it waits for Bind now.
  v.rest = 2;
  CHECK(session.status(mvc, scene, v, true) == BindStatus::Starting);
  session.update(scene, v, true, false);
  session.cancel();
  CHECK(session.status(mvc, scene, v, true) == BindStatus::Cancelled);
  session.update(scene, v, true, false);
  CHECK_FALSE(session.binding());

  // Automatic binding off: Bind now, however small the model.
  v.rest = 3;
  session.autoBind = false;
  CHECK(session.status(mvc, scene, v, true) == BindStatus::Manual);
  session.autoBind = true;

  // Too long to start by itself: ten times the automatic limit (with gradients).
  Scene large = cpuScene("l-checkerboard", {"mvc"});
  large.display.distortion = true;
  const double perPoint =
      session.estimatedBindSeconds(large, true) / double(large.model.positions.size());
  large.model.positions.resize(std::size_t(10.0 * DeformationSession::kAutoBindSeconds / perPoint),
                               glm::dvec3(0.0));
  REQUIRE(session.estimatedBindSeconds(large, true) > DeformationSession::kAutoBindSeconds);
  CHECK(session.status(mvc, large, v, true) == BindStatus::TooLarge);

  // Not shown: update() does not bind it, so it is not "starting" either.
  CHECK(session.status(session.slot("green"), scene, v, true) == BindStatus::NotShown);

  // Shown, but no cage yet.
  Scene bare = scene;
  bare.restCage2 = bare.deformedCage2 = Cage2{};
  CHECK(session.status(session.slot("green"), bare, v, true) == BindStatus::NoCage);
}

TEST_CASE("bind estimates read as a person would say them, never 'about 0.0 s'", "[ui][session]") {
  CHECK(bindEstimateText(0.0) == "under 0.1 s");
  CHECK(bindEstimateText(0.0006) == "under 0.1 s");
  CHECK(bindEstimateText(0.099) == "under 0.1 s");
  CHECK(bindEstimateText(0.1) == "about 0.1 s");
  CHECK(bindEstimateText(1.44) == "about 1.4 s");
  CHECK(bindEstimateText(9.96) == "about 10 s");
  CHECK(bindEstimateText(42.3) == "about 42 s");
  CHECK(bindEstimateText(725.0) == "about 12 min");
  // The demo's estimate: a few milliseconds (3201 points x 15 edges at the registry's cost per
  // pair and thread; binds under a million pairs teach the estimate nothing), shown as such.
  MessageLog log;
  DeformationSession session(log);
  const Scene demo = cpuScene("l-checkerboard", sideBySideMethods());
  CHECK(session.estimatedBindSeconds(demo, false) < 0.05);
  CHECK(bindEstimateText(session.estimatedBindSeconds(demo, false)) == "under 0.1 s");
}

TEST_CASE("a cancelled bind that cannot stop at once is not waited for; it is dropped when done",
          "[ui][session]") {
  MessageLog log;
  DeformationSession session(log);
  session.deformOn = DeformOn::Cpu;
  Scene scene = cpuScene("planes-circles", {"harmonic"});
  scene.meshSize = 0.03;
  DocumentVersions v;
  session.update(scene, v, true, true);
  REQUIRE(session.binding());
  // Cancelled while it meshes (Gmsh's steps are not interrupted): the session stops binding at
  // once, keeps the job until it has finished, and drops it in a later update.
  const auto start = std::chrono::steady_clock::now();
  while (session.slot("harmonic").job && session.slot("harmonic").job->phase() != "meshing" &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  session.cancel();
  CHECK_FALSE(session.binding());
  CHECK(session.retiredBinds() <= 1);
  while (session.retiredBinds() > 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    session.update(scene, v, false, false);
  }
  CHECK(session.retiredBinds() == 0);
  CHECK_FALSE(session.slot("harmonic").deformation);  // nothing was bound
  // A new bind (Bind now) runs and finishes as usual.
  session.update(scene, v, true, true);
  CHECK(session.binding());
  finishBinds(session, scene, v);
  CHECK(session.usable(session.slot("harmonic"), v));
}
