// Drawing the cages of a view: hidden-line ghosting, quad diagonals, exit faces, intersecting
// faces, vertex discs.
#include "render/scene_drawing.h"

namespace gc {

using namespace scene_drawing;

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

  // Faces that intersect another: over the cage lines, and seen through the model (they are
  // what needs fixing).
  if (scene.display.showCage && !in.intersectingFaces.empty()) {
    std::vector<unsigned> triangles, outline;
    const std::size_t n = deformed.vertices.size();
    const auto addFace = [&](const auto& face) {
      for (const int v : face)
        if (v < 0 || std::size_t(v) >= n) return;
      const int d = int(face.size());
      for (int k = 0; k < d; ++k) {
        if (d == 2 && k == 1) break;
        outline.push_back(unsigned(face[std::size_t(k)]));
        outline.push_back(unsigned(face[std::size_t((k + 1) % d)]));
      }
      if (d == 3)
        for (const int v : face) triangles.push_back(unsigned(v));
    };
    for (const int j : in.intersectingFaces) {
      if (j < 0) continue;
      if (is3d && std::size_t(j) < scene.deformedCage3.numFaces())
        addFace(scene.deformedCage3.faces[std::size_t(j)]);
      if (!is3d && std::size_t(j) < scene.deformedCage2.numFaces())
        addFace(scene.deformedCage2.faces[std::size_t(j)]);
    }
    glDisable(GL_DEPTH_TEST);
    if (is3d)
      drawFlat(deformed.vertices, nullptr, triangles, matrix,
               rgba(palette::kIntersectingFace, 0.30f), GL_TRIANGLES);
    drawLines(deformed.vertices, outline, matrix, size, is3d ? 1.6f * s : std::max(3.0f, 3.5f * s),
              rgba(palette::kIntersectingFace, 0.95f));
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

}  // namespace gc
