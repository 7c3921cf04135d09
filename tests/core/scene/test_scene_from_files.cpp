// Scenes from the files a user names (the editor's FILE rules): which file is what, models with
// and without cages, planar meshes, and the refusals.
#include <catch2/catch.hpp>

#include "core/util/errors.h"
#include "core/scene/scene_from_files.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

using Catch::Matchers::Contains;

namespace {

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
    "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
    "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";

/// A small triangle mesh inside the unit cube.
const char* kInnerMesh = "v 0.2 0.2 0.2\nv 0.8 0.2 0.3\nv 0.5 0.8 0.6\nf 1 2 3\n";

}  // namespace

TEST_CASE("file roles follow the names", "[core][scene-from-files]") {
  CHECK(gc::fileRoleOf("demo:torus") == gc::FileRole::Scene);
  CHECK(gc::fileRoleOf("a/b.JSON") == gc::FileRole::Scene);
  CHECK(gc::fileRoleOf("checkerboard:4x4") == gc::FileRole::Picture);
  CHECK(gc::fileRoleOf("p.jpeg") == gc::FileRole::Picture);
  CHECK(gc::fileRoleOf("m.glb") == gc::FileRole::Mesh);
  CHECK(gc::fileRoleOf("c.cage2") == gc::FileRole::Cage2);
  CHECK(gc::fileRoleOf("notes.txt") == gc::FileRole::Unknown);
}

TEST_CASE("a mesh and a second mesh make a model with its cage", "[core][scene-from-files]") {
  gc::test::TempFolder dir("scene_from_files");
  const std::string model = dir.write("model.obj", kInnerMesh);
  const std::string cage = dir.write("cage.obj", kCube);
  const gc::Scene s = gc::sceneFromFiles({model, cage});
  CHECK(s.dim == 3);
  CHECK(s.model.positions.size() == 3);
  CHECK(s.restCage3.numFaces() == 12);
  CHECK(s.deformedCage3.vertices == s.restCage3.vertices);
  CHECK(gc::sceneHasCage(s));
  // A model alone has no cage yet.
  const gc::Scene alone = gc::sceneFromFiles({model});
  CHECK(alone.dim == 3);
  CHECK_FALSE(gc::sceneHasCage(alone));
}

TEST_CASE("a picture with a .cage2 is a 2D scene; a mesh in the x-z plane takes (x, z)",
          "[core][scene-from-files]") {
  gc::test::TempFolder dir("scene_from_files");
  const std::string cage = dir.write("square.cage2", "-1 -1\n40 -1\n40 40\n-1 40\n");
  const gc::Scene picture = gc::sceneFromFiles({"checkerboard:1x1", cage});
  CHECK(picture.dim == 2);
  CHECK(picture.restCage2.numFaces() == 4);

  const std::string xz = dir.write("xz.obj", "v 0 0 0\nv 2 0 0\nv 0 0 3\nf 1 2 3\n");
  const gc::Scene flat = gc::sceneFromFiles({xz, dir.write("tri.cage2", "-1 -1\n5 -1\n-1 5\n")});
  CHECK(flat.dim == 2);
  REQUIRE(flat.model.positions.size() == 3);
  CHECK(flat.model.positions[2] == glm::dvec3(0.0, 3.0, 0.0));
  REQUIRE_FALSE(flat.warnings.empty());
  CHECK_THAT(flat.warnings[0], Contains("x-z plane"));

  // A mesh in no coordinate plane cannot take a 2D cage.
  const std::string tilted = dir.write("tilted.obj", "v 0 0 0\nv 1 1 0\nv 0 1 1\nf 1 2 3\n");
  CHECK_THAT(gc::test::invalidInputMessage([&] {
               gc::sceneFromFiles({tilted, cage});
             }),
             Contains("not in the x-y plane"));
}

TEST_CASE("file lists the editor cannot open are refused with the reason",
          "[core][scene-from-files]") {
  gc::test::TempFolder dir("scene_from_files");
  const std::string model = dir.write("model.obj", kInnerMesh);
  const std::string cage = dir.write("cage.obj", kCube);
  const std::string cage2 = dir.write("square.cage2", "0 0\n1 0\n1 1\n0 1\n");
  using gc::test::invalidInputMessage;
  CHECK_THAT(invalidInputMessage([] { gc::sceneFromFiles({}); }), Contains("no file"));
  CHECK_THAT(invalidInputMessage([&] {
               gc::sceneFromFiles({"demo:torus", model});
             }),
             Contains("on its own"));
  CHECK_THAT(invalidInputMessage([&] { gc::sceneFromFiles({dir.write("x.txt", "")}); }),
             Contains("not a file the editor opens"));
  CHECK_THAT(invalidInputMessage([&] { gc::sceneFromFiles({cage2}); }), Contains("needs a model"));
  CHECK_THAT(invalidInputMessage([&] {
               gc::sceneFromFiles({model, cage, cage2});
             }),
             Contains("one model and one cage"));
  // A 2D cage for a 3D model and a 3D cage for a picture.
  gc::Scene s = gc::makeModelScene(model);
  std::vector<std::string> warnings;
  CHECK_THAT(invalidInputMessage([&] { gc::setSceneCage(s, cage2, warnings); }),
             Contains("does not fit the 3D model"));
  gc::Scene p = gc::makeModelScene("checkerboard:2x2");
  CHECK_THAT(invalidInputMessage([&] { gc::setSceneCage(p, cage, warnings); }),
             Contains("does not fit the 2D model"));
  CHECK_FALSE(gc::sceneHasCage(p));
}

TEST_CASE("a cage that cannot be used leaves the model opened alone, with the cage's error",
          "[core][scene-from-files]") {
  gc::test::TempFolder dir("scene_from_files");
  const std::string model = dir.write("model.obj", kInnerMesh);
  const std::string cage = dir.write("cage.obj", kCube);
  const std::string badCage = dir.write("bad_cage.obj", "this is a text file, not a cage\n");

  // A good pair: as sceneFromFiles.
  const gc::OpenedFiles good = gc::sceneFromFilesKeepingModel({model, cage});
  CHECK(good.cageError.empty());
  CHECK(good.cagePath == cage);
  CHECK(gc::sceneHasCage(good.scene));

  // A cage that cannot be read: the model as it opens alone.
  const gc::OpenedFiles bad = gc::sceneFromFilesKeepingModel({model, badCage});
  CHECK(bad.cagePath == badCage);
  CHECK_THAT(bad.cageError, Contains("bad_cage.obj"));
  CHECK(bad.scene.dim == 3);
  CHECK(bad.scene.model.positions.size() == 3);
  CHECK_FALSE(gc::sceneHasCage(bad.scene));
  CHECK(bad.scene.name == "model.obj");
  CHECK_THROWS_AS(gc::sceneFromFiles({model, badCage}), gc::Error);

  // A 2D cage that a mesh in no coordinate plane cannot take: the mesh, 3D, alone.
  const std::string tilted = dir.write("tilted.obj", "v 0 0 0\nv 1 1 0\nv 0 1 1\nf 1 2 3\n");
  const std::string square = dir.write("square.cage2", "-1 -1\n40 -1\n40 40\n-1 40\n");
  const gc::OpenedFiles plane = gc::sceneFromFilesKeepingModel({tilted, square});
  CHECK_THAT(plane.cageError, Contains("not in the x-y plane"));
  CHECK(plane.scene.dim == 3);
  CHECK_FALSE(gc::sceneHasCage(plane.scene));

  // A 3D cage for a picture: the picture alone.
  const gc::OpenedFiles picture = gc::sceneFromFilesKeepingModel({"checkerboard:2x2", cage});
  CHECK_THAT(picture.cageError, Contains("does not fit the 2D model"));
  CHECK(picture.scene.dim == 2);
  CHECK_FALSE(gc::sceneHasCage(picture.scene));

  // The model's own errors and the FILE rules still throw.
  const std::string badModel = dir.write("bad_model.obj", "v 0 0 0\nv 1 0 0\nf 1 2 x\n");
  CHECK_THROWS_AS(gc::sceneFromFilesKeepingModel({badModel, cage}), gc::Error);
  CHECK_THAT(gc::test::invalidInputMessage([&] {
               gc::sceneFromFilesKeepingModel({model, cage, square});
             }),
             Contains("one model and one cage"));
  // A scene file opens as itself.
  CHECK(gc::sceneFromFilesKeepingModel({"demo:torus"}).cageError.empty());
}
