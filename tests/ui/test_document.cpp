// The editor's document without a UI: versions, dirty state and history of cage edits (and of the
// picture's placement), saving, exports and the autosave (written only when due, never over an
// earlier session's).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/scene/demo_scenes.h"
#include "core/scene/picture_clip.h"
#include "core/scene/picture_placement.h"
#include "core/scene/scene_file.h"
#include "core/util/errors.h"
#include "support/temp_folder.h"
#include "ui/document.h"

namespace fs = std::filesystem;
using namespace gc;

namespace {

/// GREENCAGE_HOME set to a folder for one scope (the autosave goes there).
class ScopedHome {
 public:
  explicit ScopedHome(const std::string& home) {
    if (const char* old = std::getenv("GREENCAGE_HOME")) old_ = old;
    ::setenv("GREENCAGE_HOME", home.c_str(), 1);
  }
  ~ScopedHome() {
    if (old_.empty())
      ::unsetenv("GREENCAGE_HOME");
    else
      ::setenv("GREENCAGE_HOME", old_.c_str(), 1);
  }

 private:
  std::string old_;
};

}  // namespace

TEST_CASE("a replaced document is saved, has a fresh history and new versions", "[ui][document]") {
  Document doc;
  const DocumentVersions before = doc.versions();
  CHECK(doc.replace(makeDemoScene("l-checkerboard"), "").empty());
  CHECK_FALSE(doc.dirty());
  CHECK(doc.versions().model > before.model);
  CHECK(doc.versions().rest > before.rest);
  CHECK(doc.versions().deformed > before.deformed);
  CHECK_FALSE(doc.canUndo());
  CHECK(doc.title() == "demo:l-checkerboard - GreenCage");
}

TEST_CASE("cage edits are undo steps that move the versions they change", "[ui][document]") {
  Document doc;
  doc.replace(makeDemoScene("l-checkerboard"), "");
  CHECK_FALSE(doc.commit());  // nothing changed
  const DocumentVersions v0 = doc.versions();
  const glm::dvec2 original = doc.scene().deformedCage2.vertices[0];
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(5.0, 0.0);
  REQUIRE(doc.commit());
  CHECK(doc.dirty());
  CHECK(doc.title().front() == '*');
  CHECK(doc.versions().deformed == v0.deformed + 1);
  CHECK(doc.versions().rest == v0.rest);  // only the deformed cage moved
  doc.scene().restCage2.vertices[1] += glm::dvec2(0.0, 3.0);
  REQUIRE(doc.commit());
  CHECK(doc.versions().rest == v0.rest + 1);

  doc.step(false);  // undo the rest edit
  CHECK(doc.versions().rest == v0.rest + 2);
  CHECK(doc.scene().deformedCage2.vertices[0] == original + glm::dvec2(5.0, 0.0));
  doc.step(false);
  CHECK(doc.scene().deformedCage2.vertices[0] == original);
  CHECK_FALSE(doc.canUndo());
  doc.step(false);  // nothing more: no change
  CHECK(doc.scene().deformedCage2.vertices[0] == original);
  doc.step(true);
  CHECK(doc.scene().deformedCage2.vertices[0] == original + glm::dvec2(5.0, 0.0));
  CHECK(doc.canRedo());
}

TEST_CASE("a picture placed anew is an undo step: undo and redo put the picture back",
          "[ui][document]") {
  Scene gecko = makeDemoScene("image");
  gecko.clipPicture = true;  // the picture clipped to its cage
  applyPictureClip(gecko);
  Document doc;
  doc.replace(std::move(gecko), "");
  const SceneModel before = doc.scene().model;
  REQUIRE(before.clippedToCage);
  const Cage2 cage = doc.scene().restCage2;
  // The picture at half its size, its corner at (-100, 50): the cage (in pixels) stays put.
  const Similarity2 placement{0.5, {-100.0, 50.0}};
  REQUIRE(placePicture(doc.scene(), placement));
  doc.modelChanged();
  const SceneModel placed = doc.scene().model;
  const DocumentVersions v0 = doc.versions();
  REQUIRE(doc.commit("placed the picture"));
  CHECK(doc.versions().rest == v0.rest);  // the cages did not change
  CHECK(doc.canUndo());

  CHECK(doc.step(false) == "placed the picture");
  CHECK(doc.scene().model.placement.isIdentity());
  CHECK(doc.scene().model.clippedToCage);  // made again and clipped to the cage
  CHECK(doc.scene().model.positions == before.positions);
  CHECK(doc.scene().model.triangles == before.triangles);
  CHECK(doc.scene().model.texcoords == before.texcoords);
  CHECK(doc.scene().restCage2.vertices == cage.vertices);
  CHECK(doc.versions().model > v0.model);  // everything binds anew

  const DocumentVersions v1 = doc.versions();
  CHECK(doc.step(true) == "placed the picture");
  CHECK(doc.scene().model.placement == placement);
  CHECK(doc.scene().model.positions == placed.positions);
  CHECK(doc.scene().model.triangles == placed.triangles);
  CHECK(doc.versions().model > v1.model);
  // A cage edit after it keeps the placement through its own undo.
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(5.0, 0.0);
  REQUIRE(doc.commit("moved vertex 0"));
  const DocumentVersions v2 = doc.versions();
  doc.step(false);
  CHECK(doc.scene().model.placement == placement);
  CHECK(doc.versions().model == v2.model);  // the picture stayed where it was
}

TEST_CASE("saving writes a scene that reads back and clears the unsaved state", "[ui][document]") {
  test::TempFolder dir("document");
  Document doc;
  doc.replace(makeDemoScene("l-checkerboard"), "");
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(5.0, 0.0);
  doc.commit();
  const std::string path = (dir.path / "new folder" / "saved.json").string();
  CHECK(doc.saveAs(path).empty());
  CHECK_FALSE(doc.dirty());
  CHECK(doc.path() == path);
  CHECK(doc.title() == "saved.json - GreenCage");
  const Scene back = loadScene(path);
  CHECK(back.deformedCage2.vertices == doc.scene().deformedCage2.vertices);
  CHECK(back.view == doc.scene().view);

  // A failed save leaves the document as it was.
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(1.0, 0.0);
  doc.commit();
  const std::string blocked = dir.write("file", "x");
  CHECK_THROWS(doc.saveAs(blocked + "/inside.json"));
  CHECK(doc.dirty());
  CHECK(doc.path() == path);

  // Without a cage there is nothing to save.
  Document empty;
  CHECK_THROWS_AS(empty.saveAs((dir.path / "empty.json").string()), InvalidInput);
}

TEST_CASE("exports write the given positions and the deformed cage", "[ui][document]") {
  test::TempFolder dir("document");
  Document doc;
  doc.replace(makeDemoScene("bar-twist"), "");
  const std::string obj = (dir.path / "bar.obj").string();
  doc.exportModel(obj, doc.scene().model.positions);
  CHECK(fs::file_size(obj) > 1000);
  CHECK_THROWS_AS(doc.exportModel((dir.path / "bar.stl").string(), doc.scene().model.positions),
                  InvalidInput);
  doc.exportCage((dir.path / "cage.obj").string());
  CHECK(fs::exists(dir.path / "cage.obj"));
  CHECK_THROWS_AS(Document().exportCage((dir.path / "none.obj").string()), InvalidInput);
}

TEST_CASE("the autosave is written when due, never over an earlier one, and recovered",
          "[ui][document]") {
  test::TempFolder dir("document");
  ScopedHome home(dir.path.string());
  Document doc;
  doc.replace(makeDemoScene("l-checkerboard"), "");
  CHECK(doc.autosaveIfDue(0.0) == Document::Autosave::NotDue);   // autosave off
  CHECK(doc.autosaveIfDue(1e-9) == Document::Autosave::NotDue);  // nothing unsaved
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(5.0, 0.0);
  doc.commit();
  CHECK(doc.autosaveIfDue(1e6) == Document::Autosave::NotDue);  // not due yet
  CHECK(doc.autosaveIfDue(1e-9) == Document::Autosave::Written);
  REQUIRE(fs::exists(recoveryScenePath()));

  // A second session finds it, does not write over it, and recovers it.
  Document next;
  next.findEarlierAutosave();
  REQUIRE(next.recovery());
  next.replace(makeDemoScene("bar-twist"), "");
  next.scene().deformedCage3.vertices[0] += glm::dvec3(1.0, 0.0, 0.0);
  next.commit();
  CHECK(next.autosaveIfDue(1e-9) == Document::Autosave::Blocked);
  auto [scene, original] = next.loadAutosave();
  CHECK(original.empty());
  CHECK(scene.deformedCage2.vertices == doc.scene().deformedCage2.vertices);
  next.replace(std::move(scene), original);
  next.adoptAutosave();
  CHECK(next.dirty());
  CHECK_FALSE(next.recovery());
  // Saving removes the autosave this session now owns.
  CHECK(next.saveAs((dir.path / "recovered.json").string()).empty());
  CHECK_FALSE(fs::exists(recoveryScenePath()));
}

TEST_CASE("undo and redo name the edit; Save as suggests the scene's own name", "[ui][document]") {
  Document doc;
  doc.replace(makeDemoScene("l-checkerboard"), "");
  CHECK(doc.fileStem() == "l-checkerboard");
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(5.0, 0.0);
  doc.commit("moved vertex 0");
  doc.scene().deformedCage2.vertices[1] += glm::dvec2(5.0, 0.0);
  doc.commit("moved vertex 1");
  CHECK(doc.step(false) == "moved vertex 1");
  CHECK(doc.step(false) == "moved vertex 0");
  CHECK(doc.step(true) == "moved vertex 0");
  Scene picture = makeDemoScene("text");
  picture.name = "gecko.png";
  doc.replace(std::move(picture), "");
  CHECK(doc.fileStem() == "gecko");
  doc.replace(makeDemoScene("text"), "/tmp/some/scene.json");
  CHECK(doc.fileStem() == "scene");
  Document empty;
  CHECK(empty.fileStem() == "untitled");
}

TEST_CASE("the autosave is written again only after a new change", "[ui][document]") {
  test::TempFolder dir("document");
  ScopedHome home(dir.path.string());
  Document doc;
  doc.replace(makeDemoScene("l-checkerboard"), "");
  doc.scene().deformedCage2.vertices[0] += glm::dvec2(5.0, 0.0);
  doc.commit("moved");
  CHECK(doc.autosaveIfDue(1e-9) == Document::Autosave::Written);
  CHECK(doc.autosaveIfDue(1e-9) == Document::Autosave::NotDue);  // nothing new
  doc.markDirty();
  CHECK(doc.autosaveIfDue(1e-9) == Document::Autosave::Written);
  doc.discardOwnAutosave();
}
