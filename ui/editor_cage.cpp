// The editor's cage: undo/redo snapshots, committing edits, and the edits themselves (closing a
// clicked loop, inserting and deleting vertices, exit faces, moving the edited vertices).
#include <algorithm>
#include <cstdio>

#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/cage_validation.h"
#include "core/scene/picture_cage_fit.h"
#include "core/scene/picture_clip.h"
#include "core/scene/picture_placement.h"
#include "core/scene/scene_from_files.h"
#include "core/scene/scene_models.h"
#include "core/util/errors.h"
#include "ui/editor.h"

namespace gc {

namespace {

constexpr double kEdgePickRadius = 8.0;  ///< pixels (times the UI scale)

}  // namespace

void Editor::commitEdit(const std::string& description) {
  const std::uint64_t rest = versions().rest;
  if (!doc_.commit(description)) return;
  log_.info(description);
  if (versions().rest != rest) pictureFollowsCage();
}

void Editor::pictureFollowsCage() {
  std::string warning;
  if (applyPictureClip(doc_.scene(), &warning)) {
    doc_.modelChanged();
    modelReplaced();
  }
  if (!warning.empty()) log_.warning(warning);
}

void Editor::modelReplaced() {
  renderer_->invalidateModel();
  selection_.clampTo(editedVertexCount());
}

void Editor::undo() {
  stepHistory(false);
}

void Editor::redo() {
  stepHistory(true);
}

void Editor::stepHistory(bool forward) {
  cancelTransform();
  if (forward ? !doc_.canRedo() : !doc_.canUndo()) {
    log_.info(forward ? "nothing to redo" : "nothing to undo");
    return;
  }
  const DocumentVersions before = versions();
  std::string warning;
  const std::string what = doc_.step(forward, &warning);
  if (versions().model != before.model) {
    modelReplaced();  // the picture back at another placement, clipped to the cage already
    if (!warning.empty()) log_.warning(warning);
  } else if (versions().rest != before.rest) {
    pictureFollowsCage();
  }
  // A cage back from nothing (an undone delete of every vertex): the loop tool is done.
  if (tool_ == Tool::DrawLoop && loopPoints_.empty() && sceneHasCage(doc_.scene()))
    tool_ = Tool::Select;
  selection_.clampTo(editedVertexCount());
  log_.info(std::string(forward ? "redone: " : "undone: ") + (what.empty() ? "the edit" : what));
}

void Editor::warnIfCageIntersects(const std::string& source) {
  const Scene& scene = doc_.scene();
  if (!sceneHasCage(scene)) return;
  SelfIntersections found;
  try {
    found = scene.dim == 2 ? findSelfIntersections(scene.restCage2, 1)
                           : findSelfIntersections(scene.restCage3, 1);
  } catch (const std::exception& e) {
    reportError("the cage could not be checked for self-intersections", e);
    return;
  }
  const std::string faces = scene.dim == 2 ? "edges" : "faces";
  if (found.any()) {
    log_.warning(source + ": " + describeSelfIntersections(found, scene.dim) +
                 ": the cage intersects or touches itself (its coordinates are still defined; "
                 "harmonic coordinates refuse such a cage); the view draws those " +
                 faces + " in magenta");
    return;
  }
  // A pose that folds the cage (the twisted bar's does): drawn the same way, worth a word.
  try {
    found = scene.dim == 2 ? findSelfIntersections(scene.deformedCage2, 1)
                           : findSelfIntersections(scene.deformedCage3, 1);
  } catch (const std::exception&) {
    return;
  }
  if (found.any())
    log_.info("the deformed cage folds through itself (" +
              describeSelfIntersections(found, scene.dim) + "); the view draws those " + faces +
              " in magenta (View > Cage intersections)");
}

void Editor::resetCage() {
  cancelTransform();
  doc_.scene().deformedCage2 = doc_.scene().restCage2;
  doc_.scene().deformedCage3 = doc_.scene().restCage3;
  commitEdit("the cage is back at its rest pose");
}

int Editor::editedVertexCount() const {
  return int(doc_.scene().dim == 2 ? doc_.scene().restCage2.numVertices()
                                   : doc_.scene().restCage3.numVertices());
}

std::vector<glm::dvec3> Editor::editedCageVertices() const {
  std::vector<glm::dvec3> out;
  const bool rest = mode_ == EditMode::Rest;
  if (doc_.scene().dim == 2) {
    for (const auto& v : (rest ? doc_.scene().restCage2 : doc_.scene().deformedCage2).vertices)
      out.emplace_back(v.x, v.y, 0.0);
  } else {
    out = (rest ? doc_.scene().restCage3 : doc_.scene().deformedCage3).vertices;
  }
  return out;
}

void Editor::setEditedVertices(const std::vector<int>& indices,
                               const std::vector<glm::dvec3>& pos) {
  const bool rest = mode_ == EditMode::Rest;
  for (std::size_t k = 0; k < indices.size() && k < pos.size(); ++k) {
    const int i = indices[k];
    if (i < 0 || i >= editedVertexCount()) continue;
    if (doc_.scene().dim == 2) {
      const glm::dvec2 p(pos[k].x, pos[k].y);
      if (rest) {
        // The deformation offset of the vertex is kept: its deformed position moves along.
        doc_.scene().deformedCage2.vertices[i] += p - doc_.scene().restCage2.vertices[i];
        doc_.scene().restCage2.vertices[i] = p;
      } else {
        doc_.scene().deformedCage2.vertices[i] = p;
      }
    } else {
      if (rest) {
        doc_.scene().deformedCage3.vertices[i] += pos[k] - doc_.scene().restCage3.vertices[i];
        doc_.scene().restCage3.vertices[i] = pos[k];
      } else {
        doc_.scene().deformedCage3.vertices[i] = pos[k];
      }
    }
  }
  doc_.deformedChanged();
  if (rest) doc_.restChanged();
}

void Editor::fitCageToPicture() {
  Scene& scene = doc_.scene();
  if (scene.dim != 2 || !scene.model.texture || !sceneHasCage(scene)) {
    log_.info("fitting a cage to its picture needs a picture with a cage");
    return;
  }
  cancelTransform();
  const Similarity2 s = gc::fitCageToPicture(scene.restCage2, scene.model.texture->width,
                                             scene.model.texture->height, scene.model.placement);
  for (auto& v : scene.restCage2.vertices) v = s.apply(v);
  for (auto& v : scene.deformedCage2.vertices) v = s.apply(v);
  for (auto& pose : scene.poses)
    for (auto& v : pose.cage2.vertices) v = s.apply(v);
  scene.cagePath.clear();
  scene.deformedCagePath.clear();
  for (auto& pose : scene.poses) pose.path.clear();
  scene.camera.autoFrame = true;
  char line[120];
  std::snprintf(line, sizeof line, "fitted the cage to the picture (scaled by %.6g)", s.scale);
  commitEdit(line);
}

void Editor::fitPictureToCage() {
  Scene& scene = doc_.scene();
  if (scene.dim != 2 || !scene.model.texture || !sceneHasCage(scene)) {
    log_.info("fitting a picture to its cage needs a picture with a cage");
    return;
  }
  if (!isPictureModel(scene.model)) {
    log_.info("only a picture can be fitted to its cage (this model is a textured mesh)");
    return;
  }
  cancelTransform();
  const Similarity2 placement = gc::fitPictureToCage(scene.restCage2, scene.model.texture->width,
                                                     scene.model.texture->height);
  std::string warning;
  try {
    if (!placePicture(scene, placement, &warning)) {
      log_.info("the picture is fitted to the cage already");
      return;
    }
  } catch (const std::exception& e) {
    reportError("the picture was not fitted to the cage", e);
    return;
  }
  doc_.modelChanged();
  modelReplaced();
  if (!warning.empty()) log_.warning(warning);
  scene.camera.autoFrame = true;
  char line[160];
  std::snprintf(line, sizeof line,
                "fitted the picture to the cage (%.6g world units per pixel; the cage keeps its "
                "coordinates)",
                placement.scale);
  commitEdit(line);
}

void Editor::flipCageVertically() {
  if (doc_.scene().dim != 2 || !sceneHasCage(doc_.scene())) return;
  cancelTransform();
  // Mirror about the model's horizontal middle line: a cage given in picture rows (y down, as some
  // tools write them) lands on the picture (y up).
  double lo = 1e300, hi = -1e300;
  if (const auto& picture = doc_.scene().model.texture) {
    // A picture spans pixel y in [0, height] at its placement (its model may be clipped).
    const Similarity2& placement = doc_.scene().model.placement;
    lo = placement.apply({0.0, 0.0}).y;
    hi = placement.apply({0.0, double(picture->height)}).y;
  } else {
    for (const auto& p : doc_.scene().model.positions) {
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
  }
  if (!(hi >= lo)) return;
  Cage2 rest = doc_.scene().restCage2, deformed = doc_.scene().deformedCage2;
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
  doc_.scene().restCage2 = rest;
  doc_.scene().deformedCage2 = deformed;
  doc_.scene().cagePath.clear();
  doc_.scene().deformedCagePath.clear();
  doc_.scene().poses.clear();
  commitEdit("flipped the cage vertically (picture rows down to y up)");
}

void Editor::closeLoop() {
  if (loopPoints_.size() < 3) {
    log_.warning("a loop needs at least 3 vertices (it has " + std::to_string(loopPoints_.size()) +
                 ")");
    return;
  }
  CageState state = doc_.captureCage();
  try {
    addLoop(state.cage2, loopPoints_);
  } catch (const std::exception& e) {
    reportError("the loop was not added", e);
    return;
  }
  const std::size_t added = loopPoints_.size();
  const bool first = doc_.scene().restCage2.numFaces() == 0;
  doc_.scene().restCage2 = state.cage2.rest;
  doc_.scene().deformedCage2 = state.cage2.deformed;
  doc_.scene().exitFaces = state.cage2.exitFaces;
  loopPoints_.clear();
  tool_ = Tool::Select;
  doc_.scene().cagePath.clear();
  doc_.scene().deformedCagePath.clear();
  commitEdit(std::string(first ? "closed the cage" : "added a loop") + " (" +
             std::to_string(added) + " vertices)");
}

void Editor::takeEditedCage(const CageState& state) {
  Scene& scene = doc_.scene();
  if (scene.dim == 2) {
    scene.restCage2 = state.cage2.rest;
    scene.deformedCage2 = state.cage2.deformed;
    scene.exitFaces = state.cage2.exitFaces;
  } else {
    scene.restCage3 = state.cage3.rest;
    scene.deformedCage3 = state.cage3.deformed;
    scene.exitFaces = state.cage3.exitFaces;
  }
  // An edited cage is no longer the file's, and poses no longer fit its vertices.
  scene.cagePath.clear();
  scene.deformedCagePath.clear();
  scene.poses.clear();
}

void Editor::deleteSelected() {
  if (selection_.empty()) {
    log_.info("select cage vertices to delete first");
    return;
  }
  if (doc_.scene().dim != 2) {
    editCage3(Cage3Op::DeleteVertex);  // one at a time, its hole filled
    return;
  }
  CageState state = doc_.captureCage();
  try {
    const std::vector<int> newIndex = deleteVertices(state.cage2, selection_.indices());
    (void)newIndex;
  } catch (const std::exception& e) {
    reportError("the vertices were not deleted", e);
    return;
  }
  const std::size_t count = selection_.size();
  cancelTransform();
  takeEditedCage(state);
  selection_.clear();
  commitEdit("deleted " + std::to_string(count) + " cage vertices");
  if (doc_.scene().restCage2.numFaces() == 0) tool_ = Tool::DrawLoop;
}

EdgePick Editor::cageEdgeAt(const PickView& view, glm::dvec2 mouse) const {
  return pickEdge(editedCageVertices(), doc_.scene().restCage2.faces, view, mouse,
                  kEdgePickRadius * options_.uiScale);
}

void Editor::toggleExitFaceAt(glm::dvec2 mouse) {
  const PickView* view = viewAt(mouse);
  if (!view) return;
  const int face = doc_.scene().dim == 2 ? cageEdgeAt(*view, mouse).edge
                                         : pickTriangle(editedCageVertices(),
                                                        doc_.scene().restCage3.faces, *view, mouse);
  if (face < 0) {
    log_.info(doc_.scene().dim == 2 ? "click on a cage edge to mark it as an exit face"
                                    : "click on a cage triangle to mark it as an exit face");
    return;
  }
  CageState state = doc_.captureCage();
  const bool was =
      std::binary_search(doc_.scene().exitFaces.begin(), doc_.scene().exitFaces.end(), face);
  if (doc_.scene().dim == 2) {
    toggleExitFace(state.cage2, face);
    doc_.scene().exitFaces = state.cage2.exitFaces;
  } else {
    toggleExitFace(state.cage3, face);
    doc_.scene().exitFaces = state.cage3.exitFaces;
  }
  commitEdit(std::string(was ? "unmarked" : "marked") + " exit face " + std::to_string(face));
}

void Editor::insertVertexAt(glm::dvec2 mouse) {
  if (doc_.scene().dim != 2) return;
  const PickView* view = viewAt(mouse);
  if (!view) return;
  const EdgePick pick = cageEdgeAt(*view, mouse);
  if (pick.edge < 0) {
    log_.info("click on a cage edge to insert a vertex there");
    return;
  }
  CageState state = doc_.captureCage();
  int v = -1;
  try {
    v = insertVertexOnEdge(state.cage2, pick.edge, pick.t);
  } catch (const std::exception& e) {
    reportError("no vertex inserted", e);
    return;
  }
  takeEditedCage(state);
  selection_.set({v});
  commitEdit("inserted vertex " + std::to_string(v) + " on edge " + std::to_string(pick.edge));
}

}  // namespace gc
