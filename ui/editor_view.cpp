// The editor's view: mouse and keys on the cage (select, box select, drag, G / R / S, clicking
// loops, inserting vertices, exit faces), the camera (orbit, pan, zoom), overlays drawn over the
// view, and the distortion value under the cursor.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/deform/deformation_method.h"
#include "core/util/errors.h"
#include "core/scene/scene_from_files.h"
#include "ui/camera_navigation.h"
#include "ui/editor.h"

namespace gc {

namespace {

constexpr double kPickRadius = 10.0;    ///< pixels (times the UI scale)
constexpr double kDragThreshold = 4.0;  ///< pixels before a press becomes a drag
/// Window depth by which a vertex may lie behind the drawn model and still count as seen (about
/// 30 steps of the 24-bit depth buffer: a vertex on the model's surface is seen).
constexpr double kDepthTolerance = 2e-6;

bool inside(const Viewport& v, glm::dvec2 p) {
  return p.x >= v.x && p.y >= v.y && p.x < v.x + v.width && p.y < v.y + v.height;
}

ImU32 colour(const glm::vec3& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, alpha));
}

}  // namespace

const PickView* Editor::viewAt(glm::dvec2 mouse) const {
  for (const auto& v : pickViews_)
    if (inside(v.viewport, mouse)) return &v;
  return nullptr;
}

bool Editor::overUi(glm::dvec2 mouse) const {
  if (modalOpen_ || prompt_ != Prompt::None || browser_.isOpen()) return true;
  if (!inside(viewport_, mouse)) return true;
  for (const auto& r : floatingRects_)
    if (mouse.x >= r[0] && mouse.y >= r[1] && mouse.x < r[0] + r[2] && mouse.y < r[1] + r[3])
      return true;
  return false;
}

SeenTest Editor::seenTest() const {
  // The cage is drawn as lines, so only the model hides a vertex: what the last frame's depth
  // buffer holds (the cage does not write depth). 2D has nothing in front of anything.
  if (doc_.scene().dim != 3 || !view_) return {};
  return [this](int, const glm::dvec3& pixel) {
    const float depth = view_->depthAt(int(std::floor(pixel.x)) - viewport_.x,
                                       int(std::floor(pixel.y)) - viewport_.y);
    return pixel.z <= double(depth) + kDepthTolerance;
  };
}

int Editor::hoveredVertexAt(glm::dvec2 mouse) const {
  const PickView* view = overUi(mouse) ? nullptr : viewAt(mouse);
  if (!view || tool_ != Tool::Select || !sceneHasCage(doc_.scene())) return -1;
  return pickVertex(editedCageVertices(), nullptr, *view, mouse, kPickRadius * options_.uiScale,
                    seenTest());
}

void Editor::setMode(EditMode mode) {
  if (mode == mode_) return;
  cancelTransform();
  mode_ = mode;
  session_.invalidateEvaluations();  // the view showed the rest pose meanwhile
  log_.info(mode == EditMode::Rest ? "editing the rest cage (the model is shown undeformed)"
                                   : "deforming: moving cage vertices poses the model");
}

// ---- mouse ------------------------------------------------------------------------------------

void Editor::viewportMouseDown(const InputEvent& e) {
  const glm::dvec2 mouse(mouse_);
  if (transform_) {
    if (e.button == MouseButton::Left)
      confirmTransform();
    else if (e.button == MouseButton::Right)
      cancelTransform();
    return;
  }
  if (drag_ != Drag::None) return;
  const PickView* view = viewAt(mouse);
  if (!view) return;
  dragStart_ = mouse;
  dragButton_ = e.button;
  dragModifiers_ = e.modifiers;
  dragCamera_ = doc_.scene().camera;
  if (e.button == MouseButton::Middle) {
    drag_ = (doc_.scene().dim == 3 && !(e.modifiers & kModShift)) ? Drag::Orbit : Drag::Pan;
    return;
  }
  if (e.button == MouseButton::Right) {
    drag_ = Drag::Pan;
    return;
  }
  if (e.modifiers & kModAlt) {  // Alt-drag orbits (3D) or pans (2D), for a mouse without a wheel
    drag_ = doc_.scene().dim == 3 ? Drag::Orbit : Drag::Pan;
    return;
  }
  switch (tool_) {
    case Tool::DrawLoop: {
      if (doc_.scene().dim != 2) return;
      const glm::dvec3 p = unprojectAtDepthOf(*view, mouse, glm::dvec3(0.0));
      if (loopPoints_.size() >= 3) {
        const glm::dvec3 first =
            projectToPixel(view->matrices, view->viewport, glm::dvec3(loopPoints_[0], 0.0));
        if (glm::length(glm::dvec2(first) - mouse) <= kPickRadius * options_.uiScale) {
          closeLoop();
          return;
        }
      }
      const glm::dvec2 q(p.x, p.y);
      if (!loopPoints_.empty() && glm::length(q - loopPoints_.back()) <= 0.0) return;
      if (!loopPoints_.empty() &&
          segmentCrossesCage(doc_.scene().restCage2, loopPoints_.back(), q)) {
        log_.warning("that edge would cross the cage; click elsewhere");
        return;
      }
      loopPoints_.push_back(q);
      return;
    }
    case Tool::InsertVertex:
      insertVertexAt(mouse);
      return;
    case Tool::ExitFaces:
      toggleExitFaceAt(mouse);
      return;
    case Tool::Select:
      break;
  }
  if (!sceneHasCage(doc_.scene())) return;
  const std::vector<glm::dvec3> vertices = editedCageVertices();
  const int v =
      pickVertex(vertices, nullptr, *view, mouse, kPickRadius * options_.uiScale, seenTest());
  pressedVertex_ = v;
  pressedWasSelected_ = v >= 0 && selection_.contains(v);
  drag_ = Drag::Pending;
  if (v >= 0) {
    if (e.modifiers & kModShift)
      selection_.toggle(v);
    else if (!selection_.contains(v))
      selection_.set({v});
  }
}

void Editor::viewportMouseMove(glm::dvec2 mouse) {
  switch (drag_) {
    case Drag::None:
      if (transform_) {
        transform_->mouseMove(mouse);
        updateTransform();
      }
      if (!transform_) hoveredVertex_ = hoveredVertexAt(mouse);
      return;
    case Drag::Pending:
      if (glm::length(mouse - dragStart_) < kDragThreshold) return;
      if (pressedVertex_ >= 0 && selection_.contains(pressedVertex_)) {
        beginTransform(TransformMode::Grab, dragStart_);
        if (!transform_) {
          drag_ = Drag::None;
          return;
        }
        drag_ = Drag::Move;
        transform_->mouseMove(mouse);
        updateTransform();
      } else if (pressedVertex_ < 0) {
        drag_ = Drag::Box;
      }
      return;
    case Drag::Move:
      if (transform_) {
        transform_->mouseMove(mouse);
        updateTransform();
      }
      return;
    case Drag::Box:
      return;
    case Drag::Orbit:
      doc_.scene().camera = orbitCamera(dragCamera_, mouse - dragStart_);
      return;
    case Drag::Pan:
      doc_.scene().camera = panCamera(dragCamera_, doc_.scene().dim, mouse - dragStart_,
                                      viewport_.width, viewport_.height);
      return;
  }
}

void Editor::viewportMouseUp(const InputEvent& e) {
  if (e.button != dragButton_) return;
  const Drag drag = drag_;
  drag_ = Drag::None;
  switch (drag) {
    case Drag::Pending:
      // A click without a drag: on empty space it clears the selection; on a vertex of a larger
      // selection it selects that vertex alone (a drag would have moved them all).
      if (!(dragModifiers_ & kModShift)) {
        if (pressedVertex_ < 0)
          selection_.clear();
        else if (pressedWasSelected_)
          selection_.set({pressedVertex_});
      }
      return;
    case Drag::Move:
      confirmTransform();
      return;
    case Drag::Box: {
      const PickView* view = viewAt(dragStart_);
      if (!view || !sceneHasCage(doc_.scene())) return;
      const std::vector<int> hit =
          verticesInRect(editedCageVertices(), nullptr, *view, dragStart_, mouse_, seenTest());
      if (dragModifiers_ & kModShift)
        selection_.add(hit);
      else
        selection_.set(hit);
      return;
    }
    default:
      return;
  }
}

void Editor::viewportScroll(const InputEvent& e) {
  Scene& scene = doc_.scene();
  glm::dvec2 anchor = scene.camera.center;
  if (scene.dim == 2) {
    // 2D: zoom about the point under the cursor.
    const PickView* view = viewAt(mouse_);
    if (!view) return;
    anchor = glm::dvec2(unprojectAtDepthOf(*view, mouse_, glm::dvec3(0.0)));
  }
  scene.camera = zoomCamera(scene.camera, scene.dim, e.y, anchor);
}

// ---- keys -------------------------------------------------------------------------------------

bool Editor::viewportKey(const InputEvent& e, bool modalOnly) {
  const unsigned mods = e.modifiers;
  if (transform_) {
    switch (e.key) {
      case Key::X:
        transform_->setAxis(AxisConstraint::X);
        updateTransform();
        return true;
      case Key::Y:
        transform_->setAxis(AxisConstraint::Y);
        updateTransform();
        return true;
      case Key::Z:
        if (mods & kModCtrl) break;
        transform_->setAxis(AxisConstraint::Z);
        updateTransform();
        return true;
      case Key::Enter:
        confirmTransform();
        return true;
      case Key::Escape:
        cancelTransform();
        return true;
      case Key::Backspace:
        transform_->eraseChar();
        updateTransform();
        return true;
      default:
        if (!(mods & kModCtrl)) return true;  // digits etc. arrive as characters
        break;
    }
  }
  // Escape dismisses the command line's error banner before anything else it does, unless a
  // loop is being clicked (dropping its points comes first then).
  if (e.key == Key::Escape && !(mods & kModCtrl) && !startupError_.title.empty() &&
      loopPoints_.empty()) {
    dismissStartupError();
    return true;
  }
  if (tool_ == Tool::DrawLoop && !(mods & kModCtrl)) {
    if (e.key == Key::Enter) {
      closeLoop();
      return true;
    }
    if (e.key == Key::Backspace && !loopPoints_.empty()) {
      loopPoints_.pop_back();
      return true;
    }
    if (e.key == Key::Escape) {
      if (!loopPoints_.empty()) {
        loopPoints_.clear();
        log_.info("the loop was dropped");
      } else if (sceneHasCage(doc_.scene())) {
        tool_ = Tool::Select;
      }
      return true;
    }
  }
  if (modalOnly) return false;
  if (mods & kModCtrl) return false;
  switch (e.key) {
    case Key::G:
      beginTransform(TransformMode::Grab, mouse_);
      return true;
    case Key::R:
      beginTransform(TransformMode::Rotate, mouse_);
      return true;
    case Key::S:
      beginTransform(TransformMode::Scale, mouse_);
      return true;
    case Key::Escape:
      if (generatingCage()) {
        cancelCageGeneration();
      } else if (binding()) {
        cancelBinds();
        log_.info("binding cancelled; the previous binding is kept (Cage > Bind now binds again)");
      } else if (tool_ != Tool::Select && sceneHasCage(doc_.scene()))
        tool_ = Tool::Select;
      else
        selection_.clear();
      return true;
    default:
      return false;
  }
}

// ---- transforms -------------------------------------------------------------------------------

void Editor::beginTransform(TransformMode mode, glm::dvec2 mouse) {
  if (transform_) return;
  if (selection_.empty()) {
    log_.info("select cage vertices first (click, shift-click, drag a box, or A for all)");
    return;
  }
  const PickView* view = viewAt(mouse);
  if (!view) view = pickViews_.empty() ? nullptr : &pickViews_[0];
  if (!view) return;
  const std::vector<glm::dvec3> all = editedCageVertices();
  transformIndices_ = selection_.indices();
  std::vector<glm::dvec3> start;
  for (int i : transformIndices_) start.push_back(all[std::size_t(i)]);
  transformStart_ = doc_.captureCage();
  try {
    transform_.emplace(mode, doc_.scene().dim, *view, start, mouse);
  } catch (const std::exception& e) {
    reportError("the transform could not start", e);
    return;
  }
}

void Editor::updateTransform() {
  if (!transform_) return;
  setEditedVertices(transformIndices_, transform_->positions());
}

void Editor::confirmTransform() {
  if (!transform_) return;
  updateTransform();
  const std::string what = transform_->describe();
  const std::size_t n = transformIndices_.size();
  transform_.reset();
  drag_ = Drag::None;
  commitEdit(what + " (" + std::to_string(n) + (n == 1 ? " vertex)" : " vertices)"));
  session_.invalidateEvaluations();  // a full evaluation after partial updates
}

void Editor::cancelTransform() {
  if (!transform_) return;
  transform_.reset();
  if (drag_ == Drag::Move) drag_ = Drag::None;
  doc_.apply(transformStart_);
  selection_.clampTo(editedVertexCount());
}

void Editor::frameModel() {
  doc_.scene().camera.autoFrame = true;
}

// ---- what is drawn over the view ---------------------------------------------------------------

std::optional<glm::dvec2> Editor::cageVertexPixel(int vertex, std::string* why) const {
  auto fail = [&](const std::string& reason) -> std::optional<glm::dvec2> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (pickViews_.empty()) return fail("no view is drawn");
  if (vertex < 0 || vertex >= editedVertexCount())
    return fail("the cage has no vertex " + std::to_string(vertex) + " (it has " +
                std::to_string(editedVertexCount()) + ")");
  const PickView& view = pickViews_[0];
  const std::vector<glm::dvec3> vertices = editedCageVertices();
  const glm::dvec3 p = projectToPixel(view.matrices, view.viewport, vertices[std::size_t(vertex)]);
  const glm::dvec2 pixel(p);
  if (p.z < 0.0 || p.z > 1.0 || !inside(view.viewport, pixel))
    return fail("cage vertex " + std::to_string(vertex) + " is outside the view");
  if (overUi(pixel)) return fail("cage vertex " + std::to_string(vertex) + " is under a panel");
  const int picked = pickVertex(vertices, nullptr, view, pixel, 0.5, seenTest());
  if (picked < 0)
    return fail("cage vertex " + std::to_string(vertex) + " is hidden behind the model");
  if (picked != vertex &&
      glm::length(vertices[std::size_t(picked)] - vertices[std::size_t(vertex)]) > 0)
    return fail("cage vertex " + std::to_string(vertex) + " is covered by vertex " +
                std::to_string(picked));
  return pixel;
}

void Editor::updateCursorValue() {
  if (mode_ == EditMode::Rest || !wantsDistortion()) {
    cursorValue_.clear();
    return;
  }
  if (mouse_ == cursorValueMouse_ && cursorValueDeform_ == doc_.versions().deformed) return;
  cursorValueMouse_ = mouse_;
  cursorValueDeform_ = doc_.versions().deformed;
  cursorValue_.clear();
  if (overUi(mouse_)) return;
  for (std::size_t k = 0; k < views_.size(); ++k) {
    if (!inside(views_[k].viewport, mouse_)) continue;
    const MethodSlot& s = session_.slot(views_[k].method);
    const std::vector<glm::dvec3>& pts =
        (s.model().positions.size() == doc_.scene().model.positions.size() &&
         !(s.deformation && s.deformation->evaluatedOnGpu()))
            ? s.model().positions
            : doc_.scene().model.positions;
    if (s.model().distortion.size() != pts.size()) return;
    const double radius = 12.0 * options_.uiScale;
    double best = radius * radius;
    std::size_t bestIndex = pts.size();
    const glm::dmat4 mvp = views_[k].matrices.projection * views_[k].matrices.view;
    const Viewport& vp = views_[k].viewport;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const glm::dvec4 c = mvp * glm::dvec4(pts[i], 1.0);
      if (c.w <= 0.0) continue;
      const double x = vp.x + (c.x / c.w * 0.5 + 0.5) * vp.width;
      const double y = vp.y + (0.5 - c.y / c.w * 0.5) * vp.height;
      const double d = (x - mouse_.x) * (x - mouse_.x) + (y - mouse_.y) * (y - mouse_.y);
      if (d < best) {
        best = d;
        bestIndex = i;
      }
    }
    if (bestIndex == pts.size()) return;
    char line[128];
    std::snprintf(line, sizeof line, "%s: %.3f at model vertex %zu",
                  methodInfo(s.method).shortLabel.c_str(), double(s.model().distortion[bestIndex]),
                  bestIndex);
    cursorValue_ = line;
  }
}

void Editor::drawViewOverlays() {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float scale = options_.uiScale;
  // A view whose method cannot pose the model yet says so (the model is drawn at rest meanwhile).
  if (mode_ == EditMode::Deform && sceneHasCage(doc_.scene()))
    for (const ViewLayout& v : views_) {
      const MethodSlot& s = session_.slot(v.method);
      if (session_.usable(s, versions())) continue;
      const std::string label = methodInfo(s.method).shortLabel;
      char line[160];
      if (s.job || bindsDeferred_)
        std::snprintf(line, sizeof line, "binding %s (%.0f%%): the model is shown at rest until then",
                      label.c_str(), s.job ? 100.0 * s.job->progress() : 0.0);
      else if (!s.failure.empty())
        std::snprintf(line, sizeof line, "%s could not bind (see the log)", label.c_str());
      else
        std::snprintf(line, sizeof line, "%s needs a bind: Cage > Bind now", label.c_str());
      const ImVec2 at(float(v.viewport.x) + 10.0f * scale,
                      float(v.viewport.y + v.viewport.height) - 26.0f * scale);
      const ImVec2 size = ImGui::CalcTextSize(line);
      draw->AddRectFilled(ImVec2(at.x - 4.0f * scale, at.y - 3.0f * scale),
                          ImVec2(at.x + size.x + 4.0f * scale, at.y + size.y + 3.0f * scale),
                          IM_COL32(255, 255, 255, 220), 3.0f * scale);
      draw->AddText(at, colour(palette::kText, 1.0f), line);
    }
  // A cage being generated says so on the first view.
  if (cageJob_ && !views_.empty()) {
    char line[160];
    const std::string phase = cageJob_->phase();
    std::snprintf(line, sizeof line, "generating a cage: %s %.0f%% (Escape cancels)",
                  phase.empty() ? "starting" : phase.c_str(), 100.0 * cageJob_->progress());
    const Viewport& v = views_.front().viewport;
    const ImVec2 at(float(v.x) + 10.0f * scale, float(v.y) + 10.0f * scale);
    const ImVec2 size = ImGui::CalcTextSize(line);
    draw->AddRectFilled(ImVec2(at.x - 4.0f * scale, at.y - 3.0f * scale),
                        ImVec2(at.x + size.x + 4.0f * scale, at.y + size.y + 3.0f * scale),
                        IM_COL32(255, 255, 255, 220), 3.0f * scale);
    draw->AddText(at, colour(palette::kText, 1.0f), line);
  }
  // What a click would take: the cage vertex under the mouse (Select; found when the mouse
  // moves), or where a vertex would be inserted (Insert vertex).
  const PickView* hover =
      (drag_ == Drag::None && !transform_ && !overUi(mouse_)) ? viewAt(mouse_) : nullptr;
  if (hover && tool_ == Tool::Select && hoveredVertex_ >= 0 &&
      hoveredVertex_ < editedVertexCount()) {
    const glm::dvec3 p = projectToPixel(hover->matrices, hover->viewport,
                                        editedCageVertices()[std::size_t(hoveredVertex_)]);
    draw->AddCircle(ImVec2(float(p.x), float(p.y)), 7.5f * scale,
                    colour(palette::kSelectedVertex, 0.9f), 0, 2.0f * scale);
  }
  if (hover && doc_.scene().dim == 2 && sceneHasCage(doc_.scene()) && tool_ == Tool::InsertVertex) {
    const EdgePick e = cageEdgeAt(*hover, mouse_);
    if (e.edge >= 0) {
      const std::vector<glm::dvec3> vertices = editedCageVertices();
      const auto& f = doc_.scene().restCage2.faces[std::size_t(e.edge)];
      const glm::dvec3 q = vertices[std::size_t(f[0])] +
                           (vertices[std::size_t(f[1])] - vertices[std::size_t(f[0])]) * e.t;
      const glm::dvec3 p = projectToPixel(hover->matrices, hover->viewport, q);
      draw->AddCircleFilled(ImVec2(float(p.x), float(p.y)), 4.5f * scale,
                            colour(palette::kSelectedVertex, 0.9f));
    }
  }
  if (tool_ == Tool::DrawLoop && !pickViews_.empty()) {
    const PickView& view = pickViews_[0];
    std::vector<ImVec2> pts;
    for (const auto& p : loopPoints_) {
      const glm::dvec3 q = projectToPixel(view.matrices, view.viewport, glm::dvec3(p, 0.0));
      pts.emplace_back(float(q.x), float(q.y));
    }
    const ImU32 edge = colour(palette::kCageEdge);
    for (std::size_t i = 1; i < pts.size(); ++i)
      draw->AddLine(pts[i - 1], pts[i], edge, 2.0f * scale);
    if (!pts.empty() && !overUi(mouse_))
      draw->AddLine(pts.back(), ImVec2(float(mouse_.x), float(mouse_.y)),
                    colour(palette::kCageEdge, 0.5f), 1.5f * scale);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      draw->AddCircleFilled(pts[i], 4.5f * scale, colour(palette::kCageVertex));
      if (i == 0 && pts.size() >= 3)
        draw->AddCircle(pts[0], float(kPickRadius) * scale, colour(palette::kSelectedVertex), 0,
                        2.0f * scale);
    }
  }
  if (drag_ == Drag::Box) {
    const ImVec2 a(float(dragStart_.x), float(dragStart_.y)), b(float(mouse_.x), float(mouse_.y));
    draw->AddRectFilled(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)),
                        ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                        colour(palette::kCageVertex, 0.12f));
    draw->AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)),
                  ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                  colour(palette::kCageVertex, 0.8f), 0.0f, 0, 1.0f * scale);
  }
  if (transform_ && !pickViews_.empty() && transform_->mode() != TransformMode::Grab) {
    const PickView& view = viewAt(mouse_) ? *viewAt(mouse_) : pickViews_[0];
    const glm::dvec3 c = projectToPixel(view.matrices, view.viewport, transform_->pivot());
    draw->AddLine(ImVec2(float(c.x), float(c.y)), ImVec2(float(mouse_.x), float(mouse_.y)),
                  colour(palette::kText, 0.6f), 1.0f * scale);
  }
  if (transform_ && transform_->axis() != AxisConstraint::None && !pickViews_.empty()) {
    const PickView& view = pickViews_[0];
    glm::dvec3 axis(0.0);
    glm::vec3 c(0.85f, 0.2f, 0.2f);
    if (transform_->axis() == AxisConstraint::X) axis.x = 1;
    if (transform_->axis() == AxisConstraint::Y) {
      axis.y = 1;
      c = {0.2f, 0.65f, 0.2f};
    }
    if (transform_->axis() == AxisConstraint::Z) {
      axis.z = 1;
      c = {0.2f, 0.35f, 0.9f};
    }
    const double len = doc_.scene().dim == 2 ? cageDiameter(doc_.scene().deformedCage2)
                                             : cageDiameter(doc_.scene().deformedCage3);
    const glm::dvec3 a =
        projectToPixel(view.matrices, view.viewport, transform_->pivot() - axis * len);
    const glm::dvec3 b =
        projectToPixel(view.matrices, view.viewport, transform_->pivot() + axis * len);
    if (a.z > 0 && b.z > 0) {
      // Within its view (not across the other views or the panels).
      const Viewport& v = view.viewport;
      draw->PushClipRect(ImVec2(float(v.x), float(v.y)),
                         ImVec2(float(v.x + v.width), float(v.y + v.height)), true);
      draw->AddLine(ImVec2(float(a.x), float(a.y)), ImVec2(float(b.x), float(b.y)), colour(c, 0.8f),
                    1.5f * scale);
      draw->PopClipRect();
    }
  }
}

}  // namespace gc
