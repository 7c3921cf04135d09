// Scene renderer: real pixels of small headless frames (coverage, colours, cage, labels,
// histogram).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/deform/distortion_scale.h"
#include "core/scene/scene.h"
#include "core/scene/scene_view.h"
#include "render/camera.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"

using namespace gc;

namespace {

constexpr int kW = 160, kH = 120;

/// A current headless context with GL loaded, or null (with a WARN) when none can be created.
std::unique_ptr<GlContext> openContext() {
  try {
    auto ctx = createHeadlessContext("auto");
    loadGl(*ctx);
    return ctx;
  } catch (const GlUnavailable& e) {
    WARN("skipped: no GL context: " << e.what());
    return nullptr;
  }
}

/// Writes the frame to $GREENCAGE_RENDER_PNG_DIR/name.png when that variable is set.
void keep(const Image& image, const std::string& name) {
  if (const char* dir = std::getenv("GREENCAGE_RENDER_PNG_DIR"))
    writePngFile(std::string(dir) + "/" + name + ".png", image);
}

glm::vec3 colourAt(const Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

float distance(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}

/// The background at row y (vertical gradient from the top colour to the bottom colour).
glm::vec3 background(int y) {
  const float t = (y + 0.5f) / kH;
  return palette::kBackgroundTop * (1.0f - t) + palette::kBackgroundBottom * t;
}

bool isBackground(const Image& img, int x, int y) {
  return distance(colourAt(img, x, y), background(y)) < 3.0f / 255.0f;
}

/// Whether any pixel in [x0, x1) x [y0, y1) is within `tol` of `colour`.
bool anyPixelNear(const Image& img, int x0, int y0, int x1, int y1, const glm::vec3& colour,
                  float tol) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x)
      if (distance(colourAt(img, x, y), colour) < tol) return true;
  return false;
}

int countDifferent(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (distance(colourAt(a, x, y), colourAt(b, x, y)) > 2.0f / 255.0f) ++n;
  return n;
}

/// A box [lo, hi]^3 as a closed, outward-oriented triangle mesh (8 vertices, 12 triangles).
Cage3 box(double lo, double hi) {
  Cage3 c;
  for (int i = 0; i < 8; ++i)
    c.vertices.push_back({i & 1 ? hi : lo, i & 2 ? hi : lo, i & 4 ? hi : lo});
  c.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
             {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return c;
}

/// A unit cube model [-0.5, 0.5]^3 in the box cage [-1, 1]^3.
Scene cubeScene() {
  Scene s;
  s.dim = 3;
  s.name = "test:cube";
  const Cage3 cube = box(-0.5, 0.5);
  s.model.positions = cube.vertices;
  s.model.triangles = cube.faces;
  s.restCage3 = box(-1.0, 1.0);
  s.deformedCage3 = s.restCage3;
  return s;
}

/// An n x n vertex grid over [0, 1]^2 (the whole picture, its top row at y = 1) in the square cage
/// [-0.25, 1.25]^2.
Scene squareScene(int n = 5) {
  Scene s;
  s.dim = 2;
  s.name = "test:square";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = double(i) / (n - 1), y = double(j) / (n - 1);
      s.model.positions.push_back({x, y, 0.0});
      s.model.texcoords.push_back({float(x), float(1.0 - y)});  // v down: image row order
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      s.model.triangles.push_back({a, a + 1, a + n + 1});
      s.model.triangles.push_back({a, a + n + 1, a + n});
    }
  s.restCage2.vertices = {{-0.25, -0.25}, {1.25, -0.25}, {1.25, 1.25}, {-0.25, 1.25}};
  s.restCage2.faces = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  s.deformedCage2 = s.restCage2;
  return s;
}

/// A 4x4 picture: top-left red, top-right green, bottom-left blue, bottom-right transparent.
std::shared_ptr<Image> quadrantPicture() {
  auto img = std::make_shared<Image>(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      std::uint8_t* p = img->pixel(x, y);
      const bool top = y < 2, left = x < 2;
      p[0] = top && left ? 255 : 0;
      p[1] = top && !left ? 255 : 0;
      p[2] = !top && left ? 255 : 0;
      p[3] = (!top && !left) ? 0 : 255;
    }
  return img;
}

/// Pixel (x, y) of world point p in the first (or given) view of a frame of `in`.
glm::ivec2 pixelOf(const SceneRenderer& r, const FrameInput& in, const glm::dvec3& p,
                   int view = 0) {
  const std::vector<ViewLayout> views = r.layout(in, kW, kH);
  const glm::dvec3 q = projectToPixel(views[view].matrices, views[view].viewport, p);
  return glm::ivec2(int(std::floor(q.x)), int(std::floor(q.y)));
}

}  // namespace

TEST_CASE("camera: 2D framing and projection, 3D orbit framing", "[render][camera]") {
  Camera c;
  c = frameBounds(c, 2, {0, 0, 0}, {4, 2, 0}, 2.0, 1.0);
  CHECK(c.center.x == Approx(2.0));
  CHECK(c.center.y == Approx(1.0));
  CHECK(c.viewHeight == Approx(2.0));
  const ViewMatrices m = viewMatrices(c, 2, 2.0);
  const Viewport vp{10, 20, 200, 100};
  const glm::dvec3 corner = projectToPixel(m, vp, {0, 2, 0});
  CHECK(corner.x == Approx(10.0));
  CHECK(corner.y == Approx(20.0));
  const glm::dvec3 centre = projectToPixel(m, vp, {2, 1, 0});
  CHECK(centre.x == Approx(110.0));
  CHECK(centre.y == Approx(70.0));

  Camera o;
  o.yaw = 0.3;
  o.pitch = 0.4;
  o = frameBounds(o, 3, {-1, -1, -1}, {1, 1, 1}, 0.5, 1.0);
  CHECK(glm::length(o.target) == Approx(0.0).margin(1e-12));
  const ViewMatrices p = viewMatrices(o, 3, 0.5);
  CHECK(glm::length(p.eye - o.target) == Approx(o.distance));
  // Every box corner lands inside the (narrow) viewport, and the box fills it (margin 1).
  double widest = 0.0;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 q = projectToPixel(
        p, {0, 0, 50, 100}, {i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
    CHECK(q.x >= 0.0);
    CHECK(q.x <= 50.0);
    CHECK(q.y >= 0.0);
    CHECK(q.y <= 100.0);
    CHECK(q.z > 0.0);
    CHECK(q.z < 1.0);
    widest = std::max({widest, std::abs(q.x - 25.0) / 25.0, std::abs(q.y - 50.0) / 50.0});
  }
  CHECK(widest == Approx(1.0));
  CHECK_THROWS_AS(viewMatrices(o, 4, 1.0), InvalidInput);
}

TEST_CASE("3D cube: model in the centre, background in the corners, cage vertices drawn",
          "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = cubeScene();
  FrameInput in;
  in.scene = &scene;
  renderer.render(in, fb);
  const Image img = fb.read();
  keep(img, "cube");
  CHECK_FALSE(isBackground(img, kW / 2, kH / 2));
  const glm::vec3 centre = colourAt(img, kW / 2, kH / 2);
  CHECK(centre.z > centre.x);  // the grey-blue material
  for (auto [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}})
    CHECK(isBackground(img, x, y));
  // The cage corner nearest to the eye is drawn as a vertex disc.
  const std::vector<ViewLayout> views = renderer.layout(in, kW, kH);
  const glm::dvec3 eye = views[0].matrices.eye;
  glm::dvec3 nearest = scene.deformedCage3.vertices[0];
  for (const auto& v : scene.deformedCage3.vertices)
    if (glm::length(v - eye) < glm::length(nearest - eye)) nearest = v;
  const glm::ivec2 px = pixelOf(renderer, in, nearest);
  CHECK(distance(colourAt(img, px.x, px.y), palette::kCageVertex) < 0.05f);

  // Wireframe and rest-cage ghost change the picture; hiding the cage removes the vertex disc.
  scene.display.wireframe = true;
  renderer.render(in, fb);
  const Image wire = fb.read();
  keep(wire, "cube_wireframe");
  CHECK(countDifferent(img, wire, 0, 0, kW, kH) > 20);
  scene.display.wireframe = false;
  scene.display.showCage = false;
  scene.camera.autoFrame = false;
  scene.camera = views[0].camera;
  renderer.render(in, fb);
  const Image bare = fb.read();
  CHECK(distance(colourAt(bare, px.x, px.y), palette::kCageVertex) > 0.1f);
}

TEST_CASE("3D exit faces and the rest cage ghost are drawn", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = cubeScene();
  FrameInput in;
  in.scene = &scene;
  // Move one cage corner far out so that the rest and deformed cages differ.
  scene.deformedCage3.vertices[7] = {1.6, 1.6, 1.6};
  renderer.render(in, fb);
  const Image plain = fb.read();
  scene.exitFaces = {2, 3};  // the +z face (towards the default camera)
  scene.display.showRestCage = true;
  renderer.render(in, fb);
  const Image marked = fb.read();
  keep(marked, "cube_exit_rest");
  // Inside the +z exit triangle (4, 5, 7) the colour turns orange-ish: red up, blue down.
  const auto& v = scene.deformedCage3.vertices;
  const glm::ivec2 c = pixelOf(renderer, in, 0.5 * v[4] + 0.25 * v[5] + 0.25 * v[7]);
  const glm::vec3 before = colourAt(plain, c.x, c.y), after = colourAt(marked, c.x, c.y);
  CHECK(after.x - after.z > before.x - before.z + 0.1f);
  // The ghost of the rest corner (1, 1, 1) is drawn where nothing was.
  const glm::ivec2 r = pixelOf(renderer, in, {1.0, 1.0, 1.0});
  CHECK(distance(colourAt(plain, r.x, r.y), colourAt(marked, r.x, r.y)) > 0.05f);
}

TEST_CASE("intersecting cage faces are drawn magenta, in 3D and 2D", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = cubeScene();
  FrameInput in;
  in.scene = &scene;
  renderer.render(in, fb);
  const Image plain = fb.read();
  in.intersectingFaces = {2, 3, 99, -1};  // the +z face; out-of-range ones skipped
  renderer.render(in, fb);
  const Image marked = fb.read();
  keep(marked, "cube_intersecting");
  // Inside triangle (4, 5, 7), towards the camera: red and blue up against green.
  const auto& v = scene.deformedCage3.vertices;
  const glm::ivec2 c = pixelOf(renderer, in, 0.5 * v[4] + 0.25 * v[5] + 0.25 * v[7]);
  const glm::vec3 before = colourAt(plain, c.x, c.y), after = colourAt(marked, c.x, c.y);
  CHECK(after.x - after.y > before.x - before.y + 0.1f);
  CHECK(after.z - after.y > before.z - before.y + 0.1f);
  // Their outline in the colour, a face not listed unchanged.
  const glm::ivec2 e = pixelOf(renderer, in, 0.5 * (v[4] + v[5]));
  CHECK(anyPixelNear(marked, e.x - 2, e.y - 2, e.x + 3, e.y + 3, palette::kIntersectingFace, 0.2f));
  const glm::ivec2 other = pixelOf(renderer, in, (v[1] + v[3] + v[7]) / 3.0);  // on the +x face
  CHECK(distance(colourAt(plain, other.x, other.y), colourAt(marked, other.x, other.y)) < 0.01f);
  // Hidden with the cage.
  scene.display.showCage = false;
  renderer.render(in, fb);
  const Image hidden = fb.read();
  in.intersectingFaces.clear();
  renderer.render(in, fb);
  CHECK(countDifferent(hidden, fb.read(), 0, 0, kW, kH) == 0);

  // 2D: edge 0 (the bottom of the square's cage) broad in the colour.
  Scene square = squareScene();
  FrameInput in2;
  in2.scene = &square;
  in2.intersectingFaces = {0};
  renderer.render(in2, fb);
  const Image edge = fb.read();
  keep(edge, "square_intersecting_edge");
  const glm::ivec2 b = pixelOf(renderer, in2, {0.5, -0.25, 0.0});
  CHECK(distance(colourAt(edge, b.x, b.y), palette::kIntersectingFace) < 0.1f);
  const glm::ivec2 t = pixelOf(renderer, in2, {0.5, 1.25, 0.0});
  CHECK(distance(colourAt(edge, t.x, t.y), palette::kIntersectingFace) > 0.3f);
}

TEST_CASE("2D textured square: picture upright, alpha blended, cage around it", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = squareScene();
  scene.model.texture = quadrantPicture();
  FrameInput in;
  in.scene = &scene;
  renderer.render(in, fb);
  const Image img = fb.read();
  keep(img, "square_textured");
  auto at = [&](double x, double y) {
    const glm::ivec2 p = pixelOf(renderer, in, {x, y, 0.0});
    return colourAt(img, p.x, p.y);
  };
  CHECK(distance(at(0.25, 0.75), {1, 0, 0}) < 0.02f);  // top-left red (image row 0 at the top)
  CHECK(distance(at(0.75, 0.75), {0, 1, 0}) < 0.02f);
  CHECK(distance(at(0.25, 0.25), {0, 0, 1}) < 0.02f);
  const glm::ivec2 clear = pixelOf(renderer, in, {0.8, 0.2, 0.0});
  CHECK(isBackground(img, clear.x, clear.y));  // transparent quadrant shows the background
  for (auto [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}})
    CHECK(isBackground(img, x, y));
  const glm::ivec2 v = pixelOf(renderer, in, {-0.25, -0.25, 0.0});
  CHECK(distance(colourAt(img, v.x, v.y), palette::kCageVertex) < 0.05f);

  // A 2D exit edge (edge 0, the bottom) is highlighted beside the cage line.
  scene.exitFaces = {0};
  renderer.render(in, fb);
  const Image exit = fb.read();
  keep(exit, "square_exit_edge");
  const glm::ivec2 e = pixelOf(renderer, in, {0.5, -0.25, 0.0});
  const glm::vec3 beside = colourAt(exit, e.x, e.y + 3);
  CHECK(beside.x - beside.z > 0.2f);
}

TEST_CASE("distortion colours: ratio 1 is the bottom of the map, 10 the top; legend drawn",
          "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = squareScene();
  scene.display.distortion = true;
  scene.display.distortionMax = 10.0;
  std::vector<float> ratios(scene.model.positions.size(), 1.0f);
  FrameInput in;
  in.scene = &scene;
  in.of("green").distortion = &ratios;
  const glm::ivec2 c = pixelOf(renderer, in, {0.5, 0.5, 0.0});

  renderer.render(in, fb);
  const Image low = fb.read();
  CHECK(distance(colourAt(low, c.x, c.y), viridis(0.0)) < 1.5f / 255.0f);
  // The legend bar (right edge of the frame) shows the top colour, which the model does not (the
  // bar's gradient is linear between the map's stops, so a pixel row holds the top to ~0.06).
  CHECK(anyPixelNear(low, kW * 3 / 4, 0, kW, kH, viridis(1.0), 0.07f));
  CHECK(anyPixelNear(low, kW * 3 / 4, 0, kW, kH, viridis(0.0), 0.07f));
  CHECK_FALSE(anyPixelNear(low, 0, 0, kW / 2, kH, viridis(1.0), 0.1f));

  std::fill(ratios.begin(), ratios.end(), 10.0f);
  renderer.render(in, fb);
  CHECK(distance(colourAt(fb.read(), c.x, c.y), viridis(1.0)) < 1.5f / 255.0f);

  // The legend sits beside the view, not over the model: every model point and cage vertex
  // projects into the view, and the view and the legend panel do not meet.
  {
    const FrameLayout parts = renderer.frameLayout(in, kW, kH);
    REQUIRE(parts.views.size() == 1);
    REQUIRE(parts.legend.width > 0);
    CHECK_FALSE(parts.overlapping);
    const Viewport& v = parts.views[0].viewport;
    const Viewport& g = parts.legend;
    CHECK((g.x >= v.x + v.width || g.y >= v.y + v.height || g.x + g.width <= v.x ||
           g.y + g.height <= v.y));
    std::vector<glm::dvec3> points = scene.model.positions;
    for (const auto& c : scene.deformedCage2.vertices) points.push_back({c.x, c.y, 0.0});
    for (const auto& p : points) {
      const glm::dvec3 q = projectToPixel(parts.views[0].matrices, v, p);
      CHECK(q.x >= v.x);
      CHECK(q.x <= v.x + v.width);
      CHECK(q.y >= v.y);
      CHECK(q.y <= v.y + v.height);
    }
  }

  // Left column ratio 1, right column 10: the colour runs along the map between them. A fixed
  // camera this time (the view keeps its place beside the legend).
  scene.camera.autoFrame = false;
  scene.camera.center = {0.5, 0.5};
  scene.camera.viewHeight = 1.2;
  for (std::size_t i = 0; i < ratios.size(); ++i)
    ratios[i] = scene.model.positions[i].x < 0.5
                    ? 1.0f
                    : (scene.model.positions[i].x > 0.5 ? 10.0f : 3.1622777f);
  renderer.render(in, fb);
  const Image ramp = fb.read();
  keep(ramp, "square_distortion");
  const glm::ivec2 l = pixelOf(renderer, in, {0.02, 0.5, 0.0});
  const glm::ivec2 r = pixelOf(renderer, in, {0.98, 0.5, 0.0});
  CHECK(distance(colourAt(ramp, l.x, l.y), viridis(0.0)) < 0.06f);
  CHECK(distance(colourAt(ramp, r.x, r.y), viridis(1.0)) < 0.06f);
  const glm::ivec2 m = pixelOf(renderer, in, {0.5, 0.5, 0.0});
  CHECK(distance(colourAt(ramp, m.x, m.y), viridis(0.5)) < 0.03f);

  // Distortion off: the picture's own texture again, no legend.
  scene.display.distortion = false;
  renderer.render(in, fb);
  CHECK_FALSE(anyPixelNear(fb.read(), 0, 0, kW, kH, viridis(1.0), 0.05f));
}

TEST_CASE("selected cage vertices are drawn in the highlight colour where they project",
          "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  for (int dim : {2, 3}) {
    Scene scene = dim == 2 ? squareScene() : cubeScene();
    FrameInput in;
    in.scene = &scene;
    in.selectedVertices = {1, 99};  // 99 is out of range and skipped
    renderer.render(in, fb);
    const Image img = fb.read();
    keep(img, dim == 2 ? "square_selected" : "cube_selected");
    for (int v = 0; v < 4; ++v) {
      const glm::dvec3 p = dim == 2 ? glm::dvec3(scene.deformedCage2.vertices[v], 0.0)
                                    : scene.deformedCage3.vertices[v];
      const glm::ivec2 px = pixelOf(renderer, in, p);
      INFO("dim " << dim << " vertex " << v << " at " << px.x << "," << px.y);
      const bool selected = distance(colourAt(img, px.x, px.y), palette::kSelectedVertex) < 0.05f;
      CHECK(selected == (v == 1));
    }
  }
}

TEST_CASE("side by side: Green left, MVC right, one camera, labelled", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = cubeScene();
  scene.view = sideBySideMethods();
  std::vector<glm::dvec3> same = scene.model.positions, moved = scene.model.positions;
  for (auto& p : moved) p = glm::dvec3(p.x * 1.6, p.y * 0.5, p.z);
  FrameInput in;
  in.scene = &scene;
  in.of("green").positions = &same;
  in.of("mvc").positions = &same;
  const std::vector<ViewLayout> views = renderer.layout(in, kW, kH);
  REQUIRE(views.size() == 2);
  CHECK(views[0].method == "green");
  CHECK(views[1].method == "mvc");
  CHECK(views[0].viewport.width + views[1].viewport.width == kW);
  CHECK(views[0].camera.distance == Approx(views[1].camera.distance));

  renderer.render(in, fb);
  const Image equal = fb.read();
  in.of("mvc").positions = &moved;
  renderer.render(in, fb);
  const Image differ = fb.read();
  keep(differ, "cube_side_by_side");

  // Below the labels and away from the separator, the halves match pixel for pixel only when the
  // two methods agree.
  const int half = kW / 2, top = 28;
  auto halvesDiffer = [&](const Image& img) {
    int n = 0;
    for (int y = top; y < kH; ++y)
      for (int x = 2; x < half - 2; ++x)  // not the separator line between the halves
        if (distance(colourAt(img, x, y), colourAt(img, x + half, y)) > 2.0f / 255.0f) ++n;
    return n;
  };
  CHECK(halvesDiffer(equal) == 0);
  CHECK(halvesDiffer(differ) > 50);
  // The label boxes at the top of each half hold dark text pixels and the method swatches.
  CHECK(anyPixelNear(equal, 0, 0, half, top, palette::kText, 0.2f));
  CHECK(anyPixelNear(equal, half, 0, kW, top, palette::kText, 0.2f));
  CHECK(anyPixelNear(equal, 0, 0, half, top, methodInfo("green").colour, 0.03f));
  CHECK(anyPixelNear(equal, half, 0, kW, top, methodInfo("mvc").colour, 0.03f));
  CHECK(countDifferent(equal, differ, 0, 0, half, kH) == 0);  // Green untouched
}

TEST_CASE("distortion histogram panel appears when enabled", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = squareScene(11);
  std::vector<float> green(scene.model.positions.size()), mvc(green.size());
  for (std::size_t i = 0; i < green.size(); ++i) {
    green[i] = 1.0f + 0.2f * float(i % 7);
    mvc[i] = 1.0f + 1.1f * float(i % 9);
  }
  FrameInput in;
  in.scene = &scene;
  in.of("green").distortion = &green;
  in.of("mvc").distortion = &mvc;
  renderer.render(in, fb);
  const Image off = fb.read();
  scene.display.histogram = true;
  renderer.render(in, fb);
  const Image on = fb.read();
  keep(on, "square_histogram");
  // Bottom-left panel: changed pixels and both method colours (legend swatches, outlines).
  CHECK(countDifferent(off, on, 0, kH / 2, kW / 2, kH) > 500);
  // The panel lies below the view (which shrinks to make room), so it hides none of the model:
  // every model point and cage vertex projects into the view, above the panel; and beside the
  // panel, below the view, the frame keeps its background (the panel draws only in its rectangle).
  {
    const FrameLayout parts = renderer.frameLayout(in, kW, kH);
    REQUIRE(parts.views.size() == 1);
    REQUIRE(parts.histogram.width > 0);
    CHECK_FALSE(parts.overlapping);
    const Viewport& v = parts.views[0].viewport;
    const Viewport& h = parts.histogram;
    CHECK(v.y + v.height <= h.y);
    std::vector<glm::dvec3> points = scene.model.positions;
    for (const auto& c : scene.deformedCage2.vertices) points.push_back({c.x, c.y, 0.0});
    for (const auto& p : points) {
      const glm::dvec3 q = projectToPixel(parts.views[0].matrices, v, p);
      CHECK(q.x >= v.x);
      CHECK(q.x <= v.x + v.width);
      CHECK(q.y >= v.y);
      CHECK(q.y <= v.y + v.height);
    }
    REQUIRE(h.x + h.width + 2 < kW);
    int drawn = 0;
    for (int y = v.y + v.height; y < kH; ++y)
      for (int x = h.x + h.width + 2; x < kW; ++x) drawn += !isBackground(on, x, y);
    CHECK(drawn == 0);
  }
  CHECK(anyPixelNear(on, 0, kH / 2, kW * 3 / 4, kH, methodInfo("green").colour, 0.03f));
  CHECK(anyPixelNear(on, 0, kH / 2, kW * 3 / 4, kH, methodInfo("mvc").colour, 0.03f));
  CHECK(anyPixelNear(on, 0, kH / 2, kW * 3 / 4, kH, palette::kText, 0.2f));

  // A larger frame with the side-by-side view, for a look at the full layout.
  scene.view = sideBySideMethods();
  scene.display.distortion = true;
  scene.display.showRestCage = true;
  scene.deformedCage2.vertices[2] = {1.6, 1.5};
  std::vector<glm::dvec3> bent = scene.model.positions;
  for (auto& p : bent) p += glm::dvec3(0.3 * p.x * p.y, 0.2 * p.x * p.y, 0.0);
  in.of("green").positions = &bent;
  in.of("mvc").positions = &bent;
  Framebuffer big(640, 400);
  renderer.render(in, big);
  keep(big.read(), "square_side_by_side_histogram");
}

TEST_CASE("frame layout: panels beside the views, not over the model, wide content stacked",
          "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  auto overlap = [](const Viewport& a, const Viewport& b) {
    if (a.width <= 0 || b.width <= 0) return false;
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
           b.y < a.y + a.height;
  };
  auto inside = [](const Viewport& a, int w, int h) {
    return a.x >= 0 && a.y >= 0 && a.x + a.width <= w && a.y + a.height <= h;
  };
  for (int dim : {2, 3}) {
    for (double stretch : {1.0, 6.0}) {  // a square-ish model, and one six times as wide
      Scene scene = dim == 2 ? squareScene(11) : cubeScene();
      for (auto& p : scene.model.positions) p.x *= stretch;
      for (auto& v : scene.restCage2.vertices) v.x *= stretch;
      for (auto& v : scene.restCage3.vertices) v.x *= stretch;
      scene.deformedCage2 = scene.restCage2;
      scene.deformedCage3 = scene.restCage3;
      scene.view = sideBySideMethods();
      scene.display.distortion = true;
      scene.camera.yaw = 0.0;  // 3D: seen from the front, so the stretched box looks wide
      std::vector<float> ratios(scene.model.positions.size(), 2.0f);
      FrameInput in;
      in.scene = &scene;
      in.of("green").distortion = &ratios;
      in.of("mvc").distortion = &ratios;
      for (bool histogram : {false, true})
        for (glm::ivec2 size :
             {glm::ivec2(320, 240), glm::ivec2(640, 480), glm::ivec2(1280, 720)}) {
          scene.display.histogram = histogram;
          INFO("dim " << dim << " stretch " << stretch << " histogram " << histogram << " "
                      << size.x << "x" << size.y);
          const FrameLayout parts = renderer.frameLayout(in, size.x, size.y);
          CHECK_FALSE(parts.overlapping);
          REQUIRE(parts.views.size() == 2);
          CHECK(parts.views[0].method == "green");
          CHECK(parts.views[1].method == "mvc");
          // Wide content goes Green above MVC; the square-ish side by side.
          CHECK(parts.stacked == (stretch > 1.0));
          if (parts.stacked)
            CHECK(parts.views[0].viewport.y + parts.views[0].viewport.height <=
                  parts.views[1].viewport.y);
          else
            CHECK(parts.views[0].viewport.x + parts.views[0].viewport.width <=
                  parts.views[1].viewport.x);
          CHECK(parts.views[0].viewport.width == Approx(parts.views[1].viewport.width).margin(1));
          CHECK(parts.views[0].viewport.height == Approx(parts.views[1].viewport.height).margin(1));
          CHECK(parts.legend.width > 0);
          CHECK((parts.histogram.width > 0) == histogram);
          std::vector<Viewport> panels = parts.labels;
          panels.push_back(parts.legend);
          panels.push_back(parts.histogram);
          if (renderer.hasText()) CHECK(parts.labels.size() == 2);
          for (const Viewport& p : panels) {
            if (p.width <= 0) continue;
            CHECK(inside(p, size.x, size.y));
            for (const ViewLayout& v : parts.views) CHECK_FALSE(overlap(p, v.viewport));
          }
          for (std::size_t i = 0; i < panels.size(); ++i)
            for (std::size_t j = i + 1; j < panels.size(); ++j)
              CHECK_FALSE(overlap(panels[i], panels[j]));
          // Every model point and cage vertex lands inside each view (autoFrame).
          std::vector<glm::dvec3> points = scene.model.positions;
          if (dim == 2)
            for (const auto& c : scene.deformedCage2.vertices) points.push_back({c.x, c.y, 0.0});
          else
            points.insert(points.end(), scene.deformedCage3.vertices.begin(),
                          scene.deformedCage3.vertices.end());
          for (const ViewLayout& v : parts.views) {
            CHECK(inside(v.viewport, size.x, size.y));
            int outside = 0;
            for (const auto& p : points) {
              const glm::dvec3 q = projectToPixel(v.matrices, v.viewport, p);
              outside += q.x < v.viewport.x || q.x > v.viewport.x + v.viewport.width ||
                         q.y < v.viewport.y || q.y > v.viewport.y + v.viewport.height;
            }
            CHECK(outside == 0);
          }
        }
    }
  }
}

TEST_CASE("with the legend's place kept, distortion colours on and off lay out the same views",
          "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  for (int views : {1, 2}) {
    for (glm::ivec2 size : {glm::ivec2(320, 240), glm::ivec2(620, 428), glm::ivec2(1280, 720)}) {
      Scene scene = squareScene(11);
      if (views == 2) scene.view = sideBySideMethods();
      std::vector<float> ratios(scene.model.positions.size(), 2.0f);
      FrameInput in;
      in.scene = &scene;
      for (const std::string& m : scene.view) in.of(m).distortion = &ratios;
      INFO(views << " views, " << size.x << "x" << size.y);
      scene.display.distortion = true;
      const FrameLayout on = renderer.frameLayout(in, size.x, size.y);
      REQUIRE(on.legend.width > 0);
      scene.display.distortion = false;
      const FrameLayout plain = renderer.frameLayout(in, size.x, size.y);
      in.keepLegendPlace = true;
      const FrameLayout kept = renderer.frameLayout(in, size.x, size.y);
      // Kept: the views of the frame with the legend, and no legend drawn in its place.
      CHECK(kept.legend.width == 0);
      REQUIRE(kept.views.size() == on.views.size());
      CHECK(kept.stacked == on.stacked);
      for (std::size_t k = 0; k < on.views.size(); ++k) {
        CHECK(kept.views[k].viewport.x == on.views[k].viewport.x);
        CHECK(kept.views[k].viewport.y == on.views[k].viewport.y);
        CHECK(kept.views[k].viewport.width == on.views[k].viewport.width);
        CHECK(kept.views[k].viewport.height == on.views[k].viewport.height);
        CHECK(kept.views[k].camera.center == on.views[k].camera.center);
        CHECK(kept.views[k].camera.viewHeight == on.views[k].camera.viewHeight);
      }
      // Not kept (a single picture, `greencage render`): the views take the legend's margin.
      REQUIRE(plain.views.size() == on.views.size());
      CHECK(plain.legend.width == 0);
      CHECK(plain.views[0].viewport.width * plain.views[0].viewport.height >
            on.views[0].viewport.width * on.views[0].viewport.height);
      // And drawn: the frame with the place kept shows no legend while the colours are off.
      Framebuffer fb(size.x, size.y);
      renderer.render(in, fb);
      CHECK_FALSE(anyPixelNear(fb.read(), 0, 0, size.x, size.y, viridis(1.0), 0.05f));
      scene.display.distortion = true;
      renderer.render(in, fb);
      CHECK(anyPixelNear(fb.read(), 0, 0, size.x, size.y, viridis(1.0), 0.07f));
    }
  }
}

TEST_CASE("identical input gives identical pixels", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  Scene scene = cubeScene();
  scene.view = sideBySideMethods();
  scene.display.distortion = true;
  scene.display.histogram = true;
  scene.display.wireframe = true;
  std::vector<float> ratios(scene.model.positions.size());
  for (std::size_t i = 0; i < ratios.size(); ++i) ratios[i] = 1.0f + float(i);
  FrameInput in;
  in.scene = &scene;
  in.of("green").distortion = &ratios;
  in.of("mvc").distortion = &ratios;
  in.selectedVertices = {0, 5};
  Image first;
  {
    SceneRenderer renderer;
    Framebuffer fb(kW, kH);
    renderer.render(in, fb);
    first = fb.read();
    renderer.render(in, fb);
    CHECK(fb.read().rgba == first.rgba);
  }
  SceneRenderer fresh;
  Framebuffer fb(kW, kH);
  fresh.render(in, fb);
  CHECK(fb.read().rgba == first.rgba);
  keep(first, "cube_everything");
}

TEST_CASE("GPU positions: the position buffer is drawn as is, normals from derivatives",
          "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  Scene scene = cubeScene();
  scene.display.showCage = false;
  FrameInput in;
  in.scene = &scene;
  renderer.render(in, fb);
  const Image cpu = fb.read();
  scene.camera = renderer.layout(in, kW, kH)[0].camera;
  scene.camera.autoFrame = false;

  // A "GPU pass": the cube moved by +0.6 in x, written straight into the buffer.
  renderer.prepare(scene);
  ModelBuffers& buffers = renderer.modelBuffers("green");
  REQUIRE(buffers.numVertices() == 8);
  std::vector<float> moved;
  for (const auto& p : scene.model.positions)
    moved.insert(moved.end(), {float(p.x + 0.6), float(p.y), float(p.z)});
  glBindBuffer(GL_ARRAY_BUFFER, buffers.positionBuffer());
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(moved.size() * sizeof(float)), moved.data());
  const std::vector<glm::dvec3> ignored(3);  // wrong size, but not read
  in.gpuPositions = true;
  in.of("green").positions = &ignored;
  renderer.render(in, fb);
  const Image gpu = fb.read();
  keep(gpu, "cube_gpu_positions");
  const glm::ivec2 shifted = pixelOf(renderer, in, {1.1, 0.0, 0.0});
  CHECK(isBackground(cpu, shifted.x, shifted.y));
  CHECK_FALSE(isBackground(gpu, shifted.x, shifted.y));
  // Flat normals: across the front (+z) face the colour varies less than with the CPU path's
  // smooth vertex normals (only the headlight direction changes), with a clear step to the +x face.
  const glm::ivec2 a = pixelOf(renderer, in, {0.3, -0.2, 0.5});
  const glm::ivec2 b = pixelOf(renderer, in, {0.9, 0.2, 0.5});
  const glm::ivec2 side = pixelOf(renderer, in, {1.1, 0.0, 0.0});
  const glm::vec3 ca = colourAt(gpu, a.x, a.y), cb = colourAt(gpu, b.x, b.y);
  CHECK(distance(ca, colourAt(gpu, side.x, side.y)) > 0.08f);
  CHECK(ca.z > 0.3f);
  std::vector<glm::dvec3> movedOnCpu;
  for (const auto& p : scene.model.positions) movedOnCpu.push_back(p + glm::dvec3(0.6, 0.0, 0.0));
  in.gpuPositions = false;
  in.of("green").positions = &movedOnCpu;
  renderer.render(in, fb);
  const Image smooth = fb.read();
  CHECK_FALSE(isBackground(smooth, shifted.x, shifted.y));
  CHECK(distance(ca, cb) < 0.5f * distance(colourAt(smooth, a.x, a.y), colourAt(smooth, b.x, b.y)));

  // autoFrame frames what the buffer holds, as the CPU path frames its positions.
  scene.camera.autoFrame = true;
  const Camera onCpu = renderer.layout(in, kW, kH)[0].camera;
  in.gpuPositions = true;
  const Camera onGpu = renderer.layout(in, kW, kH)[0].camera;
  CHECK(onGpu.target.x == Approx(onCpu.target.x).margin(1e-6));
  CHECK(onGpu.target.x == Approx(0.6).margin(1e-6));
  CHECK(onGpu.distance == Approx(onCpu.distance).epsilon(1e-6));
  CHECK_THROWS_AS(renderer.modelBuffers("side-by-side"), InvalidInput);
}

TEST_CASE("bad sizes and indices are rejected", "[render][scene]") {
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(16, 12);
  Scene scene = cubeScene();
  FrameInput in;
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);  // no scene
  in.scene = &scene;
  const std::vector<glm::dvec3> shortPositions(5);
  in.of("green").positions = &shortPositions;
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);
  in.of("green").positions = nullptr;
  const std::vector<float> shortRatios(3, 1.0f);
  in.of("mvc").distortion = &shortRatios;
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);
  in.of("mvc").distortion = nullptr;
  CHECK_THROWS_AS(renderer.render(in, fb.handle(), 0, 12), InvalidInput);
  CHECK_THROWS_AS(Framebuffer(0, 12), InvalidInput);
  Scene bad = scene;
  bad.dim = 4;
  in.scene = &bad;
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);
  bad = scene;
  bad.deformedCage3.faces[0][1] = 42;
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);
  bad = scene;
  bad.model.triangles[3][2] = -1;
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);
  bad = scene;
  bad.model.colours.resize(2);
  CHECK_THROWS_AS(renderer.render(in, fb), InvalidInput);
  // And the renderer still draws afterwards.
  in.scene = &scene;
  CHECK_NOTHROW(renderer.render(in, fb));
  CHECK_NOTHROW(renderer.render(in, fb.handle(), 1, 1));
}

TEST_CASE("closed models drawn with their back faces culled look as when drawn whole",
          "[render][scene][cull]") {
  // A small triangle hidden inside the cube makes the mesh open, so it is drawn without culling;
  // the closed cube (culled) must give the same pixels, whichever way it winds. Culling the wrong
  // side would show the far faces of the inward-wound cube.
  auto ctx = openContext();
  if (!ctx) return;
  SceneRenderer renderer;
  Framebuffer fb(kW, kH);
  for (const bool inward : {false, true}) {
    Scene closed = cubeScene();
    if (inward)
      for (auto& t : closed.model.triangles) std::swap(t[1], t[2]);
    Scene open = closed;
    const int base = int(open.model.positions.size());
    open.model.positions.push_back({-0.1, -0.1, 0.0});
    open.model.positions.push_back({0.1, -0.1, 0.0});
    open.model.positions.push_back({0.0, 0.1, 0.0});
    open.model.triangles.push_back({base, base + 1, base + 2});
    for (Scene* s : {&closed, &open}) {
      s->camera.autoFrame = false;
      s->camera.target = glm::dvec3(0.0);
      s->camera.distance = 4.0;
    }
    FrameInput in;
    in.scene = &closed;
    renderer.render(in, fb);
    const Image culled = fb.read();
    in.scene = &open;
    renderer.render(in, fb);
    const Image whole = fb.read();
    keep(culled, inward ? "cube_inward_culled" : "cube_culled");
    INFO((inward ? "wound inward" : "wound outward"));
    CHECK_FALSE(isBackground(culled, kW / 2, kH / 2));
    CHECK(countDifferent(culled, whole, 0, 0, kW, kH) == 0);
  }
}
