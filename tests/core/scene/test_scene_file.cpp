// Tests of scene files: loading every field, pictures and checkerboards as models (placed in the
// world by picture_placement), saving and reloading (demos and file scenes), and clear errors for
// bad scene files.
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/procedural_shapes.h"
#include "core/io/atomic_file.h"
#include "core/io/cage_io.h"
#include "core/io/gltf_io.h"
#include "core/io/image.h"
#include "core/scene/demo_scenes.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_view.h"
#include "core/util/errors.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::TempFolder;

namespace {

/// The message of the exception of type E that f throws ("<...>" when another or none).
template <class E, class F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<another exception: ") + e.what() + ">";
  }
  return "<no exception>";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

Cage3 cube(double h) { return makeBoxCage({-h, -h, -h}, {h, h, h}, {1, 1, 1}); }

/// A tetrahedron model with per-vertex colours.
const char* kColouredTetra =
    "v 0 0 0 1 0 0\nv 0.5 0 0 0 1 0\nv 0 0.5 0 0 0 1\nv 0 0 0.5 0.25 0.5 0.75\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

/// A folder with a 3D model, a cube cage, a deformed cube and a scene naming them.
struct ThreeDFiles {
  TempFolder dir{"scene"};
  std::string scene;
  ThreeDFiles() {
    dir.write("data/model.obj", kColouredTetra);
    writeCageFile(dir.file("data/cage.obj"), cube(1));
    Cage3 moved = cube(1);
    moved.vertices[0] += glm::dvec3(-0.5, 0, 0);
    writeCageFile(dir.file("data/moved.obj"), moved);
    scene = dir.write("scenes/s.json", R"({
      "version": 1, "dim": 3, "model": "../data/model.obj", "cage": "../data/cage.obj",
      "deformed_cage": "../data/moved.obj", "method": "mvc", "scale_blend": 0.5,
      "mesh_size": 0.03, "exit_faces": [1, 3], "view": "side-by-side", "distortion": true, "histogram": true,
      "show_cage": false, "show_rest_cage": true, "wireframe": true, "distortion_max": 20,
      "camera": {"auto_frame": false, "target": [1, 2, 3], "distance": 7, "yaw": 0.1, "pitch": -0.2,
                 "fov_y": 50, "center": [4, 5], "view_height": 6}})");
  }
};

/// Writes a scene with `fields` (JSON object members) into `dir` next to a cube cage and a model.
std::string sceneWith(const TempFolder& dir, const std::string& fields, const std::string& name = "bad.json") {
  if (!fs::exists(dir.file("cage.obj"))) {
    writeCageFile(dir.file("cage.obj"), cube(1));
    dir.write("model.obj", kColouredTetra);
  }
  return dir.write(name, "{" + fields + "}");
}

void checkSameScene(const Scene& a, const Scene& b) {
  CHECK(a.dim == b.dim);
  CHECK(a.restCage2.vertices == b.restCage2.vertices);
  CHECK(a.restCage2.faces == b.restCage2.faces);
  CHECK(a.deformedCage2.vertices == b.deformedCage2.vertices);
  CHECK(a.restCage3.vertices == b.restCage3.vertices);
  CHECK(a.restCage3.faces == b.restCage3.faces);
  CHECK(a.deformedCage3.vertices == b.deformedCage3.vertices);
  CHECK(a.deformedCage3.faces == b.deformedCage3.faces);
  CHECK(a.model.positions == b.model.positions);
  CHECK(a.model.triangles == b.model.triangles);
  CHECK(a.model.colours == b.model.colours);
  CHECK(a.model.texcoords == b.model.texcoords);
  CHECK(a.model.placement == b.model.placement);
  REQUIRE(bool(a.model.texture) == bool(b.model.texture));
  if (a.model.texture) {
    CHECK(a.model.texture->width == b.model.texture->width);
    CHECK(a.model.texture->height == b.model.texture->height);
    CHECK(a.model.texture->rgba == b.model.texture->rgba);
  }
  CHECK(a.method == b.method);
  CHECK(a.scaleBlend == b.scaleBlend);
  CHECK(a.exitFaces == b.exitFaces);
  CHECK(a.meshSize == b.meshSize);
  CHECK(a.view == b.view);
  CHECK(a.display.showCage == b.display.showCage);
  CHECK(a.display.showRestCage == b.display.showRestCage);
  CHECK(a.display.wireframe == b.display.wireframe);
  CHECK(a.display.distortion == b.display.distortion);
  CHECK(a.display.histogram == b.display.histogram);
  CHECK(a.display.distortionMax == b.display.distortionMax);
  CHECK(a.camera.autoFrame == b.camera.autoFrame);
  CHECK(a.camera.target == b.camera.target);
  CHECK(a.camera.distance == b.camera.distance);
  CHECK(a.camera.yaw == b.camera.yaw);
  CHECK(a.camera.pitch == b.camera.pitch);
  CHECK(a.camera.fovY == b.camera.fovY);
  CHECK(a.camera.center == b.camera.center);
  CHECK(a.camera.viewHeight == b.camera.viewHeight);
  REQUIRE(a.poses.size() == b.poses.size());
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    CHECK(a.poses[k].name == b.poses[k].name);
    CHECK(a.poses[k].cage2.vertices == b.poses[k].cage2.vertices);
    CHECK(a.poses[k].cage3.vertices == b.poses[k].cage3.vertices);
  }
}

}  // namespace

TEST_CASE("a 3D scene file gives its model, cages and every option", "[scene]") {
  ThreeDFiles files;
  const Scene s = loadScene(files.scene);
  CHECK(s.dim == 3);
  CHECK(s.name == files.scene);
  CHECK(s.model.positions.size() == 4);
  CHECK(s.model.triangles.size() == 4);
  REQUIRE(s.model.colours.size() == 4);
  CHECK(s.model.colours[3] == glm::vec3(0.25f, 0.5f, 0.75f));
  CHECK(s.restCage3.vertices == cube(1).vertices);
  CHECK(s.deformedCage3.vertices[0] == cube(1).vertices[0] + glm::dvec3(-0.5, 0, 0));
  CHECK(s.deformedCage3.faces == s.restCage3.faces);
  CHECK(s.method == "mvc");
  CHECK(s.scaleBlend == 0.5);
  CHECK(s.meshSize == 0.03);
  CHECK(s.exitFaces == std::vector<int>{1, 3});
  CHECK(s.view == sideBySideMethods());
  CHECK(s.display.distortion);
  CHECK(s.display.histogram);
  CHECK_FALSE(s.display.showCage);
  CHECK(s.display.showRestCage);
  CHECK(s.display.wireframe);
  CHECK(s.display.distortionMax == 20);
  CHECK_FALSE(s.camera.autoFrame);
  CHECK(s.camera.target == glm::dvec3(1, 2, 3));
  CHECK(s.camera.distance == 7);
  CHECK(s.camera.yaw == 0.1);
  CHECK(s.camera.pitch == -0.2);
  CHECK(s.camera.fovY == 50);
  CHECK(s.camera.center == glm::dvec2(4, 5));
  CHECK(s.camera.viewHeight == 6);
  CHECK(s.modelPath == "../data/model.obj");
  CHECK(s.cagePath == "../data/cage.obj");
  CHECK(s.deformedCagePath == "../data/moved.obj");
  CHECK(s.warnings.empty());
}

TEST_CASE("optional scene fields take their defaults", "[scene]") {
  TempFolder dir("scene");
  const Scene s = loadScene(sceneWith(dir, R"("version": 1, "dim": 3, "model": "model.obj", "cage": "cage.obj", "extra": 1)"));
  CHECK(s.deformedCage3.vertices == s.restCage3.vertices);  // the deformed cage defaults to the rest
  CHECK(s.deformedCage3.faces == s.restCage3.faces);
  CHECK(s.method == "green");
  CHECK(s.scaleBlend == 1.0);
  CHECK(s.exitFaces.empty());
  CHECK(s.view == std::vector<std::string>{"green"});
  CHECK(s.display.showCage);
  CHECK_FALSE(s.display.distortion);
  CHECK(s.camera.autoFrame);
  REQUIRE(s.warnings.size() == 1);  // the unknown field
  CHECK(contains(s.warnings[0], "unknown field 'extra'"));
}

TEST_CASE("an inward cage is re-oriented with a warning, its deformed pose too", "[scene]") {
  TempFolder dir("scene");
  Cage3 inward = cube(1);
  for (auto& f : inward.faces) std::swap(f[1], f[2]);
  writeCageFile(dir.file("inward.obj"), inward);
  Cage3 moved = inward;
  moved.vertices[2].z += 0.25;
  writeCageFile(dir.file("moved.obj"), moved);
  const std::string path = sceneWith(
      dir, R"("version": 1, "dim": 3, "model": "model.obj", "cage": "inward.obj", "deformed_cage": "moved.obj")");
  const Scene s = loadScene(path);
  CHECK(s.restCage3.faces == cube(1).faces);
  CHECK(s.deformedCage3.faces == cube(1).faces);
  CHECK(!s.warnings.empty());
  // Saved and reloaded, it stays the same.
  saveScene(s, dir.file("again.json"));
  checkSameScene(loadScene(dir.file("again.json")), s);
}

TEST_CASE("a picture model spans its pixels, y up, keeping the alpha", "[scene]") {
  TempFolder dir("scene");
  // 64 x 32: the left half opaque red with a blue top row, the right half fully transparent.
  Image picture(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      std::uint8_t* p = picture.pixel(x, y);
      p[0] = y == 0 ? 0 : 255;
      p[2] = y == 0 ? 255 : 0;
      p[3] = 255;
    }
  writePngFile(dir.file("picture.png"), picture);
  dir.write("square.cage2", "-1 -1\n65 -1\n65 33\n-1 33\n");
  const Scene s = loadScene(dir.write("p.json", R"({"version": 1, "dim": 2, "model": "picture.png", "cage": "square.cage2"})"));
  REQUIRE(s.model.texture);
  CHECK(s.model.texture->width == 64);
  CHECK(s.model.texture->height == 32);
  CHECK(s.model.texture->rgba == picture.rgba);
  REQUIRE(s.model.texcoords.size() == s.model.positions.size());
  // Cells of 1 pixel (1/64 of the larger side); the transparent half left out.
  CHECK(s.model.triangles.size() == std::size_t(2 * 32 * 32));
  CHECK(s.model.positions.size() == std::size_t(33 * 33));
  bool topLeft = false, bottomLeft = false;
  for (std::size_t i = 0; i < s.model.positions.size(); ++i) {
    const glm::dvec3 p = s.model.positions[i];
    CHECK(p.x <= 32);
    CHECK(p.z == 0);
    if (p.x == 0 && p.y == 32) {
      topLeft = true;  // the file's first row is at y = height: texcoord v = 0 (the top row)
      CHECK(s.model.texcoords[i] == glm::vec2(0, 0));
    }
    if (p.x == 0 && p.y == 0) {
      bottomLeft = true;
      CHECK(s.model.texcoords[i] == glm::vec2(0, 1));
    }
  }
  CHECK(topLeft);
  CHECK(bottomLeft);
  CHECK(s.restCage2.numFaces() == 4);
}

TEST_CASE("checkerboard:NxM is a procedural picture", "[scene]") {
  TempFolder dir("scene");
  dir.write("square.cage2", "-1 -1\n129 -1\n129 65\n-1 65\n");
  const Scene s = loadScene(dir.write("c.json", R"({"version": 1, "dim": 2, "model": "checkerboard:4x2", "cage": "square.cage2"})"));
  REQUIRE(s.model.texture);
  const Image& board = *s.model.texture;
  CHECK(board.width == 128);
  CHECK(board.height == 64);
  CHECK(board.pixel(0, 63)[0] < 128);   // the bottom-left square is dark
  CHECK(board.pixel(32, 63)[0] > 128);  // its right neighbour light
  CHECK(board.pixel(0, 31)[0] > 128);   // and the square above it light
  CHECK(board.pixel(0, 0)[3] == 255);
  CHECK(s.model.positions.size() == std::size_t(65 * 33));  // opaque: the whole 64 x 32 grid
  // Saved, it stays procedural.
  saveScene(s, dir.file("saved.json"));
  CHECK(contains(readFileBytes(dir.file("saved.json")), "\"checkerboard:4x2\""));
  for (const char* bad : {"checkerboard:0x3", "checkerboard:ax3", "checkerboard:3", "checkerboard:300x2"}) {
    INFO(bad);
    const std::string path =
        dir.write("bad.json", std::string(R"({"version": 1, "dim": 2, "cage": "square.cage2", "model": ")") + bad + "\"}");
    const std::string message = errorMessage<InvalidInput>([&] { loadScene(path); });
    CHECK(contains(message, path + ": model: "));
    CHECK(contains(message, "checkerboard:NxM"));
  }
}

TEST_CASE("mesh models: OBJ texture coordinates with a texture, glTF", "[scene]") {
  TempFolder dir("scene");
  dir.write("tri.obj", "v 0 0 0\nv 4 0 0\nv 0 4 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
  Image texture(2, 2);
  writePngFile(dir.file("tex.png"), texture);
  dir.write("square.cage2", "-1 -1\n5 -1\n5 5\n-1 5\n");
  const Scene s = loadScene(dir.write(
      "t.json", R"({"version": 1, "dim": 2, "model": "tri.obj", "texture": "tex.png", "cage": "square.cage2"})"));
  REQUIRE(s.model.texcoords.size() == 3);
  CHECK(s.model.texcoords[0] == glm::vec2(0, 1));  // OBJ's v runs up the image, ours down
  CHECK(s.model.texcoords[2] == glm::vec2(0, 0));
  REQUIRE(s.model.texture);
  CHECK(s.model.texture->width == 2);

  // Built in code (not a picture grid): saved as an OBJ plus a PNG texture, and back.
  Scene built = s;
  built.modelPath.clear();
  built.texturePath.clear();
  built.cagePath.clear();
  built.model.texcoords = {{0.25f, 0.5f}, {0.75f, 0.125f}, {0.5f, 0.875f}};
  built.model.colours = {{1, 0, 0}, {0, 1, 0}, {0.1f, 0.2f, 0.3f}};
  saveScene(built, dir.file("built.json"));
  CHECK(fs::exists(dir.file("built-model.obj")));
  CHECK(fs::exists(dir.file("built-texture.png")));
  CHECK(fs::exists(dir.file("built-cage.cage2")));
  checkSameScene(loadScene(dir.file("built.json")), built);

  // glTF.
  const std::vector<glm::dvec3> points = {{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}};
  const std::vector<std::array<int, 3>> triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  dir.write("tetra.gltf", encodePlainGltf(points, triangles, {}, false));
  writeCageFile(dir.file("cube.obj"), cube(1));
  const Scene g = loadScene(dir.write("g.json", R"({"version": 1, "dim": 3, "model": "tetra.gltf", "cage": "cube.obj"})"));
  CHECK(g.model.positions == points);
  CHECK(g.model.triangles == triangles);
}

TEST_CASE("every demo saves and loads back the same", "[scene]") {
  TempFolder dir("scene");
  for (const std::string& name : demoSceneNames()) {
    INFO("demo:" << name);
    const Scene demo = makeDemoScene(name);
    const std::string path = dir.file(name + ".json");
    const SavedSceneParts parts = saveScene(demo, path);
    const Scene back = loadScene(path);
    checkSameScene(back, demo);
    // What saveScene says it wrote is what the file names.
    CHECK(parts.modelPath == back.modelPath);
    CHECK(parts.texturePath == back.texturePath);
    CHECK(parts.cagePath == back.cagePath);
    CHECK(parts.deformedCagePath == back.deformedCagePath);
    CHECK(parts.baseDir == back.baseDir);
    REQUIRE(parts.posePaths.size() == back.poses.size());
    for (std::size_t k = 0; k < back.poses.size(); ++k) CHECK(parts.posePaths[k] == back.poses[k].path);
    CHECK(back.warnings.empty());
    CHECK(fs::exists(dir.file(name + (demo.dim == 2 ? "-cage.cage2" : "-cage.obj"))));
    CHECK(fs::exists(dir.file(name + (demo.dim == 2 ? "-image.png" : "-model.obj"))));
    CHECK(back.modelPath == name + (demo.dim == 2 ? "-image.png" : "-model.obj"));
    CHECK(back.deformedCagePath == name + (demo.dim == 2 ? "-deformed.cage2" : "-deformed.obj"));
  }
}

TEST_CASE("a loaded scene saved elsewhere keeps its files; edited cages are written", "[scene]") {
  ThreeDFiles files;
  Scene s = loadScene(files.scene);
  const std::string out = files.dir.file("other/out.json");
  fs::create_directories(files.dir.file("other"));
  saveScene(s, out);
  const std::string text = readFileBytes(out);
  CHECK(contains(text, "\"model\": \"../data/model.obj\""));
  CHECK(contains(text, "\"cage\": \"../data/cage.obj\""));
  CHECK(contains(text, "\"deformed_cage\": \"../data/moved.obj\""));
  CHECK_FALSE(fs::exists(files.dir.file("other/out-cage.obj")));
  checkSameScene(loadScene(out), s);

  // The user dragged a vertex: the new pose is written next to the scene, the old file kept.
  const std::string before = readFileBytes(files.dir.file("data/moved.obj"));
  s.deformedCage3.vertices[5] += glm::dvec3(0, 0.5, 0);
  saveScene(s, out);
  CHECK(contains(readFileBytes(out), "\"deformed_cage\": \"out-deformed.obj\""));
  CHECK(readFileBytes(files.dir.file("data/moved.obj")) == before);
  checkSameScene(loadScene(out), s);

  // Back at rest: the deformed cage names the rest cage's file.
  s.deformedCage3 = s.restCage3;
  saveScene(s, out);
  CHECK(contains(readFileBytes(out), "\"deformed_cage\": \"../data/cage.obj\""));
  checkSameScene(loadScene(out), s);
}

TEST_CASE("a failed save leaves no file behind", "[scene]") {
  TempFolder dir("scene");
  const Scene s = makeDemoScene("bar-twist");
  CHECK(!errorMessage<IoError>([&] { saveScene(s, dir.file("missing/folder/s.json")); }).empty());
  CHECK_FALSE(fs::exists(dir.file("missing")));
  Scene bad = s;
  bad.dim = 4;
  CHECK(contains(errorMessage<InvalidInput>([&] { saveScene(bad, dir.file("s.json")); }), "dimension"));
  CHECK(fs::is_empty(dir.path));
}

TEST_CASE("bad scene files give one clear line naming the file and the field", "[scene]") {
  TempFolder dir("scene");
  const std::string base = R"("version": 1, "dim": 3, "model": "model.obj", "cage": "cage.obj")";
  struct Case {
    std::string fields;
    std::vector<std::string> expected;  // parts of the message
  };
  const std::vector<Case> invalid = {
      {R"("dim": 3, "model": "model.obj", "cage": "cage.obj")", {"version: missing"}},
      {R"("version": 2, "dim": 3, "model": "model.obj", "cage": "cage.obj")", {"version: unknown version 2"}},
      {R"("version": "1", "dim": 3, "model": "model.obj", "cage": "cage.obj")", {"version: must be an integer"}},
      {R"("version": 1, "model": "model.obj", "cage": "cage.obj")", {"dim: missing"}},
      {R"("version": 1, "dim": 4, "model": "model.obj", "cage": "cage.obj")", {"dim: must be 2 or 3"}},
      {R"("version": 1, "dim": "3", "model": "model.obj", "cage": "cage.obj")", {"dim: must be an integer"}},
      {R"("version": 1, "dim": 3, "cage": "cage.obj")", {"model: missing"}},
      {R"("version": 1, "dim": 3, "model": 5, "cage": "cage.obj")", {"model: must be a string"}},
      {R"("version": 1, "dim": 3, "model": "model.obj")", {"cage: missing"}},
      {R"("version": 1, "dim": 3, "model": "model.txt", "cage": "cage.obj")", {"model: ", "unsupported model format"}},
      {base + R"(, "method": "bogus")", {"method: unknown method 'bogus'"}},
      {base + R"(, "scale_blend": 1.5)", {"scale_blend: must be in [0, 1]"}},
      {base + R"(, "scale_blend": "1")", {"scale_blend: must be a number"}},
      {base + R"(, "mesh_size": 0.9)", {"mesh_size: must be in [0.001, 0.5]"}},
      {base + R"(, "mesh_size": 0)", {"mesh_size: must be in [0.001, 0.5]"}},
      {base + R"(, "mesh_size": "fine")", {"mesh_size: must be a number"}},
      {base + R"(, "exit_faces": [12])", {"exit_faces: face 12 out of range", "12 faces"}},
      {base + R"(, "exit_faces": "1,2")", {"exit_faces: must be an array"}},
      {base + R"(, "exit_faces": [1.5])", {"exit_faces: must be an integer"}},
      {base + R"(, "exit_faces": [1, 1])", {"exit_faces: face 1 is listed twice"}},
      {base + R"(, "view": "top")", {"view: unknown view 'top'"}},
      {base + R"(, "distortion": "yes")", {"distortion: must be true or false"}},
      {base + R"(, "distortion_max": 1)", {"distortion_max: must be greater than 1"}},
      {base + R"(, "camera": [])", {"camera: must be an object"}},
      {base + R"(, "camera": {"target": [1, 2]})", {"camera.target: must be an array of 3 numbers"}},
      {base + R"(, "camera": {"distance": -1})", {"camera.distance: must be positive"}},
      {base + R"(, "deformed_cage": "nine.obj")", {"deformed_cage: ", "nine.obj", "9 vertices, the rest cage 8"}},
      {base + R"(, "deformed_cage": "square.cage2")", {"deformed_cage: ", "2D"}},
      {base + R"(, "poses": [{"name": "x"}])", {"poses[0].cage: missing"}},
      {base + R"(, "poses": [{"cage": "nine.obj"}])", {"poses[0].cage: ", "9 vertices"}},
      {base + R"(, "texture": "t.png")", {"texture: ", "no texture coordinates"}},
      {R"("version": 1, "dim": 2, "model": "model.obj", "cage": "square.cage2")", {"model: ", "not in the x-y plane"}},
      {R"("version": 1, "dim": 2, "model": "checkerboard:2x2", "cage": "cage.obj")", {"cage: ", "3D cage", "dim is 2"}},
      {R"("version": 1, "dim": 3, "model": "checkerboard:2x2", "cage": "cage.obj")", {"model: ", "picture"}},
  };
  sceneWith(dir, base, "ok.json");
  Cage3 nine = cube(1);
  nine.vertices.push_back({0, 0, 0});
  writeCageFile(dir.file("nine.obj"), nine);
  dir.write("square.cage2", "-1 -1\n1 -1\n1 1\n-1 1\n");
  for (const Case& c : invalid) {
    INFO(c.fields);
    const std::string path = dir.write("bad.json", "{" + c.fields + "}");
    const std::string message = errorMessage<InvalidInput>([&] { loadScene(path); });
    CHECK(contains(message, path + ": "));
    CHECK(message.find('\n') == std::string::npos);
    for (const std::string& part : c.expected) CHECK(contains(message, part));
  }

  // Not JSON, or not an object.
  for (const char* text : {"{\"version\": 1,", "[1, 2]", ""}) {
    INFO(text);
    const std::string path = dir.write("bad.json", text);
    const std::string message = errorMessage<InvalidInput>([&] { loadScene(path); });
    CHECK(contains(message, path + ": "));
    CHECK((contains(message, "not valid JSON") || contains(message, "JSON object")));
  }

  // Files that are not there: IoError naming the scene file and the field.
  CHECK(contains(errorMessage<IoError>([&] { loadScene(dir.file("none.json")); }), dir.file("none.json")));
  const std::vector<std::pair<std::string, std::string>> missing = {
      {R"("version": 1, "dim": 3, "model": "gone.obj", "cage": "cage.obj")", "model: "},
      {R"("version": 1, "dim": 3, "model": "model.obj", "cage": "gone.obj")", "cage: "},
      {base + R"(, "deformed_cage": "gone.obj")", "deformed_cage: "},
      {base + R"(, "texture": "gone.png")", "texture: "},
  };
  dir.write("uv.obj", "v 0 0 0\nv 0.5 0 0\nv 0 0.5 0\nvt 0 0\nf 1/1 2/1 3/1\n");
  for (const auto& [fields, field] : missing) {
    INFO(fields);
    std::string text = fields;
    if (field == "texture: ") text = R"("version": 1, "dim": 3, "model": "uv.obj", "cage": "cage.obj", "texture": "gone.png")";
    const std::string path = dir.write("bad.json", "{" + text + "}");
    const std::string message = errorMessage<IoError>([&] { loadScene(path); });
    CHECK(contains(message, path + ": " + field));
    CHECK(contains(message, "gone."));
  }
  CHECK_NOTHROW(loadScene(dir.file("ok.json")));
}

TEST_CASE("a picture's placement is read, saved and read back; bad placements name the field",
          "[scene]") {
  TempFolder dir("scene");
  Image picture(80, 40);
  for (std::size_t i = 0; i < picture.rgba.size(); ++i) picture.rgba[i] = std::uint8_t(i % 251);
  writePngFile(dir.file("p.png"), picture);
  // The picture at 1/100 unit a pixel from (-0.3, 0.2): it covers [-0.3, 0.5] x [0.2, 0.6]; a
  // square cage of side 0.2 inside it, in those units.
  dir.write("square.cage2", "0 0.3\n0.2 0.3\n0.2 0.5\n0 0.5\n");
  const std::string base = R"("version": 1, "dim": 2, "model": "p.png", "cage": "square.cage2")";
  const Scene s = loadScene(
      dir.write("placed.json",
                "{" + base + R"(, "picture_placement": {"scale": 0.01, "offset": [-0.3, 0.2]}})"));
  CHECK(s.warnings.empty());
  CHECK(s.model.placement == Similarity2{0.01, {-0.3, 0.2}});
  CHECK(s.model.clippedToCage);  // the cage is on the placed picture
  double area = 0.0;
  for (const auto& t : s.model.triangles) {
    const glm::dvec2 a(s.model.positions[std::size_t(t[0])]),
        b(s.model.positions[std::size_t(t[1])]), c(s.model.positions[std::size_t(t[2])]);
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  CHECK(area == Approx(0.04).epsilon(1e-12));
  for (std::size_t i = 0; i < s.model.positions.size(); ++i) {
    const glm::dvec3 p = s.model.positions[i];
    CHECK(s.model.texcoords[i].x == Approx((p.x + 0.3) / 0.01 / 80.0).margin(1e-6));
    CHECK(s.model.texcoords[i].y == Approx(1.0 - (p.y - 0.2) / 0.01 / 40.0).margin(1e-6));
  }

  // Saved elsewhere, the placement is written and read back exactly.
  fs::create_directories(dir.file("out"));
  saveScene(s, dir.file("out/again.json"));
  CHECK(contains(readFileBytes(dir.file("out/again.json")), "\"picture_placement\""));
  checkSameScene(loadScene(dir.file("out/again.json")), s);
  // An odd scale survives the text: the shortest digits that read back as the same double.
  Scene odd = s;
  odd.model = makeImageModel(s.model.texture, Similarity2{1.0 / 3.0, {0.1, -1.0 / 7.0}});
  saveScene(odd, dir.file("out/odd.json"));
  CHECK(loadScene(dir.file("out/odd.json")).model.placement == odd.model.placement);

  // Without the field, a picture lies at its pixels, and saving writes the identity.
  const Scene plain = loadScene(dir.write("plain.json", "{" + base + "}"));
  CHECK(plain.model.placement.isIdentity());
  saveScene(plain, dir.file("out/plain.json"));
  CHECK(contains(readFileBytes(dir.file("out/plain.json")), R"("scale": 1.0)"));
  CHECK(loadScene(dir.file("out/plain.json")).model.placement.isIdentity());
  // An unknown member is a warning.
  const Scene typo =
      loadScene(dir.write("typo.json", "{" + base + R"(, "picture_placement": {"scael": 2}})"));
  REQUIRE(typo.warnings.size() == 1);
  CHECK(contains(typo.warnings[0], "unknown field 'picture_placement.scael' ignored"));

  struct Case {
    std::string fields;
    std::string expected;
  };
  writeCageFile(dir.file("cage.obj"), cube(1));
  dir.write("model.obj", kColouredTetra);
  const std::vector<Case> invalid = {
      {base + R"(, "picture_placement": 2)", "picture_placement: must be an object, not number"},
      {base + R"(, "picture_placement": {"scale": 0})",
       "picture_placement.scale: must be positive"},
      {base + R"(, "picture_placement": {"scale": -0.5})",
       "picture_placement.scale: must be positive"},
      {base + R"(, "picture_placement": {"scale": "1"})",
       "picture_placement.scale: must be a number"},
      {base + R"(, "picture_placement": {"offset": [1]})",
       "picture_placement.offset: must be an array of 2 numbers, not 1"},
      {base + R"(, "picture_placement": {"offset": [1, "a"]})",
       "picture_placement.offset: must be an array of 2 numbers"},
      {base + R"(, "picture_placement": {"offset": {"x": 1}})",
       "picture_placement.offset: must be an array of 2 numbers"},
      {base + R"(, "picture_placement": {"scale": 1e308})",
       "picture_placement: puts the picture's far corner beyond the finite numbers"},
      {R"("version": 1, "dim": 3, "model": "model.obj", "cage": "cage.obj", "picture_placement": {})",
       "picture_placement: applies to pictures only"},
  };
  for (const Case& c : invalid) {
    INFO(c.fields);
    const std::string path = dir.write("bad.json", "{" + c.fields + "}");
    const std::string message = errorMessage<InvalidInput>([&] { loadScene(path); });
    CHECK(contains(message, path + ": " + c.expected));
    CHECK(message.find('\n') == std::string::npos);
  }
}
