// The open document: the scene, the file it is saved in, its unsaved state, the undo history of its
// cage, the versions the deformations follow, and its autosave. No UI: the editor asks the
// questions and logs; the document does the file work and throws when it fails.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/similarity_2d.h"
#include "core/scene/scene.h"
#include "ui/cage_edits.h"
#include "ui/deformation_session.h"
#include "ui/edit_history.h"
#include "ui/user_files.h"

namespace gc {

/// The cage as undo/redo keeps it, with the picture's placement under it (Fit picture to cage).
struct CageState {
  CagePair2 cage2;
  CagePair3 cage3;
  Similarity2 picturePlacement;  ///< SceneModel::placement (the identity for meshes)
  std::string label;  ///< the edit that made it ("moved vertex 3"), for undo and redo messages
  /// The cages and the placement (the label is not compared).
  bool operator==(const CageState& o) const {
    return cage2 == o.cage2 && cage3 == o.cage3 && picturePlacement == o.picturePlacement;
  }
};

class Document {
 public:
  Document();

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  /// The scene file it was opened from or saved to ("" when none).
  const std::string& path() const { return path_; }
  bool dirty() const { return dirty_; }
  /// Marks a change that is not a cage edit (a display option, the blend).
  void markDirty() {
    dirty_ = true;
    ++changes_;
  }
  const DocumentVersions& versions() const { return versions_; }
  /// The model's arrays changed in place (a new picture clip, say): everything is bound anew.
  void modelChanged();
  /// The deformed cage changed without an undo step (a transform being dragged).
  void deformedChanged() { ++versions_.deformed; }
  /// The rest cage changed without an undo step (a rest vertex being dragged).
  void restChanged() { ++versions_.rest; }
  /// "*name - GreenCage" with the star while unsaved.
  std::string title() const;
  /// The name a Save as suggests, without extension: the scene file's, else the picture's or
  /// model's ("l.png": "l"), a demo's name, or "untitled".
  std::string fileStem() const;

  /// Takes `scene` (loaded in full) as the document saved at `path` ("" none): nothing unsaved, a
  /// fresh history, every version new. The replaced document's own autosave is removed; when that
  /// fails the reason is returned ("" otherwise) and the autosave stays offered.
  std::string replace(Scene scene, const std::string& path);

  // The cage's history.
  CageState captureCage() const;
  /// Puts the cage of `state` into the scene (no undo step; the versions follow what changed).
  /// A picture placed elsewhere is made again there and clipped to the cage (placePicture; the
  /// model's version moves on), `warning` (when not null) set when the cage misses it there.
  void apply(const CageState& state, std::string* warning = nullptr);
  /// Records the cage as it is now as one undo step named `label`; false when nothing changed.
  bool commit(const std::string& label = "");
  bool canUndo() const { return history_->canUndo(); }
  bool canRedo() const { return history_->canRedo(); }
  /// Steps back (false) or forward (true) through the history; returns the label of the edit
  /// undone or redone (`warning` as for apply).
  std::string step(bool forward, std::string* warning = nullptr);

  // Files.
  /// Saves the scene to `path` (its folder made when missing; generated parts beside it) and refers
  /// to its parts relative to it from now on. Throws, the document unchanged, when it fails.
  /// Returns why the autosave could not be removed afterwards ("" when it was, or there was none).
  std::string saveAs(const std::string& path);
  /// Writes `positions` with the model's triangles as .obj, .gltf or .glb (by the extension).
  void exportModel(const std::string& path, const std::vector<glm::dvec3>& positions) const;
  /// Writes the deformed cage (.obj in 3D, .cage2 in 2D); InvalidInput without a cage.
  void exportCage(const std::string& path) const;

  // The autosave.
  enum class Autosave { NotDue, Written, Blocked };
  /// Writes the autosave when there are unsaved changes not autosaved yet and `intervalSeconds`
  /// (> 0) have passed since the last try; Blocked when an earlier session's autosave waits (it is never written
  /// over). Throws when writing fails.
  Autosave autosaveIfDue(double intervalSeconds);
  /// An earlier session's autosave, not yet recovered or discarded.
  const std::optional<RecoveryInfo>& recovery() const { return recovery_; }
  /// Looks for an earlier session's autosave (at start).
  void findEarlierAutosave() { recovery_ = findRecovery(); }
  /// Removes the autosave files; throws IoError when they cannot be removed (still offered then).
  void discardAutosave();
  /// The autosave's scene (parts that lived in the recovery folder forgotten, so that saving writes
  /// them anew) and the file it was saved from. Throws when it cannot be read.
  std::pair<Scene, std::string> loadAutosave() const;
  /// After the autosave's scene replaced the document: it is unsaved (only the autosave holds it),
  /// and this session owns the autosave now (saving or closing removes it).
  void adoptAutosave();
  /// Removes the autosave when this session wrote or recovered it; returns why it could not ("").
  std::string discardOwnAutosave();

 private:
  Scene scene_;
  std::string path_;
  bool dirty_ = false;
  DocumentVersions versions_;
  std::unique_ptr<EditHistory<CageState>> history_;
  std::optional<RecoveryInfo> recovery_;
  bool wroteRecovery_ = false;
  std::uint64_t changes_ = 0;          ///< counts the changes, for the autosave
  std::uint64_t autosavedChanges_ = 0;  ///< changes_ when the autosave was last written
  std::chrono::steady_clock::time_point lastAutosave_;
};

}  // namespace gc
