// The editor's deformations: which methods are bound, background binds (automatic for small
// models, by a button for large ones), and the per-frame evaluation on the CPU or the GPU.
#include "ui/deformation_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/deform/deformation_method.h"
#include "core/scene/scene_from_files.h"
#include "core/util/errors.h"
#include "ui/number_text.h"

namespace gc {

const DeformedModel& MethodSlot::model() const {
  static const DeformedModel none;
  return deformation ? deformation->model() : none;
}

DeformationSession::DeformationSession(MessageLog& log) : log_(log) {
  for (const MethodInfo& m : deformationMethods()) {
    slots_.emplace_back();
    slots_.back().method = m.name;
  }
}

DeformationSession::~DeformationSession() {
  for (auto& s : slots_) s.job.reset();
}

MethodSlot& DeformationSession::slot(const std::string& method) {
  for (auto& s : slots_)
    if (s.method == method) return s;
  methodInfo(method);  // throws naming the known methods
  throw InvalidInput("no slot for method '" + method + "'");
}

const MethodSlot& DeformationSession::slot(const std::string& method) const {
  return const_cast<DeformationSession*>(this)->slot(method);
}

bool DeformationSession::shown(const Scene& scene, const std::string& method) {
  return std::find(scene.view.begin(), scene.view.end(), method) != scene.view.end();
}

bool DeformationSession::wantsDistortion(const Scene& scene) {
  return scene.display.distortion || scene.display.histogram;
}

namespace {

/// How much more a kernel setup at the scene's mesh size costs than at the default: about
/// (default / size)^D (the cell count), 1 for methods without a mesh.
double meshSizeFactor(const MethodInfo& info, const Scene& scene) {
  if (!info.supportsMeshSize || !scene.meshSize) return 1.0;
  return std::pow(info.defaultMeshSize(scene.dim) / *scene.meshSize, double(scene.dim));
}

}  // namespace

double DeformationSession::estimatedBindSeconds(const Scene& scene, bool gradients) const {
  const double faces =
      double(scene.dim == 2 ? scene.restCage2.numFaces() : scene.restCage3.numFaces());
  const double pairs = faces * double(scene.model.positions.size());
  // The costliest of the methods shown (the registry's costs are per thread): the kernel's setup
  // (harmonic: meshing and solves), then the pass over the points.
  double seconds = 0.0;
  for (const std::string& method : scene.view) {
    const MethodInfo& info = methodInfo(method);
    const auto learnedSetup = measuredSetup_.find({method, scene.dim});
    const double setup = (learnedSetup != measuredSetup_.end() ? learnedSetup->second
                                                               : info.cost.setupSeconds(scene.dim)) *
                         meshSizeFactor(info, scene);
    const auto learned = measured_.find({method, gradients});
    const double pass = learned != measured_.end()
                            ? pairs * learned->second / bindThreads
                            : pairs * info.cost.secondsPerPointFace / bindThreads *
                                  (gradients ? info.cost.gradientFactor : 1.0);
    seconds = std::max(seconds, setup + pass);
  }
  return seconds;
}

namespace {

/// Whether a binding made with the interior mesh size `meshSize` fits the scene's (always for
/// methods without one).
bool meshSizeFits(const MethodSlot& s, const std::optional<double>& meshSize, const Scene& scene) {
  return !methodInfo(s.method).supportsMeshSize || meshSize == scene.meshSize;
}

}  // namespace

bool DeformationSession::usable(const MethodSlot& s, const DocumentVersions& v) const {
  return s.deformation && s.boundModel == v.model && s.boundRest == v.rest;
}

bool DeformationSession::current(const MethodSlot& s, const Scene& scene,
                                 const DocumentVersions& v) const {
  return usable(s, v) && (s.boundGradients || !wantsDistortion(scene)) &&
         meshSizeFits(s, s.boundMeshSize, scene);
}

bool DeformationSession::binding() const {
  for (const auto& s : slots_)
    if (s.job) return true;
  return false;
}

std::string bindEstimateText(double seconds) {
  char text[48];
  if (!(seconds >= 0.1))
    return "under 0.1 s";
  else if (seconds < 9.95)
    std::snprintf(text, sizeof text, "about %.1f s", seconds);
  else if (seconds < 119.5)
    std::snprintf(text, sizeof text, "about %.0f s", seconds);
  else
    std::snprintf(text, sizeof text, "about %.0f min", seconds / 60.0);
  return text;
}

namespace {

bool failedForThisCage(const MethodSlot& s, const Scene& scene, const DocumentVersions& v) {
  return !s.failure.empty() && s.boundModel == v.model && s.boundRest == v.rest &&
         meshSizeFits(s, s.boundMeshSize, scene);
}

bool cancelledForThisCage(const MethodSlot& s, const DocumentVersions& v) {
  return s.cancelledModel == v.model && s.cancelledRest == v.rest;
}

}  // namespace

bool DeformationSession::startsAutomatically(const MethodSlot& s, const Scene& scene,
                                             const DocumentVersions& v) const {
  return autoBind && !failedForThisCage(s, scene, v) && !cancelledForThisCage(s, v) &&
         estimatedBindSeconds(scene, wantsDistortion(scene)) <= kAutoBindSeconds;
}

BindStatus DeformationSession::status(const MethodSlot& s, const Scene& scene,
                                      const DocumentVersions& v, bool mayStart) const {
  if (s.job) return BindStatus::Binding;
  if (failedForThisCage(s, scene, v)) return BindStatus::Failed;
  if (!sceneHasCage(scene)) return BindStatus::NoCage;
  if (current(s, scene, v)) return BindStatus::Current;
  if (!shown(scene, s.method)) return BindStatus::NotShown;  // update() binds shown methods only
  if (startsAutomatically(s, scene, v)) return mayStart ? BindStatus::Starting : BindStatus::Paused;
  if (cancelledForThisCage(s, v)) return BindStatus::Cancelled;
  if (!autoBind) return BindStatus::Manual;
  return BindStatus::TooLarge;
}

void DeformationSession::start(MethodSlot& s, const Scene& scene, const DocumentVersions& v) {
  retired_.add(std::move(s.job));  // a bind for an older cage
  s.failure.clear();
  if (beforeBind) beforeBind();
  Scene copy;
  copy.dim = scene.dim;
  copy.model.positions = scene.model.positions;
  copy.restCage2 = scene.restCage2;
  copy.restCage3 = scene.restCage3;
  copy.exitFaces = scene.exitFaces;
  copy.meshSize = scene.meshSize;
  s.jobMeshSize = scene.meshSize;
  copy.scaleBlend = scene.scaleBlend;
  s.job = std::make_unique<BindJob>(copy, s.method, wantsDistortion(scene), bindThreads,
                                    Precision::Single, wake);
  s.jobModel = v.model;
  s.jobRest = v.rest;
}

void DeformationSession::waitForShortBinds(const Scene& scene, double limit) {
  if (!binding() || estimatedBindSeconds(scene, wantsDistortion(scene)) > limit) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit);
  for (auto& s : slots_) {
    if (!s.job) continue;
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0 || !s.job->waitFor(left)) return;
  }
}

void DeformationSession::cancel() {
  for (auto& s : slots_)
    if (s.job) {
      retired_.add(std::move(s.job));
      s.cancelledModel = s.jobModel;
      s.cancelledRest = s.jobRest;
    }
}

void DeformationSession::reset() {
  cancel();
  for (auto& s : slots_) {
    s.deformation.reset();
    s.evaluatedDeform = ~0ull;
    s.failure.clear();
  }
}

void DeformationSession::invalidateEvaluations() {
  for (auto& s : slots_) s.evaluatedDeform = ~0ull;
}

void DeformationSession::take(MethodSlot& s, const Scene& scene, const DocumentVersions& v) {
  std::unique_ptr<BindJob> job = std::move(s.job);
  const MethodInfo& info = methodInfo(s.method);
  if (job->cancelled()) {
    s.cancelledModel = s.jobModel;
    s.cancelledRest = s.jobRest;
    log_.info("the " + info.shortLabel + " bind was cancelled; the previous binding is kept");
    return;
  }
  if (!job->error().empty()) {
    s.failure = job->error();
    log_.error("binding " + s.method + " failed: " + job->error());
    s.boundModel = s.jobModel;  // do not retry the same cage in a loop
    s.boundRest = s.jobRest;
    s.boundMeshSize = s.jobMeshSize;
    s.deformation.reset();
    return;
  }
  if (s.jobModel != v.model || s.jobRest != v.rest || !meshSizeFits(s, s.jobMeshSize, scene))
    return;  // a newer cage or mesh size waits for its bind
  s.boundModel = s.jobModel;
  s.boundRest = s.jobRest;
  s.boundMeshSize = s.jobMeshSize;
  s.boundGradients = job->withDistortion();
  s.bindSeconds = job->seconds();
  {
    const double faces =
        double(scene.dim == 2 ? scene.restCage2.numFaces() : scene.restCage3.numFaces());
    const double pairs = faces * double(scene.model.positions.size());
    // Binds of fewer than a million pairs are mostly set-up: they teach nothing about big ones.
    const BindStats& stats = job->bindStats();
    const double pass = std::max(0.0, s.bindSeconds - stats.setupSeconds);
    if (pairs >= 1e6) measured_[{s.method, s.boundGradients}] = pass * bindThreads / pairs;
    if (stats.setupSeconds > 0.0)
      measuredSetup_[{s.method, scene.dim}] = stats.setupSeconds / meshSizeFactor(info, scene);
  }
  s.outside = job->outsidePoints();
  if (s.outside > 0)
    log_.warning(outsideCageWarning(s.method, s.outside, scene.model.positions.size()) +
                 ". Enlarge the cage" + (info.supportsExitFaces ? ", or mark exit faces (E)" : ""));
  s.evaluatedDeform = ~0ull;
  const bool tryGpu = wantsGpu(deformOn, glRenderer);
  std::string note;
  s.deformation = std::make_unique<MethodDeformation>(job->take(), scene, tryGpu, &note);
  if (!note.empty()) log_.warning(note);
  char line[256];
  std::snprintf(line, sizeof line, "bound %s in %.2f s (%zu points%s)", info.shortLabel.c_str(),
                s.bindSeconds, scene.model.positions.size(),
                s.boundGradients ? ", with gradients" : "");
  std::string text = line;
  // A kernel with a setup says what it made (harmonic: its interior mesh).
  const BindStats& stats = job->bindStats();
  if (!stats.setupFigures.empty() && stats.setupSeconds > 0.0) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f s", stats.setupSeconds);
    text += std::string("; set up in ") + seconds + ":";
    for (const auto& [name, value] : stats.setupFigures)
      if (name.find("seconds") == std::string::npos && name.find("bytes") == std::string::npos)
        text += " " + formatFigure(value) + " " + name + ",";
    text.pop_back();
  } else if (!stats.setupFigures.empty()) {
    text += "; the set-up of the last bind of this cage reused";
  }
  log_.info(text);
}

bool DeformationSession::needsStart(const MethodSlot& s, const Scene& scene,
                                    const DocumentVersions& v, bool force) const {
  if (!shown(scene, s.method) || current(s, scene, v)) return false;
  if (s.job && s.jobModel == v.model && s.jobRest == v.rest &&
      meshSizeFits(s, s.jobMeshSize, scene) && (s.job->withDistortion() || !wantsDistortion(scene)))
    return false;  // the right bind is running
  return force || startsAutomatically(s, scene, v);
}

void DeformationSession::update(const Scene& scene, const DocumentVersions& v, bool mayStart,
                                bool force) {
  for (auto& s : slots_)
    if (s.job && s.job->done()) take(s, scene, v);
  retired_.dropFinished();
  if (!sceneHasCage(scene) || !mayStart) return;
  for (auto& s : slots_)
    if (needsStart(s, scene, v, force)) start(s, scene, v);
}

bool DeformationSession::wouldStart(const Scene& scene, const DocumentVersions& v, bool mayStart,
                                    bool force) const {
  if (!sceneHasCage(scene) || !mayStart) return false;
  for (const auto& s : slots_)
    if (needsStart(s, scene, v, force)) return true;
  return false;
}

void DeformationSession::evaluate(const Scene& scene, const DocumentVersions& v,
                                  SceneRenderer* renderer) {
  if (!sceneHasCage(scene)) return;
  for (auto& s : slots_) {
    // A binding without gradients (their bind cancelled or not yet done) still poses the model.
    if (!shown(scene, s.method) || !usable(s, v)) continue;
    const bool distortion = wantsDistortion(scene) && s.boundGradients;
    SceneDeformation& binding = s.deformation->binding();
    if (binding.scaleBlend() != scene.scaleBlend) {
      binding.setScaleBlend(scene);
      s.evaluatedDeform = ~0ull;
    }
    const bool needDistortion =
        distortion && s.model().distortion.size() != scene.model.positions.size();
    if (s.evaluatedDeform == v.deformed && !needDistortion) continue;
    try {
      // Partial update when the previous result is of this binding (paper section 5).
      s.deformation->evaluate(scene, renderer, s.evaluatedDeform != ~0ull, distortion);
    } catch (const std::exception& e) {
      log_.error("the " + s.method + " deformation failed: " + e.what());
    }
    s.evaluatedDeform = v.deformed;
  }
}

bool DeformationSession::fill(FrameInput& in, const Scene& scene, bool withDistortion) const {
  bool gpu = false;
  for (const auto& s : slots_) {
    if (!shown(scene, s.method) || !s.deformation) continue;
    gpu = s.deformation->fill(in.of(s.method), scene.model.positions.size(), withDistortion) || gpu;
  }
  return gpu;
}

}  // namespace gc
