// Where the parts of a frame go: 1-4 views in a row, a column or a grid, and the panels (method
// labels, distortion legend, histogram) in margins beside them. Pure layout arithmetic, no GL.
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "render/camera.h"

namespace gc {

/// One view of a frame: the method, its rectangle, and the camera after autoFrame (a UI can copy it
/// into the scene and turn autoFrame off to keep the view still).
struct ViewLayout {
  std::string method;  ///< the registered method shown ("green", "mvc", ...)
  Viewport viewport;
  Camera camera;
  ViewMatrices matrices;
};

/// Where render() puts the parts of a frame. The views hold the model and the cages; the panels
/// (method labels, distortion legend, histogram) sit in margins beside them, so that they never
/// cover the model (unless the frame is too small for margins: then `overlapping` is set and the
/// panels are drawn over the views, as a last resort). A rectangle of width 0 is not drawn.
struct FrameLayout {
  std::vector<ViewLayout> views;
  /// Views in more than one row (for two views: the first above the second, chosen when stacking
  /// shows the content larger than placing the views left and right, e.g. a long bar).
  bool stacked = false;
  int columns = 1, rows = 1;  ///< the grid of views (row-major)
  /// One method label box per view when there are several views (none without the font).
  std::vector<Viewport> labels;
  Viewport legend;  ///< the distortion colour bar's panel
  bool legendHorizontal = false;
  Viewport histogram;  ///< the distortion histogram's panel
  bool overlapping = false;
};

/// What arrangeFrame() places: the frame size, the number of views and the panels' sizes.
struct FramePanels {
  int width = 0, height = 0;
  int views = 1;                   ///< 1 to 4
  std::vector<glm::ivec2> labels;  ///< one label box size per view (empty: no labels)
  bool legend = false;
  glm::ivec2 legendVertical{0};    ///< the legend as a column (beside the views)
  glm::ivec2 legendHorizontal{0};  ///< the legend as a band (below the views)
  bool histogram = false;
  glm::ivec2 histogramSize{0};
  int gap = 0;  ///< space around the panels and between them and the views
};

/// The view grids tried for n views, in order of preference: n = 2: side by side, then stacked;
/// n = 3: a row, a column, 2 x 2; n = 4: 2 x 2, a row, a column. {columns, rows}.
std::vector<glm::ivec2> viewGrids(int views);

/// Lays out the views (their viewports; method, camera and matrices are left for the caller) and
/// the panels. Every arrangement (grid, label placement, legend beside or below) that leaves each
/// view at least 24 pixels is tried; the one whose smallest view shows the content largest
/// (contentScale of its viewport; a later arrangement must be 2% better to win) is taken. When none
/// fits, the views split the frame into columns and the panels go over them (`overlapping`).
FrameLayout arrangeFrame(const FramePanels& panels,
                         const std::function<double(const Viewport&)>& contentScale);

}  // namespace gc
