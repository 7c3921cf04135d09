// Cages generated around pictures' shapes: every shape pixel strictly inside, loops simple and
// apart (CGAL's exact predicates), orientation, holes, separate shapes, the vertex budget, the
// world frame, colour shapes, specks, bad input, and the built-in pictures.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/cagegen/picture_cage.h"
#include "core/geometry/cage_validation.h"
#include "core/io/image.h"
#include "core/scene/demo_scenes.h"
#include "support/error_message.h"

using namespace gc;
using Catch::Matchers::Contains;

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Box = Kernel::Iso_rectangle_2;

Point toPoint(const glm::dvec2& p) { return Point(p.x, p.y); }

/// A w x h picture, opaque green where `inside(x, y)` holds at the pixel's centre (x right, y
/// down, in pixels), transparent elsewhere.
Image pictureOf(int w, int h, const std::function<bool(double, double)>& inside) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool in = inside(x + 0.5, y + 0.5);
      p[0] = 40;
      p[1] = 160;
      p[2] = 60;
      p[3] = in ? 255 : 0;
    }
  return image;
}

std::function<bool(double, double)> disc(double cx, double cy, double r) {
  return [=](double x, double y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r; };
}

/// The winding number of p about the cage, counted exactly (crossings of a rightward ray, sides
/// by CGAL's orientation).
int windingNumber(const Cage2& cage, const glm::dvec2& p) {
  int w = 0;
  const Point q = toPoint(p);
  for (const auto& f : cage.faces) {
    const glm::dvec2 a = cage.vertices[std::size_t(f[0])], b = cage.vertices[std::size_t(f[1])];
    if (a.y <= p.y && b.y > p.y && CGAL::orientation(toPoint(a), toPoint(b), q) == CGAL::LEFT_TURN)
      ++w;
    else if (b.y <= p.y && a.y > p.y &&
             CGAL::orientation(toPoint(a), toPoint(b), q) == CGAL::RIGHT_TURN)
      --w;
  }
  return w;
}

/// The square of shape pixel (x, y) in the world frame (y up, row 0 at the top).
Box pixelSquare(const PictureShape& shape, int x, int y) {
  return Box(Point(x, shape.height - 1 - y), Point(x + 1, shape.height - y));
}

/// Edge pairs that meet (beyond the vertex that adjacent edges share): must be none.
std::size_t meetingEdgePairs(const Cage2& cage) {
  std::size_t bad = 0;
  const std::size_t n = cage.faces.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& e = cage.faces[i];
    const Segment si(toPoint(cage.vertices[std::size_t(e[0])]),
                     toPoint(cage.vertices[std::size_t(e[1])]));
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& f = cage.faces[j];
      const Segment sj(toPoint(cage.vertices[std::size_t(f[0])]),
                       toPoint(cage.vertices[std::size_t(f[1])]));
      int shared = -1, other_i = -1, other_j = -1;
      if (e[1] == f[0]) shared = e[1], other_i = e[0], other_j = f[1];
      if (e[0] == f[1]) shared = e[0], other_i = e[1], other_j = f[0];
      if (shared >= 0 && !(e[1] == f[0] && e[0] == f[1])) {
        const Point c = toPoint(cage.vertices[std::size_t(shared)]);
        const Point x = toPoint(cage.vertices[std::size_t(other_i)]);
        const Point y = toPoint(cage.vertices[std::size_t(other_j)]);
        if (CGAL::collinear(x, c, y) && !CGAL::collinear_are_strictly_ordered_along_line(x, c, y))
          ++bad;
      } else if (CGAL::do_intersect(si, sj)) {
        ++bad;
      }
    }
  }
  return bad;
}

struct Generated {
  Cage2 cage;
  PictureCageReport report;
  PictureShape shape;
};

/// Generates the cage and checks every guarantee: a valid cage needing no re-orientation, simple
/// loops that do not touch, every shape pixel's closed square met by no edge and at winding
/// number 1, the margin kept, and a report that matches the cage.
Generated generateAndCheck(const Image& picture, const PictureCageOptions& options) {
  Generated g;
  g.cage = generatePictureCage(picture, options, &g.report);
  g.shape = pictureShape(picture, options.shape);
  INFO(describePictureCageReport(g.report));
  Cage2 copy = g.cage;
  std::vector<std::string> warnings;
  REQUIRE_NOTHROW(validateCage(copy, "generated", warnings));
  CHECK(warnings.empty());
  CHECK(meetingEdgePairs(g.cage) == 0);

  std::size_t crossed = 0, notInside = 0;
  for (int y = 0; y < g.shape.height; ++y)
    for (int x = 0; x < g.shape.width; ++x) {
      if (!g.shape.at(x, y)) continue;
      const Box square = pixelSquare(g.shape, x, y);
      for (const auto& f : g.cage.faces) {
        const glm::dvec2 a = g.cage.vertices[std::size_t(f[0])];
        const glm::dvec2 b = g.cage.vertices[std::size_t(f[1])];
        if (std::max(a.x, b.x) < x || std::min(a.x, b.x) > x + 1 ||
            std::max(a.y, b.y) < square.ymin() || std::min(a.y, b.y) > square.ymax())
          continue;
        if (CGAL::do_intersect(Segment(toPoint(a), toPoint(b)), square)) ++crossed;
      }
      if (windingNumber(g.cage, {x + 0.5, g.shape.height - y - 0.5}) != 1) ++notInside;
    }
  CHECK(crossed == 0);
  CHECK(notInside == 0);

  CHECK(g.report.vertices == g.cage.vertices.size());
  CHECK(g.report.requestedVertices == options.vertices);
  CHECK(g.report.budgetMet == (g.cage.vertices.size() <= std::size_t(options.vertices)));
  std::size_t sum = 0;
  for (int n : g.report.loopVertices) {
    CHECK(n >= 3);
    sum += std::size_t(n);
  }
  CHECK(sum == g.cage.vertices.size());
  CHECK(g.report.loopVertices.size() == std::size_t(g.report.outerLoops + g.report.holeLoops));
  CHECK(g.report.shapePixels == g.shape.pixelCount);
  CHECK(g.report.minDistance >= options.margin - 1.0);
  CHECK(g.report.maxDistance >= g.report.meanDistance);
  CHECK(g.report.meanDistance >= g.report.minDistance);
  return g;
}

PictureCageOptions withVertices(int n, double margin = 4.0) {
  PictureCageOptions o;
  o.vertices = n;
  o.margin = margin;
  return o;
}

}  // namespace

TEST_CASE("picture cage: a disc gets one loop of the requested size, close to it",
          "[core][picture-cage]") {
  const Image picture = pictureOf(100, 90, disc(50, 45, 30));
  const Generated g = generateAndCheck(picture, PictureCageOptions{});
  CHECK(g.report.shapeFromAlpha);
  CHECK(g.report.shapeComponents == 1);
  CHECK(g.report.shapeHoles == 0);
  CHECK(g.report.outerLoops == 1);
  CHECK(g.report.holeLoops == 0);
  CHECK(g.cage.vertices.size() == 24);
  // The grown pixels' boundary lies within margin + 1.2 of the shape (cell corners beyond the
  // centres within margin + 1/2); a 24-gon round a circle of radius 35 adds at most 0.3 to that,
  // and the corners made where edges' lines meet about as much again.
  CHECK(g.report.maxDistance < 4.0 + 2.0);
  CHECK(g.report.minDistance >= 3.0);
}

TEST_CASE("picture cage: vertex budgets from 4 to 2000 hold", "[core][picture-cage]") {
  const Image picture = pictureOf(90, 80, disc(45, 40, 28));
  for (int n : {4, 5, 8, 24, 60, 300, 2000}) {
    INFO("vertices " << n);
    const Generated g = generateAndCheck(picture, withVertices(n));
    CHECK(g.report.budgetMet);
    CHECK(g.cage.vertices.size() <= std::size_t(n));
    if (n <= 60) CHECK(g.cage.vertices.size() == std::size_t(n));
  }
}

TEST_CASE("picture cage: the cage is in the picture's world frame, y up", "[core][picture-cage]") {
  // A square near the top-left corner of the picture: rows 5..14 from the top, columns 10..24.
  const Image picture = pictureOf(60, 50, [](double x, double y) {
    return x > 10 && x < 25 && y > 5 && y < 15;
  });
  const Generated g = generateAndCheck(picture, withVertices(8, 3.0));
  glm::dvec2 lo(1e9), hi(-1e9);
  for (const auto& v : g.cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  // The shape covers x in [10, 25] and, y up with row 0 at y = 50, y in [35, 45].
  CHECK(lo.x >= 10 - 3 - 1);
  CHECK(lo.x <= 10 - 2);
  CHECK(hi.x >= 25 + 2);
  CHECK(hi.x <= 25 + 3 + 1);
  CHECK(lo.y >= 35 - 3 - 1);
  CHECK(lo.y <= 35 - 2);
  CHECK(hi.y >= 45 + 2);
  CHECK(hi.y <= 45 + 3 + 1);
}

TEST_CASE("picture cage: a ring gets a hole loop; a hole narrower than the margin does not",
          "[core][picture-cage]") {
  const auto ring = [](double inner) {
    return [inner](double x, double y) {
      const double d2 = (x - 50) * (x - 50) + (y - 50) * (y - 50);
      return d2 <= 40.0 * 40.0 && d2 >= inner * inner;
    };
  };
  {
    const Generated g = generateAndCheck(pictureOf(100, 100, ring(20)), PictureCageOptions{});
    CHECK(g.report.shapeHoles == 1);
    CHECK(g.report.outerLoops == 1);
    CHECK(g.report.holeLoops == 1);
    CHECK(g.cage.vertices.size() <= 24);
    CHECK(windingNumber(g.cage, {50, 50}) == 0);  // the hole's middle is outside the cage
    CHECK(windingNumber(g.cage, {50 + 30, 50}) == 1);
  }
  {
    // A hole of radius 3 (6 pixels across) is narrower than twice the margin of 4: filled.
    const Generated g = generateAndCheck(pictureOf(100, 100, ring(3)), PictureCageOptions{});
    CHECK(g.report.shapeHoles == 1);
    CHECK(g.report.holeLoops == 0);
    CHECK(windingNumber(g.cage, {50, 50}) == 1);
  }
  {
    // Four vertices cannot hold a hole loop as well: the hole is given up, the ring enclosed.
    const Generated g = generateAndCheck(pictureOf(100, 100, ring(20)), withVertices(4));
    CHECK(g.report.budgetMet);
    CHECK(g.report.holeLoops == 0);
    CHECK(g.cage.vertices.size() == 4);
  }
}

TEST_CASE("picture cage: separate shapes get separate loops unless closer than the margin",
          "[core][picture-cage]") {
  {
    const auto two = [](double x, double y) { return disc(25, 30, 15)(x, y) || disc(85, 30, 12)(x, y); };
    const Generated g = generateAndCheck(pictureOf(110, 60, two), PictureCageOptions{});
    CHECK(g.report.shapeComponents == 2);
    CHECK(g.report.outerLoops == 2);
    CHECK(g.report.holeLoops == 0);
    CHECK(g.cage.vertices.size() <= 24);
    CHECK(windingNumber(g.cage, {55, 30}) == 0);  // between them
  }
  {
    // Two boxes 3 pixels apart, closer than the margin of 4: one loop round both.
    const auto near = [](double x, double y) {
      return y > 10 && y < 40 && ((x > 10 && x < 40) || (x > 43 && x < 70));
    };
    const Generated g = generateAndCheck(pictureOf(80, 50, near), PictureCageOptions{});
    CHECK(g.report.shapeComponents == 2);
    CHECK(g.report.outerLoops == 1);
  }
  {
    // Both as one loop at a budget too small for two: the report says so.
    const auto two = [](double x, double y) { return disc(25, 30, 15)(x, y) || disc(85, 30, 12)(x, y); };
    const Generated g = generateAndCheck(pictureOf(110, 60, two), withVertices(4));
    CHECK(g.report.outerLoops == 2);
    CHECK_FALSE(g.report.budgetMet);
    CHECK(g.cage.vertices.size() >= 6);
    CHECK(g.cage.vertices.size() <= 8);
    CHECK_THAT(describePictureCageReport(g.report), Contains("the shape needs more"));
  }
}

TEST_CASE("picture cage: a shape touching the picture's border is enclosed beyond it",
          "[core][picture-cage]") {
  const auto corner = [](double x, double y) { return x < 30 && y < 20; };  // top-left corner
  const Generated g = generateAndCheck(pictureOf(70, 50, corner), PictureCageOptions{});
  glm::dvec2 lo(1e9), hi(-1e9);
  for (const auto& v : g.cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  CHECK(lo.x < 0.0);
  CHECK(hi.y > 50.0);
  CHECK(g.report.outerLoops == 1);
}

TEST_CASE("picture cage: an L keeps its notch with 6 vertices", "[core][picture-cage]") {
  const auto ell = [](double x, double y) {
    return (x > 10 && x < 30 && y > 10 && y < 70) || (x > 10 && x < 70 && y > 50 && y < 70);
  };
  const Generated g = generateAndCheck(pictureOf(80, 80, ell), withVertices(6));
  CHECK(g.cage.vertices.size() <= 6);
  CHECK(g.report.outerLoops == 1);
  // The notch (the empty upper right square, picture rows 10..50 -> y 30..70) stays outside.
  CHECK(windingNumber(g.cage, {50, 50}) == 0);
  CHECK(g.report.maxDistance < 4.0 * std::sqrt(2.0) + 1.0);
}

TEST_CASE("picture cage: an opaque picture's shape is where colour differs from the border's",
          "[core][picture-cage]") {
  Image picture(80, 60);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(-12, 12);
  std::size_t expected = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      std::uint8_t* p = picture.pixel(x, y);
      const bool in = (x >= 20 && x < 50 && y >= 15 && y < 45) || (x >= 60 && x < 64 && y == 30);
      expected += in ? 1 : 0;
      const int base[3] = {in ? 30 : 200, in ? 60 : 40, in ? 210 : 50};  // blue on red
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::clamp(base[k] + noise(rng), 0, 255));
      p[3] = 255;
    }
  const PictureShape shape = pictureShape(picture, {});
  CHECK_FALSE(shape.fromAlpha);
  CHECK(std::abs(shape.borderColour[0] - 200) <= 3);
  CHECK(std::abs(shape.borderColour[1] - 40) <= 3);
  CHECK(std::abs(shape.borderColour[2] - 50) <= 3);
  CHECK(shape.pixelCount == expected);
  const Generated g = generateAndCheck(picture, PictureCageOptions{});
  CHECK_FALSE(g.report.shapeFromAlpha);
  CHECK(g.report.shapeComponents == 2);
  CHECK(g.report.outerLoops == 2);
  CHECK(g.cage.vertices.size() <= 24);
  // With alpha forced, the opaque picture is all shape.
  PictureCageOptions alpha;
  alpha.shape.source = PictureShapeSource::Alpha;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(picture, alpha); }),
             Contains("every pixel of the picture is shape"));
}

TEST_CASE("picture cage: one-pixel specks are enclosed, alone or inside a hole",
          "[core][picture-cage]") {
  {
    const Generated g = generateAndCheck(pictureOf(20, 20, [](double x, double y) {
                                           return int(x) == 7 && int(y) == 12;
                                         }),
                                         PictureCageOptions{});
    CHECK(g.report.shapePixels == 1);
    CHECK(g.report.outerLoops == 1);
  }
  {
    // A speck far from a disc has its own loop.
    const auto shape = [](double x, double y) {
      return disc(30, 30, 20)(x, y) || (int(x) == 80 && int(y) == 10);
    };
    const Generated g = generateAndCheck(pictureOf(90, 60, shape), PictureCageOptions{});
    CHECK(g.report.outerLoops == 2);
  }
  {
    // A speck in the middle of a ring's hole: enclosed by an island loop or a filled hole.
    const auto shape = [](double x, double y) {
      const double d2 = (x - 50) * (x - 50) + (y - 50) * (y - 50);
      return (d2 <= 40.0 * 40.0 && d2 >= 25.0 * 25.0) || (int(x) == 50 && int(y) == 50);
    };
    for (int n : {8, 24, 100}) {
      INFO("vertices " << n);
      generateAndCheck(pictureOf(100, 100, shape), withVertices(n));
    }
  }
}

TEST_CASE("picture cage: seeded random blobs, rings and specks", "[core][picture-cage]") {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 4; ++trial) {
    struct Blob {
      double x, y, r, inner;
    };
    std::vector<Blob> blobs;
    std::uniform_real_distribution<double> px(0, 96), py(0, 72), pr(0.5, 12), u(0, 1);
    for (int k = 0; k < 14; ++k) {
      const double r = pr(rng);
      blobs.push_back({px(rng), py(rng), r, u(rng) < 0.3 ? r * 0.6 : 0.0});
    }
    const Image picture = pictureOf(96, 72, [&](double x, double y) {
      for (const Blob& b : blobs) {
        const double d2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y);
        if (d2 <= b.r * b.r && d2 >= b.inner * b.inner) return true;
      }
      return false;
    });
    for (int n : {4, 24, 300})
      for (double margin : {1.0, 2.5}) {
        INFO("trial " << trial << ", vertices " << n << ", margin " << margin);
        generateAndCheck(picture, withVertices(n, margin));
      }
  }
}

TEST_CASE("picture cage: empty, all-shape and bad input are refused with a message",
          "[core][picture-cage]") {
  const Image empty = pictureOf(30, 20, [](double, double) { return false; });
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(empty, {}); }),
             Contains("the picture has no shape: no pixel has alpha at least 128"));
  Image plain(30, 20);
  for (std::size_t i = 0; i < plain.rgba.size(); ++i) plain.rgba[i] = i % 4 == 3 ? 255 : 90;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(plain, {}); }),
             Contains("no pixel differs from its border colour (90, 90, 90) by more than 32"));
  Image half = plain;
  for (std::size_t i = 3; i < half.rgba.size(); i += 4) half.rgba[i] = 200;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(half, {}); }),
             Contains("every pixel of the picture is shape (alpha at least 128)"));
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(Image(), {}); }),
             Contains("the picture has no pixels"));

  const Image dot = pictureOf(30, 20, disc(15, 10, 5));
  PictureCageOptions o;
  o.vertices = 2;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(dot, o); }),
             Contains("the vertex count must be 3..100000, got 2"));
  o = {};
  o.margin = 0.5;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(dot, o); }),
             Contains("the margin must be 1..1000 pixels"));
  o.margin = std::nan("");
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(dot, o); }),
             Contains("the margin must be 1..1000 pixels"));
  o = {};
  o.shape.alphaThreshold = 0;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(dot, o); }),
             Contains("the alpha threshold must be 1..255, got 0"));
  o = {};
  o.shape.colourTolerance = 255;
  CHECK_THAT(test::invalidInputMessage([&] { generatePictureCage(dot, o); }),
             Contains("the colour tolerance must be 0..254, got 255"));
}

TEST_CASE("picture cage: the built-in gecko and text pictures get usable cages",
          "[core][picture-cage]") {
  const std::string demos = assetsFolder() + "/demos/";
  {
    const Generated g = generateAndCheck(readImageFile(demos + "image-image.png"), {});
    CHECK(g.report.outerLoops == 1);
    CHECK(g.cage.vertices.size() == 24);
    CHECK(g.report.maxDistance < 30.0);
    // The legs get their own parts of the cage: the gaps between the front and hind legs, beside
    // the body (which spans about y 78..178 there), stay outside.
    CHECK(windingNumber(g.cage, {220, 195}) == 0);
    CHECK(windingNumber(g.cage, {220, 60}) == 0);
    CHECK(windingNumber(g.cage, {220, 128}) == 1);
  }
  {
    const Generated g = generateAndCheck(readImageFile(demos + "text-image.png"), {});
    CHECK(g.report.outerLoops >= 4);
    CHECK(g.report.holeLoops == 0);
    CHECK(g.cage.vertices.size() <= 24);
    CHECK(g.report.maxDistance < 40.0);
  }
  {
    // More vertices follow the letters closer.
    const Generated g = generateAndCheck(readImageFile(demos + "text-image.png"), withVertices(120));
    CHECK(g.cage.vertices.size() <= 120);
    CHECK(g.cage.vertices.size() >= 100);
    CHECK(g.report.maxDistance < 15.0);
  }
}

TEST_CASE("picture cage: the shared long-fish photograph (colour shape) when present",
          "[core][picture-cage]") {
  const std::string path = std::string(GREENCAGE_SHARED_DATA) + "/2d/long-fish.jpeg";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " is absent");
    return;
  }
  const Generated g = generateAndCheck(readImageFile(path), withVertices(40));
  CHECK_FALSE(g.report.shapeFromAlpha);
  CHECK(g.cage.vertices.size() <= 40);
}
