// Scene drawing: GL state, model buffers, the frame (views, model, labels); the cages, legend and
// histogram are drawn by cage_drawing.cpp, legend_drawing.cpp and histogram_drawing.cpp.
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <utility>

#include "core/deform/deformation_method.h"
#include "core/deform/distortion_scale.h"
#include "core/io/image.h"
#include "core/scene/scene_view.h"
#include "core/util/errors.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/scene_drawing.h"
#include "render/shader_sources.h"

namespace gc {

using namespace scene_drawing;

// ---------------------------------------------------------------------------------------------

bool SceneRenderer::ModelKey::operator==(const ModelKey& o) const {
  return positions == o.positions && triangles == o.triangles && texture == o.texture &&
         numPositions == o.numPositions && numTriangles == o.numTriangles &&
         numColours == o.numColours && numTexcoords == o.numTexcoords && dim == o.dim;
}

SceneRenderer::SceneRenderer(const std::string& fontPath)
    : flatProgram_("flat", shaderFiles("flat.vert", "", "flat.frag")),
      plainProgram_("plain", shaderFiles("plain.vert", "", "plain.frag")),
      lineProgram_("line", shaderFiles("line.vert", "line.geom", "line.frag")),
      pointProgram_("point", shaderFiles("point.vert", "", "point.frag")) {
  try {
    text_ = std::make_unique<TextRenderer>(fontPath);
  } catch (const Error& e) {
    textWarning_ = std::string("labels are not drawn: ") + e.what();
  }
  glGenVertexArrays(1, &streamVao_);
  glGenBuffers(1, &streamVertices_);
  glGenBuffers(1, &streamColours_);
  glGenBuffers(1, &streamIndices_);
  glBindVertexArray(streamVao_);
  glBindBuffer(GL_ARRAY_BUFFER, streamVertices_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, streamColours_);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, streamIndices_);
  glBindVertexArray(0);
  checkGl("SceneRenderer()");
}

const ShaderProgram& SceneRenderer::modelProgram(int colourMode, bool textureAlpha, bool lit,
                                                 bool screenNormals) {
  const int key = colourMode | (textureAlpha ? 4 : 0) | (lit ? 8 : 0) | (screenNormals ? 16 : 0);
  auto it = modelPrograms_.find(key);
  if (it == modelPrograms_.end()) {
    const ShaderSources sources = withDefines(shaderFiles("model.vert", "", "model.frag"),
                                              {{"COLOUR_MODE", colourMode},
                                               {"TEXTURE_ALPHA", textureAlpha ? 1 : 0},
                                               {"LIT", lit ? 1 : 0},
                                               {"SCREEN_NORMALS", screenNormals ? 1 : 0}});
    it = modelPrograms_.emplace(key, ShaderProgram("model", sources)).first;
  }
  return it->second;
}

SceneRenderer::~SceneRenderer() {
  if (texture_) glDeleteTextures(1, &texture_);
  glDeleteBuffers(1, &streamIndices_);
  glDeleteBuffers(1, &streamColours_);
  glDeleteBuffers(1, &streamVertices_);
  glDeleteVertexArrays(1, &streamVao_);
}

ModelBuffers& SceneRenderer::modelBuffers(const std::string& method) {
  methodInfo(method);  // throws for a name that is not registered
  const auto it = buffers_.find(method);
  if (it == buffers_.end())
    throw InvalidInput("render: no model buffers for method '" + method +
                       "' yet (prepare() makes them for the shown methods)");
  return *it->second;
}

void SceneRenderer::invalidateModel() {
  modelValid_ = false;
}

void SceneRenderer::prepare(const Scene& scene) {
  const SceneModel& m = scene.model;
  ModelKey key;
  key.positions = m.positions.data();
  key.triangles = m.triangles.data();
  key.texture = m.texture.get();
  key.numPositions = m.positions.size();
  key.numTriangles = m.triangles.size();
  key.numColours = m.colours.size();
  key.numTexcoords = m.texcoords.size();
  key.dim = scene.dim;
  const bool same = modelValid_ && key == modelKey_;
  for (const std::string& method : scene.view) {
    if (buffers_.count(method)) continue;
    methodInfo(method);  // throws for a name that is not registered
    auto made = std::make_unique<ModelBuffers>();
    if (same) made->setModel(m, scene.dim == 3);
    buffers_.emplace(method, std::move(made));
  }
  if (same) return;
  modelValid_ = false;
  for (auto& [method, buffers] : buffers_) buffers->setModel(m, scene.dim == 3);
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  if (m.texture && m.texture->width > 0 && m.texture->height > 0 && !m.texcoords.empty())
    uploadTexture(*m.texture);
  modelKey_ = key;
  modelValid_ = true;
}

void SceneRenderer::uploadTexture(const Image& picture) {
  if (picture.rgba.size() != std::size_t(picture.width) * picture.height * 4)
    throw InvalidInput("render: the model texture's pixels do not match its size");
  // A picture larger than this GL's textures are shown box-filtered down (not as an empty view).
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  textureWarning_.clear();
  Image reduced;
  if (maxSize > 0 && std::max(picture.width, picture.height) > maxSize) {
    reduced = downscaleImage(picture, maxSize);
    textureWarning_ = "the picture (" + std::to_string(picture.width) + " x " +
                      std::to_string(picture.height) + " pixels) is larger than this OpenGL's " +
                      std::to_string(maxSize) + "-pixel texture limit: it is shown at 1/" +
                      std::to_string(downscaleFactor(picture.width, picture.height, maxSize)) +
                      " resolution (" + std::to_string(reduced.width) + " x " +
                      std::to_string(reduced.height) + ")";
  }
  const Image& image = textureWarning_.empty() ? picture : reduced;
  // Premultiplied alpha (clean filtering at transparent edges); rows as stored, so that texture
  // coordinate v = 0 is the image's top row (the scene convention, v = 1 - y / height).
  std::vector<std::uint8_t> pixels(image.rgba.size());
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    const unsigned a = image.rgba[i + 3];
    for (int k = 0; k < 3; ++k) pixels[i + k] = std::uint8_t((image.rgba[i + k] * a + 127) / 255);
    pixels[i + 3] = std::uint8_t(a);
  }
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

// ---------------------------------------------------------------------------------------------
// Layout: views, and the panels in margins beside them.

glm::ivec2 SceneRenderer::labelBoxSize(const std::string& label, int frameHeight) const {
  if (!text_) return glm::ivec2(0);
  const int fontSize = labelFontSize(frameHeight);
  const float pad = std::round(fontSize * 0.4f);
  const float swatch = std::round(fontSize * 0.7f);
  const float textWidth = std::ceil(text_->measure(label, fontSize));
  const float ascent = std::ceil(text_->ascent(fontSize));
  const float descent = std::ceil(text_->descent(fontSize));
  return glm::ivec2(int(std::ceil(pad + swatch + pad * 0.8f + textWidth + pad)),
                    int(std::ceil(ascent + descent + pad)));
}

std::vector<glm::dvec3> SceneRenderer::shownPoints(const FrameInput& in,
                                                   std::size_t maxModelPoints) const {
  const Scene& scene = *in.scene;
  std::vector<glm::dvec3> points;
  for (const std::string& m : scene.view) {
    const auto buffers = buffers_.find(m);
    // The GPU buffers are read back only for framing (interactive callers keep autoFrame off and
    // the arrangement then follows the rest positions).
    if (in.gpuPositions && scene.camera.autoFrame && modelValid_ && buffers != buffers_.end() &&
        std::size_t(buffers->second->numVertices()) == scene.model.positions.size()) {
      for (const glm::vec3& p : buffers->second->downloadPositions())
        points.push_back(glm::dvec3(p));
    } else {
      const std::vector<glm::dvec3>& positions = positionsOf(in, m);
      const std::size_t step =
          maxModelPoints > 0 ? std::max<std::size_t>(1, positions.size() / maxModelPoints) : 1;
      for (std::size_t i = 0; i < positions.size(); i += step) points.push_back(positions[i]);
    }
  }
  auto addCage = [&](bool show, const auto& cage2, const auto& cage3) {
    if (!show) return;
    if (scene.dim == 2)
      for (const auto& v : cage2.vertices) points.push_back(glm::dvec3(v, 0.0));
    else
      points.insert(points.end(), cage3.vertices.begin(), cage3.vertices.end());
  };
  addCage(scene.display.showCage, scene.deformedCage2, scene.deformedCage3);
  addCage(scene.display.showRestCage, scene.restCage2, scene.restCage3);
  if (scene.dim == 2)
    for (glm::dvec3& p : points) p.z = 0.0;
  // Only the finite ones.
  points.erase(std::remove_if(points.begin(), points.end(),
                              [](const glm::dvec3& p) {
                                return !std::isfinite(p.x) || !std::isfinite(p.y) ||
                                       !std::isfinite(p.z);
                              }),
               points.end());
  return points;
}

std::vector<ViewLayout> SceneRenderer::layout(const FrameInput& in, int width, int height) const {
  return frameLayout(in, width, height).views;
}

FrameLayout SceneRenderer::frameLayout(const FrameInput& in, int width, int height) const {
  if (!in.scene) throw InvalidInput("render: no scene");
  const Scene& scene = *in.scene;
  if (scene.dim != 2 && scene.dim != 3)
    throw InvalidInput("render: scene dimension " + std::to_string(scene.dim) + " is not 2 or 3");
  const std::vector<std::string>& methods = scene.view;
  if (methods.empty() || methods.size() > std::size_t(kMaxShownMethods))
    throw InvalidInput("render: the scene shows " + std::to_string(methods.size()) +
                       " methods (1 to " + std::to_string(kMaxShownMethods) + ")");
  const bool severalViews = methods.size() > 1;
  bool legend = false;
  if (scene.display.distortion)
    for (const std::string& m : methods) legend = legend || frameOf(in, m).distortion != nullptr;
  // The legend's margin: made when it is drawn, or kept for it (in.keepLegendPlace).
  const bool legendPlace = legend || in.keepLegendPlace;
  const bool histogram = scene.display.histogram;
  const glm::ivec2 frame(width, height);
  const int gap = panelGap(height);
  const DistortionScale scale(scene.display.distortionMax);

  // Panel sizes.
  FramePanels panels;
  panels.width = width;
  panels.height = height;
  panels.views = int(methods.size());
  panels.gap = gap;
  if (severalViews && text_)
    for (const std::string& m : methods)
      panels.labels.push_back(labelBoxSize(methodInfo(m).shortLabel, height));
  panels.legend = legendPlace;
  if (legendPlace) {
    panels.legendVertical = legendGeometry(scale, frame, false).size;
    panels.legendHorizontal = legendGeometry(scale, frame, true).size;
  }
  panels.histogram = histogram;
  if (histogram)
    panels.histogramSize = glm::ivec2(int(std::round(std::clamp(0.32f * width, 120.0f, 380.0f))),
                                      int(std::round(std::clamp(0.30f * height, 72.0f, 230.0f))));

  // The points to frame: all of them for autoFrame; otherwise only to choose the arrangement, and
  // then a sample of the model's points is enough (and none when there is no choice).
  const bool choice = viewGrids(panels.views).size() > 1 || legendPlace;
  std::vector<glm::dvec3> points;
  if (scene.camera.autoFrame)
    points = shownPoints(in, 0);
  else if (choice)
    points = shownPoints(in, 4096);
  const bool haveBounds = !points.empty();
  // How large the content appears (pixels per world unit, up to a constant) in a view this size.
  auto scaleIn = [&](const Viewport& v) {
    if (!haveBounds) return double(std::min(v.width, v.height));
    const Camera c = framePoints(scene.camera, scene.dim, points, v.aspect(), 1.15);
    return scene.dim == 2 ? v.height / c.viewHeight : v.height / c.distance;
  };
  FrameLayout best = arrangeFrame(panels, scaleIn);
  if (!legend) best.legend = Viewport{};  // its place kept empty
  for (std::size_t k = 0; k < best.views.size(); ++k) {
    best.views[k].method = methods[k];
    best.views[k].camera = scene.camera;
  }

  if (scene.camera.autoFrame && haveBounds) {
    const Camera framed =
        framePoints(scene.camera, scene.dim, points, best.views[0].viewport.aspect(), 1.15);
    for (ViewLayout& v : best.views) v.camera = framed;
  }
  for (ViewLayout& v : best.views)
    v.matrices = viewMatrices(v.camera, scene.dim, v.viewport.aspect());
  return best;
}

void SceneRenderer::render(const FrameInput& in, const Framebuffer& target) {
  render(in, target.handle(), target.width(), target.height());
}

void SceneRenderer::render(const FrameInput& in, unsigned framebuffer, int width, int height) {
  if (width <= 0 || height <= 0)
    throw InvalidInput("render: frame size " + std::to_string(width) + "x" +
                       std::to_string(height) + " is not positive");
  if (!in.scene) throw InvalidInput("render: no scene");
  const Scene& scene = *in.scene;
  if (scene.dim != 2 && scene.dim != 3)
    throw InvalidInput("render: scene dimension " + std::to_string(scene.dim) + " is not 2 or 3");
  const std::size_t n = scene.model.positions.size();
  for (const auto& [name, f] : in.methods) {
    if (f.positions && !in.gpuPositions && f.positions->size() != n)
      throw InvalidInput(std::string("render: the ") + name + " model has " +
                         std::to_string(f.positions->size()) + " positions, the scene model " +
                         std::to_string(n));
    if (f.distortion && f.distortion->size() != n)
      throw InvalidInput(std::string("render: the ") + name + " model has " +
                         std::to_string(f.distortion->size()) +
                         " distortion values, the scene model " + std::to_string(n) + " points");
  }
  const CageGeometry deformed =
      scene.dim == 2
          ? CageGeometry::from(scene.deformedCage2, scene.exitFaces, "deformed")
          : CageGeometry::from(scene.deformedCage3, scene.exitFaces, "deformed", &scene.restCage3);
  const CageGeometry rest = scene.dim == 2
                                ? CageGeometry::from(scene.restCage2, {}, "rest")
                                : CageGeometry::from(scene.restCage3, {}, "rest", &scene.restCage3);

  prepare(scene);
  const FrameLayout parts = frameLayout(in, width, height);
  const std::vector<ViewLayout>& views = parts.views;
  for (const ViewLayout& v : views) {
    ModelBuffers& buffers = modelBuffers(v.method);
    if (!in.gpuPositions) buffers.uploadPositions(positionsOf(in, v.method), scene.dim == 3);
    const ModelFrame& f = frameOf(in, v.method);
    buffers.uploadDistortion(scene.display.distortion ? f.distortion : nullptr);
  }

  // A known state: nothing from the caller (ImGui, a GPU pass) leaks into the frame.
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_RASTERIZER_DISCARD);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glLineWidth(1.0f);
  glViewport(0, 0, width, height);
  glClearColor(palette::kBackgroundBottom.x, palette::kBackgroundBottom.y,
               palette::kBackgroundBottom.z, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  drawBackground(width, height);

  const glm::ivec2 frame(width, height);
  for (const ViewLayout& v : views) {
    if (v.viewport.width <= 0 || v.viewport.height <= 0) continue;
    glViewport(v.viewport.x, v.viewport.glY(height), v.viewport.width, v.viewport.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(v.viewport.x, v.viewport.glY(height), v.viewport.width, v.viewport.height);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    drawModel(in, v);
    drawCages(in, v, rest, deformed, frame);
    glDisable(GL_SCISSOR_TEST);
  }
  glViewport(0, 0, width, height);
  if (views.size() == 2) {
    // A line between the two views, across their label strip or column too.
    FlatBatch separator;
    const Viewport& a = views[0].viewport;
    const Viewport& b = views[1].viewport;
    const glm::vec4 grey(0.55f, 0.58f, 0.64f, 1.0f);
    if (!parts.stacked) {
      const float x = float(b.x);
      const float bottom = parts.overlapping ? float(height) : float(b.y + b.height);
      separator.rect(x - 1.0f, 0.0f, x + 1.0f, bottom, grey);
    } else {
      const float y = float(a.y + a.height);
      separator.rect(0.0f, y - 1.0f, float(b.x + b.width), y + 1.0f, grey);
    }
    drawRects(separator, frame);
  }
  for (std::size_t k = 0; k < parts.labels.size() && k < views.size(); ++k) {
    const MethodInfo& method = methodInfo(views[k].method);
    drawLabel(method.shortLabel, method.colour, parts.labels[k], frame);
  }
  if (parts.legend.width > 0)
    drawLegend(DistortionScale(scene.display.distortionMax), parts.legend, parts.legendHorizontal,
               frame);
  if (parts.histogram.width > 0) drawHistogram(in, parts.histogram, frame);
  glBindVertexArray(0);
  glUseProgram(0);
  checkGl("SceneRenderer::render");
}

// ---------------------------------------------------------------------------------------------
// Stream drawing

void SceneRenderer::stream(const std::vector<glm::vec3>& points,
                           const std::vector<glm::vec4>* colours,
                           const std::vector<unsigned>& indices) {
  glBindVertexArray(streamVao_);
  glBindBuffer(GL_ARRAY_BUFFER, streamVertices_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(glm::vec3)), points.data(),
               GL_STREAM_DRAW);
  if (colours) {
    glBindBuffer(GL_ARRAY_BUFFER, streamColours_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(colours->size() * sizeof(glm::vec4)), colours->data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(1);
  } else {
    glDisableVertexAttribArray(1);
    glVertexAttrib4f(1, 1.0f, 1.0f, 1.0f, 1.0f);
  }
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(unsigned)),
               indices.data(), GL_STREAM_DRAW);
}

void SceneRenderer::blendStraight() {
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void SceneRenderer::drawRects(const FlatBatch& batch, glm::ivec2 frame) {
  if (batch.indices.empty()) return;
  glDisable(GL_DEPTH_TEST);
  blendStraight();
  drawFlat(batch.points, &batch.colours, batch.indices, pixelMatrix(frame), glm::vec4(1.0f),
           GL_TRIANGLES);
}

void SceneRenderer::drawFlat(const std::vector<glm::vec3>& points,
                             const std::vector<glm::vec4>* colours,
                             const std::vector<unsigned>& indices, const glm::mat4& matrix,
                             const glm::vec4& tint, unsigned mode) {
  if (indices.empty()) return;
  flatProgram_.use();
  flatProgram_.setMat4("uMatrix", matrix);
  flatProgram_.setVec4("uTint", tint);
  stream(points, colours, indices);
  glDrawElements(GLenum(mode), GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
}

void SceneRenderer::drawLines(const std::vector<glm::vec3>& points,
                              const std::vector<unsigned>& indices, const glm::mat4& matrix,
                              glm::vec2 viewportSize, float halfWidth, const glm::vec4& colour) {
  if (indices.empty()) return;
  lineProgram_.use();
  lineProgram_.setMat4("uMatrix", matrix);
  lineProgram_.setVec2("uViewportSize", viewportSize);
  lineProgram_.setFloat("uHalfWidth", halfWidth);
  lineProgram_.setVec4("uColour", colour);
  stream(points, nullptr, indices);
  glDrawElements(GL_LINES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
}

void SceneRenderer::drawPoints(const std::vector<glm::vec3>& points,
                               const std::vector<unsigned>& indices, const glm::mat4& matrix,
                               float size, const glm::vec4& fill, const glm::vec4& outline) {
  if (indices.empty()) return;
  pointProgram_.use();
  pointProgram_.setMat4("uMatrix", matrix);
  pointProgram_.setFloat("uPointSize", size);
  pointProgram_.setFloat("uOutlineWidth", std::max(1.0f, size * 0.14f));
  pointProgram_.setVec4("uFill", fill);
  pointProgram_.setVec4("uOutline", outline);
  stream(points, nullptr, indices);
  glDrawElements(GL_POINTS, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
}

// ---------------------------------------------------------------------------------------------
// Frame parts

void SceneRenderer::drawBackground(int width, int height) {
  FlatBatch bg;
  bg.rect(0.0f, 0.0f, float(width), float(height), rgba(palette::kBackgroundTop, 1.0f),
          rgba(palette::kBackgroundBottom, 1.0f));
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  drawFlat(bg.points, &bg.colours, bg.indices, pixelMatrix({width, height}), glm::vec4(1.0f),
           GL_TRIANGLES);
}

void SceneRenderer::drawModel(const FrameInput& in, const ViewLayout& view) {
  const Scene& scene = *in.scene;
  ModelBuffers& buffers = modelBuffers(view.method);
  if (buffers.numTriangles() == 0) return;
  const bool is3d = scene.dim == 3;
  const bool textured = texture_ != 0 && buffers.hasTexcoords();
  int colourMode = 0;
  if (buffers.hasDistortion())
    colourMode = 3;
  else if (textured)
    colourMode = 2;
  else if (buffers.hasColours())
    colourMode = 1;

  const glm::mat4 viewMatrix(view.matrices.view), projection(view.matrices.projection);
  const bool textureAlpha = textured && colourMode == 3;
  const ShaderProgram& program = modelProgram(colourMode, textureAlpha, is3d, is3d && in.gpuPositions);
  program.use();
  program.setMat4("uView", viewMatrix);
  program.setMat4("uProjection", projection);
  program.setFloat("uLogMax", float(DistortionScale(scene.display.distortionMax).logTop()));
  program.setVec3("uMaterial", palette::kMaterial);
  program.setVec3("uFillDirection", glm::normalize(glm::vec3(-0.55f, 0.75f, 0.35f)));
  glm::vec3 stops[9];
  for (int i = 0; i < 9; ++i) stops[i] = distortionColourStops()[std::size_t(i)];
  program.setVec3Array("uMap", stops, 9);
  program.setInt("uTexture", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);

  // Constant values of the attributes a model lacks.
  glVertexAttrib3f(kColourAttribute, 1.0f, 1.0f, 1.0f);
  glVertexAttrib2f(kTexcoordAttribute, 0.0f, 0.0f);
  glVertexAttrib1f(kDistortionAttribute, 1.0f);

  if (is3d) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  // Only a picture's texels can be transparent (premultiplied); other fragments are opaque and
  // need no read of the frame (costly on a software rasteriser).
  if (colourMode == 2 || textureAlpha) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
  if (scene.display.wireframe && is3d) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  // A closed surface seen from outside shows only its front faces: culling the back ones halves
  // a software rasteriser's work (173K vertices on llvmpipe: 36 -> 18 ms) and changes no pixel.
  const bool cull = is3d && buffers.closedSurface();
  if (cull) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(buffers.outwardCounterClockwise() ? GL_CCW : GL_CW);
  }
  glBindVertexArray(buffers.triangleArray());
  glDrawElements(GL_TRIANGLES, buffers.numTriangles() * 3, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (cull) {
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
  }

  if (scene.display.wireframe) buffers.makeEdges();
  if (scene.display.wireframe && buffers.numEdges() > 0) {
    // Positions only (a constant colour attribute would slow llvmpipe's vertex fetch).
    plainProgram_.use();
    plainProgram_.setMat4("uMatrix", projection * viewMatrix);
    plainProgram_.setVec4("uColour", glm::vec4(0.08f, 0.10f, 0.16f, is3d ? 0.45f : 0.35f));
    if (is3d) {
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
    }
    blendStraight();
    glBindVertexArray(buffers.edgeArray());
    glDrawElements(GL_LINES, buffers.numEdges() * 2, GL_UNSIGNED_INT, nullptr);
    glDepthMask(GL_TRUE);
  }
  glBindVertexArray(0);
}

void SceneRenderer::drawLabel(const std::string& label, const glm::vec3& colour,
                              const Viewport& box, glm::ivec2 frame) {
  if (!text_ || box.width <= 0) return;
  const int fontSize = labelFontSize(frame.y);
  const float pad = std::round(fontSize * 0.4f);
  const float swatch = std::round(fontSize * 0.7f);
  const float ascent = std::ceil(text_->ascent(fontSize));
  const float x0 = float(box.x), y0 = float(box.y);
  const float x1 = float(box.x + box.width), y1 = float(box.y + box.height);
  FlatBatch panel;
  panel.rect(x0, y0, x1, y1, glm::vec4(1.0f, 1.0f, 1.0f, 0.82f));
  panel.outline(x0, y0, x1, y1, 1.0f, glm::vec4(0.45f, 0.48f, 0.55f, 0.6f));
  const float baseline = y0 + std::round(0.5f * pad) + ascent;
  const float sy = std::round(baseline - 0.5f * ascent * 0.75f - 0.5f * swatch);
  panel.rect(x0 + pad, sy, x0 + pad + swatch, sy + swatch, rgba(colour, 1.0f));
  drawRects(panel, frame);
  text_->draw(label, {x0 + pad + swatch + pad * 0.8f, baseline}, fontSize,
              rgba(palette::kText, 1.0f), frame);
}

}  // namespace gc
