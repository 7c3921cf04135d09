// Shared by the scene renderer's drawing files (render/scene_renderer.cpp, cage_drawing.cpp,
// legend_drawing.cpp, histogram_drawing.cpp): batches of 2D geometry, size rules of the panels,
// the cage geometry of a frame. Internal to render/.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "render/gl.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"

namespace gc {
namespace scene_drawing {

inline glm::vec4 rgba(const glm::vec3& c, float a) {
  return glm::vec4(c, a);
}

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
inline glm::mat4 pixelMatrix(glm::ivec2 frame) {
  return glm::ortho(0.0f, float(frame.x), float(frame.y), 0.0f, -1.0f, 1.0f);
}

/// "1", "3", "10", "2.5": up to three significant digits, no trailing zeros.
inline std::string formatTick(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

/// Counts as "1", "10", "100", "1k", "10k", "100k", "1M", ...
inline std::string formatCount(double v) {
  if (v >= 1e9) return formatTick(v / 1e9) + "G";
  if (v >= 1e6) return formatTick(v / 1e6) + "M";
  if (v >= 1e3) return formatTick(v / 1e3) + "k";
  return formatTick(v);
}

inline int labelFontSize(int frameHeight) {
  return std::clamp(int(std::lround(frameHeight / 36.0)), 11, 22);
}
inline int tickFontSize(int frameHeight) {
  return std::clamp(labelFontSize(frameHeight) - 3, 9, 15);
}
/// Size factor of the panels (labels, legend, histogram): 1 up to 720 pixels high, then growing.
inline float uiScale(int frameHeight) {
  return std::clamp(float(frameHeight) / 720.0f, 1.0f, 3.0f);
}
/// Size factor of the cage's lines: they also shrink in small frames (down to 0.6 at 432
/// pixels high and below) so that a coarse cage does not bury a small model.
inline float cageScale(int frameHeight) {
  return std::clamp(float(frameHeight) / 720.0f, 0.6f, 3.0f);
}
/// Size factor of the cage's vertex discs: in small frames as small as 0.45 for a 3D cage (its
/// many vertices crowd the model), 0.6 for a 2D one (a sparse outline whose vertices must show).
inline float discScale(int frameHeight, bool is3d) {
  return std::clamp(float(frameHeight) / 720.0f, is3d ? 0.45f : 0.6f, 3.0f);
}
/// Space around the panels and between them and the views.
inline int panelGap(int frameHeight) {
  return std::clamp(int(std::lround(frameHeight / 60.0)), 4, 24);
}

inline const char* const kLegendTitle = "σmax/σmin";

/// The named method's frame of `in` (an empty one, the rest pose, when it has none).
inline const ModelFrame& frameOf(const FrameInput& in, const std::string& method) {
  static const ModelFrame rest;
  const auto it = in.methods.find(method);
  return it == in.methods.end() ? rest : it->second;
}

inline const std::vector<glm::dvec3>& positionsOf(const FrameInput& in, const std::string& method) {
  const ModelFrame& f = frameOf(in, method);
  return (in.gpuPositions || !f.positions) ? in.scene->model.positions : *f.positions;
}

inline void checkGl(const char* where) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", unsigned(error));
  throw GlError(std::string("render: OpenGL error ") + code + " in " + where);
}

}  // namespace scene_drawing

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

struct SceneRenderer::LegendGeometry {
  glm::ivec2 size{0};  ///< the panel
  int fontSize = 0;
  float pad = 0, ascent = 0, tickLen = 0, titleW = 0;
  float barX0 = 0, barY0 = 0, barX1 = 0, barY1 = 0;  ///< the colour bar, relative to the panel
  glm::vec2 title{0.0f};                             ///< the title's baseline start, relative
  std::vector<double> ticks;
};

}  // namespace gc
