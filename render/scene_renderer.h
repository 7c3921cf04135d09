// Draws a Scene (model, cages, exit faces, distortion colours, labels, histogram) into a
// framebuffer.
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/deform/deformation_method.h"
#include "core/deform/distortion_scale.h"
#include "core/scene/scene.h"
#include "render/camera.h"
#include "render/frame_layout.h"
#include "render/framebuffer.h"
#include "render/model_buffers.h"
#include "render/shader_program.h"
#include "render/text_renderer.h"

namespace gc {

/// The deformed model of one method for this frame.
struct ModelFrame {
  /// Deformed model points, one per SceneModel::positions (null: the rest positions).
  const std::vector<glm::dvec3>* positions = nullptr;
  /// sigma_max/sigma_min per model point (null: none; the model then keeps its own colours).
  const std::vector<float>* distortion = nullptr;
};

/// What render() draws: one view per method of scene->view, each reading that method's ModelFrame
/// (a method without one is drawn at rest). The histogram overlays every non-null distortion, the
/// shown methods' first (callers fill only the shown methods: one curve each).
struct FrameInput {
  const Scene* scene = nullptr;
  /// The deformed models by method name ("green", "mvc", ...); only the shown ones are read.
  std::map<std::string, ModelFrame> methods;
  /// The named method's frame, made when absent.
  ModelFrame& of(const std::string& method) { return methods[method]; }
  /// Indices of deformed-cage vertices drawn in the selection colour (out-of-range ones skipped).
  std::vector<int> selectedVertices;
  /// Faces of the deformed cage (3D triangles, 2D edges) drawn in the intersection colour: those
  /// that cross or touch another face (the editor's highlight; out-of-range ones skipped).
  std::vector<int> intersectingFaces;
  /// GPU positions: the model positions are already in modelBuffers(...).positionBuffer() (filled
  /// by a GPU deformation pass after prepare()), so ModelFrame::positions is not read; autoFrame
  /// reads the buffer back (a GPU-to-CPU copy: interactive callers keep autoFrame off); and 3D
  /// normals come from screen-space derivatives of the view-space position in the fragment shader
  /// (normalize(cross(dFdx(p), dFdy(p))): flat per pixel, turned to face the viewer) instead of the
  /// per-vertex normals recomputed on the CPU from ModelFrame::positions.
  bool gpuPositions = false;
  /// Lays the frame out as if the distortion legend were drawn, whether it is or not: a view that
  /// turns distortion colours on and off (the editor) keeps its views and the legend's place
  /// where they are; the place stays empty while the colours are off. Off: the legend's margin
  /// is made only when it is drawn (`greencage render`, one picture).
  bool keepLegendPlace = false;
};

/// The renderer's colours (RGB in [0, 1]), for tests and for UI elements that should match.
namespace palette {
inline const glm::vec3 kBackgroundTop{0.965f, 0.968f, 0.975f};
inline const glm::vec3 kBackgroundBottom{0.855f, 0.870f, 0.895f};
inline const glm::vec3 kMaterial{0.66f, 0.72f, 0.80f};  ///< neutral grey-blue
inline const glm::vec3 kCageEdge{0.10f, 0.24f, 0.50f};
inline const glm::vec3 kCageVertex{0.16f, 0.42f, 0.85f};
inline const glm::vec3 kSelectedVertex{0.95f, 0.18f, 0.12f};
inline const glm::vec3 kExitFace{1.00f, 0.55f, 0.10f};  ///< drawn translucent
/// Faces of a cage that intersect another: magenta, apart from the selection's red and the exit
/// faces' orange (3D faces translucent with their outline, 2D edges broad).
inline const glm::vec3 kIntersectingFace{0.85f, 0.05f, 0.75f};
inline const glm::vec3 kRestCage{0.35f, 0.37f, 0.42f};  ///< drawn faint
inline const glm::vec3 kText{0.10f, 0.11f, 0.14f};
}  // namespace palette

/// Draws scenes with OpenGL 3.3 core. Create and use it with one current context (GL loaded).
///
/// 3D: the model lit by a headlight and a weaker fill light (two-sided), with per-vertex normals
/// recomputed from the deformed positions each frame; an optional wireframe overlay; the deformed
/// cage as anti-aliased screen-space lines (quads from a geometry shader) and round point sprites,
/// the parts hidden by the model drawn faint, the diagonals that split the rest cage's flat quads
/// thin and light; exit faces translucent orange with their outline; faces that intersect
/// another (FrameInput::intersectingFaces) translucent magenta with their outline, drawn through
/// the model. 2D: the model unlit, textured
/// (texcoords in image order: (0, 0) is the top-left pixel of the picture, v down, i.e. v = 1 - y /
/// height for a picture spanning [0, height] with y up; alpha blended over the background) or
/// coloured. Distortion colours: viridis of log(ratio) / log(distortionMax), interpolated per
/// pixel, with a legend bar (ticks 1, 3, 10, ...). Selected vertices are drawn on top of
/// everything. Several methods: a grid of views in the order of scene.view (two: left and right,
/// or stacked when that shows the content larger), one camera, each labelled with the method's
/// short label and colour from the registry. Histogram: a panel below the views (paper figure
/// 13). Labels, legend and histogram are laid out in margins outside the views (see FrameLayout).
/// No multisampling; the same input gives the same pixels.
class SceneRenderer {
 public:
  /// Compiles the shaders and loads the label font. Without the font it still draws, only no text
  /// (textWarning() says why). Throws GlError when a shader fails.
  explicit SceneRenderer(const std::string& fontPath = TextRenderer::kDefaultFontPath);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws one frame into `target` (its whole area). Throws InvalidInput for a null scene, a
  /// dimension other than 2 or 3, positions or distortion not one per model point, model colours or
  /// texcoords of the wrong count, or a triangle / cage face index out of range; GlError when GL
  /// reports an error. Leaves `target` bound.
  void render(const FrameInput& in, const Framebuffer& target);

  /// The same into framebuffer object `framebuffer` (0: the default one) of width x height pixels
  /// (InvalidInput when not positive).
  void render(const FrameInput& in, unsigned framebuffer, int width, int height);

  /// The views of a width x height frame of `in` (one per shown method), cameras framed when
  /// scene->camera.autoFrame (framePoints): the points of the shown models, the deformed cage when
  /// shown and the rest cage when shown, with a 15% margin. The same as frameLayout(...).views.
  std::vector<ViewLayout> layout(const FrameInput& in, int width, int height) const;

  /// The whole frame's layout: the views and the panels beside them. Among the arrangements that
  /// fit (the view grids of viewGrids(); the legend in a column on the right or in a band at
  /// the bottom, where the histogram goes) it takes the one that shows the points above largest
  /// with the scene camera's orientation (without autoFrame: a sample of them), preferring the
  /// first listed on (near) ties; deterministic. The legend is drawn when the scene shows
  /// distortion colours and a shown method has them; its place is made for it then, or always
  /// with in.keepLegendPlace (FrameLayout::legend has width 0 when it is not drawn).
  FrameLayout frameLayout(const FrameInput& in, int width, int height) const;

  /// Makes the model buffers of the shown methods (and of any made before) match scene.model
  /// (re-created when the model's vertex/triangle arrays, counts or texture changed, or made for a
  /// method shown the first time; positions reset to the rest pose).
  /// render() calls it; a GPU deformation pass calls it first and then fills positionBuffer().
  void prepare(const Scene& scene);

  /// The buffers of the named method's model (made by prepare() for the shown methods);
  /// InvalidInput for a method that is not registered or has no buffers yet.
  ModelBuffers& modelBuffers(const std::string& method);

  /// Forces prepare() to rebuild the model buffers (after editing the model's arrays in place).
  void invalidateModel();

  /// Whether labels can be drawn, and if not, why.
  bool hasText() const { return text_ != nullptr; }
  const std::string& textWarning() const { return textWarning_; }
  /// Why the model's picture is shown at a lower resolution ("" when it is shown as it is): it is
  /// larger than GL_MAX_TEXTURE_SIZE, so it was box-filtered down (callers show it to the user).
  const std::string& textureWarning() const { return textureWarning_; }

 private:
  struct ModelKey {
    const void* positions = nullptr;
    const void* triangles = nullptr;
    const void* texture = nullptr;
    std::size_t numPositions = 0, numTriangles = 0, numColours = 0, numTexcoords = 0;
    int dim = 0;
    bool operator==(const ModelKey& o) const;
  };
  struct CageGeometry;
  struct FlatBatch;
  struct LegendGeometry;

  glm::ivec2 labelBoxSize(const std::string& label, int frameHeight) const;
  LegendGeometry legendGeometry(const DistortionScale& scale, glm::ivec2 frame,
                                bool horizontal) const;
  /// The finite points of the shown models (every k-th when maxModelPoints > 0, about that many)
  /// and the shown cages' vertices.
  std::vector<glm::dvec3> shownPoints(const FrameInput& in, std::size_t maxModelPoints) const;

  void drawBackground(int width, int height);
  void drawModel(const FrameInput& in, const ViewLayout& view);
  void drawCages(const FrameInput& in, const ViewLayout& view, const CageGeometry& rest,
                 const CageGeometry& deformed, glm::ivec2 frame);
  void drawLabel(const std::string& label, const glm::vec3& colour, const Viewport& box,
                 glm::ivec2 frame);
  void drawLegend(const DistortionScale& scale, const Viewport& panel, bool horizontal,
                  glm::ivec2 frame);
  void drawHistogram(const FrameInput& in, const Viewport& panel, glm::ivec2 frame);

  void stream(const std::vector<glm::vec3>& points, const std::vector<glm::vec4>* colours,
              const std::vector<unsigned>& indices);
  static void blendStraight();
  void drawRects(const FlatBatch& batch, glm::ivec2 frame);
  void drawFlat(const std::vector<glm::vec3>& points, const std::vector<glm::vec4>* colours,
                const std::vector<unsigned>& indices, const glm::mat4& matrix,
                const glm::vec4& tint, unsigned mode);
  void drawLines(const std::vector<glm::vec3>& points, const std::vector<unsigned>& indices,
                 const glm::mat4& matrix, glm::vec2 viewportSize, float halfWidth,
                 const glm::vec4& colour);
  void drawPoints(const std::vector<glm::vec3>& points, const std::vector<unsigned>& indices,
                  const glm::mat4& matrix, float size, const glm::vec4& fill,
                  const glm::vec4& outline);
  void uploadTexture(const Image& picture);

  /// The model program of one variant (model.frag explains them), compiled on first use.
  const ShaderProgram& modelProgram(int colourMode, bool textureAlpha, bool lit, bool screenNormals);

  std::map<int, ShaderProgram> modelPrograms_;  ///< by variant (modelProgram's bits)
  ShaderProgram flatProgram_, plainProgram_, lineProgram_, pointProgram_;
  std::unique_ptr<TextRenderer> text_;
  std::string textWarning_;
  std::string textureWarning_;
  std::map<std::string, std::unique_ptr<ModelBuffers>> buffers_;  ///< by method name
  ModelKey modelKey_;
  bool modelValid_ = false;
  unsigned texture_ = 0;
  unsigned streamVao_ = 0, streamVertices_ = 0, streamColours_ = 0, streamIndices_ = 0;
};

}  // namespace gc
