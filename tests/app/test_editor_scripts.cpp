// The editor driven as a user drives it: input scripts replayed by `greencage --script FILE
// --headless` (one also in a real window under Xvfb), checked by exit status, log, saved files
// and the pictures of the view. Goldens: tests/golden/editor-*.png, compared on the view region
// only (the panels hold times); refresh with GREENCAGE_UPDATE_GOLDEN=1.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "core/io/cage_io.h"
#include "core/io/image.h"
#include "core/io/obj_io.h"
#include "core/scene/scene_file.h"
#include "core/geometry/winding_number.h"
#include "support/image_region.h"
#include "support/model_area.h"
#include "support/run_in_folder.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using gc::test::PixelRect;

namespace {

/// The window size of every scripted run: small enough for software GL, large enough for the
/// side panel to leave a view of a useful size.
constexpr const char* kWindowSize = "960x600";
/// The 3D/2D view in a 960x600 window: left of the 340-pixel side panel, below the 21-pixel menu
/// bar, above the 130-pixel log panel and the 21-pixel status bar (measured on a screenshot: row
/// 20 is the menu bar, row 449 the log's title, column 620 the side panel). At 1280x800 the same
/// layout gives x in [0, 940), y in [21, 649).
constexpr PixelRect kView{0, 21, 620, 428};
/// The view of one method in kView: the distortion legend's column (54 pixels, 7-pixel gaps) is
/// kept on its right whether distortion colours are on or off (measured on a screenshot: the
/// legend's panel spans columns [559, 613)).
constexpr PixelRect kSingleView{0, 21, 552, 428};

struct Run {
  int status = -1;
  std::string err;  ///< stderr: the editor's log ("greencage: ..." lines)
};

/// A fresh folder per test, where the editor runs, with its own GREENCAGE_HOME inside.
struct Workspace {
  gc::test::TempFolder folder{"editor"};
  std::string home = folder.file("home");

  std::string path(const std::string& name) const { return folder.file(name); }
  std::string write(const std::string& name, const std::string& text) const {
    return folder.write(name, text);
  }
  std::string read(const std::string& name) const { return folder.read(name); }
  bool exists(const std::string& name) const { return folder.exists(name); }

  /// Runs `PREFIX greencage ARGS` in the folder (GREENCAGE_HOME set, no standard input).
  Run command(const std::string& args, const std::string& prefix = "") const {
    const gc::test::CommandResult r =
        gc::test::runInFolder(folder.path, "GREENCAGE_HOME='" + home + "' " + prefix +
                                               " '" GREENCAGE_EXECUTABLE "' " + args);
    return {r.status, r.err};
  }

  /// Writes `script` as the file `name` and replays it headless at kWindowSize on `files`.
  Run script(const std::string& name, const std::string& script, const std::string& files = "",
             const std::string& options = "--headless") const {
    write(name, script);
    return command("--script " + name + " " + options + " --size " + kWindowSize + " " + files);
  }

  /// The view region of the screenshot `name`.
  gc::Image view(const std::string& name) const {
    const gc::Image shot = gc::readImageFile(path(name));
    REQUIRE(shot.width == 960);
    REQUIRE(shot.height == 600);
    return gc::test::crop(shot, kView);
  }
};

/// Whether two view pictures are the same by the golden rule.
bool samePicture(const gc::Image& a, const gc::Image& b) {
  return gc::test::sameByGoldenRule(gc::test::compareImages(a, b, gc::test::kGoldenTolerance));
}

/// Whether two view pictures clearly differ: more than 1% of the pixels beyond the tolerance (five
/// times the share the golden rule allows).
bool clearlyDifferent(const gc::Image& a, const gc::Image& b) {
  return gc::test::compareImages(a, b, gc::test::kGoldenTolerance).differingFraction() > 0.01;
}

/// Compares a view picture with tests/golden/editor-NAME.png by the golden rule; on failure writes
/// editor-NAME-actual.png and -diff.png to golden-failures/ in the build folder. With
/// GREENCAGE_UPDATE_GOLDEN set the golden is rewritten instead.
void checkGolden(const std::string& name, const gc::Image& actual) {
  const fs::path golden = fs::path(GREENCAGE_GOLDEN_DIR) / ("editor-" + name + ".png");
  if (std::getenv("GREENCAGE_UPDATE_GOLDEN")) {
    gc::writePngFile(golden.string(), actual);
    WARN("rewrote " << golden.string());
    return;
  }
  INFO("golden " << golden.string());
  REQUIRE(fs::exists(golden));
  const gc::Image expected = gc::readImageFile(golden.string());
  REQUIRE(expected.width == actual.width);
  REQUIRE(expected.height == actual.height);
  const gc::test::ImageDifference d =
      gc::test::compareImages(expected, actual, gc::test::kGoldenTolerance);
  const bool ok = gc::test::sameByGoldenRule(d);
  const fs::path failDir = GREENCAGE_GOLDEN_FAILURE_DIR;
  if (!ok) {
    fs::create_directories(failDir);
    gc::writePngFile((failDir / ("editor-" + name + "-actual.png")).string(), actual);
    gc::writePngFile((failDir / ("editor-" + name + "-diff.png")).string(), d.diff);
  }
  INFO(d.differing << " of " << d.pixels << " pixels differ by more than "
                   << gc::test::kGoldenTolerance << " (worst " << d.worst
                   << "); actual and diff in " << failDir.string());
  CHECK(ok);
}

/// A UV sphere of radius 0.3 around (0.5, 0.5, 0.5), inside the unit cube: `rings` latitude bands
/// of `segments` quads (two triangles each; fans at the poles), outward-facing.
struct Sphere {
  std::vector<glm::dvec3> positions;
  std::string obj;
};

Sphere makeSphere(int segments, int rings) {
  Sphere s;
  const double r = 0.3, pi = 3.14159265358979323846;
  s.positions.emplace_back(0.5, 0.5 + r, 0.5);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      s.positions.emplace_back(0.5 + r * std::sin(theta) * std::cos(phi), 0.5 + r * std::cos(theta),
                               0.5 + r * std::sin(theta) * std::sin(phi));
    }
  s.positions.emplace_back(0.5, 0.5 - r, 0.5);
  std::string& o = s.obj;
  o.reserve(s.positions.size() * 64);
  char line[96];
  for (const auto& p : s.positions) {
    std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
    o += line;
  }
  auto at = [segments](int ring, int j) {
    return 2 + (ring - 1) * segments + j % segments;
  };  // 1-based
  auto face = [&](int a, int b, int c) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", a, b, c);
    o += line;
  };
  const int south = int(s.positions.size());
  for (int j = 0; j < segments; ++j) face(1, at(1, j + 1), at(1, j));
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      face(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      face(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  for (int j = 0; j < segments; ++j) face(south, at(rings - 1, j), at(rings - 1, j + 1));
  return s;
}

/// The unit cube as an outward OBJ cage: vertex 8 (index 7) is (1, 1, 1); triangle 2 (zero-based)
/// is (0,0,1) (1,0,1) (1,1,1) of the face z = 1.
const char* kCubeCage =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
    "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
    "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";

/// A 3D scene: the small sphere in the cube cage, seen from straight in front (+z), Green only.
void writeSphereScene(const Workspace& w) {
  w.write("sphere.obj", makeSphere(24, 12).obj);
  w.write("cube.obj", kCubeCage);
  w.write("sphere.json",
          R"({"version": 1, "dim": 3, "model": "sphere.obj", "cage": "cube.obj", "view": "green",
              "camera": {"yaw": 0, "pitch": 0}})");
}

/// A new 8 x 8 checkerboard (256 x 256 world units), caged by four clicks around it, clockwise
/// on screen from the top-left; the last click on the first point closes the loop.
const char* kClickedCage =
    "menu \"File/New 2D scene from checkerboard\" 8x8\n"
    "click 110 35\n"
    "click 510 35\n"
    "click 510 435\n"
    "click 110 435\n"
    "click 110 35\n";
/// Where the four clicks were, in window pixels.
const glm::dvec2 kClicks[4] = {{110, 35}, {510, 35}, {510, 435}, {110, 435}};

/// The world point under window pixel `p` of a 2D single view (orthographic: camera.center at the
/// view's centre, camera.viewHeight world units from bottom to top, y up).
glm::dvec2 unproject2d(const gc::Camera& c, glm::dvec2 p) {
  const double perPixel = c.viewHeight / kSingleView.height;
  return c.center + glm::dvec2(p.x - (kSingleView.x + kSingleView.width / 2.0),
                               (kSingleView.y + kSingleView.height / 2.0) - p.y) *
                        perPixel;
}

/// Where world point `p` lands in the single view of a 3D orbit camera (docs/scene-format.md: the
/// eye at target + distance (cos p sin y, sin p, cos p cos y), y up, vertical field of view fov_y):
/// (x, y) window pixels and z the depth along the viewing direction.
glm::dvec3 project3d(const gc::Camera& c, const glm::dvec3& p) {
  const glm::dvec3 eye =
      c.target + c.distance * glm::dvec3(std::cos(c.pitch) * std::sin(c.yaw), std::sin(c.pitch),
                                         std::cos(c.pitch) * std::cos(c.yaw));
  const glm::dmat4 view = glm::lookAt(eye, c.target, glm::dvec3(0, 1, 0));
  const glm::dmat4 proj =
      glm::perspective(glm::radians(c.fovY), double(kSingleView.width) / kSingleView.height,
                       0.01 * c.distance, 100.0 * c.distance);
  glm::dvec4 q = proj * view * glm::dvec4(p, 1.0);
  q /= q.w;
  return {kSingleView.x + (q.x * 0.5 + 0.5) * kSingleView.width,
          kSingleView.y + (0.5 - q.y * 0.5) * kSingleView.height,
          glm::dot(p - eye, glm::normalize(c.target - eye))};
}

}  // namespace

TEST_CASE("a 2D cage clicked around a new checkerboard and a vertex dragged", "[ui][editor]") {
  Workspace w;
  const Run r = w.script("cage.txt", std::string(kClickedCage) +
                                         "screenshot rest.png\n"
                                         "drag 510 435 570 300\n"
                                         "screenshot dragged.png\n"
                                         "menu \"File/Save scene as\" saved.json\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("closed the cage (4 vertices)"));

  const gc::Scene saved = gc::loadScene(w.path("saved.json"));
  REQUIRE(saved.dim == 2);
  REQUIRE(saved.restCage2.numVertices() == 4);
  REQUIRE(saved.deformedCage2.numVertices() == 4);
  const double perPixel = saved.camera.viewHeight / kSingleView.height;
  // The rest cage is where it was clicked (half a pixel: the view's centre pixel rounding).
  for (int k = 0; k < 4; ++k) {
    const glm::dvec2 expected = unproject2d(saved.camera, kClicks[k]);
    INFO("rest vertex " << k);
    CHECK(saved.restCage2.vertices[k].x == Approx(expected.x).margin(0.5 * perPixel));
    CHECK(saved.restCage2.vertices[k].y == Approx(expected.y).margin(0.5 * perPixel));
  }
  // Only the dragged vertex moved, by the drag: 60 pixels right, 135 up.
  for (int k : {0, 1, 3}) CHECK(saved.deformedCage2.vertices[k] == saved.restCage2.vertices[k]);
  const glm::dvec2 moved = saved.deformedCage2.vertices[2] - saved.restCage2.vertices[2];
  CHECK(moved.x == Approx(60 * perPixel).margin(0.5 * perPixel));
  CHECK(moved.y == Approx(135 * perPixel).margin(0.5 * perPixel));

  // The checkerboard follows the cage.
  const gc::Image rest = w.view("rest.png"), dragged = w.view("dragged.png");
  CHECK(clearlyDifferent(rest, dragged));
  checkGolden("2d-clicked-cage-dragged", dragged);
}

TEST_CASE("a 3D cage vertex selected and dragged", "[ui][editor]") {
  Workspace w;
  writeSphereScene(w);
  // Press on vertex 7 (where the editor draws it), drag it to (470, 90).
  const Run r = w.script("drag.txt",
                         "click-cage-vertex 7\n"
                         "mouse-down\n"
                         "mouse-move 480 80\n"
                         "mouse-move 470 90\n"
                         "mouse-up\n"
                         "screenshot dragged.png\n"
                         "menu \"File/Save scene as\" saved.json\n",
                         "sphere.json");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("Grab:"));

  const gc::Scene saved = gc::loadScene(w.path("saved.json"));
  REQUIRE(saved.dim == 3);
  REQUIRE(saved.deformedCage3.numVertices() == 8);
  for (int k = 0; k < 7; ++k) CHECK(saved.deformedCage3.vertices[k] == saved.restCage3.vertices[k]);
  const glm::dvec3 rest = saved.restCage3.vertices[7], moved = saved.deformedCage3.vertices[7];
  REQUIRE(rest == glm::dvec3(1, 1, 1));
  const glm::dvec3 from = project3d(saved.camera, rest), to = project3d(saved.camera, moved);
  // The vertex went under the mouse, in the plane through it facing the camera ...
  CHECK(to.x == Approx(470).margin(1.0));
  CHECK(to.y == Approx(90).margin(1.0));
  CHECK(to.z == Approx(from.z).margin(1e-6));
  // ... by the pixels the mouse moved times the world size of a pixel at that depth.
  const double perPixel =
      2.0 * from.z * std::tan(glm::radians(saved.camera.fovY) / 2.0) / kSingleView.height;
  const double pixels = glm::length(glm::dvec2(470, 90) - glm::dvec2(from));
  CHECK(pixels > 20.0);
  CHECK(glm::length(moved - rest) == Approx(pixels * perPixel).epsilon(0.03));

  checkGolden("3d-vertex-dragged", w.view("dragged.png"));
}

TEST_CASE("undo gives back the picture before a drag and redo the dragged one", "[ui][editor]") {
  Workspace w;
  const Run r = w.script("undo.txt",
                         "click-cage-vertex 2\n"
                         "screenshot before.png\n"
                         "mouse-down\n"
                         "mouse-move 230 170\n"
                         "mouse-move 220 160\n"
                         "mouse-up\n"
                         "screenshot dragged.png\n"
                         "key Z CTRL\n"
                         "screenshot undone.png\n"
                         "key Z CTRL SHIFT\n"
                         "screenshot redone.png\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("undone"));
  CHECK_THAT(r.err, Contains("redone"));
  const gc::Image before = w.view("before.png"), dragged = w.view("dragged.png");
  REQUIRE(clearlyDifferent(before, dragged));
  CHECK(samePicture(before, w.view("undone.png")));
  CHECK(samePicture(dragged, w.view("redone.png")));
}

TEST_CASE("keys 1 2 3 show Green then MVC then both side by side", "[ui][editor]") {
  Workspace w;
  const Run r = w.script("views.txt",
                         "key 1\n"
                         "screenshot green.png\n"
                         "key 2\n"
                         "screenshot mvc.png\n"
                         "key 3\n"
                         "screenshot side.png\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const gc::Image green = w.view("green.png"), mvc = w.view("mvc.png"), side = w.view("side.png");
  CHECK(clearlyDifferent(green, mvc));
  CHECK(clearlyDifferent(green, side));
  CHECK(clearlyDifferent(mvc, side));
  checkGolden("view-green", green);
  checkGolden("view-mvc", mvc);
  checkGolden("view-side-by-side", side);
}

TEST_CASE("an exit face marked with the E tool is saved in exit_faces", "[ui][editor]") {
  Workspace w;
  SECTION("2D: a clicked edge") {
    // The top edge of the clicked square, between the first two clicks.
    const Run r = w.script("exit.txt", std::string(kClickedCage) +
                                           "key E\n"
                                           "click 310 35\n"
                                           "menu \"File/Save scene as\" saved.json\n");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const gc::Scene saved = gc::loadScene(w.path("saved.json"));
    REQUIRE(saved.exitFaces.size() == 1);
    const int edge = saved.exitFaces[0];
    REQUIRE(edge >= 0);
    REQUIRE(std::size_t(edge) < saved.restCage2.numFaces());
    const auto& f = saved.restCage2.faces[std::size_t(edge)];
    CHECK(std::min(f[0], f[1]) == 0);
    CHECK(std::max(f[0], f[1]) == 1);
    CHECK_THAT(w.read("saved.json"), Contains("\"exit_faces\": [" + std::to_string(edge) + "]"));
  }
  SECTION("3D: a clicked triangle") {
    writeSphereScene(w);
    // Below the diagonal of the front face z = 1 (seen from +z): triangle 2.
    const Run r = w.script("exit.txt",
                           "key E\n"
                           "click 380 300\n"
                           "menu \"File/Save scene as\" saved.json\n",
                           "sphere.json");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("marked exit face 2"));
    const gc::Scene saved = gc::loadScene(w.path("saved.json"));
    CHECK(saved.exitFaces == std::vector<int>{2});
    CHECK_THAT(w.read("saved.json"), Contains("\"exit_faces\": [2]"));
  }
}

TEST_CASE("a saved scene reopened in a second run shows the same picture", "[ui][editor]") {
  // Both runs frame the deformed model the same way before the picture (Frame model once the
  // binds are done; a scene is framed at its first frame, before its bind): what is compared is
  // what the file holds, not the camera (the test below).
  Workspace w;
  const Run first = w.script("save.txt", std::string(kClickedCage) +
                                             "drag 510 435 570 300\n"
                                             "menu \"Edit/Select none\"\n"
                                             "screenshot settled.png\n"
                                             "menu \"View/Frame model\"\n"
                                             "screenshot first.png\n"
                                             "menu \"File/Save scene as\" saved.json\n");
  INFO(first.err);
  REQUIRE(first.status == 0);
  const Run second = w.script("reopen.txt",
                              "screenshot settled.png\n"
                              "menu \"View/Frame model\"\n"
                              "screenshot second.png\n",
                              "saved.json");
  INFO(second.err);
  REQUIRE(second.status == 0);
  CHECK_THAT(second.err, Contains("opened saved.json"));
  const gc::Image a = w.view("first.png"), b = w.view("second.png");
  CHECK(samePicture(a, b));
  // Not just the same framing of any picture: the checkerboard is still deformed.
  const Run fresh = w.script("fresh.txt", std::string(kClickedCage) +
                                              "menu \"Edit/Select none\"\n"
                                              "screenshot settled.png\n"
                                              "menu \"View/Frame model\"\n"
                                              "screenshot fresh.png\n");
  REQUIRE(fresh.status == 0);
  CHECK(clearlyDifferent(b, w.view("fresh.png")));
}

TEST_CASE("a reopened scene keeps the camera it was saved with", "[ui][editor]") {
  // The scene file stores the camera with "auto_frame": false, but the editor frames the model
  // again on opening: an orbited 3D view comes back at another distance, and a 2D view edited
  // after it was framed comes back framed around the edit.
  Workspace w;
  std::string script, files;
  SECTION("3D, orbited") {
    writeSphereScene(w);
    script = "drag 300 300 360 280 left ALT\n";
    files = "sphere.json";
  }
  SECTION("2D, a vertex dragged") {
    script = std::string(kClickedCage) + "drag 510 435 570 300\nmenu \"Edit/Select none\"\n";
  }
  const Run first = w.script(
      "edit.txt", script + "screenshot first.png\nmenu \"File/Save scene as\" saved.json\n", files);
  INFO(first.err);
  REQUIRE(first.status == 0);
  CHECK_THAT(w.read("saved.json"), Contains("\"auto_frame\": false"));
  const Run second = w.script("reopen.txt", "screenshot second.png\n", "saved.json");
  INFO(second.err);
  REQUIRE(second.status == 0);
  CHECK(samePicture(w.view("first.png"), w.view("second.png")));
}

TEST_CASE("a generated box cage exported to a file holds every model vertex", "[ui][editor]") {
  Workspace w;
  const Sphere sphere = makeSphere(24, 12);
  w.write("sphere.obj", sphere.obj);
  const Run r = w.script("box.txt",
                         "menu \"Cage/Generate box cage\" \"3x3x3 0.05\"\n"
                         "menu \"File/Export cage\" box.obj\n",
                         "sphere.obj");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("generated a box cage of 56 vertices and 108 triangles"));
  const gc::CageFile file = gc::readCageFile(w.path("box.obj"));
  REQUIRE(file.dim == 3);
  CHECK(file.vertices.size() == 56);    // 4^3 grid points less the 2^3 inner ones
  CHECK(file.triangles.size() == 108);  // 6 sides x 9 cells x 2
  gc::Cage3 cage;
  cage.vertices = file.vertices;
  cage.faces = file.triangles;
  std::size_t inside = 0;
  double worst = 0;
  for (const auto& p : sphere.positions) {
    const double wn = gc::windingNumber(cage, p);
    worst = std::max(worst, std::abs(wn - 1.0));
    inside += std::abs(wn - 1.0) < 1e-6 ? 1 : 0;
  }
  INFO("largest |winding number - 1|: " << worst);
  CHECK(inside == sphere.positions.size());
  // And the cage is no bigger than the margin allows: a point outside the unit cube is outside it.
  CHECK(std::abs(gc::windingNumber(cage, glm::dvec3(1.2, 0.5, 0.5))) < 1e-6);
}

TEST_CASE("a generated cage encloses the model, is undoable, and can be cancelled", "[ui][editor]") {
  Workspace w;
  const Sphere sphere = makeSphere(24, 12);
  w.write("sphere.obj", sphere.obj);
  SECTION("generated, exported, undone") {
    const Run r = w.script("generate.txt",
                           "menu \"Cage/Generate cage\" \"40\"\n"
                           "screenshot generated.png\n"
                           "menu \"File/Export cage\" cage.obj\n"
                           "menu \"Edit/Undo\"\n",
                           "sphere.obj");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("generating a cage of about 40 vertices"));
    CHECK_THAT(r.err, Contains("generated a cage: "));
    CHECK_THAT(r.err, Contains("encloses the model"));
    CHECK_THAT(r.err, Contains("undone: generated a cage"));
    const gc::CageFile file = gc::readCageFile(w.path("cage.obj"));
    REQUIRE(file.dim == 3);
    CHECK(file.vertices.size() <= 52);
    CHECK(file.vertices.size() >= 30);
    gc::Cage3 cage;
    cage.vertices = file.vertices;
    cage.faces = file.triangles;
    for (const auto& p : sphere.positions) CHECK(gc::windingNumber(cage, p) == Approx(1.0).margin(1e-9));
  }
  SECTION("cancelled at once: no cage") {
    const Run r = w.script("cancel.txt",
                           "menu \"Cage/Generate cage\" \"2000\"\n"
                           "menu \"Cage/Cancel cage generation\"\n"
                           "screenshot cancelled.png\n",
                           "sphere.obj");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("cage generation cancelled"));
    CHECK_THAT(r.err, !Contains("generated a cage"));
  }
  SECTION("2D: around a picture's opaque shape") {
    gc::Image picture(120, 80);  // transparent, with an opaque disc of radius 25 at (60, 40)
    for (int y = 0; y < picture.height; ++y)
      for (int x = 0; x < picture.width; ++x)
        if ((x + 0.5 - 60) * (x + 0.5 - 60) + (y + 0.5 - 40) * (y + 0.5 - 40) < 25.0 * 25.0) {
          std::uint8_t* p = picture.pixel(x, y);
          p[0] = 200, p[1] = 40, p[2] = 40, p[3] = 255;
        }
    gc::writePngFile(w.path("disc.png"), picture);
    const Run r = w.script("generate2d.txt",
                           "menu \"Cage/Generate cage\" \"16\"\n"
                           "screenshot generated.png\n"
                           "menu \"File/Export cage\" disc.cage2\n",
                           "disc.png");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("generated a cage: "));
    CHECK_THAT(r.err, Contains("in 1 loop (0 holes)"));
    const gc::CageFile file = gc::readCageFile(w.path("disc.cage2"));
    REQUIRE(file.dim == 2);
    CHECK(file.vertices.size() <= 16);
    CHECK(file.vertices.size() >= 8);
    gc::Cage2 cage;
    for (const glm::dvec3& v : file.vertices) cage.vertices.emplace_back(v.x, v.y);
    for (const auto& loop : file.loops)
      for (std::size_t k = 0; k < loop.size(); ++k) cage.faces.push_back({loop[k], loop[(k + 1) % loop.size()]});
    // The disc's centre and rim (world y up: row y at height - y) inside, the corners outside.
    CHECK(gc::windingNumber(cage, glm::dvec2(60, 40)) == Approx(1.0).margin(1e-9));
    CHECK(gc::windingNumber(cage, glm::dvec2(60, 80 - 14.6)) == Approx(1.0).margin(1e-9));
    CHECK(gc::windingNumber(cage, glm::dvec2(2, 2)) == Approx(0.0).margin(1e-9));
  }
  SECTION("a bad budget is refused with a message") {
    const Run r = w.script("bad.txt", "menu \"Cage/Generate cage\" \"3\"\n", "sphere.obj");
    CHECK(r.status == 0);  // a menu item's error is logged, as in the editor
    CHECK_THAT(r.err, Contains("a generated cage has 8 to 5000 vertices, not 3"));
    CHECK_THAT(r.err, !Contains("generating a cage"));
  }
}

TEST_CASE("a cancelled bind keeps the previous state, its binding still deforms, editing goes on",
          "[ui][editor]") {
  // One run on a model of about 100 000 vertices in an 8x8x8 box cage (768 faces), whose bind
  // takes a while on any machine (about 77 million point-face pairs, three times the work with
  // gradients), so the cancel, one frame after the bind starts, always finds it running (with a
  // 2x2x2 cage a fast machine finished the gradient bind first and "Cancel bind" was no longer
  // enabled): a box cage, a picture, distortion colours turned on (a new bind, with gradients;
  // "Bind now" in case it is too big to start by itself), cancelled at once, a picture, then a
  // vertex dragged and the deformed model exported. One test case, so that the run is made once.
  Workspace w;
  const Sphere model = makeSphere(400, 250);
  w.write("big.obj", model.obj);
  const Run run = w.script("cancel.txt",
                           "menu \"Cage/Generate box cage\" \"8x8x8 0.05\"\n"
                           "menu \"Cage/Bind now\"\n"
                           "screenshot before.png\n"
                           "menu \"View/Distortion colours\"\n"
                           "menu \"Cage/Bind now\"\n"
                           "menu \"Cage/Cancel bind\"\n"
                           "screenshot cancelled.png\n"
                           "click-cage-vertex 25\n"
                           "mouse-down\n"
                           "mouse-move 480 80\n"
                           "mouse-move 470 90\n"
                           "mouse-up\n"
                           "screenshot edited.png\n"
                           "menu \"File/Export deformed model as OBJ\" deformed.obj\n",
                           "big.obj");
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.err, Contains("opened big.obj (99602 vertices, 3D)"));
  CHECK_THAT(run.err, Contains("bound Green"));
  CHECK_THAT(run.err, Contains("binding cancelled"));
  CHECK(samePicture(w.view("before.png"), w.view("cancelled.png")));
  // Editing goes on: the drag was done, later commands ran.
  CHECK_THAT(run.err, Contains("Grab:"));
  CHECK(w.exists("edited.png"));
  // The cancel said "the previous binding is kept", but with distortion colours on, the kept
  // binding (without gradients) was once not used: a cage edit left the model where it was.
  REQUIRE(w.exists("deformed.obj"));
  const gc::ObjModel deformed = gc::readObjFile(w.path("deformed.obj"));
  REQUIRE(deformed.positions.size() == model.positions.size());
  double moved = 0;
  for (std::size_t i = 0; i < deformed.positions.size(); ++i)
    moved = std::max(moved, glm::length(deformed.positions[i] - model.positions[i]));
  CHECK(moved > 0.01);
}

TEST_CASE("a bad file shows an error and the editor goes on", "[ui][editor]") {
  Workspace w;
  w.write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 x\n");
  SECTION("dropped") {
    const Run r = w.script("drop.txt",
                           "screenshot before.png\n"
                           "drop bad.obj\n"
                           "wait 2\n"
                           "screenshot after.png\n");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("error: could not open"));
    CHECK_THAT(r.err, Contains("bad.obj:3"));
    CHECK(samePicture(w.view("before.png"), w.view("after.png")));
  }
  SECTION("on the command line: the demo opens instead") {
    const Run r = w.script("start.txt", "screenshot start.png\n", "bad.obj");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("error: could not open bad.obj"));
    CHECK_THAT(r.err, Contains("bad.obj:3"));
    CHECK_THAT(r.err, Contains("opened demo:l-checkerboard"));
    CHECK(w.exists("start.png"));
  }
}

TEST_CASE("a picture wider than the GL texture limit opens downscaled, with a warning in the log",
          "[ui][editor]") {
  Workspace w;
  gc::Image wide(16385, 512);  // llvmpipe's GL_MAX_TEXTURE_SIZE is 16384
  for (int y = 0; y < wide.height; ++y)
    for (int x = 0; x < wide.width; ++x) {
      std::uint8_t* p = wide.pixel(x, y);
      p[0] = x < wide.width / 2 ? 255 : 0;
      p[2] = x < wide.width / 2 ? 0 : 255;
      p[3] = 255;
    }
  gc::writePngFile(w.path("wide.png"), wide);
  const Run r = w.script("open.txt", "wait 2\nscreenshot open.png\n", "wide.png");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("opened wide.png"));
  CHECK_THAT(r.err, Contains("greencage: warning: the picture (16385 x 512 pixels) is larger than "
                             "this OpenGL's 16384-pixel texture limit"));
  // The picture shows (red left half, blue right half), not an empty view.
  const gc::Image view = w.view("open.png");
  int red = 0, blue = 0;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const std::uint8_t* p = view.pixel(x, y);
      red += p[0] > 200 && p[1] < 60 && p[2] < 60;
      blue += p[2] > 200 && p[0] < 60 && p[1] < 60;
    }
  CHECK(red > 50);
  CHECK(blue > 50);
}

TEST_CASE("menu items are found whatever the case and the articles and colour spelling",
          "[ui][editor]") {
  Workspace w;
  const Run r = w.script("menus.txt",
                         "menu \"file/new 2D scene from a checkerboard\" 4x4\n"
                         "menu \"View/Distortion Colors\"\n"
                         "menu \"File/Save screenshot...\" shot.png\n"
                         "menu \"File/Export deformed model\" model.glb\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("opened checkerboard:4x4"));
  CHECK(w.exists("shot.png"));
  // The format follows the extension (GLB starts with "glTF").
  CHECK(w.read("model.glb").substr(0, 4) == "glTF");
}

TEST_CASE("a failing script line exits with status 2 and its line number", "[ui][editor]") {
  Workspace w;
  SECTION("an unknown command") {
    const Run r = w.script("unknown.txt", "wait 1\n\nfrobnicate 3\nscreenshot never.png\n");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("unknown.txt:3:"));
    CHECK_THAT(r.err, Contains("frobnicate"));
    CHECK_FALSE(w.exists("never.png"));
  }
  SECTION("a cage vertex that does not exist") {
    const Run r = w.script("vertex.txt",
                           "screenshot first.png\nclick-cage-vertex 9999\nscreenshot never.png\n");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("vertex.txt:2:"));
    CHECK_THAT(r.err, Contains("9999"));
    CHECK(w.exists("first.png"));
    CHECK_FALSE(w.exists("never.png"));
  }
  SECTION("an unknown menu item") {
    const Run r = w.script("menu.txt", "menu \"File/Frobnicate\"\n");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("menu.txt:1:"));
    CHECK_THAT(r.err, Contains("File/Frobnicate"));
  }
}

TEST_CASE("quitting with unsaved changes asks: Escape cancels and D quits without saving",
          "[ui][editor]") {
  Workspace w;
  const Run r = w.script("quit.txt",
                         "click-cage-vertex 2\n"
                         "mouse-down\n"
                         "mouse-move 230 170\n"
                         "mouse-move 220 160\n"
                         "mouse-up\n"
                         "screenshot edited.png\n"
                         "menu \"File/Quit\"\n"
                         "screenshot asking.png\n"
                         "key ESCAPE\n"
                         "screenshot cancelled.png\n"
                         "menu \"File/Quit\"\n"
                         "key D\n"
                         "screenshot after-quit.png\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const gc::Image edited = w.view("edited.png");
  // The prompt is drawn over the view; Escape closes it and the editor goes on.
  CHECK(clearlyDifferent(edited, w.view("asking.png")));
  CHECK(samePicture(edited, w.view("cancelled.png")));
  // D quit at once: the script's last line did not run.
  CHECK_FALSE(w.exists("after-quit.png"));
  CHECK_FALSE(w.exists("saved.json"));
}

namespace {

/// Run 1 drags a cage vertex of the demo, exports the dragged cage, waits for an autosave (period
/// 1 s) and quits; run 2 recovers the autosave and saves it. Shared by the tests below (run once).
struct AutosaveRuns {
  Workspace w;
  Run first, second;
  std::string recovery = w.home + "/state/recovery";
  bool recoveryWritten = false;  ///< whether run 1 left recovery/autosave.json
  std::string recoveryCopy = w.path("recovery-after-run-1");  ///< the recovery folder after run 1
  AutosaveRuns() {
    // Frames, not seconds, are what a script waits: wait longer if the machine drew them in less
    // than the period.
    for (int frames = 100; frames <= 1600; frames *= 2) {
      first = w.script("edit.txt",
                       "click-cage-vertex 2\n"
                       "mouse-down\n"
                       "mouse-move 230 170\n"
                       "mouse-move 220 160\n"
                       "mouse-up\n"
                       "menu \"File/Export cage\" edited.cage2\n"
                       "wait " +
                           std::to_string(frames) +
                           "\n"
                           "quit\n",
                       "", "--headless --autosave-seconds 1");
      if (first.status != 0 || fs::exists(recovery + "/autosave.json")) break;
    }
    recoveryWritten = fs::exists(recovery + "/autosave.json");
    if (recoveryWritten) fs::copy(recovery, recoveryCopy, fs::copy_options::recursive);
    second = w.script("recover.txt",
                      "menu \"File/Recover autosave\"\n"
                      "menu \"File/Save scene as\" recovered.json\n");
  }
};

const AutosaveRuns& autosaveRuns() {
  static const AutosaveRuns result;
  return result;
}

}  // namespace

TEST_CASE("an autosave is offered at the next start and recovered", "[ui][editor]") {
  const AutosaveRuns& a = autosaveRuns();
  {
    INFO(a.first.err);
    REQUIRE(a.first.status == 0);
    CHECK_THAT(a.first.err, Contains("autosaved to"));
    REQUIRE(a.recoveryWritten);
  }
  // The recovery file holds the dragged cage.
  const gc::CageFile edited = gc::readCageFile(a.w.path("edited.cage2"));
  const gc::Scene autosaved = gc::loadScene(a.recoveryCopy + "/autosave.json");
  REQUIRE(autosaved.deformedCage2.numVertices() == edited.vertices.size());
  const gc::Scene demo = gc::loadScene("demo:l-checkerboard");
  CHECK(glm::length(edited.vertices[2] - glm::dvec3(demo.deformedCage2.vertices[2], 0.0)) > 1.0);
  for (std::size_t k = 0; k < edited.vertices.size(); ++k)
    CHECK(glm::length(glm::dvec3(autosaved.deformedCage2.vertices[k], 0.0) - edited.vertices[k]) <
          1e-9);

  INFO(a.second.err);
  REQUIRE(a.second.status == 0);
  CHECK_THAT(a.second.err, Contains("an autosave from"));
  CHECK_THAT(a.second.err, Contains("can be recovered"));
  CHECK_THAT(a.second.err, Contains("recovered the autosave"));
  CHECK_THAT(a.second.err, Contains("saved "));
  CHECK(a.w.exists("recovered.json"));
  // Saving the recovered scene is the end of the autosave.
  CHECK_FALSE(fs::exists(a.recovery + "/autosave.json"));
}

TEST_CASE("a scene saved after recovering the autosave opens with the edited cage",
          "[ui][editor]") {
  // Saving refers to the recovered parts in the recovery folder (relative paths), then removes
  // that folder: the saved scene names files that no longer exist.
  const AutosaveRuns& a = autosaveRuns();
  INFO(a.first.err << a.second.err);
  REQUIRE(a.second.status == 0);
  const gc::CageFile edited = gc::readCageFile(a.w.path("edited.cage2"));
  const gc::Scene saved = gc::loadScene(a.w.path("recovered.json"));
  REQUIRE(saved.deformedCage2.numVertices() == edited.vertices.size());
  for (std::size_t k = 0; k < edited.vertices.size(); ++k)
    CHECK(glm::length(glm::dvec3(saved.deformedCage2.vertices[k], 0.0) - edited.vertices[k]) <
          1e-9);
}

namespace {

/// Drags cage vertex 2 of the demo: an unsaved change.
const char* kDragVertex =
    "click-cage-vertex 2\n"
    "mouse-down\n"
    "mouse-move 230 170\n"
    "mouse-move 220 160\n"
    "mouse-up\n";

/// The end of a script that checks that something is unsaved: Ctrl+Q asks first (quitting at once
/// would end the script before asked.png), Escape cancels, and `quit` leaves any autosave.
const char* kQuitAsks =
    "key CTRL+Q\n"
    "screenshot asked.png\n"
    "key ESCAPE\n"
    "quit\n";

/// The lines a scripted run wrote to stderr that start with `prefix`.
std::vector<std::string> linesStarting(const std::string& err, const std::string& prefix) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < err.size()) {
    std::size_t end = err.find('\n', at);
    if (end == std::string::npos) end = err.size();
    const std::string line = err.substr(at, end - at);
    if (line.rfind(prefix, 0) == 0) lines.push_back(line.substr(prefix.size()));
    at = end + 1;
  }
  return lines;
}

/// The last window title a scripted run echoed ("greencage: title: ..."), "" when none.
std::string lastTitle(const std::string& err) {
  const std::vector<std::string> titles = linesStarting(err, "greencage: title: ");
  return titles.empty() ? "" : titles.back();
}

/// The log's last line (what the status bar shows), the echoed titles left out.
std::string lastLogLine(const std::string& err) {
  std::string last;
  for (const std::string& line : linesStarting(err, "greencage: "))
    if (line.rfind("title: ", 0) != 0) last = line;
  return last;
}

}  // namespace

TEST_CASE("a file that fails to open leaves the document with its unsaved state and autosave",
          "[ui][editor]") {
  // Edited (autosaved at once), then a replacement that fails after the unsaved-changes prompt
  // was answered D (Don't save): the edit is still unsaved, its autosave still there, and Ctrl+Q
  // still asks.
  Workspace w;
  const std::string bad = w.write("bad.obj", "this is a text file, not a mesh\n");
  w.write("bad.png", "not a picture either\n");
  const std::string autosave = w.home + "/state/recovery/autosave.json";
  std::string action, error = "error: could not open";
  SECTION("File > Open (Ctrl+O, the file chosen in the browser)") {
    action = "key CTRL+O\ntype bad.obj\nkey ENTER\nkey D\n";
  }
  SECTION("File > Open with the path") {
    action = "menu \"File/Open\" bad.obj\nkey D\n";
  }
  SECTION("File > Recent") {
    w.write("home/config/recent-files.txt", bad + "\n");
    action = "menu \"File/Recent/1\"\nkey D\n";
  }
  SECTION("File > New 3D scene from mesh") {
    action = "menu \"File/New 3D scene from mesh\" bad.obj\nkey D\n";
    error = "error: could not start a 3D scene from";
  }
  SECTION("File > New 2D scene from image") {
    action = "menu \"File/New 2D scene from image\" bad.png\nkey D\n";
    error = "error: could not start a 2D scene from";
  }
  SECTION("a dropped file") {
    action = "drop bad.obj\nkey D\n";
  }
  SECTION("a failed Save scene as") {
    w.write("a-file", "a file, not a folder\n");
    action = "menu \"File/Save scene as\" a-file/scene.json\n";
    error = "error: could not save";
  }
  const Run r = w.script("fail.txt",
                         std::string(kDragVertex) + "wait 2\nscreenshot edited.png\n" + action +
                             "wait 2\nscreenshot failed.png\n" + kQuitAsks,
                         "", "--headless --autosave-seconds 0.001");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("autosaved to"));
  CHECK_THAT(r.err, Contains(error));
  // The edited scene is still shown, still unsaved.
  CHECK(samePicture(w.view("edited.png"), w.view("failed.png")));
  CHECK(lastTitle(r.err) == "*demo:l-checkerboard - GreenCage");
  CHECK(fs::exists(autosave));
  CHECK(w.exists("asked.png"));
  CHECK_FALSE(w.exists("scene.json"));
}

TEST_CASE("an autosave that fails to recover leaves the document and the autosave",
          "[ui][editor]") {
  Workspace w;
  const std::string autosave = w.home + "/state/recovery/autosave.json";
  // Run 1 leaves an autosave; it is then damaged.
  const Run first = w.script("edit.txt", std::string(kDragVertex) + "wait 3\nquit\n", "",
                             "--headless --autosave-seconds 0.001");
  INFO(first.err);
  REQUIRE(first.status == 0);
  REQUIRE(fs::exists(autosave));
  const std::string damaged = "{ this is not a scene";
  w.write("home/state/recovery/autosave.json", damaged);
  // Run 2 edits (wireframe on), answers D to recovering, and edits again: the edits stay unsaved,
  // and the autosave stays offered, so that autosaving does not write over it.
  const Run r = w.script("recover.txt",
                         "menu \"View/Wireframe\"\n"
                         "menu \"File/Recover autosave\"\n"
                         "key D\n"
                         "menu \"View/Wireframe\"\n"
                         "wait 3\n" +
                             std::string(kQuitAsks),
                         "", "--headless --autosave-seconds 0.001");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("error: could not recover the autosave"));
  CHECK(lastTitle(r.err) == "*demo:l-checkerboard - GreenCage");
  CHECK(w.exists("asked.png"));
  CHECK(w.read("home/state/recovery/autosave.json") == damaged);
  // Still offered: Discard autosave is enabled, and removes it.
  const Run third = w.script("discard.txt", "menu \"File/Discard autosave\"\nquit\n");
  INFO(third.err);
  REQUIRE(third.status == 0);
  CHECK_THAT(third.err, Contains("the autosave was discarded"));
  CHECK_FALSE(fs::exists(autosave));
}

TEST_CASE("a model with a cage that fails to load opens without the cage", "[ui][editor]") {
  Workspace w;
  w.write("sphere.obj", makeSphere(24, 12).obj);
  w.write("bad_cage.obj", "this is a text file, not a cage\n");
  SECTION("on the command line: the model opens, the cage's error is shown last") {
    const Run r = w.script("start.txt", "screenshot start.png\n", "sphere.obj bad_cage.obj");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("opened sphere.obj"));
    CHECK_THAT(r.err, !Contains("opened demo:"));
    CHECK_THAT(r.err, Contains("error: could not load the cage bad_cage.obj"));
    // The status bar shows the log's last line.
    CHECK_THAT(lastLogLine(r.err), Contains("error: could not load the cage bad_cage.obj"));
    CHECK(lastTitle(r.err) == "sphere.obj - GreenCage");
    // The model is drawn: the view is not the empty background of a scene without a model.
    CHECK(w.exists("start.png"));
  }
  SECTION("Cage > Open cage: the model stays") {
    const Run r = w.script("cage.txt", "menu \"Cage/Open cage\" bad_cage.obj\n", "sphere.obj");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("opened sphere.obj"));
    CHECK_THAT(r.err, Contains("error: could not load the cage"));
    CHECK(lastTitle(r.err) == "sphere.obj - GreenCage");
  }
}

TEST_CASE("without a display the editor says to use greencage render", "[ui][editor]") {
  Workspace w;
  const std::string noDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";
  const Run plain = w.command("", noDisplay);
  CHECK(plain.status == 3);
  CHECK_THAT(plain.err, Contains("greencage render"));
  w.write("s.txt", "screenshot never.png\n");
  const Run scripted = w.command("--script s.txt", noDisplay);
  CHECK(scripted.status == 3);
  CHECK_THAT(scripted.err, Contains("greencage render"));
  CHECK_FALSE(w.exists("never.png"));
}

/// A 3D scene: a small tetrahedron in the cube cage (kCubeCage), seen from the default camera
/// (every cage vertex but 0 in view); `cage` replaces the cube.
void writeCubeCageScene(const Workspace& w, const char* cage = kCubeCage) {
  w.write("tet.obj",
          "v 0.4 0.4 0.4\nv 0.6 0.4 0.4\nv 0.4 0.6 0.4\nv 0.4 0.4 0.6\n"
          "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  w.write("cube.obj", cage);
  w.write("cube.json", R"({"version": 1, "dim": 3, "model": "tet.obj", "cage": "cube.obj",
                           "view": "green"})");
}

/// Whether `cage` has an edge from a to b.
bool hasEdge(const gc::Cage3& cage, int a, int b) {
  for (const auto& f : cage.faces)
    for (int k = 0; k < 3; ++k)
      if ((f[k] == a && f[(k + 1) % 3] == b) || (f[k] == b && f[(k + 1) % 3] == a)) return true;
  return false;
}

TEST_CASE("3D cage edits from the Cage menu on the selection, each undone",
          "[ui][editor][cage-edits-3d]") {
  Workspace w;
  writeCubeCageScene(w);
  const std::string edge = "click-cage-vertex 4\nclick-cage-vertex 7 SHIFT\n";
  const Run r = w.script("edits.txt",
                         edge +
                             "menu \"Cage/Split edge\"\n"
                             "menu \"File/Save scene as\" split-edge.json\n"
                             "key Z CTRL\n" +
                             edge +
                             "menu \"Cage/Flip edge\"\n"
                             "menu \"File/Save scene as\" flipped.json\n"
                             "key Z CTRL\n" +
                             edge +
                             "menu \"Cage/Collapse edge\"\n"
                             "menu \"File/Save scene as\" collapsed.json\n"
                             "key Z CTRL\n"
                             "click-cage-vertex 4\n"
                             "click-cage-vertex 5 SHIFT\n"
                             "click-cage-vertex 7 SHIFT\n"
                             "menu \"Cage/Split face\"\n"
                             "menu \"File/Save scene as\" split-face.json\n"
                             "key Z CTRL\n"
                             "click-cage-vertex 5\n"
                             "menu \"Cage/Delete vertex\"\n"
                             "menu \"File/Save scene as\" deleted.json\n"
                             "key Z CTRL\n"
                             "click-cage-vertex 5\n"
                             "key X\n"
                             "menu \"File/Save scene as\" deleted-by-x.json\n"
                             "key Z CTRL\n"
                             "menu \"File/Save scene as\" undone.json\n",
                         "cube.json");
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* line :
       {"split edge 4-7 (new vertex 8)", "undone: split edge 4-7", "flipped edge 4-7 to 6-5",
        "undone: flipped edge", "collapsed edge 4-7 into vertex 4", "split face 2 (new vertex 8)",
        "deleted vertex 5 (its hole filled with 2 faces)", "undone: deleted vertex 5"})
    CHECK_THAT(r.err, Contains(line));
  // Each edit of the rest cage is bound again before the next one.
  const std::size_t split = r.err.find("split edge 4-7"), undone = r.err.find("undone: split");
  CHECK(r.err.find("bound Green", split) < undone);

  const gc::Scene original = gc::loadScene(w.path("cube.json"));
  const gc::Scene splitEdge = gc::loadScene(w.path("split-edge.json"));
  REQUIRE(splitEdge.restCage3.numVertices() == 9);
  CHECK(splitEdge.restCage3.numFaces() == 14);
  CHECK(splitEdge.restCage3.vertices[8] == glm::dvec3(0.5, 0.5, 1.0));
  CHECK(splitEdge.deformedCage3.numVertices() == 9);
  const gc::Scene flipped = gc::loadScene(w.path("flipped.json"));
  CHECK(hasEdge(flipped.restCage3, 5, 6));
  CHECK_FALSE(hasEdge(flipped.restCage3, 4, 7));
  const gc::Scene collapsed = gc::loadScene(w.path("collapsed.json"));
  CHECK(collapsed.restCage3.numVertices() == 7);
  CHECK(collapsed.restCage3.numFaces() == 10);
  CHECK(collapsed.restCage3.vertices[4] == glm::dvec3(0.5, 0.5, 1.0));
  const gc::Scene splitFace = gc::loadScene(w.path("split-face.json"));
  REQUIRE(splitFace.restCage3.numVertices() == 9);
  CHECK(splitFace.restCage3.vertices[8].x == Approx(2.0 / 3.0));
  CHECK(splitFace.restCage3.vertices[8].z == Approx(1.0));
  for (const char* name : {"deleted.json", "deleted-by-x.json"}) {
    const gc::Scene deleted = gc::loadScene(w.path(name));
    CHECK(deleted.restCage3.numVertices() == 7);
    CHECK(deleted.restCage3.numFaces() == 10);
  }
  const gc::Scene undoneAll = gc::loadScene(w.path("undone.json"));
  CHECK(undoneAll.restCage3.vertices == original.restCage3.vertices);
  CHECK(undoneAll.restCage3.faces == original.restCage3.faces);
}

TEST_CASE("3D cage edits: the deformed cage follows, and refusals are messages",
          "[ui][editor][cage-edits-3d]") {
  Workspace w;
  writeCubeCageScene(w);
  const Run r = w.script("mapped.txt",
                         // Pose the cage: vertex 7 half a unit along x.
                         "click-cage-vertex 7\n"
                         "key G\nkey X\ntype 0.5\nkey ENTER\n"
                         "click-cage-vertex 4\nclick-cage-vertex 7 SHIFT\n"
                         "menu \"Cage/Split edge\"\n"
                         "menu \"File/Save scene as\" mapped.json\n"
                         // Not an edge; one vertex for an edge; a split face's corner pinching.
                         "click-cage-vertex 4\nclick-cage-vertex 3 SHIFT\n"
                         "menu \"Cage/Flip edge\"\n"
                         "click-cage-vertex 5\n"
                         "menu \"Cage/Collapse edge\"\n"
                         "click-cage-vertex 1\nclick-cage-vertex 3 SHIFT\n"
                         "click-cage-vertex 7 SHIFT\n"
                         "menu \"Cage/Split face\"\n"
                         "click-cage-vertex 1\nclick-cage-vertex 3 SHIFT\n"
                         "menu \"Cage/Collapse edge\"\n"
                         "menu \"File/Save scene as\" refused.json\n",
                         "cube.json");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const gc::Scene mapped = gc::loadScene(w.path("mapped.json"));
  REQUIRE(mapped.restCage3.numVertices() == 9);
  REQUIRE(mapped.deformedCage3.numVertices() == 9);
  CHECK(mapped.restCage3.vertices[8] == glm::dvec3(0.5, 0.5, 1.0));
  // The midpoint of the deformed edge from (0, 0, 1) to (1.5, 1, 1).
  CHECK(glm::length(mapped.deformedCage3.vertices[8] - glm::dvec3(0.75, 0.5, 1.0)) < 1e-12);
  CHECK_THAT(r.err, Contains("Cage > Flip edge: select the two vertices of a cage edge (2 "
                             "selected, not joined by an edge)"));
  CHECK_THAT(r.err, Contains("Cage > Collapse edge: select the two vertices of a cage edge (1 "
                             "selected)"));
  CHECK_THAT(r.err, Contains("Cage > Collapse edge: edge 1-3 cannot be collapsed: its ends share "
                             "the neighbour 7"));
  // The refused collapse left the split face as it was.
  const gc::Scene refused = gc::loadScene(w.path("refused.json"));
  CHECK(refused.restCage3.numVertices() == 10);
  CHECK(refused.restCage3.numFaces() == 16);
}

/// The cube cage with its corner (1, 1, 1) pushed through the bottom to (0.3, 0.4, -0.5).
const char* kFoldedCubeCage =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 0.3 0.4 -0.5\n"
    "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
    "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";

/// The pixels of the view drawn in the intersection colour (magenta: red and blue well above
/// green).
int magentaPixels(const gc::Image& view) {
  int n = 0;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const std::uint8_t* p = view.pixel(x, y);
      if (p[0] > 150 && p[2] > 130 && p[1] < 90) ++n;
    }
  return n;
}

TEST_CASE("a self-intersecting cage is warned about and highlighted while it is dragged",
          "[ui][editor][self-intersections]") {
  Workspace w;
  writeCubeCageScene(w, kFoldedCubeCage);
  // Deform mode: vertex 7 moved back to (1, 1, 1) unfolds the deformed cage; the rest cage
  // (Tab) still folds.
  const Run r = w.script("folded.txt",
                         "screenshot folded.png\n"
                         "click-cage-vertex 7\n"
                         "key G\nkey X\ntype 0.7\nkey ENTER\n"
                         "key G\nkey Y\ntype 0.6\nkey ENTER\n"
                         "key G\nkey Z\ntype 1.5\nkey ENTER\n"
                         "screenshot unfolded.png\n"
                         "key TAB\n"
                         "screenshot rest.png\n"
                         "menu \"View/Cage intersections\"\n"
                         "screenshot hidden.png\n",
                         "cube.json");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("cube.obj: faces 0 and 2 intersect (5 intersecting pairs): the cage "
                             "intersects or touches itself"));
  const int folded = magentaPixels(w.view("folded.png"));
  CHECK(folded > 200);
  CHECK(magentaPixels(w.view("unfolded.png")) < 10);
  CHECK(magentaPixels(w.view("rest.png")) > 200);
  CHECK(magentaPixels(w.view("hidden.png")) < 10);
}

TEST_CASE("a script in a real window draws what the headless run draws", "[ui][editor][.xvfb]") {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    WARN("skipped: no DISPLAY (ctest runs this test under xvfb-run)");
    return;
  }
  const std::string script =
      "click-cage-vertex 2\n"
      "mouse-down\n"
      "mouse-move 230 170\n"
      "mouse-move 220 160\n"
      "mouse-up\n"
      "screenshot shot.png\n";
  Workspace windowed, headless;
  const Run a = windowed.script("s.txt", script, "", "");
  INFO(a.err);
  REQUIRE(a.status == 0);
  const Run b = headless.script("s.txt", script);
  INFO(b.err);
  REQUIRE(b.status == 0);
  const gc::test::ImageDifference d = gc::test::compareImages(
      windowed.view("shot.png"), headless.view("shot.png"), gc::test::kGoldenTolerance);
  INFO(d.differing << " pixels differ by more than " << gc::test::kGoldenTolerance << ", worst "
                   << d.worst);
  CHECK(gc::test::sameByGoldenRule(d));
}

TEST_CASE("a picture with a cage from elsewhere: clipped, fitted and flipped onto the picture",
          "[ui][editor][clip]") {
  Workspace w;
  // A white picture with a black L (rows pointing down: the foot along the bottom rows).
  gc::Image picture(100, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      std::uint8_t* p = picture.pixel(x, y);
      const bool ink = x >= 10 && x < 90 && y >= 10 && y < 90 && (x < 40 || y >= 60);
      p[0] = p[1] = p[2] = ink ? 0 : 255;
      p[3] = 255;
    }
  gc::writePngFile(w.path("l.png"), picture);
  // The L's cage in picture rows (y down), and the same cage in units of about 1.
  w.write("rows.cage2", "10 90\n90 90\n90 60\n40 60\n40 10\n10 10\n");
  w.write("unit.cage2", "-0.4 -0.4\n0.4 -0.4\n0.4 -0.1\n-0.1 -0.1\n-0.1 0.4\n-0.4 0.4\n");

  const Run flip = w.script("flip.txt",
                            "wait 2\n"
                            "menu \"Cage/Flip cage vertically\"\n"
                            "wait 2\n"
                            "menu \"File/Save scene as\" flipped.json\n",
                            "l.png rows.cage2");
  INFO(flip.err);
  REQUIRE(flip.status == 0);
  CHECK_THAT(flip.err, Contains("better mirrored top to bottom"));
  CHECK_THAT(flip.err, Contains("flipped the cage vertically"));
  const gc::Scene flipped = gc::loadScene(w.path("flipped.json"));
  CHECK(flipped.model.clippedToCage);
  // Mirrored about the picture's middle (y -> 100 - y): the L's foot now along world y 10..40.
  for (const glm::dvec2& v : flipped.restCage2.vertices) {
    CHECK((v.y == Approx(10.0) || v.y == Approx(40.0) || v.y == Approx(90.0)));
    CHECK(v.x >= 10.0 - 1e-9);
  }

  const Run fit = w.script("fit.txt",
                           "wait 2\n"
                           "menu \"Cage/Fit cage to picture\"\n"
                           "wait 2\n"
                           "menu \"File/Save scene as\" fitted.json\n",
                           "l.png unit.cage2");
  INFO(fit.err);
  REQUIRE(fit.status == 0);
  CHECK_THAT(fit.err, Contains("the cage lies mostly outside the picture"));
  CHECK_THAT(fit.err, Contains("fitted the cage to the picture"));
  const gc::Scene fitted = gc::loadScene(w.path("fitted.json"));
  glm::dvec2 lo(1e9), hi(-1e9);
  for (const glm::dvec2& v : fitted.restCage2.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  CHECK(lo.x == Approx(2.5));
  CHECK(lo.y == Approx(2.5));
  CHECK(hi.x == Approx(97.5));
  CHECK(hi.y == Approx(97.5));
  CHECK(fitted.model.clippedToCage);  // and the picture follows the fitted cage
}

TEST_CASE("a picture fitted to a cage in small units: the cage keeps its coordinates, undo restores",
          "[ui][editor][clip]") {
  Workspace w;
  // A 100 x 50 white picture with a black band, and an L cage of about +-0.5 units: the cage's
  // width takes 95% of the picture's, so the picture is placed at 1/95 unit a pixel, centred.
  gc::Image picture(100, 50);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 100; ++x) {
      std::uint8_t* p = picture.pixel(x, y);
      p[0] = p[1] = p[2] = x >= 10 && x < 90 && y >= 20 && y < 35 ? 0 : 255;
      p[3] = 255;
    }
  gc::writePngFile(w.path("band.png"), picture);
  w.write("small.cage2", "-0.5 -0.2\n0.5 -0.2\n0.5 0\n0 0\n0 0.2\n-0.5 0.2\n");
  const std::vector<glm::dvec2> cage = {{-0.5, -0.2}, {0.5, -0.2}, {0.5, 0.0},
                                        {0.0, 0.0},   {0.0, 0.2},  {-0.5, 0.2}};
  const Run fit = w.script("fit.txt",
                           "wait 2\n"
                           "menu \"Cage/Fit picture to cage\"\n"
                           "wait 2\n"
                           "menu \"File/Save scene as\" fitted.json\n"
                           "screenshot fitted.png\n"
                           "menu \"Edit/Undo\"\n"
                           "wait 2\n"
                           "menu \"File/Save scene as\" undone.json\n"
                           "screenshot undone.png\n"
                           "menu \"Edit/Redo\"\n"
                           "wait 2\n"
                           "menu \"File/Save scene as\" redone.json\n",
                           "band.png small.cage2");
  INFO(fit.err);
  REQUIRE(fit.status == 0);
  CHECK_THAT(fit.err, Contains("the cage lies mostly outside the picture"));
  CHECK_THAT(fit.err, Contains("Cage > Fit picture to cage puts the picture under the cage"));
  CHECK_THAT(fit.err, Contains("fitted the picture to the cage"));
  CHECK_THAT(fit.err, Contains("undone: fitted the picture to the cage"));

  const gc::Scene fitted = gc::loadScene(w.path("fitted.json"));
  CHECK(fitted.restCage2.vertices == cage);  // the cage's own coordinates, bit for bit
  CHECK(fitted.deformedCage2.vertices == cage);
  CHECK(fitted.model.placement.scale == Approx(1.0 / 95.0));
  CHECK(fitted.model.placement.offset.x == Approx(-50.0 / 95.0));
  CHECK(fitted.model.placement.offset.y == Approx(-25.0 / 95.0));
  // The model is the picture inside the cage: it covers the L, in the cage's units.
  CHECK(fitted.model.clippedToCage);
  CHECK(gc::test::modelArea(fitted.model) == Approx(1.0 * 0.2 + 0.5 * 0.2).epsilon(1e-9));
  for (const auto& t : fitted.model.triangles) {
    const glm::dvec3 c = (fitted.model.positions[std::size_t(t[0])] +
                          fitted.model.positions[std::size_t(t[1])] +
                          fitted.model.positions[std::size_t(t[2])]) /
                         3.0;
    CHECK(gc::windingNumber(fitted.restCage2, glm::dvec2(c)) == Approx(1.0).margin(1e-9));
  }
  // Undone, the picture is back at its pixels and the cage as it was.
  const gc::Scene undone = gc::loadScene(w.path("undone.json"));
  CHECK(undone.model.placement.isIdentity());
  CHECK(undone.restCage2.vertices == cage);
  for (const glm::dvec3& p : undone.model.positions) {
    CHECK(p.x >= 0.0);
    CHECK(p.x <= 100.0);
    CHECK(p.y >= 0.0);
    CHECK(p.y <= 50.0);
  }
  CHECK(clearlyDifferent(w.view("fitted.png"), w.view("undone.png")));
  const gc::Scene redone = gc::loadScene(w.path("redone.json"));
  CHECK(redone.model.placement == fitted.model.placement);
  CHECK(redone.model.positions == fitted.model.positions);

  // Fitting the cage to the placed picture leaves it where it is; the flip mirrors it about the
  // placed picture's middle (y = 0 here).
  const Run more = w.script("more.txt",
                            "wait 2\n"
                            "menu \"Cage/Fit cage to picture\"\n"
                            "wait 2\n"
                            "menu \"File/Save scene as\" refit.json\n"
                            "menu \"Cage/Flip cage vertically\"\n"
                            "wait 2\n"
                            "menu \"File/Save scene as\" flipped.json\n",
                            "fitted.json");
  INFO(more.err);
  REQUIRE(more.status == 0);
  const gc::Scene refit = gc::loadScene(w.path("refit.json"));
  const gc::Scene flipped = gc::loadScene(w.path("flipped.json"));
  REQUIRE(refit.restCage2.vertices.size() == cage.size());
  REQUIRE(flipped.restCage2.vertices.size() == cage.size());
  for (std::size_t i = 0; i < cage.size(); ++i) {
    CHECK(refit.restCage2.vertices[i].x == Approx(cage[i].x).margin(1e-12));
    CHECK(refit.restCage2.vertices[i].y == Approx(cage[i].y).margin(1e-12));
    CHECK(flipped.restCage2.vertices[i].x == Approx(cage[i].x).margin(1e-12));
    CHECK(flipped.restCage2.vertices[i].y == Approx(-cage[i].y).margin(1e-12));
  }
  CHECK(flipped.model.placement == fitted.model.placement);
  CHECK(flipped.model.clippedToCage);
}

TEST_CASE("Tab after a click on a panel still switches the cage mode and keys stay shortcuts",
          "[ui][editor]") {
  Workspace w;
  const Run r = w.script("tab.txt",
                         "click 958 137\n"  // the auto-bind check box, on and off again
                         "wait 1\n"
                         "click 958 137\n"
                         "wait 1\n"
                         "key Tab\n"
                         "wait 1\n"
                         "key 2\n"
                         "wait 1\n"
                         "key Tab\n"
                         "wait 1\n"
                         "menu \"File/Save scene as\" after.json\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("editing the rest cage"));
  CHECK_THAT(r.err, Contains("deforming: moving cage vertices poses the model"));
  const gc::Scene s = gc::loadScene(w.path("after.json"));
  CHECK(s.view == std::vector<std::string>{"mvc"});
  CHECK(s.scaleBlend == 1.0);  // nothing was typed into the blend field
}

TEST_CASE("an error names the file once", "[ui][editor]") {
  Workspace w;
  w.write("broken.json", "{ not json");
  const Run r = w.script("open.txt", "menu \"File/Open\" broken.json\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("broken.json: not valid JSON"));
  const std::size_t first = r.err.find("broken.json");
  REQUIRE(first != std::string::npos);
  CHECK(r.err.find("broken.json", first + 1) == std::string::npos);  // named once
}

namespace {

gc::Image cropOf(const Workspace& w, const std::string& name, const PixelRect& rect) {
  return gc::test::crop(gc::readImageFile(w.path(name)), rect);
}

const PixelRect kMenuBar{0, 0, 960, 21};

}  // namespace

TEST_CASE("Escape closes an open menu, and the same press does nothing else", "[ui][editor]") {
  Workspace w;
  // Two points of a loop being clicked: Escape given to the view would drop them.
  const Run r = w.script("menu.txt",
                         "menu \"File/New 2D scene from checkerboard\" 8x8\n"
                         "click 110 35\n"
                         "click 510 35\n"
                         "screenshot before.png\n"
                         "click 20 10\n"  // File
                         "screenshot open.png\n"
                         "key ESCAPE\n"
                         "mouse-move 510 35\n"
                         "screenshot closed.png\n"
                         "click 510 435\n"
                         "click 110 435\n"
                         "click 110 35\n"
                         "menu \"File/Save scene as\" saved.json\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(clearlyDifferent(w.view("before.png"), w.view("open.png")));  // the menu is over the view
  CHECK(samePicture(w.view("before.png"), w.view("closed.png")));
  CHECK(samePicture(cropOf(w, "before.png", kMenuBar), cropOf(w, "closed.png", kMenuBar)));
  CHECK_THAT(r.err, !Contains("the loop was dropped"));
  CHECK_THAT(r.err, Contains("closed the cage (4 vertices)"));
  CHECK(gc::loadScene(w.path("saved.json")).restCage2.numVertices() == 4);
}

namespace {

/// The window parts of a 960x600 frame outside the file browser (centred, x in [193, 767),
/// y in [90, 510)) besides the menu bar: the side column's top beside the browser, the log's lines
/// at its left end (below its title, which loses its focus colour to the dialog) and the status
/// bar.
const PixelRect kColumnBesideDialog{780, 21, 180, 400};
const PixelRect kLogLeft{0, 472, 180, 106};
const PixelRect kStatusBar{0, 580, 960, 20};

}  // namespace

TEST_CASE("typing into a dialog's field leaves the menu bar, panels and log drawn as they were",
          "[ui][editor]") {
  Workspace w;
  std::string typing = "screenshot before.png\nmenu \"File/Save scene as\"\n";
  for (const char* c : {"s", "c", "e", "n", "e", "-", "2"})
    typing += std::string("type ") + c + "\nwait 2\n";
  const Run r = w.script("type.txt", typing + "screenshot typing.png\nkey ESCAPE\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(clearlyDifferent(w.view("before.png"), w.view("typing.png")));  // the browser is open
  for (const PixelRect& part : {kMenuBar, kColumnBesideDialog, kLogLeft, kStatusBar}) {
    INFO("x " << part.x << " y " << part.y << " " << part.width << "x" << part.height);
    CHECK(samePicture(cropOf(w, "before.png", part), cropOf(w, "typing.png", part)));
  }
}

TEST_CASE("F12 and File > Save screenshot save the window without the file browser",
          "[ui][editor]") {
  Workspace w;
  const Run r = w.script("shots.txt",
                         "key F12\n"
                         "type f12.png\n"
                         "key ENTER\n"
                         "wait 2\n"
                         "screenshot after-f12.png\n"
                         "click 20 10\n"   // File
                         "click 70 371\n"  // Save screenshot...
                         "wait 2\n"        // the browser appears, its name field focused
                         "type menu.png\n"
                         "key ENTER\n"
                         "wait 2\n"
                         "screenshot after-menu.png\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("saved a screenshot to " + w.path("f12.png")));
  CHECK_THAT(r.err, Contains("saved a screenshot to " + w.path("menu.png")));
  // The scene and the panels as they are without the browser (the log and the Stats times go on).
  const PixelRect deformerPanel{622, 21, 336, 160};
  const std::pair<std::string, std::string> shots[] = {{"f12.png", "after-f12.png"},
                                                       {"menu.png", "after-menu.png"}};
  for (const auto& [shot, reference] : shots) {
    INFO(shot);
    CHECK(samePicture(w.view(shot), w.view(reference)));
    CHECK(samePicture(cropOf(w, shot, kMenuBar), cropOf(w, reference, kMenuBar)));
    CHECK(samePicture(cropOf(w, shot, deformerPanel), cropOf(w, reference, deformerPanel)));
  }
}

namespace {

/// The pixels of `rect` in `image` for which `test(r, g, b)` holds: their count and centroid.
struct PixelSet {
  std::size_t count = 0;
  glm::dvec2 centroid{0.0};
};

PixelSet pixelsWhere(const gc::Image& image, const PixelRect& rect,
                     const std::function<bool(int, int, int)>& test) {
  PixelSet s;
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (!test(p[0], p[1], p[2])) continue;
      ++s.count;
      s.centroid += glm::dvec2(x, y);
    }
  if (s.count) s.centroid /= double(s.count);
  return s;
}

/// Selected cage vertices (palette::kSelectedVertex, 0.95 0.18 0.12); no distortion colour is red.
bool selectionRed(int r, int g, int b) {
  return r > 200 && g < 100 && b < 90;
}

/// The top of the distortion colour map (viridis yellow), which only the legend shows here.
bool legendYellow(int r, int g, int b) {
  return r > 200 && g > 190 && b < 90;
}

}  // namespace

TEST_CASE("distortion colours on and off leave the views and the legend where they are",
          "[ui][editor]") {
  Workspace w;
  // The selected cage vertices are drawn on top, in red, whatever colours the model has: where
  // they land says where the views are.
  const Run r = w.script("toggle.txt",
                         "key A\n"
                         "key 3\n"
                         "screenshot side-off.png\n"
                         "key D\n"
                         "screenshot side-on.png\n"
                         "key D\n"
                         "key 1\n"
                         "screenshot one-off.png\n"
                         "key D\n"
                         "screenshot one-on.png\n"
                         "key D\n"
                         "screenshot one-off-again.png\n");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const PixelRect leftHalf{kView.x, kView.y, kView.width / 2, kView.height};
  const PixelRect rightHalf{kView.x + kView.width / 2, kView.y, kView.width / 2, kView.height};
  auto sameVertices = [&](const std::string& a, const std::string& b, const PixelRect& part) {
    INFO(a << " and " << b << " at x " << part.x);
    const PixelSet pa = pixelsWhere(gc::readImageFile(w.path(a)), part, selectionRed);
    const PixelSet pb = pixelsWhere(gc::readImageFile(w.path(b)), part, selectionRed);
    REQUIRE(pa.count > 50);
    CHECK(double(pb.count) == Approx(double(pa.count)).epsilon(0.1));
    CHECK(pb.centroid.x == Approx(pa.centroid.x).margin(0.5));
    CHECK(pb.centroid.y == Approx(pa.centroid.y).margin(0.5));
  };
  sameVertices("side-off.png", "side-on.png", leftHalf);
  sameVertices("side-off.png", "side-on.png", rightHalf);
  sameVertices("one-off.png", "one-on.png", kView);
  sameVertices("one-off.png", "one-off-again.png", kView);
  // The legend shows with the colours only.
  for (const char* on : {"side-on.png", "one-on.png"})
    CHECK(pixelsWhere(gc::readImageFile(w.path(on)), kView, legendYellow).count > 20);
  for (const char* off : {"side-off.png", "one-off.png", "one-off-again.png"})
    CHECK(pixelsWhere(gc::readImageFile(w.path(off)), kView, legendYellow).count == 0);
}

namespace {

/// The editor's error colour (kErrorColour, 0.80 0.10 0.08), anti-aliased text included.
bool errorRed(int r, int g, int b) {
  return r > 150 && g < 90 && b < 90 && r > 2 * g;
}

}  // namespace

TEST_CASE("a command-line error stays on the view and in the status bar until dismissed",
          "[ui][editor]") {
  Workspace w;
  w.write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 x\n");
  const Run r = w.script("start.txt",
                         "screenshot start.png\n"
                         "key ESCAPE\n"
                         "screenshot dismissed.png\n",
                         "bad.obj");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("error: could not open bad.obj"));
  // Routine messages came after it (the demo's binds) ...
  CHECK_THAT(lastLogLine(r.err), Contains("bound"));
  const Run plain = w.script("plain.txt", "screenshot plain.png\n");
  REQUIRE(plain.status == 0);
  const gc::Image start = gc::readImageFile(w.path("start.png"));
  const gc::Image dismissed = gc::readImageFile(w.path("dismissed.png"));
  // ... but the status bar still shows the error, in red, and a banner in the view's bottom-right
  // quarter says it too.
  CHECK(pixelsWhere(start, kStatusBar, errorRed).count > 40);
  const PixelRect bottomRight{kView.x + kView.width / 2, kView.y + kView.height / 2,
                              kView.width / 2, kView.height / 2};
  CHECK(pixelsWhere(start, bottomRight, errorRed).count > 40);
  CHECK(clearlyDifferent(w.view("start.png"), w.view("plain.png")));
  // Escape dismissed both: the view and the status bar as after a start without an error.
  CHECK(pixelsWhere(dismissed, kStatusBar, errorRed).count == 0);
  CHECK(pixelsWhere(dismissed, bottomRight, errorRed).count == 0);
  CHECK(samePicture(w.view("dismissed.png"), w.view("plain.png")));

  // A newer error is not hidden behind it: the status bar shows that one (the banner stays).
  const Run newer = w.script("newer.txt",
                             "screenshot start.png\n"
                             "menu \"File/Open\" missing.obj\n"
                             "screenshot newer.png\n",
                             "bad.obj");
  INFO(newer.err);
  REQUIRE(newer.status == 0);
  CHECK_THAT(lastLogLine(newer.err), Contains("error: could not open"));
  const gc::Image later = gc::readImageFile(w.path("newer.png"));
  CHECK(pixelsWhere(later, kStatusBar, errorRed).count > 40);
  CHECK(clearlyDifferent(cropOf(w, "start.png", kStatusBar), cropOf(w, "newer.png", kStatusBar)));
  CHECK(pixelsWhere(later, bottomRight, errorRed).count > 40);
}
