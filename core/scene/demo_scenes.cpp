// The built-in demo scenes: procedural models, pictures and cages for the paper's figures 1, 4, 5/14,
// 6, 8, 9 and 13, each with a deformed cage that reproduces the figure's manipulation.
#include "core/scene/demo_scenes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>

#include <stb_truetype.h>

#include "core/io/atomic_file.h"
#include "core/geometry/cage_validation.h"
#include "core/util/errors.h"
#include "core/geometry/procedural_shapes.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_view.h"

namespace gc {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) { return degrees * kPi / 180.0; }

double smoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

glm::dvec2 rotateAbout(const glm::dvec2& p, const glm::dvec2& pivot, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const glm::dvec2 d = p - pivot;
  return pivot + glm::dvec2(c * d.x - s * d.y, s * d.x + c * d.y);
}

/// A single counter-clockwise polygon as a 2D cage (vertex k to k + 1).
Cage2 polygonCage(const std::vector<glm::dvec2>& points) {
  std::vector<int> loop(points.size());
  for (std::size_t i = 0; i < loop.size(); ++i) loop[i] = static_cast<int>(i);
  return cageFromLoops(points, {loop});
}

/// A closed triangle mesh as a model.
SceneModel meshModel(const Cage3& surface) {
  SceneModel m;
  m.positions = surface.vertices;
  m.triangles = surface.faces;
  return m;
}

/// A closed tube along x: `rings` + 1 rings of `sides` vertices (radius `radius`, the first at
/// angle `phase`) from x0 to x1, capped by a fan around a centre vertex at each end; outward. The
/// faces are the sides (ring by ring), then the x0 cap, then the x1 cap (the last `sides` faces).
Cage3 makeTube(double x0, double x1, double radius, int rings, int sides, double phase) {
  Cage3 t;
  for (int i = 0; i <= rings; ++i) {
    const double x = x0 + (x1 - x0) * i / rings;
    for (int j = 0; j < sides; ++j) {
      const double a = phase + 2 * kPi * j / sides;
      t.vertices.push_back({x, radius * std::cos(a), radius * std::sin(a)});
    }
  }
  const int c0 = static_cast<int>(t.vertices.size());
  t.vertices.push_back({x0, 0, 0});
  t.vertices.push_back({x1, 0, 0});
  auto v = [&](int i, int j) { return i * sides + (j % sides); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sides; ++j) {
      t.faces.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
      t.faces.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
    }
  for (int j = 0; j < sides; ++j) t.faces.push_back({c0, v(0, j + 1), v(0, j)});
  for (int j = 0; j < sides; ++j) t.faces.push_back({c0 + 1, v(rings, j), v(rings, j + 1)});
  return t;
}

/// A torus around the y axis (up): `nu` steps around the axis, `nv` around the tube, the tube's
/// cross section given by `section(v)` = (distance from the axis, height y); outward when the
/// section runs counter-clockwise in the (distance, height) plane.
Cage3 makeTorus(int nu, int nv, const std::function<glm::dvec2(int)>& section) {
  Cage3 t;
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * kPi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const glm::dvec2 s = section(j);
      t.vertices.push_back({s.x * std::cos(u), s.y, -s.x * std::sin(u)});
    }
  }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      t.faces.push_back({a, b, c});
      t.faces.push_back({a, c, d});
    }
  return t;
}

/// Camera framing the model and both cages (auto-framing stays on; these are its fallbacks).
void frameCamera(Scene& scene) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  auto add = [&](const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (const auto& p : scene.model.positions) add(p);
  if (scene.dim == 2) {
    for (const auto* c : {&scene.restCage2, &scene.deformedCage2})
      for (const auto& v : c->vertices) add({v.x, v.y, 0.0});
  } else {
    for (const auto* c : {&scene.restCage3, &scene.deformedCage3})
      for (const auto& v : c->vertices) add(v);
  }
  Camera& cam = scene.camera;
  cam.autoFrame = true;
  const glm::dvec3 centre = 0.5 * (lo + hi), size = hi - lo;
  if (scene.dim == 2) {
    cam.center = {centre.x, centre.y};
    cam.viewHeight = 1.1 * std::max(size.y, size.x / 1.6);
  } else {
    cam.target = centre;
    const double radius = 0.5 * glm::length(size);
    cam.distance = 1.15 * radius / std::sin(radians(cam.fovY) / 2);
  }
}

Scene makeScene(const std::string& name, int dim) {
  Scene s;
  s.name = "demo:" + name;
  s.dim = dim;
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figure 4: an L-shaped checkerboard in an L cage, bent.

Scene lCheckerboard() {
  Scene s = makeScene("l-checkerboard", 2);
  // 16 x 16 squares of 32 pixels (512 x 512 world units); the top-right quadrant transparent.
  Image board = makeCheckerboardImage(16, 16);
  for (int y = 0; y < 256; ++y)
    for (int x = 256; x < 512; ++x) board.pixel(x, y)[3] = 0;
  s.model = makeImageModel(std::make_shared<const Image>(std::move(board)));

  const double m = 16, a = 256 + m, e = 512 + m;
  const std::vector<glm::dvec2> rest = {
      {-m, -m}, {128, -m}, {256, -m}, {384, -m}, {e, -m}, {e, a}, {384, a}, {a, a},
      {a, 384}, {a, e},    {128, e},  {-m, e},   {-m, 384}, {-m, 256}, {-m, 128}};
  s.restCage2 = polygonCage(rest);
  // Bend: the foot (x > 256) turns up about the corner, up to 35 degrees at its tip; the upright
  // (y > 256) leans right, up to 25 degrees at its top.
  s.deformedCage2 = s.restCage2;
  for (glm::dvec2& v : s.deformedCage2.vertices) {
    if (v.x > 256) v = rotateAbout(v, {256, 128}, radians(35) * std::min(1.0, (v.x - 256) / (e - 256)));
    if (v.y > 256) v = rotateAbout(v, {128, 256}, -radians(25) * std::min(1.0, (v.y - 256) / (e - 256)));
  }
  s.view = sideBySideMethods();
  s.display.wireframe = false;
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figure 8: a bar twisted by 2 pi, each of the cage's five levels a quarter turn more.

Scene barTwist() {
  Scene s = makeScene("bar-twist", 3);
  s.model = meshModel(makeBoxCage({-4, -0.5, -0.5}, {4, 0.5, 0.5}, {48, 6, 6}));
  s.restCage3 = makeBoxCage({-4.25, -0.75, -0.75}, {4.25, 0.75, 0.75}, {4, 1, 1});
  s.deformedCage3 = s.restCage3;
  twistAboutX(s.deformedCage3.vertices, -4.25, 4.25, 1.0);
  s.view = sideBySideMethods();
  s.display.distortion = true;
  // From the front and a little above and to the right (the +x end's square section in view), with
  // a narrow field of view so the bar keeps its width along its length.
  s.camera.yaw = 0.25;
  s.camera.pitch = 0.35;
  s.camera.fovY = 28.0;
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figure 13: two orthogonal planes with a circles pattern in a box cage, two manipulations.

Scene planesCircles() {
  Scene s = makeScene("planes-circles", 3);
  const int n = 80;
  const glm::vec3 paper(0.95f, 0.94f, 0.88f);
  const glm::vec3 ink[2] = {{0.15f, 0.35f, 0.85f}, {0.85f, 0.25f, 0.15f}};
  for (int plane = 0; plane < 2; ++plane) {
    const int base = static_cast<int>(s.model.positions.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double a = -1 + 2.0 * i / n, b = -1 + 2.0 * j / n;  // a along x or z, b along y (up)
        s.model.positions.push_back(plane == 0 ? glm::dvec3(a, b, 0) : glm::dvec3(0, b, -a));
        // 4 x 4 circles: a ring of width 0.07 around each lattice centre, a faint disc inside.
        const double ca = 0.5 * std::floor((a + 1) / 0.5) - 0.75, cb = 0.5 * std::floor((b + 1) / 0.5) - 0.75;
        const double d = std::hypot(a - std::clamp(ca, -0.75, 0.75), b - std::clamp(cb, -0.75, 0.75));
        const double ring = 1 - smoothStep(0.035, 0.06, std::abs(d - 0.19));
        const double disc = 0.25 * (1 - smoothStep(0.17, 0.19, d));
        const float t = static_cast<float>(std::max(ring, disc));
        s.model.colours.push_back(paper + t * (ink[plane] - paper));
      }
    auto at = [&](int i, int j) { return base + j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        s.model.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        s.model.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  s.restCage3 = makeBoxCage({-1.25, -1.25, -1.25}, {1.25, 1.25, 1.25}, {2, 2, 2});
  // First manipulation: the centre of the top face (y up) pulled up. Second (a pose): the top
  // level turned by 60 degrees and the middle level by 30 about the planes' common (y) axis.
  s.deformedCage3 = s.restCage3;
  for (glm::dvec3& v : s.deformedCage3.vertices)
    if (v.y > 1.2 && std::abs(v.x) < 1e-9 && std::abs(v.z) < 1e-9) v.y += 1.25;
  ScenePose twist;
  twist.name = "twist";
  twist.cage3 = s.restCage3;
  for (glm::dvec3& v : twist.cage3.vertices) {
    const double angle = radians(30) * (v.y / 1.25 + 1);
    const double c = std::cos(angle), sn = std::sin(angle);
    v = {c * v.x + sn * v.z, v.y, -sn * v.x + c * v.z};
  }
  s.poses.push_back(std::move(twist));
  s.view = sideBySideMethods();
  s.display.distortion = true;
  s.display.histogram = true;
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figure 9: a torus in a genus-1 cage, its +x side stretched outwards and bent up.

Scene torus() {
  Scene s = makeScene("torus", 3);
  const double R = 2.0, r = 0.6;
  const int nu = 96, nv = 32;
  s.model = meshModel(makeTorus(nu, nv, [&](int j) {
    const double v = 2 * kPi * j / nv;
    return glm::dvec2(R + r * std::cos(v), r * std::sin(v));
  }));
  for (const glm::dvec3& p : s.model.positions) {
    const double u = std::atan2(-p.z, p.x), v = std::atan2(p.y, std::hypot(p.x, p.z) - R);
    const float t = static_cast<float>(0.5 + 0.5 * std::tanh(4 * std::sin(12 * u) * std::sin(4 * v)));
    s.model.colours.push_back(glm::vec3(0.85f, 0.75f, 0.35f) + t * glm::vec3(-0.45f, -0.35f, 0.25f));
  }
  // A square cross-section around the tube; an octagon around the axis (its edges' midpoints at
  // 3.0 cos(22.5 deg) = 2.77 > 2.6, the inner wall at 1.15 < 1.4).
  const glm::dvec2 square[4] = {{3.0, -0.85}, {3.0, 0.85}, {1.15, 0.85}, {1.15, -0.85}};
  s.restCage3 = makeTorus(8, 4, [&](int j) { return square[j]; });
  s.deformedCage3 = s.restCage3;
  for (glm::dvec3& v : s.deformedCage3.vertices) {
    const double rho = std::hypot(v.x, v.z), u = std::atan2(-v.z, v.x);
    const double w = std::max(0.0, std::cos(u));
    const double rho2 = rho + 1.2 * w;
    v = {rho2 * std::cos(u), v.y + 1.1 * w * w, -rho2 * std::sin(u)};
  }
  s.camera.pitch = 0.6;
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figure 6: a word in a coarse cage, arched.

/// The word rasterised with the TrueType font at `font`, `pixelHeight` pixels a line; alpha is
/// the glyph coverage, the colour a left-to-right gradient.
Image rasteriseWord(const std::string& word, const std::string& font, float pixelHeight) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(font, ec))
    throw InvalidInput("demo:text: font " + font + " not found (install the Debian package fonts-dejavu-core)");
  const std::string bytes = readFileBytes(font);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  stbtt_fontinfo info;
  const int offset = stbtt_GetFontOffsetForIndex(data, 0);
  if (offset < 0 || !stbtt_InitFont(&info, data, offset))
    throw InvalidInput("demo:text: " + font + " is not a TrueType font");
  const float scale = stbtt_ScaleForPixelHeight(&info, pixelHeight);
  int ascent = 0, descent = 0, lineGap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &lineGap);
  const int pad = 12;
  const int baseline = pad + static_cast<int>(std::ceil(ascent * scale));
  const int height = baseline + static_cast<int>(std::ceil(-descent * scale)) + pad;

  // Pen positions, then the width.
  std::vector<float> pen;
  float x = pad;
  for (std::size_t k = 0; k < word.size(); ++k) {
    pen.push_back(x);
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&info, word[k], &advance, &bearing);
    x += advance * scale;
    if (k + 1 < word.size()) x += scale * stbtt_GetCodepointKernAdvance(&info, word[k], word[k + 1]);
  }
  const int width = static_cast<int>(std::ceil(x)) + pad;

  std::vector<std::uint8_t> coverage(std::size_t(width) * height, 0);
  for (std::size_t k = 0; k < word.size(); ++k) {
    int w = 0, h = 0, xoff = 0, yoff = 0;
    const float shift = pen[k] - std::floor(pen[k]);
    unsigned char* glyph =
        stbtt_GetCodepointBitmapSubpixel(&info, scale, scale, shift, 0.0f, word[k], &w, &h, &xoff, &yoff);
    if (!glyph) continue;
    for (int gy = 0; gy < h; ++gy)
      for (int gx = 0; gx < w; ++gx) {
        const int px = static_cast<int>(std::floor(pen[k])) + xoff + gx, py = baseline + yoff + gy;
        if (px < 0 || py < 0 || px >= width || py >= height) continue;
        std::uint8_t& c = coverage[std::size_t(py) * width + px];
        c = std::max(c, glyph[gy * w + gx]);
      }
    stbtt_FreeBitmap(glyph, nullptr);
  }
  Image image(width, height);
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const double t = double(px) / (width - 1), v = double(py) / (height - 1);
      std::uint8_t* p = image.pixel(px, py);
      p[0] = static_cast<std::uint8_t>(20 + 110 * t);
      p[1] = static_cast<std::uint8_t>(150 + 60 * t - 50 * v);
      p[2] = static_cast<std::uint8_t>(50 + 30 * t);
      p[3] = coverage[std::size_t(py) * width + px];
    }
  return image;
}

Scene text() {
  Scene s = makeScene("text", 2);
  auto word = std::make_shared<const Image>(rasteriseWord("Green", kDemoTextFont, 160.0f));
  const double w = word->width, h = word->height, m = 10;
  s.model = makeImageModel(word);
  // Six vertices along the bottom, six along the top.
  std::vector<glm::dvec2> rest;
  for (int k = 0; k <= 5; ++k) rest.push_back({-m + (w + 2 * m) * k / 5, -m});
  for (int k = 5; k >= 0; --k) rest.push_back({-m + (w + 2 * m) * k / 5, h + m});
  s.restCage2 = polygonCage(rest);
  // Arch: x becomes an angle on a circle of radius R below the word, y the distance from its centre.
  s.deformedCage2 = s.restCage2;
  const double R = 0.9 * w, xc = 0.5 * w, yc = 0.5 * h;
  for (glm::dvec2& v : s.deformedCage2.vertices) {
    const double theta = (v.x - xc) / R, rho = R + (v.y - yc);
    v = {xc + rho * std::sin(theta), yc - R + rho * std::cos(theta)};
  }
  s.view = sideBySideMethods();
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figure 1: a picture (a stylised gecko seen from above) in a polygon cage, its tail swung up.

/// Distance from p to the segment ab.
double segmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

/// An approximate signed distance to the ellipse with centre c and radii r (negative inside).
double ellipseDistance(const glm::dvec2& p, const glm::dvec2& c, const glm::dvec2& r) {
  return (glm::length((p - c) / r) - 1.0) * std::min(r.x, r.y);
}

Image drawGecko() {
  const int W = 512, H = 256;
  Image image(W, H);
  // Tail centreline from the body's end to the tip, curving up, tapering from 30 to 4.
  std::vector<glm::dvec2> tail;
  std::vector<double> tailWidth;
  for (int k = 0; k <= 40; ++k) {
    const double t = k / 40.0, x = 320 + 170 * t;
    tail.push_back({x, 128 + 25 * t * t});
    tailWidth.push_back(30 - 26 * t);
  }
  const glm::dvec2 legs[4] = {{165, 70}, {275, 70}, {165, 186}, {275, 186}};
  const glm::dvec2 spots[6] = {{180, 110}, {215, 150}, {255, 112}, {290, 145}, {140, 140}, {360, 135}};
  for (int row = 0; row < H; ++row)
    for (int col = 0; col < W; ++col) {
      const glm::dvec2 p(col + 0.5, H - row - 0.5);  // world coordinates, y up
      double d = ellipseDistance(p, {220, 128}, {110, 50});
      d = std::min(d, glm::length(p - glm::dvec2(90, 140)) - 42);
      for (const auto& leg : legs) d = std::min(d, ellipseDistance(p, leg, {12, 22}));
      for (std::size_t k = 0; k + 1 < tail.size(); ++k) {
        const double width = 0.5 * (tailWidth[k] + tailWidth[k + 1]);
        d = std::min(d, segmentDistance(p, tail[k], tail[k + 1]) - width);
      }
      // Colour: green to yellow along the body, darker towards the outline, dark spots, eyes.
      const double t = std::clamp((p.x - 50) / 440, 0.0, 1.0);
      glm::dvec3 c = glm::mix(glm::dvec3(60, 150, 70), glm::dvec3(200, 215, 70), t);
      c *= 0.7 + 0.3 * smoothStep(0, 18, -d);
      for (const auto& spot : spots)
        c = glm::mix(c, glm::dvec3(40, 95, 45), 1 - smoothStep(7, 10, glm::length(p - spot)));
      for (const glm::dvec2 eye : {glm::dvec2(78, 162), glm::dvec2(78, 118)}) {
        c = glm::mix(c, glm::dvec3(15, 15, 20), 1 - smoothStep(6, 8, glm::length(p - eye)));
        c = glm::mix(c, glm::dvec3(245, 245, 245), 1 - smoothStep(1.5, 2.5, glm::length(p - eye - glm::dvec2(-2, 2))));
      }
      std::uint8_t* px = image.pixel(col, row);
      for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0, 255.0));
      px[3] = static_cast<std::uint8_t>(std::lround(255 * std::clamp(0.5 - d, 0.0, 1.0)));
    }
  return image;
}

Scene image() {
  Scene s = makeScene("image", 2);
  s.model = makeImageModel(std::make_shared<const Image>(drawGecko()));
  const std::vector<glm::dvec2> rest = {{30, 80},   {120, 36},  {220, 30},  {320, 36},  {400, 90},
                                        {500, 118}, {505, 170}, {400, 175}, {320, 220}, {220, 226},
                                        {120, 220}, {30, 196},  {14, 140}};
  s.restCage2 = polygonCage(rest);
  // The tail (vertices 4-7) swings up about the body's end; the head (11, 12, 0) turns down a little.
  s.deformedCage2 = s.restCage2;
  auto& v = s.deformedCage2.vertices;
  for (int k : {4, 7}) v[k] = rotateAbout(v[k], {330, 128}, radians(25));
  for (int k : {5, 6}) v[k] = rotateAbout(v[k], {330, 128}, radians(50));
  for (int k : {11, 12, 0}) v[k] = rotateAbout(v[k], {150, 128}, -radians(12));
  s.view = sideBySideMethods();
  return s;
}

// ------------------------------------------------------------------------------------------------
// Figures 5 and 14: a tube caged over its left half only, bent; the right half follows through
// the exit face (the cage's cap where the tube leaves it).

Scene partialCage() {
  Scene s = makeScene("partial-cage", 3);
  s.model = meshModel(makeTube(-4, 4, 0.5, 64, 24, 0.0));
  for (const glm::dvec3& p : s.model.positions) {
    const float t = static_cast<float>(0.5 + 0.5 * std::cos(2 * kPi * p.x));
    s.model.colours.push_back(glm::vec3(0.9f, 0.55f, 0.25f) + t * glm::vec3(-0.6f, -0.15f, 0.45f));
  }
  // The cage: an octagonal prism over x in [-4.4, 0.0625] (midway between two rings of the tube),
  // in 4 segments; its last 8 faces are the cap at x = 0.0625, where the tube leaves it.
  const double x0 = -4.4, x1 = 0.0625;
  const int sides = 8;
  s.restCage3 = makeTube(x0, x1, 0.8, 4, sides, kPi / sides);
  for (int j = 0; j < sides; ++j) s.exitFaces.push_back(static_cast<int>(s.restCage3.numFaces()) - sides + j);
  // Bend the caged half by 60 degrees towards +y about the exit face, which stays in place.
  s.deformedCage3 = s.restCage3;
  const double bendRadius = (x1 - x0) / radians(60);
  for (glm::dvec3& v : s.deformedCage3.vertices) {
    const double theta = (x1 - v.x) / bendRadius, r = bendRadius - v.y;
    v = {x1 - r * std::sin(theta), bendRadius - r * std::cos(theta), v.z};
  }
  s.method = "green";
  s.view = {"green"};
  // From the front right and a little above: the bend, and the exit face (the cap the tube leaves
  // the cage through) seen at an angle.
  s.camera.yaw = 0.7;
  s.camera.pitch = 0.3;
  return s;
}

struct DemoEntry {
  const char* name;
  Scene (*make)();
};

const DemoEntry kDemos[] = {
    {"l-checkerboard", lCheckerboard}, {"bar-twist", barTwist}, {"planes-circles", planesCircles},
    {"torus", torus},                  {"text", text},          {"image", image},
    {"partial-cage", partialCage}};

}  // namespace

std::vector<std::string> demoSceneNames() {
  std::vector<std::string> names;
  for (const DemoEntry& d : kDemos) names.push_back(d.name);
  return names;
}

Scene makeDemoScene(const std::string& name) {
  const std::string bare = name.rfind("demo:", 0) == 0 ? name.substr(5) : name;
  for (const DemoEntry& d : kDemos)
    if (bare == d.name) {
      Scene s = d.make();
      frameCamera(s);
      return s;
    }
  std::string known;
  for (const DemoEntry& d : kDemos) known += std::string(known.empty() ? "" : ", ") + "demo:" + d.name;
  throw InvalidInput("unknown scene 'demo:" + bare + "' (known: " + known + ")");
}

}  // namespace gc
