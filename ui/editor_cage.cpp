// The editor's cage: undo/redo snapshots, committing edits, and the edits themselves (closing a
// clicked loop, inserting and deleting vertices, exit faces, moving the edited vertices).
#include <algorithm>

#include "core/geometry/cage_validation.h"
#include "core/util/errors.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"

namespace gc {


CageState Editor::captureCage() const {
  CageState s;
  s.cage2.rest = scene_.restCage2;
  s.cage2.deformed = scene_.deformedCage2;
  s.cage3.rest = scene_.restCage3;
  s.cage3.deformed = scene_.deformedCage3;
  (scene_.dim == 2 ? s.cage2.exitFaces : s.cage3.exitFaces) = scene_.exitFaces;
  return s;
}

namespace {

constexpr double kEdgePickRadius = 8.0;  ///< pixels (times the UI scale)

bool sameRest(const CageState& a, const CageState& b) {
  return a.cage2.rest.vertices == b.cage2.rest.vertices &&
         a.cage2.rest.faces == b.cage2.rest.faces &&
         a.cage3.rest.vertices == b.cage3.rest.vertices &&
         a.cage3.rest.faces == b.cage3.rest.faces && a.cage2.exitFaces == b.cage2.exitFaces &&
         a.cage3.exitFaces == b.cage3.exitFaces;
}

bool sameDeformed(const CageState& a, const CageState& b) {
  return a.cage2.deformed.vertices == b.cage2.deformed.vertices &&
         a.cage3.deformed.vertices == b.cage3.deformed.vertices;
}

}  // namespace

void Editor::applyCage(const CageState& state) {
  const CageState now = captureCage();
  scene_.restCage2 = state.cage2.rest;
  scene_.deformedCage2 = state.cage2.deformed;
  scene_.restCage3 = state.cage3.rest;
  scene_.deformedCage3 = state.cage3.deformed;
  scene_.exitFaces = scene_.dim == 2 ? state.cage2.exitFaces : state.cage3.exitFaces;
  if (!sameRest(now, state)) ++restVersion_;
  if (!sameDeformed(now, state)) ++deformVersion_;
  selection_.clampTo(editedVertexCount());
}

void Editor::commitEdit(const std::string& description) {
  const CageState now = captureCage();
  const CageState& before = history_->current();
  if (now == before) return;
  if (!sameRest(now, before)) ++restVersion_;
  if (!sameDeformed(now, before)) ++deformVersion_;
  history_->push(now);
  dirty_ = true;
  log_.info(description);
}

void Editor::undo() {
  stepHistory(false);
}

void Editor::redo() {
  stepHistory(true);
}

void Editor::stepHistory(bool forward) {
  cancelTransform();
  if (forward ? !history_->canRedo() : !history_->canUndo()) {
    log_.info(forward ? "nothing to redo" : "nothing to undo");
    return;
  }
  applyCage(forward ? history_->redo() : history_->undo());
  dirty_ = true;
  log_.info(forward ? "redone" : "undone");
}

void Editor::resetCage() {
  cancelTransform();
  scene_.deformedCage2 = scene_.restCage2;
  scene_.deformedCage3 = scene_.restCage3;
  commitEdit("the cage is back at its rest pose");
}

int Editor::editedVertexCount() const {
  return int(scene_.dim == 2 ? scene_.restCage2.numVertices() : scene_.restCage3.numVertices());
}

std::vector<glm::dvec3> Editor::editedCageVertices() const {
  std::vector<glm::dvec3> out;
  const bool rest = mode_ == EditMode::Rest;
  if (scene_.dim == 2) {
    for (const auto& v : (rest ? scene_.restCage2 : scene_.deformedCage2).vertices)
      out.emplace_back(v.x, v.y, 0.0);
  } else {
    out = (rest ? scene_.restCage3 : scene_.deformedCage3).vertices;
  }
  return out;
}

void Editor::setEditedVertices(const std::vector<int>& indices,
                               const std::vector<glm::dvec3>& pos) {
  const bool rest = mode_ == EditMode::Rest;
  for (std::size_t k = 0; k < indices.size() && k < pos.size(); ++k) {
    const int i = indices[k];
    if (i < 0 || i >= editedVertexCount()) continue;
    if (scene_.dim == 2) {
      const glm::dvec2 p(pos[k].x, pos[k].y);
      if (rest) {
        // The deformation offset of the vertex is kept: its deformed position moves along.
        scene_.deformedCage2.vertices[i] += p - scene_.restCage2.vertices[i];
        scene_.restCage2.vertices[i] = p;
      } else {
        scene_.deformedCage2.vertices[i] = p;
      }
    } else {
      if (rest) {
        scene_.deformedCage3.vertices[i] += pos[k] - scene_.restCage3.vertices[i];
        scene_.restCage3.vertices[i] = pos[k];
      } else {
        scene_.deformedCage3.vertices[i] = pos[k];
      }
    }
  }
  ++deformVersion_;
  if (rest) ++restVersion_;
}

void Editor::flipCageVertically() {
  if (scene_.dim != 2 || !sceneHasCage(scene_)) return;
  cancelTransform();
  // Mirror about the model's horizontal middle line: a cage given in picture rows (y down, as some
  // tools write them) lands on the picture (y up).
  double lo = 1e300, hi = -1e300;
  for (const auto& p : scene_.model.positions) {
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  }
  if (!(hi >= lo)) return;
  Cage2 rest = scene_.restCage2, deformed = scene_.deformedCage2;
  for (auto& v : rest.vertices) v.y = lo + hi - v.y;
  for (auto& v : deformed.vertices) v.y = lo + hi - v.y;
  std::vector<std::string> warnings;
  try {
    const std::vector<int> flipped = validateCage(rest, "the flipped cage", warnings);
    flipFaces(deformed, flipped);
  } catch (const std::exception& e) {
    reportError("the cage was not flipped", e);
    return;
  }
  scene_.restCage2 = rest;
  scene_.deformedCage2 = deformed;
  scene_.cagePath.clear();
  scene_.deformedCagePath.clear();
  scene_.poses.clear();
  commitEdit("flipped the cage vertically (picture rows down to y up)");
}

void Editor::closeLoop() {
  if (loopPoints_.size() < 3) {
    log_.warning("a loop needs at least 3 vertices (it has " + std::to_string(loopPoints_.size()) +
                 ")");
    return;
  }
  CageState state = captureCage();
  try {
    addLoop(state.cage2, loopPoints_);
  } catch (const std::exception& e) {
    reportError("the loop was not added", e);
    return;
  }
  const std::size_t added = loopPoints_.size();
  const bool first = scene_.restCage2.numFaces() == 0;
  scene_.restCage2 = state.cage2.rest;
  scene_.deformedCage2 = state.cage2.deformed;
  scene_.exitFaces = state.cage2.exitFaces;
  loopPoints_.clear();
  tool_ = Tool::Select;
  scene_.cagePath.clear();
  scene_.deformedCagePath.clear();
  commitEdit(std::string(first ? "closed the cage" : "added a loop") + " (" +
             std::to_string(added) + " vertices)");
}

void Editor::deleteSelected() {
  if (selection_.empty()) {
    log_.info("select cage vertices to delete first");
    return;
  }
  if (scene_.dim != 2) {
    log_.warning(
        "vertices of a 3D cage cannot be deleted here; edit the cage file, or generate "
        "another box cage");
    return;
  }
  CageState state = captureCage();
  try {
    const std::vector<int> newIndex = deleteVertices(state.cage2, selection_.indices());
    (void)newIndex;
  } catch (const std::exception& e) {
    reportError("the vertices were not deleted", e);
    return;
  }
  const std::size_t count = selection_.size();
  cancelTransform();
  scene_.restCage2 = state.cage2.rest;
  scene_.deformedCage2 = state.cage2.deformed;
  scene_.exitFaces = state.cage2.exitFaces;
  scene_.cagePath.clear();
  scene_.deformedCagePath.clear();
  scene_.poses.clear();
  selection_.clear();
  commitEdit("deleted " + std::to_string(count) + " cage vertices");
  if (scene_.restCage2.numFaces() == 0) tool_ = Tool::DrawLoop;
}

EdgePick Editor::cageEdgeAt(const PickView& view, glm::dvec2 mouse) const {
  return pickEdge(editedCageVertices(), scene_.restCage2.faces, view, mouse,
                  kEdgePickRadius * options_.uiScale);
}

void Editor::toggleExitFaceAt(glm::dvec2 mouse) {
  const PickView* view = viewAt(mouse);
  if (!view) return;
  const int face = scene_.dim == 2
                       ? cageEdgeAt(*view, mouse).edge
                       : pickTriangle(editedCageVertices(), scene_.restCage3.faces, *view, mouse);
  if (face < 0) {
    log_.info(scene_.dim == 2 ? "click on a cage edge to mark it as an exit face"
                              : "click on a cage triangle to mark it as an exit face");
    return;
  }
  CageState state = captureCage();
  const bool was = std::binary_search(scene_.exitFaces.begin(), scene_.exitFaces.end(), face);
  if (scene_.dim == 2) {
    toggleExitFace(state.cage2, face);
    scene_.exitFaces = state.cage2.exitFaces;
  } else {
    toggleExitFace(state.cage3, face);
    scene_.exitFaces = state.cage3.exitFaces;
  }
  commitEdit(std::string(was ? "unmarked" : "marked") + " exit face " + std::to_string(face));
}

void Editor::insertVertexAt(glm::dvec2 mouse) {
  if (scene_.dim != 2) return;
  const PickView* view = viewAt(mouse);
  if (!view) return;
  const EdgePick pick = cageEdgeAt(*view, mouse);
  if (pick.edge < 0) {
    log_.info("click on a cage edge to insert a vertex there");
    return;
  }
  CageState state = captureCage();
  int v = -1;
  try {
    v = insertVertexOnEdge(state.cage2, pick.edge, pick.t);
  } catch (const std::exception& e) {
    reportError("no vertex inserted", e);
    return;
  }
  scene_.restCage2 = state.cage2.rest;
  scene_.deformedCage2 = state.cage2.deformed;
  scene_.exitFaces = state.cage2.exitFaces;
  scene_.cagePath.clear();
  scene_.deformedCagePath.clear();
  scene_.poses.clear();
  selection_.set({v});
  commitEdit("inserted vertex " + std::to_string(v) + " on edge " + std::to_string(pick.edge));
}

}  // namespace gc
