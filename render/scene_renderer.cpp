// Scene drawing: lit or textured model, cages with hidden-line ghosting, legend, labels, histogram.
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <utility>

#include "core/errors.h"
#include "core/image.h"
#include "render/colour_map.h"
#include "render/gl.h"
#include "render/gl_context.h"

namespace gc {
namespace {

// ---------------------------------------------------------------------------------------------
// Shaders

const char* kModelVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;
layout(location = 3) in vec2 aTexcoord;
layout(location = 4) in float aDistortion;
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uLogMax;
out vec3 vViewPosition;
out vec3 vNormal;
out vec3 vColour;
out vec2 vTexcoord;
out float vMapT;
void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  vViewPosition = p.xyz;
  vNormal = mat3(uView) * aNormal;
  vColour = aColour;
  vTexcoord = aTexcoord;
  vMapT = aDistortion < 0.0 ? -1.0 : log(max(aDistortion, 1.0)) / uLogMax;
  gl_Position = uProjection * p;
}
)";

// Colour modes: 0 material, 1 vertex colours, 2 texture, 3 distortion. Output is premultiplied.
const char* kModelFragment = R"(#version 330 core
in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vColour;
in vec2 vTexcoord;
in float vMapT;
uniform int uColourMode;
uniform int uTextureAlpha;
uniform int uLit;
uniform int uScreenNormals;
uniform vec3 uMaterial;
uniform vec3 uFillDirection;
uniform vec3 uMap[9];
uniform sampler2D uTexture;
out vec4 fragColour;
vec3 colourMap(float t) {
  float x = clamp(t, 0.0, 1.0) * 8.0;
  int i = min(int(x), 7);
  return mix(uMap[i], uMap[i + 1], x - float(i));
}
void main() {
  vec4 base = vec4(uMaterial, 1.0);
  if (uColourMode == 1) {
    base.rgb = vColour;
  } else if (uColourMode == 2) {
    base = texture(uTexture, vTexcoord);
  } else if (uColourMode == 3) {
    base.rgb = vMapT < 0.0 ? vec3(0.5) : colourMap(vMapT);
    if (uTextureAlpha == 1) base *= texture(uTexture, vTexcoord).a;
  }
  if (base.a < 0.002) discard;
  if (uLit == 1) {
    vec3 n = uScreenNormals == 1 ? cross(dFdx(vViewPosition), dFdy(vViewPosition)) : vNormal;
    float len = length(n);
    n = len > 1e-30 ? n / len : vec3(0.0, 0.0, 1.0);
    vec3 toEye = normalize(-vViewPosition);
    if (dot(n, toEye) < 0.0) n = -n;
    float head = max(dot(n, toEye), 0.0);
    float fill = max(dot(n, uFillDirection), 0.0);
    float specular = pow(head, 40.0);
    // Distortion colours keep closer to the legend (more ambient, a little less contrast), yet
    // shaded enough for the shape to read.
    if (uColourMode == 3) {
      // Viridis' low end is dark, so the shape reads by a light rim and highlight in white too.
      float rim = pow(1.0 - head, 3.0);
      base.rgb = base.rgb * (0.30 + 0.70 * head + 0.20 * fill) +
                 vec3(0.10 * specular + 0.22 * rim) * base.a;
    }
    else
      base.rgb = base.rgb * (0.26 + 0.62 * head + 0.24 * fill) + vec3(0.12 * specular) * base.a;
  }
  fragColour = base;
}
)";

const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColour;
uniform mat4 uMatrix;
uniform vec4 uTint;
out vec4 vColour;
void main() {
  vColour = aColour * uTint;
  gl_Position = uMatrix * vec4(aPosition, 1.0);
}
)";

const char* kFlatFragment = R"(#version 330 core
in vec4 vColour;
out vec4 fragColour;
void main() { fragColour = vColour; }
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uMatrix;
void main() { gl_Position = uMatrix * vec4(aPosition, 1.0); }
)";

// Each line becomes a screen-aligned quad uHalfWidth pixels either side (plus one pixel that fades
// out), extended by the half width at both ends so that joints close.
const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 uViewportSize;
uniform float uHalfWidth;
out float gDistance;
void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;
  vec2 s0 = p0.xy / p0.w * 0.5 * uViewportSize;
  vec2 s1 = p1.xy / p1.w * 0.5 * uViewportSize;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x);
  float h = uHalfWidth + 1.0;
  vec2 toNdc = 2.0 / uViewportSize;
  vec2 a = (-dir * uHalfWidth + side * h) * toNdc;
  vec2 b = (-dir * uHalfWidth - side * h) * toNdc;
  vec2 c = (dir * uHalfWidth + side * h) * toNdc;
  vec2 e = (dir * uHalfWidth - side * h) * toNdc;
  gl_Position = vec4(p0.xy + a * p0.w, p0.zw); gDistance = h; EmitVertex();
  gl_Position = vec4(p0.xy + b * p0.w, p0.zw); gDistance = -h; EmitVertex();
  gl_Position = vec4(p1.xy + c * p1.w, p1.zw); gDistance = h; EmitVertex();
  gl_Position = vec4(p1.xy + e * p1.w, p1.zw); gDistance = -h; EmitVertex();
  EndPrimitive();
}
)";

const char* kLineFragment = R"(#version 330 core
in float gDistance;
uniform float uHalfWidth;
uniform vec4 uColour;
out vec4 fragColour;
void main() {
  float coverage = clamp(uHalfWidth + 0.5 - abs(gDistance), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  fragColour = vec4(uColour.rgb, uColour.a * coverage);
}
)";

const char* kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uMatrix;
uniform float uPointSize;
void main() {
  gl_Position = uMatrix * vec4(aPosition, 1.0);
  gl_PointSize = uPointSize;
}
)";

// A disc with an anti-aliased rim and an outline ring.
const char* kPointFragment = R"(#version 330 core
uniform float uPointSize;
uniform float uOutlineWidth;
uniform vec4 uFill;
uniform vec4 uOutline;
out vec4 fragColour;
void main() {
  float r = length(gl_PointCoord - vec2(0.5)) * uPointSize;
  float radius = 0.5 * uPointSize - 0.5;
  float coverage = clamp(radius + 0.5 - r, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float ring = clamp(r - (radius - uOutlineWidth) + 0.5, 0.0, 1.0);
  vec4 c = mix(uFill, uOutline, ring);
  fragColour = vec4(c.rgb, c.a * coverage);
}
)";

// ---------------------------------------------------------------------------------------------
// Small geometry helpers

glm::vec4 rgba(const glm::vec3& c, float a) {
  return glm::vec4(c, a);
}

}  // namespace

/// Coloured triangles for the flat program.
struct SceneRenderer::FlatBatch {
  std::vector<glm::vec3> points;
  std::vector<glm::vec4> colours;
  std::vector<unsigned> indices;

  void rect(float x0, float y0, float x1, float y1, const glm::vec4& top, const glm::vec4& bottom) {
    const unsigned base = unsigned(points.size());
    points.insert(points.end(), {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}});
    colours.insert(colours.end(), {top, top, bottom, bottom});
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  void rect(float x0, float y0, float x1, float y1, const glm::vec4& c) {
    rect(x0, y0, x1, y1, c, c);
  }
  /// A border of `w` pixels just inside [x0, x1] x [y0, y1].
  void outline(float x0, float y0, float x1, float y1, float w, const glm::vec4& c) {
    rect(x0, y0, x1, y0 + w, c);
    rect(x0, y1 - w, x1, y1, c);
    rect(x0, y0 + w, x0 + w, y1 - w, c);
    rect(x1 - w, y0 + w, x1, y1 - w, c);
  }
};

namespace {

/// Points and index pairs for the line program.
struct LineBatch {
  std::vector<glm::vec3> points;
  std::vector<unsigned> indices;
  void add(const glm::vec3& a, const glm::vec3& b) {
    indices.push_back(unsigned(points.size()));
    points.push_back(a);
    indices.push_back(unsigned(points.size()));
    points.push_back(b);
  }
};

/// Top-down pixels of a frame -> clip space.
glm::mat4 pixelMatrix(glm::ivec2 frame) {
  return glm::ortho(0.0f, float(frame.x), float(frame.y), 0.0f, -1.0f, 1.0f);
}

/// "1", "3", "10", "2.5": up to three significant digits, no trailing zeros.
std::string formatTick(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

/// Counts as "1", "10", "100", "1k", "10k", "100k", "1M", ...
std::string formatCount(double v) {
  if (v >= 1e9) return formatTick(v / 1e9) + "G";
  if (v >= 1e6) return formatTick(v / 1e6) + "M";
  if (v >= 1e3) return formatTick(v / 1e3) + "k";
  return formatTick(v);
}

double sanitisedMax(double distortionMax) {
  if (!std::isfinite(distortionMax) || !(distortionMax > 1.0)) return 10.0;
  return std::max(distortionMax, 1.01);
}

/// Tick values on the log distortion axis 1..maxRatio: 1, 3, 10, 30, ... and maxRatio itself,
/// leaving out nice values too close (in log distance) to the top.
std::vector<double> distortionTicks(double maxRatio) {
  const double logMax = std::log(maxRatio);
  std::vector<double> ticks;
  for (double decade = 1.0; decade <= maxRatio * (1 + 1e-9); decade *= 10.0)
    for (double m : {1.0, 3.0}) {
      const double v = decade * m;
      if (v <= maxRatio * (1 + 1e-9) && std::log(maxRatio / v) > 0.18 * logMax) ticks.push_back(v);
    }
  ticks.push_back(maxRatio);
  return ticks;
}

int labelFontSize(int frameHeight) {
  return std::clamp(int(std::lround(frameHeight / 36.0)), 11, 22);
}
int tickFontSize(int frameHeight) {
  return std::clamp(labelFontSize(frameHeight) - 3, 9, 15);
}
/// Size factor of the panels (labels, legend, histogram): 1 up to 720 pixels high, then growing.
float uiScale(int frameHeight) {
  return std::clamp(float(frameHeight) / 720.0f, 1.0f, 3.0f);
}
/// Size factor of the cage's lines: they also shrink in small frames (down to 0.6 at 432
/// pixels high and below) so that a coarse cage does not bury a small model.
float cageScale(int frameHeight) {
  return std::clamp(float(frameHeight) / 720.0f, 0.6f, 3.0f);
}
/// Size factor of the cage's vertex discs: in small frames as small as 0.45 for a 3D cage (its
/// many vertices crowd the model), 0.6 for a 2D one (a sparse outline whose vertices must show).
float discScale(int frameHeight, bool is3d) {
  return std::clamp(float(frameHeight) / 720.0f, is3d ? 0.45f : 0.6f, 3.0f);
}
/// Space around the panels and between them and the views.
int panelGap(int frameHeight) {
  return std::clamp(int(std::lround(frameHeight / 60.0)), 4, 24);
}

const char* const kLegendTitle = "σmax/σmin";

std::vector<ViewMode> shownMethods(const Scene& scene) {
  if (scene.view == ViewMode::SideBySide) return {ViewMode::Green, ViewMode::Mvc};
  return {scene.view};
}

const ModelFrame& frameOf(const FrameInput& in, ViewMode method) {
  return method == ViewMode::Mvc ? in.mvc : in.green;
}

const std::vector<glm::dvec3>& positionsOf(const FrameInput& in, ViewMode method) {
  const ModelFrame& f = frameOf(in, method);
  return (in.gpuPositions || !f.positions) ? in.scene->model.positions : *f.positions;
}

void checkGl(const char* where) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", unsigned(error));
  throw GlError(std::string("render: OpenGL error ") + code + " in " + where);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Cage geometry for one frame: float vertices, edges, exit faces.

struct SceneRenderer::CageGeometry {
  std::vector<glm::vec3> vertices;
  std::vector<unsigned> edges;          // pairs
  std::vector<unsigned> softEdges;      // pairs: 3D quad diagonals (see from())
  std::vector<unsigned> exitEdges;      // pairs (2D exit faces; 3D exit triangles' edges)
  std::vector<unsigned> exitTriangles;  // triples (3D)

  /// Edges of a 3D cage that only split a flat quad of `reference` (the rest cage, same faces) in
  /// two triangles go to softEdges: both triangles beside them lie in one plane and the edge is
  /// the longest side of each (so the lines of a subdivided flat face stay edges).
  template <int D>
  static CageGeometry from(const Cage<D>& cage, const std::vector<int>& exitFaces,
                           const char* which, const Cage<D>* reference = nullptr) {
    CageGeometry g;
    const std::size_t n = cage.vertices.size();
    g.vertices.reserve(n);
    for (const auto& v : cage.vertices) {
      glm::vec3 p(0.0f);
      for (int k = 0; k < D; ++k) p[k] = float(v[k]);
      g.vertices.push_back(p);
    }
    for (std::size_t f = 0; f < cage.faces.size(); ++f)
      for (int v : cage.faces[f])
        if (v < 0 || std::size_t(v) >= n)
          throw InvalidInput(std::string("render: ") + which + " cage face " + std::to_string(f) +
                             " has vertex " + std::to_string(v) + " (the cage has " +
                             std::to_string(n) + ")");
    std::vector<std::pair<unsigned, unsigned>> edges;
    for (const auto& face : cage.faces)
      for (int k = 0; k < D; ++k) {
        if (D == 2 && k == 1) break;
        const unsigned a = unsigned(face[k]), b = unsigned(face[(k + 1) % D]);
        if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<char> soft(edges.size(), 0);
    if (D == 3 && reference && reference->vertices.size() == n &&
        reference->faces.size() == cage.faces.size()) {
      // Per edge: the faces beside it, whether it is the strict longest side of each, the normals.
      std::vector<int> count(edges.size(), 0), longest(edges.size(), 0);
      std::vector<glm::dvec3> normal(edges.size(), glm::dvec3(0.0));
      std::vector<char> flat(edges.size(), 1);
      for (const auto& face : reference->faces) {
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k)
          for (int d = 0; d < D; ++d) p[k][d] = reference->vertices[std::size_t(face[k % D])][d];
        const glm::dvec3 nf = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double area = glm::length(nf);
        for (int k = 0; k < 3; ++k) {
          const unsigned a = unsigned(face[k % D]), b = unsigned(face[(k + 1) % D]);
          const auto it = std::lower_bound(edges.begin(), edges.end(),
                                           std::make_pair(std::min(a, b), std::max(a, b)));
          if (it == edges.end() || *it != std::make_pair(std::min(a, b), std::max(a, b))) continue;
          const std::size_t e = std::size_t(it - edges.begin());
          const double len = glm::length(p[(k + 1) % 3] - p[k]);
          const double other = std::max(glm::length(p[(k + 2) % 3] - p[(k + 1) % 3]),
                                        glm::length(p[k] - p[(k + 2) % 3]));
          if (len > 1.0001 * other) ++longest[e];
          if (!(area > 0.0)) flat[e] = 0;
          const glm::dvec3 unit = area > 0.0 ? nf / area : glm::dvec3(0.0);
          if (count[e] == 1 && glm::dot(normal[e], unit) < 1.0 - 1e-9) flat[e] = 0;
          normal[e] = unit;
          ++count[e];
        }
      }
      for (std::size_t e = 0; e < edges.size(); ++e)
        soft[e] = count[e] == 2 && longest[e] == 2 && flat[e];
    }
    for (std::size_t e = 0; e < edges.size(); ++e)
      (soft[e] ? g.softEdges : g.edges)
          .insert(soft[e] ? g.softEdges.end() : g.edges.end(), {edges[e].first, edges[e].second});
    // 3D: the exit triangles, and the outline of the region they cover (edges of one of them only,
    // so that the fan of a triangulated cap does not show).
    std::vector<std::pair<unsigned, unsigned>> exitSides;
    for (int f : exitFaces) {
      if (f < 0 || std::size_t(f) >= cage.faces.size()) continue;
      const auto& face = cage.faces[std::size_t(f)];
      if (D == 2) {
        g.exitEdges.insert(g.exitEdges.end(), {unsigned(face[0]), unsigned(face[1])});
      } else {
        for (int k = 0; k < D; ++k) {
          g.exitTriangles.push_back(unsigned(face[k]));
          const unsigned a = unsigned(face[k]), b = unsigned(face[(k + 1) % D]);
          exitSides.emplace_back(std::min(a, b), std::max(a, b));
        }
      }
    }
    std::sort(exitSides.begin(), exitSides.end());
    for (std::size_t i = 0; i < exitSides.size();) {
      std::size_t j = i;
      while (j < exitSides.size() && exitSides[j] == exitSides[i]) ++j;
      if (j - i == 1)
        g.exitEdges.insert(g.exitEdges.end(), {exitSides[i].first, exitSides[i].second});
      i = j;
    }
    return g;
  }
};

// ---------------------------------------------------------------------------------------------

bool SceneRenderer::ModelKey::operator==(const ModelKey& o) const {
  return positions == o.positions && triangles == o.triangles && texture == o.texture &&
         numPositions == o.numPositions && numTriangles == o.numTriangles &&
         numColours == o.numColours && numTexcoords == o.numTexcoords && dim == o.dim;
}

SceneRenderer::SceneRenderer(const std::string& fontPath)
    : modelProgram_("model", ShaderSources{kModelVertex, "", kModelFragment, {}}),
      flatProgram_("flat", ShaderSources{kFlatVertex, "", kFlatFragment, {}}),
      lineProgram_("line", ShaderSources{kLineVertex, kLineGeometry, kLineFragment, {}}),
      pointProgram_("point", ShaderSources{kPointVertex, "", kPointFragment, {}}) {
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

SceneRenderer::~SceneRenderer() {
  if (texture_) glDeleteTextures(1, &texture_);
  glDeleteBuffers(1, &streamIndices_);
  glDeleteBuffers(1, &streamColours_);
  glDeleteBuffers(1, &streamVertices_);
  glDeleteVertexArrays(1, &streamVao_);
}

ModelBuffers& SceneRenderer::modelBuffers(ViewMode method) {
  if (method == ViewMode::SideBySide)
    throw InvalidInput("render: model buffers exist per method (Green or Mvc), not side-by-side");
  return method == ViewMode::Mvc ? mvc_ : green_;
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
  if (modelValid_ && key == modelKey_) return;
  modelValid_ = false;
  green_.setModel(m, scene.dim == 3);
  mvc_.setModel(m, scene.dim == 3);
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
    std::fprintf(stderr, "greencage: warning: %s\n", textureWarning_.c_str());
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

struct SceneRenderer::LegendGeometry {
  glm::ivec2 size{0};  ///< the panel
  int fontSize = 0;
  float pad = 0, ascent = 0, tickLen = 0, titleW = 0;
  float barX0 = 0, barY0 = 0, barX1 = 0, barY1 = 0;  ///< the colour bar, relative to the panel
  glm::vec2 title{0.0f};                             ///< the title's baseline start, relative
  std::vector<double> ticks;
};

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

SceneRenderer::LegendGeometry SceneRenderer::legendGeometry(double maxRatio, glm::ivec2 frame,
                                                            bool horizontal) const {
  LegendGeometry g;
  g.fontSize = tickFontSize(frame.y);
  const int f = g.fontSize;
  const float s = uiScale(frame.y);
  g.ticks = distortionTicks(maxRatio);
  g.pad = std::round(5.0f * s);
  g.ascent = text_ ? std::ceil(text_->ascent(f)) : 0.0f;
  const float descent = text_ ? std::ceil(text_->descent(f)) : 0.0f;
  g.titleW = text_ ? std::ceil(text_->measure(kLegendTitle, f)) : 0.0f;
  float labelW = 0.0f;
  for (double t : g.ticks)
    labelW = std::max(labelW, text_ ? text_->measure(formatTick(t), f) : 0.0f);
  const float thickness = std::round(std::max(8.0f, f * 0.9f));
  g.tickLen = std::round(3.0f * s);
  const float pad = g.pad;
  if (!horizontal) {
    // Title on top, the bar below it on the right, tick labels to its left.
    const float barH = std::round(std::clamp(0.42f * frame.y, 40.0f, 320.0f));
    const float titleH = text_ ? g.ascent + pad : 0.0f;
    const float w = std::ceil(std::max(g.titleW, labelW + g.tickLen + 2.0f + thickness)) + 2 * pad;
    g.barX1 = w - pad;
    g.barX0 = g.barX1 - thickness;
    // Room under the title for the top tick's label, which reaches above the bar's top.
    g.barY0 = pad + titleH + std::round(0.5f * f);
    g.barY1 = g.barY0 + barH;
    const float h = g.barY1 + std::round(0.5f * f) + pad;
    g.title = {w - pad - g.titleW, pad + g.ascent};
    g.size = glm::ivec2(int(w), int(h));
  } else {
    // The title on the left, the bar right of it, the tick labels under the bar.
    const float barL = std::round(std::clamp(0.22f * frame.x, 80.0f, 300.0f));
    const float lastHalf =
        text_ ? std::ceil(0.5f * text_->measure(formatTick(g.ticks.back()), f)) : 0.0f;
    const float firstHalf =
        text_ ? std::ceil(0.5f * text_->measure(formatTick(g.ticks.front()), f)) : 0.0f;
    g.barX0 = pad + (text_ ? g.titleW + pad : 0.0f) + firstHalf;
    g.barX1 = g.barX0 + barL;
    g.barY0 = pad;
    g.barY1 = pad + thickness;
    const float below = g.barY1 + 1.0f + g.tickLen + (text_ ? 1.0f + g.ascent + descent : 0.0f);
    g.title = {pad, std::round(0.5f * (g.barY0 + g.barY1) + 0.36f * g.ascent)};
    g.size = glm::ivec2(int(std::ceil(g.barX1 + std::max(pad, lastHalf + 2.0f))),
                        int(std::ceil(below + pad)));
  }
  return g;
}

std::vector<glm::dvec3> SceneRenderer::shownPoints(const FrameInput& in,
                                                   std::size_t maxModelPoints) const {
  const Scene& scene = *in.scene;
  std::vector<glm::dvec3> points;
  for (ViewMode m : shownMethods(scene)) {
    const ModelBuffers& buffers = m == ViewMode::Mvc ? mvc_ : green_;
    // The GPU buffers are read back only for framing (interactive callers keep autoFrame off and
    // the arrangement then follows the rest positions).
    if (in.gpuPositions && scene.camera.autoFrame && modelValid_ &&
        std::size_t(buffers.numVertices()) == scene.model.positions.size()) {
      for (const glm::vec3& p : buffers.downloadPositions()) points.push_back(glm::dvec3(p));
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
  const std::vector<ViewMode> methods = shownMethods(scene);
  const bool sideBySide = methods.size() == 2;
  bool legend = false;
  if (scene.display.distortion)
    for (ViewMode m : methods) legend = legend || frameOf(in, m).distortion != nullptr;
  const bool histogram = scene.display.histogram;
  const glm::ivec2 frame(width, height);
  const int gap = panelGap(height);
  const double maxRatio = sanitisedMax(scene.display.distortionMax);

  // Panel sizes.
  const glm::ivec2 labelSize[2] = {labelBoxSize("Green", height), labelBoxSize("MVC", height)};
  const bool labels = sideBySide && text_;
  const int labelW = std::max(labelSize[0].x, labelSize[1].x);
  const int labelH = std::max(labelSize[0].y, labelSize[1].y);
  const int stripH = labels ? labelH + 2 * gap : 0;
  const glm::ivec2 legendV = legend ? legendGeometry(maxRatio, frame, false).size : glm::ivec2(0);
  const glm::ivec2 legendH = legend ? legendGeometry(maxRatio, frame, true).size : glm::ivec2(0);
  const glm::ivec2 histSize =
      histogram ? glm::ivec2(int(std::round(std::clamp(0.32f * width, 120.0f, 380.0f))),
                             int(std::round(std::clamp(0.30f * height, 72.0f, 230.0f))))
                : glm::ivec2(0);

  struct Option {
    bool stacked, labelColumn, legendInBand;
  };
  std::vector<Option> options;
  for (bool stacked : sideBySide ? std::vector<bool>{false, true} : std::vector<bool>{false})
    for (bool labelColumn :
         stacked&& labels ? std::vector<bool>{true, false} : std::vector<bool>{false})
      for (bool inBand :
           legend ? (histogram ? std::vector<bool>{true, false} : std::vector<bool>{false, true})
                  : std::vector<bool>{false})
        options.push_back({stacked, labelColumn, inBand});

  // The points to frame: all of them for autoFrame; otherwise only to choose the arrangement, and
  // then a sample of the model's points is enough (and none when there is no choice).
  std::vector<glm::dvec3> points;
  if (scene.camera.autoFrame)
    points = shownPoints(in, 0);
  else if (options.size() > 1)
    points = shownPoints(in, 4096);
  const bool haveBounds = !points.empty();
  // How large the content appears (pixels per world unit, up to a constant) in a view this size.
  auto scaleIn = [&](const Viewport& v) {
    if (!haveBounds) return double(std::min(v.width, v.height));
    const Camera c = framePoints(scene.camera, scene.dim, points, v.aspect(), 1.15);
    return scene.dim == 2 ? v.height / c.viewHeight : v.height / c.distance;
  };

  const int minView = 24;
  auto build = [&](const Option& o, FrameLayout& out) {
    out = FrameLayout();
    out.stacked = o.stacked;
    const bool band = histogram || (legend && o.legendInBand);
    const int top = sideBySide && !o.stacked ? stripH : 0;
    const int left = o.stacked && o.labelColumn ? labelW + 2 * gap : 0;
    const int right = legend && !o.legendInBand ? legendV.x + 2 * gap : 0;
    const int bandH =
        band ? std::max(histSize.y, legend && o.legendInBand ? legendH.y : 0) + 2 * gap : 0;
    const Viewport area{left, top, width - left - right, height - top - bandH};
    if (area.width < minView || area.height < minView) return false;
    if (band && gap + (histogram ? histSize.x + gap : 0) +
                        (legend && o.legendInBand ? legendH.x + gap : 0) >
                    width)
      return false;
    if (legend && !o.legendInBand && legendV.y + 2 * gap > height - bandH) return false;

    std::vector<Viewport> rows;  // a view's whole rectangle (with its label strip when stacked)
    if (!sideBySide) {
      rows = {area};
    } else if (!o.stacked) {
      const int w0 = area.width / 2;
      rows = {{area.x, area.y, w0, area.height},
              {area.x + w0, area.y, area.width - w0, area.height}};
    } else {
      const int h0 = area.height / 2;
      rows = {{area.x, area.y, area.width, h0},
              {area.x, area.y + h0, area.width, area.height - h0}};
    }
    for (std::size_t k = 0; k < rows.size(); ++k) {
      Viewport v = rows[k];
      if (o.stacked && !o.labelColumn) {
        v.y += stripH;
        v.height -= stripH;
      }
      if (v.width < minView || v.height < minView) return false;
      out.views.push_back({methods[k], v, scene.camera, {}});
      if (!labels) continue;
      const glm::ivec2 box = labelSize[k];
      if (!o.stacked)
        out.labels.push_back({v.x + (v.width - box.x) / 2, (stripH - box.y) / 2, box.x, box.y});
      else if (o.labelColumn)
        out.labels.push_back({gap, v.y + (v.height - box.y) / 2, box.x, box.y});
      else
        out.labels.push_back(
            {v.x + (v.width - box.x) / 2, rows[k].y + (stripH - box.y) / 2, box.x, box.y});
    }
    if (histogram)
      out.histogram = {gap, height - bandH + (bandH - histSize.y) / 2, histSize.x, histSize.y};
    if (legend && o.legendInBand) {
      const int x0 = histogram ? 2 * gap + histSize.x : 0;
      out.legend = {x0 + (width - (histogram ? gap : 0) - x0 - legendH.x) / 2,
                    height - bandH + (bandH - legendH.y) / 2, legendH.x, legendH.y};
      out.legendHorizontal = true;
    } else if (legend) {
      out.legend = {width - gap - legendV.x, (height - bandH - legendV.y) / 2, legendV.x,
                    legendV.y};
    }
    return true;
  };

  FrameLayout best;
  double bestScale = -1.0;
  for (const Option& o : options) {
    FrameLayout candidate;
    if (!build(o, candidate)) continue;
    double scale = std::numeric_limits<double>::infinity();
    for (const ViewLayout& v : candidate.views) scale = std::min(scale, scaleIn(v.viewport));
    // A later arrangement must be clearly better to be taken.
    if (bestScale < 0.0 || scale > 1.02 * bestScale) {
      best = std::move(candidate);
      bestScale = scale;
    }
  }
  if (bestScale < 0.0) {
    // Too small for margins: the views take the frame and the panels go over them.
    best = FrameLayout();
    best.overlapping = true;
    const int w0 = sideBySide ? width / 2 : width;
    best.views.push_back({methods[0], Viewport{0, 0, w0, height}, scene.camera, {}});
    if (sideBySide)
      best.views.push_back({methods[1], Viewport{w0, 0, width - w0, height}, scene.camera, {}});
    if (labels)
      for (std::size_t k = 0; k < best.views.size(); ++k) {
        const Viewport& v = best.views[k].viewport;
        best.labels.push_back(
            {v.x + (v.width - labelSize[k].x) / 2, gap, labelSize[k].x, labelSize[k].y});
      }
    if (legend)
      best.legend = {width - gap - legendV.x, (height - legendV.y) / 2, legendV.x, legendV.y};
    if (histogram)
      best.histogram = {gap, height - gap - histSize.y, std::min(histSize.x, width - 2 * gap),
                        std::min(histSize.y, height - 2 * gap)};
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
  for (ViewMode m : {ViewMode::Green, ViewMode::Mvc}) {
    const ModelFrame& f = frameOf(in, m);
    const char* name = m == ViewMode::Mvc ? "mvc" : "green";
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
    const bool mvc = views[k].method == ViewMode::Mvc;
    drawLabel(mvc ? "MVC" : "Green", mvc ? palette::kMvcMethod : palette::kGreenMethod,
              parts.labels[k], frame);
  }
  if (parts.legend.width > 0)
    drawLegend(sanitisedMax(scene.display.distortionMax), parts.legend, parts.legendHorizontal,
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
  const ModelBuffers& buffers = modelBuffers(view.method);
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
  modelProgram_.use();
  modelProgram_.setMat4("uView", viewMatrix);
  modelProgram_.setMat4("uProjection", projection);
  modelProgram_.setFloat("uLogMax", float(std::log(sanitisedMax(scene.display.distortionMax))));
  modelProgram_.setInt("uColourMode", colourMode);
  modelProgram_.setInt("uTextureAlpha", textured ? 1 : 0);
  modelProgram_.setInt("uLit", is3d ? 1 : 0);
  modelProgram_.setInt("uScreenNormals", in.gpuPositions ? 1 : 0);
  modelProgram_.setVec3("uMaterial", palette::kMaterial);
  modelProgram_.setVec3("uFillDirection", glm::normalize(glm::vec3(-0.55f, 0.75f, 0.35f)));
  glm::vec3 stops[9];
  for (int i = 0; i < 9; ++i) stops[i] = viridis(i / 8.0);
  modelProgram_.setVec3Array("uMap", stops, 9);
  modelProgram_.setInt("uTexture", 0);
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
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (scene.display.wireframe && is3d) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  glBindVertexArray(buffers.triangleArray());
  glDrawElements(GL_TRIANGLES, buffers.numTriangles() * 3, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);

  if (scene.display.wireframe && buffers.numEdges() > 0) {
    flatProgram_.use();
    flatProgram_.setMat4("uMatrix", projection * viewMatrix);
    flatProgram_.setVec4("uTint", glm::vec4(1.0f));
    glVertexAttrib4f(1, 0.08f, 0.10f, 0.16f, is3d ? 0.45f : 0.35f);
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

void SceneRenderer::drawCages(const FrameInput& in, const ViewLayout& view,
                              const CageGeometry& rest, const CageGeometry& deformed,
                              glm::ivec2 frame) {
  const Scene& scene = *in.scene;
  const bool is3d = scene.dim == 3;
  const glm::mat4 matrix = glm::mat4(view.matrices.projection) * glm::mat4(view.matrices.view);
  const glm::vec2 size(view.viewport.width, view.viewport.height);
  const float s = cageScale(frame.y), d = discScale(frame.y, is3d);
  const glm::vec4 white(1.0f, 1.0f, 1.0f, 1.0f);
  blendStraight();
  glDepthMask(GL_FALSE);

  std::vector<unsigned> allVertices(deformed.vertices.size());
  for (std::size_t i = 0; i < allVertices.size(); ++i) allVertices[i] = unsigned(i);

  // Exit faces (paper section 4) under the cage lines.
  if (is3d) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    drawFlat(deformed.vertices, nullptr, deformed.exitTriangles, matrix,
             rgba(palette::kExitFace, 0.40f), GL_TRIANGLES);
  } else {
    glDisable(GL_DEPTH_TEST);
    // Kept at least 8 pixels wide in small frames: the exit faces are what a partial cage shows.
    drawLines(deformed.vertices, deformed.exitEdges, matrix, size, std::max(4.0f, 5.0f * s),
              rgba(palette::kExitFace, 0.8f));
  }

  if (scene.display.showRestCage && !rest.vertices.empty()) {
    glDisable(GL_DEPTH_TEST);
    std::vector<unsigned> restVertices(rest.vertices.size());
    for (std::size_t i = 0; i < restVertices.size(); ++i) restVertices[i] = unsigned(i);
    drawLines(rest.vertices, rest.edges, matrix, size, 0.6f * s, rgba(palette::kRestCage, 0.5f));
    drawLines(rest.vertices, rest.softEdges, matrix, size, 0.5f * s,
              rgba(palette::kRestCage, 0.3f));
    drawPoints(rest.vertices, restVertices, matrix, std::max(3.0f, std::round(5.0f * d)),
               rgba(palette::kRestCage, 0.45f), rgba(palette::kRestCage, 0.6f));
  }

  if (scene.display.showCage && !deformed.vertices.empty()) {
    if (is3d) {
      // What the model hides: faint.
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_GREATER);
      drawLines(deformed.vertices, deformed.edges, matrix, size, 0.7f * s,
                rgba(palette::kCageEdge, 0.30f));
      drawLines(deformed.vertices, deformed.softEdges, matrix, size, 0.5f * s,
                rgba(palette::kCageEdge, 0.15f));
      drawPoints(deformed.vertices, allVertices, matrix, std::max(3.0f, std::round(7.0f * d)),
                 rgba(palette::kCageVertex, 0.30f), rgba(palette::kCageEdge, 0.30f));
      glDepthFunc(GL_LEQUAL);
      drawLines(deformed.vertices, deformed.exitEdges, matrix, size, 1.6f * s,
                rgba(palette::kExitFace, 0.95f));
    }
    // Quad diagonals: thin and light, so that the cage reads as its quads.
    drawLines(deformed.vertices, deformed.softEdges, matrix, size, 0.55f * s,
              rgba(palette::kCageEdge, 0.45f));
    drawLines(deformed.vertices, deformed.edges, matrix, size, 2.2f * s,
              glm::vec4(1.0f, 1.0f, 1.0f, is3d ? 0.35f : 0.55f));
    drawLines(deformed.vertices, deformed.edges, matrix, size, 1.0f * s,
              rgba(palette::kCageEdge, 1.0f));
    drawPoints(deformed.vertices, allVertices, matrix, 2.0f * std::round(5.0f * d) + 1.0f,
               rgba(palette::kCageVertex, 1.0f), white);
  }

  std::vector<unsigned> selected;
  for (int v : in.selectedVertices)
    if (v >= 0 && std::size_t(v) < deformed.vertices.size()) selected.push_back(unsigned(v));
  if (!selected.empty()) {
    glDisable(GL_DEPTH_TEST);
    drawPoints(deformed.vertices, selected, matrix,
               2.0f * std::round(6.5f * std::max(d, 0.6f)) + 1.0f,
               rgba(palette::kSelectedVertex, 1.0f), white);
  }
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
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

void SceneRenderer::drawLegend(double distortionMax, const Viewport& where, bool horizontal,
                               glm::ivec2 frame) {
  const LegendGeometry g = legendGeometry(distortionMax, frame, horizontal);
  const float x0 = float(where.x), y0 = float(where.y);
  const float x1 = x0 + float(g.size.x), y1 = y0 + float(g.size.y);
  const float barX0 = x0 + g.barX0, barX1 = x0 + g.barX1;
  const float barY0 = y0 + g.barY0, barY1 = y0 + g.barY1;
  const glm::vec4 axis(0.25f, 0.27f, 0.32f, 1.0f);
  const double logMax = std::log(distortionMax);

  FlatBatch panel;
  panel.rect(x0, y0, x1, y1, glm::vec4(1.0f, 1.0f, 1.0f, 0.78f));
  panel.outline(x0, y0, x1, y1, 1.0f, glm::vec4(0.45f, 0.48f, 0.55f, 0.5f));
  // The map is linear between its nine stops, so eight gradient quads reproduce it exactly.
  for (int i = 0; i < 8; ++i) {
    const glm::vec4 a = rgba(viridis(i / 8.0), 1.0f), b = rgba(viridis((i + 1) / 8.0), 1.0f);
    if (!horizontal) {
      const float ya = barY1 - (barY1 - barY0) * (i + 1) / 8.0f;
      const float yb = barY1 - (barY1 - barY0) * i / 8.0f;
      panel.rect(barX0, ya, barX1, yb, b, a);
    } else {
      // Left to right: a quad per stop interval, its left edge colour a and right edge b.
      const float xa = barX0 + (barX1 - barX0) * i / 8.0f;
      const float xb = barX0 + (barX1 - barX0) * (i + 1) / 8.0f;
      const unsigned base = unsigned(panel.points.size());
      panel.points.insert(panel.points.end(),
                          {{xa, barY0, 0}, {xb, barY0, 0}, {xb, barY1, 0}, {xa, barY1, 0}});
      panel.colours.insert(panel.colours.end(), {a, b, b, a});
      panel.indices.insert(panel.indices.end(),
                           {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  panel.outline(barX0 - 1, barY0 - 1, barX1 + 1, barY1 + 1, 1.0f, axis);
  std::vector<float> tickPos;
  for (double t : g.ticks) {
    const float f = float(std::log(t) / logMax);
    if (!horizontal) {
      const float y = std::round(barY1 - (barY1 - barY0) * f);
      tickPos.push_back(y);
      panel.rect(barX0 - 1 - g.tickLen, y - 0.5f, barX0 - 1, y + 0.5f, axis);
    } else {
      const float x = std::round(barX0 + (barX1 - barX0) * f);
      tickPos.push_back(x);
      panel.rect(x - 0.5f, barY1 + 1, x + 0.5f, barY1 + 1 + g.tickLen, axis);
    }
  }
  drawRects(panel, frame);
  if (!text_) return;
  const glm::vec4 ink = rgba(palette::kText, 1.0f);
  text_->draw(kLegendTitle, {std::round(x0 + g.title.x), std::round(y0 + g.title.y)}, g.fontSize,
              ink, frame);
  for (std::size_t i = 0; i < g.ticks.size(); ++i) {
    const std::string label = formatTick(g.ticks[i]);
    const float w = text_->measure(label, g.fontSize);
    if (!horizontal)
      text_->draw(
          label, {std::round(barX0 - 3 - g.tickLen - w), tickPos[i] + std::round(0.36f * g.ascent)},
          g.fontSize, ink, frame);
    else
      text_->draw(label, {std::round(tickPos[i] - 0.5f * w), barY1 + 2.0f + g.tickLen + g.ascent},
                  g.fontSize, ink, frame);
  }
}

void SceneRenderer::drawHistogram(const FrameInput& in, const Viewport& where, glm::ivec2 frame) {
  const Scene& scene = *in.scene;
  const double maxRatio = sanitisedMax(scene.display.distortionMax);
  const int fontSize = tickFontSize(frame.y);
  const float s = uiScale(frame.y);
  const float pad = std::round(5.0f * s);
  const float ascent = text_ ? std::ceil(text_->ascent(fontSize)) : 0.0f;
  const float x0 = float(where.x), x1 = float(where.x + where.width);
  const float y0 = float(where.y), y1 = float(where.y + where.height);

  struct Series {
    const std::vector<float>* values;
    glm::vec3 colour;
    const char* name;
  };
  std::vector<Series> series;
  if (in.green.distortion) series.push_back({in.green.distortion, palette::kGreenMethod, "Green"});
  if (in.mvc.distortion) series.push_back({in.mvc.distortion, palette::kMvcMethod, "MVC"});

  // Axis label widths decide the plot rectangle.
  const float legendH = ascent + pad;
  const float plotX0 = x0 + pad + (text_ ? text_->measure("100k", fontSize) : 0.0f) + 4.0f * s;
  const float plotX1 = x1 - pad;
  const float plotY0 = y0 + pad + legendH + pad * 0.5f;
  const float plotY1 = y1 - pad - (text_ ? ascent + 3.0f * s : 0.0f);
  if (plotX1 - plotX0 < 10.0f || plotY1 - plotY0 < 10.0f) return;

  const int bins = std::clamp(int((plotX1 - plotX0) / (5.0f * s)), 8, 32);
  const double logMax = std::log(maxRatio);
  std::vector<std::vector<double>> counts(series.size(), std::vector<double>(bins, 0.0));
  double maxCount = 1.0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    for (float v : *series[k].values) {
      if (std::isnan(v)) continue;
      const double t = v > 1.0f ? std::log(double(v)) / logMax : 0.0;
      const int b = std::clamp(int(t * bins), 0, bins - 1);
      counts[k][b] += 1.0;
    }
    for (double c : counts[k]) maxCount = std::max(maxCount, c);
  }
  // Log counts: count c at height (1 + log10 c) / (1 + log10 top), top the decade above the max.
  const double decades = std::max(1.0, std::ceil(std::log10(maxCount) - 1e-9));
  auto countY = [&](double c) {
    return float(plotY1 - (plotY1 - plotY0) * (1.0 + std::log10(c)) / (1.0 + decades));
  };
  auto binX = [&](double b) { return float(plotX0 + (plotX1 - plotX0) * b / bins); };

  const glm::vec4 axis(0.30f, 0.32f, 0.38f, 1.0f);
  const glm::vec4 grid(0.30f, 0.32f, 0.38f, 0.15f);
  FlatBatch panel;
  panel.rect(x0, y0, x1, y1, glm::vec4(1.0f, 1.0f, 1.0f, 0.85f));
  panel.outline(x0, y0, x1, y1, 1.0f, glm::vec4(0.45f, 0.48f, 0.55f, 0.5f));
  std::vector<double> yTicks;
  for (int d = 0; d <= int(decades); ++d) yTicks.push_back(std::pow(10.0, d));
  for (double c : yTicks) {
    const float y = std::round(countY(c));
    panel.rect(plotX0, y, plotX1, y + 1.0f, grid);
    panel.rect(plotX0 - 3.0f * s, y, plotX0, y + 1.0f, axis);
  }
  const std::vector<double> xTicks = distortionTicks(maxRatio);
  for (double t : xTicks) {
    const float x = std::round(float(plotX0 + (plotX1 - plotX0) * std::log(t) / logMax));
    panel.rect(x, plotY1, x + 1.0f, plotY1 + 3.0f * s, axis);
  }
  for (std::size_t k = 0; k < series.size(); ++k)
    for (int b = 0; b < bins; ++b)
      if (counts[k][b] > 0)
        panel.rect(binX(b), countY(counts[k][b]), binX(b + 1), plotY1,
                   rgba(series[k].colour, 0.28f));
  panel.rect(plotX0 - 1.0f, plotY0, plotX0, plotY1 + 1.0f, axis);
  panel.rect(plotX0 - 1.0f, plotY1, plotX1, plotY1 + 1.0f, axis);
  drawRects(panel, frame);

  // Step outlines of each method's histogram.
  for (std::size_t k = 0; k < series.size(); ++k) {
    LineBatch steps;
    float previous = plotY1;
    for (int b = 0; b < bins; ++b) {
      const float y = counts[k][b] > 0 ? countY(counts[k][b]) : plotY1;
      steps.add({binX(b), previous, 0}, {binX(b), y, 0});
      steps.add({binX(b), y, 0}, {binX(b + 1), y, 0});
      previous = y;
    }
    steps.add({binX(bins), previous, 0}, {binX(bins), plotY1, 0});
    drawLines(steps.points, steps.indices, pixelMatrix(frame), glm::vec2(frame), 0.6f * s,
              rgba(series[k].colour, 1.0f));
  }

  if (!text_) return;
  const glm::vec4 ink = rgba(palette::kText, 1.0f);
  const float lift = std::round(0.36f * ascent);
  std::size_t step = 1;
  while ((plotY1 - plotY0) / (1.0f + float(decades)) * float(step) < fontSize * 1.1f &&
         step < yTicks.size())
    ++step;
  for (std::size_t i = 0; i < yTicks.size(); i += step) {
    const std::string label = formatCount(yTicks[i]);
    const float w = text_->measure(label, fontSize);
    text_->draw(label,
                {std::round(plotX0 - 4.0f * s - 1.0f - w), std::round(countY(yTicks[i])) + lift},
                fontSize, ink, frame);
  }
  for (double t : xTicks) {
    const std::string label = formatTick(t);
    const float w = text_->measure(label, fontSize);
    const float x = float(plotX0 + (plotX1 - plotX0) * std::log(t) / logMax);
    const float left = std::clamp(std::round(x - 0.5f * w), x0 + 2.0f, x1 - 2.0f - w);
    text_->draw(label, {left, plotY1 + std::round(3.0f * s) + ascent}, fontSize, ink, frame);
  }
  // Legend along the top: a swatch and the method name for each series, and the axis name.
  float lx = plotX0;
  const float baseline = y0 + pad + ascent;
  FlatBatch swatches;
  for (const Series& sr : series) {
    const float sw = std::round(0.7f * ascent);
    swatches.rect(lx, baseline - sw, lx + sw, baseline, rgba(sr.colour, 1.0f));
    lx += sw + 3.0f * s + text_->measure(sr.name, fontSize) + 8.0f * s;
  }
  drawRects(swatches, frame);
  lx = plotX0;
  for (const Series& sr : series) {
    const float sw = std::round(0.7f * ascent);
    text_->draw(sr.name, {lx + sw + 3.0f * s, baseline}, fontSize, ink, frame);
    lx += sw + 3.0f * s + text_->measure(sr.name, fontSize) + 8.0f * s;
  }
  const std::string axisName = "σmax/σmin";
  const float axisW = text_->measure(axisName, fontSize);
  if (lx + axisW < x1 - pad)
    text_->draw(axisName, {std::round(x1 - pad - axisW), baseline}, fontSize,
                glm::vec4(palette::kText, 0.7f), frame);
}

}  // namespace gc
