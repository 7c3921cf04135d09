// The editor's side of the deformations: when binds may start, and what the view shows.
#include <algorithm>

#include "core/deform/deformation_method.h"
#include "core/scene/scene_from_files.h"
#include "core/scene/scene_view.h"
#include "ui/editor.h"

namespace gc {

bool Editor::binding() const {
  return session_.binding();
}

bool Editor::bindsMayStart() const {
  // No binds while the rest cage is being dragged; the model is shown at rest then anyway.
  return !(mode_ == EditMode::Rest && (transform_ || drag_ == Drag::Move));
}

void Editor::updateBinds(bool force) {
  // A new document's first frame is drawn before a bind too long to wait for starts: then the
  // bind does not share the cores with that frame's shader compiles and uploads.
  const bool firstFrame = firstFrameOfDocument_ && !force;
  firstFrameOfDocument_ = false;
  bindsDeferred_ = false;
  if (firstFrame && sceneHasCage(doc_.scene()) &&
      session_.estimatedBindSeconds(doc_.scene(), wantsDistortion()) >
          DeformationSession::kShortBindWaitSeconds) {
    session_.update(doc_.scene(), versions(), false, false);
    bindsDeferred_ = bindsMayStart();
    return;
  }
  session_.update(doc_.scene(), versions(), bindsMayStart(), force || bindOnOpen_);
  bindOnOpen_ = false;
  // A bind estimated to be short is waited for (the window pauses that long at most), so that
  // the frame does not draw beside it on the same cores and shows the bound model at once.
  if (session_.binding()) {
    session_.waitForShortBinds(doc_.scene(), DeformationSession::kShortBindWaitSeconds);
    session_.update(doc_.scene(), versions(), false, false);
  }
}

void Editor::evaluate() {
  if (mode_ == EditMode::Rest) return;
  session_.evaluate(doc_.scene(), versions(), renderer_.get());
}

void Editor::showMethods(const std::vector<std::string>& methods) {
  checkView(methods, doc_.scene().dim);
  if (methods == doc_.scene().view) return;
  // Another grid of views: the model is framed for it (a single view's zoom would crop the halves).
  if (methods.size() != doc_.scene().view.size()) frameModel();
  doc_.scene().view = methods;
  if (methods.size() == 1) doc_.scene().method = methods.front();
  if (methods.size() > 1) compared_ = methods;
}

bool Editor::methodFitsScene(const std::string& method) const {
  const MethodInfo& info = methodInfo(method);
  return doc_.scene().dim == 2 ? info.supports2d : info.supports3d;
}

std::vector<std::string> Editor::comparedMethods() const {
  const std::vector<std::string>& set = doc_.scene().view.size() > 1 ? doc_.scene().view
                                        : compared_.empty()          ? sideBySideMethods()
                                                                     : compared_;
  std::vector<std::string> shown;
  for (const MethodInfo& m : deformationMethods())
    if (std::find(set.begin(), set.end(), m.name) != set.end() && methodFitsScene(m.name))
      shown.push_back(m.name);
  if (shown.size() < 2)  // too few left for this dimension: the first two that fit
    for (const MethodInfo& m : deformationMethods())
      if (shown.size() < 2 && methodFitsScene(m.name) &&
          std::find(shown.begin(), shown.end(), m.name) == shown.end())
        shown.push_back(m.name);
  return shown;
}

bool Editor::inComparedSet(const std::string& method) const {
  const std::vector<std::string> set = comparedMethods();
  return std::find(set.begin(), set.end(), method) != set.end();
}

void Editor::toggleCompared(const std::string& method) {
  std::vector<std::string> set = comparedMethods();
  const auto it = std::find(set.begin(), set.end(), method);
  if (it != set.end()) {
    if (set.size() <= 2) {
      log_.info("side by side compares at least two methods");
      return;
    }
    set.erase(it);
  } else {
    if (set.size() >= std::size_t(kMaxShownMethods)) {
      log_.info("side by side compares at most " + std::to_string(kMaxShownMethods) +
                " methods; take one out first");
      return;
    }
    set.push_back(method);
    std::vector<std::string> ordered;  // registry order
    for (const MethodInfo& m : deformationMethods())
      if (std::find(set.begin(), set.end(), m.name) != set.end()) ordered.push_back(m.name);
    set = ordered;
  }
  compared_ = set;
  if (doc_.scene().view.size() > 1) showMethods(set);
}

}  // namespace gc
