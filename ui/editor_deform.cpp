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
  force = force || bindOnOpen_;
  bindOnOpen_ = false;
  const Scene& scene = doc_.scene();
  const bool mayStart = bindsMayStart();
  // A bind estimated to be short is waited for (the window pauses that long at most), so that
  // the frame does not draw beside it on the same cores and shows the bound model at once.
  if (session_.estimatedBindSeconds(scene, wantsDistortion()) <=
      DeformationSession::kShortBindWaitSeconds) {
    session_.update(scene, versions(), mayStart, force || forceDeferred_);
    bindsDeferred_ = forceDeferred_ = false;
    if (session_.binding()) {
      session_.waitForShortBinds(scene, DeformationSession::kShortBindWaitSeconds);
      session_.update(scene, versions(), false, false);
    }
    return;
  }
  // A longer one starts when this frame has been drawn (startDeferredBinds): a frame drawn beside
  // it (the first of a document compiles shaders and uploads the model; a software renderer
  // rasterises on the same cores) would slow it down. Finished binds are taken now.
  session_.update(scene, versions(), false, false);
  if (session_.wouldStart(scene, versions(), mayStart, force)) {
    bindsDeferred_ = true;
    forceDeferred_ = forceDeferred_ || force;
  }
}

void Editor::startDeferredBinds() {
  if (!bindsDeferred_) return;
  bindsDeferred_ = false;
  const bool force = forceDeferred_;
  forceDeferred_ = false;
  // (Each bind's start waits for the frame's GL work: DeformationSession::beforeBind.)
  session_.update(doc_.scene(), versions(), bindsMayStart(), force);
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
