// Tests of the built-in demo scenes: they build, their cages are valid and enclose the model, the
// deformed cages match the rest cages and differ from them, and unknown names are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/cage_validation.h"
#include "core/scene/demo_scenes.h"
#include "core/util/errors.h"
#include "core/scene/scene_file.h"
#include "core/geometry/winding_number.h"
#include "support/error_message.h"

using namespace gc;
using gc::test::invalidInputMessage;

namespace {

/// The demo names (each is a scene file in assets/demos/).
std::vector<std::string> buildableDemos() {
  return demoSceneNames();
}

double winding(const Scene& s, const glm::dvec3& p) {
  return s.dim == 2 ? windingNumber(s.restCage2, glm::dvec2(p.x, p.y)) : windingNumber(s.restCage3, p);
}

}  // namespace

TEST_CASE("the built-in scene list holds the paper's set-ups", "[scene][demo]") {
  const std::vector<std::string> expected = {
      "l-checkerboard", "bar-twist", "planes-circles", "planes-circles-2", "torus", "text", "image",
      "partial-cage"};
  CHECK(demoSceneNames() == expected);
}

TEST_CASE("every demo builds with a valid cage around its model and a deformed pose", "[scene][demo]") {
  for (const std::string& name : buildableDemos()) {
    INFO("demo:" << name);
    const Scene s = makeDemoScene(name);
    CHECK(s.name == "demo:" + name);
    REQUIRE((s.dim == 2 || s.dim == 3));
    CHECK((s.method == "green" || s.method == "mvc"));
    CHECK(s.camera.autoFrame);

    // The model: triangles over its points, per-vertex attributes of the right sizes.
    const SceneModel& m = s.model;
    REQUIRE(!m.positions.empty());
    REQUIRE(!m.triangles.empty());
    std::size_t badTriangles = 0;
    for (const auto& t : m.triangles) {
      for (int k = 0; k < 3; ++k) badTriangles += t[k] < 0 || t[k] >= int(m.positions.size());
      badTriangles += t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    }
    CHECK(badTriangles == 0);
    if (!m.colours.empty()) CHECK(m.colours.size() == m.positions.size());
    if (m.texture) CHECK(m.texcoords.size() == m.positions.size());
    if (s.dim == 2) {
      std::size_t offPlane = 0;
      for (const auto& p : m.positions) offPlane += p.z != 0.0;
      CHECK(offPlane == 0);
      CHECK(m.texture);
    }

    // The cages: valid as generated (nothing re-oriented), the deformed ones matching.
    std::vector<std::string> warnings;
    if (s.dim == 2) {
      Cage2 rest = s.restCage2;
      CHECK(validateCage(rest, s.name, warnings).empty());
      CHECK(rest.faces == s.restCage2.faces);
      CHECK_NOTHROW(checkDeformedCage(s.restCage2, s.deformedCage2, "deformed"));
      CHECK(s.deformedCage2.vertices != s.restCage2.vertices);
      CHECK(signedMeasure(s.restCage2) > 0);
      for (const ScenePose& pose : s.poses) CHECK_NOTHROW(checkDeformedCage(s.restCage2, pose.cage2, pose.name));
    } else {
      Cage3 rest = s.restCage3;
      CHECK(validateCage(rest, s.name, warnings).empty());
      CHECK(rest.faces == s.restCage3.faces);
      CHECK_NOTHROW(checkDeformedCage(s.restCage3, s.deformedCage3, "deformed"));
      CHECK(s.deformedCage3.vertices != s.restCage3.vertices);
      CHECK(signedMeasure(s.restCage3) > 0);
      for (const ScenePose& pose : s.poses) {
        CHECK_NOTHROW(checkDeformedCage(s.restCage3, pose.cage3, pose.name));
        CHECK(pose.cage3.vertices != s.restCage3.vertices);
      }
    }
    CHECK(warnings.empty());

    // The model inside the cage, except for a partial cage, which the model leaves through its
    // exit faces.
    std::size_t inside = 0, outside = 0;
    for (const auto& p : m.positions) (winding(s, p) > 0.5 ? inside : outside)++;
    if (name == "partial-cage") {
      CHECK(inside > 0);
      CHECK(outside > 0);
      REQUIRE(!s.exitFaces.empty());
      // Every exit face lies in one plane and every outside point is beyond it.
      const auto& f0 = s.restCage3.faces[s.exitFaces[0]];
      const glm::dvec3 o = s.restCage3.vertices[f0[0]];
      const glm::dvec3 n = glm::normalize(glm::cross(s.restCage3.vertices[f0[1]] - o, s.restCage3.vertices[f0[2]] - o));
      for (int j : s.exitFaces) {
        REQUIRE((j >= 0 && j < int(s.restCage3.numFaces())));
        for (int k = 0; k < 3; ++k) CHECK(std::abs(glm::dot(s.restCage3.vertices[s.restCage3.faces[j][k]] - o, n)) < 1e-12);
      }
      std::size_t behind = 0;
      for (const auto& p : m.positions) behind += winding(s, p) <= 0.5 && glm::dot(p - o, n) <= 0;
      CHECK(behind == 0);
      // The exit faces stay in place, so the far half of the model is moved only by the extension.
      for (int j : s.exitFaces)
        for (int k = 0; k < 3; ++k) {
          const int v = s.restCage3.faces[j][k];
          CHECK(glm::length(s.deformedCage3.vertices[v] - s.restCage3.vertices[v]) < 1e-12);
        }
    } else {
      CHECK(outside == 0);
      CHECK(s.exitFaces.empty());
    }
  }
}

TEST_CASE("demo:bar-twist turns each cage level a quarter turn more", "[scene][demo]") {
  const Scene s = makeDemoScene("demo:bar-twist");
  CHECK(s.display.distortion);
  CHECK(s.restCage3.numVertices() == 20);  // 5 levels of 4
  CHECK(s.model.positions.size() > 1000);
  const double x0 = -4.25, x1 = 4.25;
  for (std::size_t i = 0; i < s.restCage3.numVertices(); ++i) {
    const glm::dvec3 r = s.restCage3.vertices[i], d = s.deformedCage3.vertices[i];
    const double level = std::round(4 * (r.x - x0) / (x1 - x0));
    const double a = level * 3.14159265358979323846 / 2;
    CHECK(d.x == r.x);
    CHECK(d.y == Approx(std::cos(a) * r.y - std::sin(a) * r.z).margin(1e-12));
    CHECK(d.z == Approx(std::sin(a) * r.y + std::cos(a) * r.z).margin(1e-12));
  }
}

TEST_CASE("demo:planes-circles has two manipulations and the histogram on", "[scene][demo]") {
  const Scene s = makeDemoScene("planes-circles");
  const Scene second = makeDemoScene("planes-circles-2");
  CHECK(s.display.histogram);
  CHECK(second.display.histogram);
  // The circles are shown (as in the paper's figure), not distortion colours over them.
  CHECK_FALSE(s.display.distortion);
  CHECK_FALSE(second.display.distortion);
  CHECK(s.display.distortionMax == 100.0);  // the histogram reaches the paper's 100
  // The two rows of figure 13: each scene's deformed cage is the other's pose, and each moves one
  // cage vertex of the rest cage (the top face's centre pushed down; a top edge's middle pushed
  // in diagonally).
  REQUIRE(s.poses.size() == 1);
  REQUIRE(second.poses.size() == 1);
  CHECK(s.poses[0].name == "edge-in");
  CHECK(second.poses[0].name == "top-down");
  CHECK(s.poses[0].cage3.vertices == second.deformedCage3.vertices);
  CHECK(second.poses[0].cage3.vertices == s.deformedCage3.vertices);
  CHECK(second.restCage3.vertices == s.restCage3.vertices);
  for (const Scene* scene : {&s, &second}) {
    int moved = 0;
    for (std::size_t i = 0; i < scene->restCage3.numVertices(); ++i)
      moved += scene->deformedCage3.vertices[i] != scene->restCage3.vertices[i];
    CHECK(moved == 1);
  }
  CHECK(s.deformedCage3.vertices[21] == glm::dvec3(0, 0.25, 0));
  CHECK(second.deformedCage3.vertices[16] == glm::dvec3(0.5, 0.5, 0));
  CHECK(s.model.colours.size() == s.model.positions.size());
  // The circles: both ink and paper colours occur.
  float lo = 1, hi = 0;
  for (const auto& c : s.model.colours) {
    lo = std::min(lo, c.y);
    hi = std::max(hi, c.y);
  }
  CHECK(hi - lo > 0.5f);
}

TEST_CASE("demo:torus has a genus-1 cage", "[scene][demo]") {
  const Scene s = makeDemoScene("torus");
  // Euler characteristic V - E + F = 0 for a torus (E = 3F / 2 for a closed triangle mesh).
  const long v = long(s.restCage3.numVertices()), f = long(s.restCage3.numFaces());
  CHECK(v - 3 * f / 2 + f == 0);
  // The hole: the axis is outside the cage and the model.
  CHECK(windingNumber(s.restCage3, glm::dvec3(0, 0, 0)) == Approx(0).margin(1e-9));
}

TEST_CASE("2D demo pictures keep their alpha and drop fully transparent cells", "[scene][demo]") {
  for (const std::string& name :
       {std::string("l-checkerboard"), std::string("image"), std::string("text")}) {
    INFO("demo:" << name);
    const Scene s = makeDemoScene(name);
    REQUIRE(s.model.texture);
    const Image& im = *s.model.texture;
    std::size_t clear = 0, opaque = 0;
    for (std::size_t i = 3; i < im.rgba.size(); i += 4) {
      clear += im.rgba[i] == 0;
      opaque += im.rgba[i] == 255;
    }
    CHECK(clear > 0);
    CHECK(opaque > 0);
    // Fewer triangles than the full grid over the picture.
    const SceneModel full = makeImageModel(std::make_shared<const Image>(
        Image(im.width, im.height)));  // fully transparent: keeps every cell
    CHECK(s.model.triangles.size() < full.triangles.size());
    // The picture spans [0, width] x [0, height].
    double maxX = 0, maxY = 0;
    for (const auto& p : s.model.positions) {
      maxX = std::max(maxX, p.x);
      maxY = std::max(maxY, p.y);
    }
    CHECK(maxX <= im.width);
    CHECK(maxY <= im.height);
  }
  // The L: exactly the three opaque quadrants are meshed.
  const Scene l = makeDemoScene("l-checkerboard");
  std::size_t inCorner = 0;
  for (const auto& p : l.model.positions) inCorner += p.x > 256 && p.y > 256;
  CHECK(inCorner == 0);
}

TEST_CASE("unknown demo names are refused with the list of known ones", "[scene][demo]") {
  const std::string message = invalidInputMessage([] { makeDemoScene("nope"); });
  CHECK(message.find("unknown scene 'demo:nope'") != std::string::npos);
  CHECK(message.find("demo:bar-twist") != std::string::npos);
  CHECK(message.find("demo:partial-cage") != std::string::npos);
  CHECK(invalidInputMessage([] { loadScene("demo:x"); }).find("unknown scene 'demo:x'") != std::string::npos);
}

TEST_CASE("loadScene builds demo scenes", "[scene][demo]") {
  const Scene a = loadScene("demo:torus"), b = makeDemoScene("torus");
  CHECK(a.name == "demo:torus");
  CHECK(a.model.positions == b.model.positions);
  CHECK(a.restCage3.vertices == b.restCage3.vertices);
  CHECK(a.deformedCage3.vertices == b.deformedCage3.vertices);
}
