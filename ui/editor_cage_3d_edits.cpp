// The editor's 3D topology edits (Cage > Split edge, Split face, Collapse edge, Delete vertex,
// Flip edge) on the selected vertices: core/geometry/cage_3d_edits.h does the work, the history
// records one step, the binds follow the new rest cage.
#include <string>

#include "core/geometry/cage_3d_edits.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"

namespace gc {

namespace {

/// The menu item of each Cage3Op, which names it in messages.
const char* opItem(int op) {
  static const char* const kItems[] = {"Cage > Split edge", "Cage > Split face",
                                       "Cage > Collapse edge", "Cage > Delete vertex",
                                       "Cage > Flip edge"};
  return kItems[op];
}

}  // namespace

void Editor::editCage3(Cage3Op op) {
  const std::string what = opItem(int(op));
  const Scene& scene = doc_.scene();
  if (scene.dim != 3 || !sceneHasCage(scene)) {
    log_.info("the 3D cage edits need a 3D cage (Cage > Generate box cage, or File > Open cage)");
    return;
  }
  const std::vector<int>& sel = selection_.indices();
  const Cage3& rest = scene.restCage3;
  const bool edge =
      op == Cage3Op::SplitEdge || op == Cage3Op::CollapseEdge || op == Cage3Op::FlipEdge;
  if (edge && (sel.size() != 2 || !hasCageEdge(rest, sel[0], sel[1]))) {
    log_.warning(what + ": select the two vertices of a cage edge (" + std::to_string(sel.size()) +
                 " selected" + (sel.size() == 2 ? ", not joined by an edge)" : ")"));
    return;
  }
  int face = -1;
  if (op == Cage3Op::SplitFace) {
    if (sel.size() == 3) face = findCageFace(rest, sel[0], sel[1], sel[2]);
    if (face < 0) {
      log_.warning(what + ": select the three vertices of a cage face (" +
                   std::to_string(sel.size()) + " selected" +
                   (sel.size() == 3 ? ", not the corners of one face)" : ")"));
      return;
    }
  }
  if (op == Cage3Op::DeleteVertex && sel.size() != 1) {
    log_.warning(what + ": select one vertex (" + std::to_string(sel.size()) +
                 " selected); a 3D cage loses one vertex at a time");
    return;
  }
  cancelTransform();
  CageState state = doc_.captureCage();
  Cage3Edit edit;
  try {
    switch (op) {
      case Cage3Op::SplitEdge:
        edit = splitEdge(rest, sel[0], sel[1]);
        break;
      case Cage3Op::SplitFace:
        edit = splitFace(rest, face);
        break;
      case Cage3Op::CollapseEdge:
        edit = collapseEdge(rest, sel[0], sel[1]);
        break;
      case Cage3Op::DeleteVertex:
        edit = deleteVertex(rest, sel[0]);
        break;
      case Cage3Op::FlipEdge:
        edit = flipEdge(rest, sel[0], sel[1]);
        break;
    }
    applyTopologyEdit(state.cage3, edit);
  } catch (const std::exception& e) {
    reportError(what, e);
    return;
  }
  takeEditedCage(state);
  selection_.set(edit.focus);
  commitEdit(edit.description);
}

}  // namespace gc
