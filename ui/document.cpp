// The document's state and file work.
#include "ui/document.h"

#include <algorithm>
#include <filesystem>

#include "core/deform/deformation_method.h"
#include "core/io/atomic_file.h"
#include "core/io/cage_io.h"
#include "core/io/gltf_io.h"
#include "core/io/mesh.h"
#include "core/io/obj_io.h"
#include "core/scene/picture_placement.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_from_files.h"
#include "core/util/errors.h"
#include "core/util/file_extension.h"

namespace gc {

namespace fs = std::filesystem;

namespace {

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

Document::Document()
    : history_(std::make_unique<EditHistory<CageState>>(captureCage())),
      lastAutosave_(std::chrono::steady_clock::now()) {}

void Document::modelChanged() {
  ++versions_.model;
  ++versions_.rest;
  ++versions_.deformed;
}

std::string Document::title() const {
  const std::string name = path_.empty() ? scene_.name : fs::path(path_).filename().string();
  return (dirty_ ? "*" : "") + name + " - GreenCage";
}

std::string Document::fileStem() const {
  if (!path_.empty()) return fs::path(path_).stem().string();
  const std::string& name = scene_.name;
  if (name.rfind("demo:", 0) == 0) return name.substr(5);
  if (name.rfind("checkerboard:", 0) == 0) return "checkerboard";
  const std::string stem = fs::path(name).stem().string();
  return stem.empty() ? "untitled" : stem;
}

std::string Document::replace(Scene scene, const std::string& path) {
  scene_ = std::move(scene);  // its camera as saved (autoFrame: framed on the first frame)
  path_ = path;
  dirty_ = false;
  modelChanged();
  history_ = std::make_unique<EditHistory<CageState>>(captureCage());
  // The replaced document's autosave goes with it (the user saved or discarded its changes); only
  // now, when the new document is in place.
  return discardOwnAutosave();
}

CageState Document::captureCage() const {
  CageState s;
  s.cage2.rest = scene_.restCage2;
  s.cage2.deformed = scene_.deformedCage2;
  s.cage3.rest = scene_.restCage3;
  s.cage3.deformed = scene_.deformedCage3;
  (scene_.dim == 2 ? s.cage2.exitFaces : s.cage3.exitFaces) = scene_.exitFaces;
  s.picturePlacement = scene_.model.placement;
  return s;
}

bool Document::commit(const std::string& label) {
  CageState now = captureCage();
  now.label = label;
  const CageState& before = history_->current();
  if (now == before) return false;
  if (!sameRest(now, before)) ++versions_.rest;
  if (!sameDeformed(now, before)) ++versions_.deformed;
  history_->push(std::move(now));
  markDirty();
  return true;
}

std::string Document::step(bool forward, std::string* warning) {
  if (forward ? !history_->canRedo() : !history_->canUndo()) return "";
  const std::string undone = history_->current().label;
  const CageState& now = forward ? history_->redo() : history_->undo();
  apply(now, warning);
  markDirty();
  return forward ? now.label : undone;
}

void Document::apply(const CageState& state, std::string* warning) {
  const CageState now = captureCage();
  scene_.restCage2 = state.cage2.rest;
  scene_.deformedCage2 = state.cage2.deformed;
  scene_.restCage3 = state.cage3.rest;
  scene_.deformedCage3 = state.cage3.deformed;
  scene_.exitFaces = scene_.dim == 2 ? state.cage2.exitFaces : state.cage3.exitFaces;
  if (!sameRest(now, state)) ++versions_.rest;
  if (!sameDeformed(now, state)) ++versions_.deformed;
  // After the cages: the picture, made again at its placement, is clipped to the new rest cage.
  if (now.picturePlacement != state.picturePlacement &&
      placePicture(scene_, state.picturePlacement, warning))
    modelChanged();
}

std::string Document::saveAs(const std::string& path) {
  if (!sceneHasCage(scene_))
    throw InvalidInput("nothing to save yet: the scene has no cage (build or load one first)");
  createParentFolder(path);
  // Parts are now referenced relative to the saved file, so that a later save refers to the same
  // files.
  const SavedSceneParts saved = saveScene(scene_, path);
  scene_.modelPath = saved.modelPath;
  scene_.texturePath = saved.texturePath;
  scene_.cagePath = saved.cagePath;
  scene_.deformedCagePath = saved.deformedCagePath;
  scene_.baseDir = saved.baseDir;
  scene_.name = path;
  for (std::size_t k = 0; k < scene_.poses.size() && k < saved.posePaths.size(); ++k)
    scene_.poses[k].path = saved.posePaths[k];
  path_ = path;
  dirty_ = false;
  return discardOwnAutosave();
}

void Document::exportModel(const std::string& path,
                           const std::vector<glm::dvec3>& positions) const {
  createParentFolder(path);
  const auto normals = computeVertexNormals(positions, scene_.model.triangles);
  const std::string ext = lowerExtension(path);
  if (ext == "obj")
    writeFileAtomically(path, encodePlainObj(positions, scene_.model.triangles, normals));
  else if (ext == "gltf" || ext == "glb")
    writeFileAtomically(path,
                        encodePlainGltf(positions, scene_.model.triangles, normals, ext == "glb"));
  else
    throw InvalidInput(path + ": export as .obj, .gltf or .glb");
}

void Document::exportCage(const std::string& path) const {
  createParentFolder(path);
  if (!sceneHasCage(scene_)) throw InvalidInput("the scene has no cage yet");
  if (scene_.dim == 2)
    writeCageFile(path, scene_.deformedCage2);
  else
    writeCageFile(path, scene_.deformedCage3);
}

Document::Autosave Document::autosaveIfDue(double intervalSeconds) {
  if (intervalSeconds <= 0 || !dirty_ || !sceneHasCage(scene_) || changes_ == autosavedChanges_)
    return Autosave::NotDue;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - lastAutosave_).count() < intervalSeconds)
    return Autosave::NotDue;
  lastAutosave_ = now;
  // An earlier session's autosave is waiting: writing over it would lose that work.
  if (recovery_) return Autosave::Blocked;
  fs::create_directories(recoveryFolder());
  saveScene(scene_, recoveryScenePath());
  writeRecoveryInfo({path_, scene_.name, ""});
  wroteRecovery_ = true;
  autosavedChanges_ = changes_;
  return Autosave::Written;
}

void Document::discardAutosave() {
  discardRecovery();  // throws when something stays
  recovery_.reset();
  wroteRecovery_ = false;
}

std::string Document::discardOwnAutosave() {
  if (!wroteRecovery_) return "";
  try {
    discardAutosave();
  } catch (const std::exception& e) {
    return std::string("could not remove the autosave: ") + e.what();
  }
  return "";
}

std::pair<Scene, std::string> Document::loadAutosave() const {
  if (!recovery_) throw InvalidInput("there is no autosave to recover");
  const RecoveryInfo info = *recovery_;
  Scene scene = loadScene(recoveryScenePath());
  scene.name = info.sceneName.empty() ? scene.name : info.sceneName;
  // Parts the autosave wrote into the recovery folder go away with it: forget where they came from,
  // so that saving writes them beside the saved scene.
  const fs::path folder = fs::absolute(recoveryFolder()).lexically_normal();
  auto inRecovery = [&](std::string& part) {
    if (part.empty() || part.rfind("checkerboard:", 0) == 0) return;
    const fs::path p = fs::absolute(fs::path(scene.baseDir) / part).lexically_normal();
    const fs::path rel = p.lexically_relative(folder);
    if (!rel.empty() && *rel.begin() != "..") part.clear();
  };
  inRecovery(scene.modelPath);
  inRecovery(scene.texturePath);
  inRecovery(scene.cagePath);
  inRecovery(scene.deformedCagePath);
  for (auto& pose : scene.poses) inRecovery(pose.path);
  return {std::move(scene), info.originalPath};
}

void Document::adoptAutosave() {
  dirty_ = true;
  wroteRecovery_ = true;
  recovery_.reset();
}

}  // namespace gc
