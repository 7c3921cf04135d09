// The editor's deformations: which methods are bound, background binds (automatic for small
// models, by a button for large ones), and the per-frame evaluation on the CPU or the GPU.
#include <chrono>

#include "core/deform/deformation_method.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"

namespace gc {

namespace {

/// Binds estimated to take longer than this wait for the Bind button.
constexpr double kAutoBindSeconds = 1.5;

}  // namespace

bool Editor::methodShown(int slot) const {
  if (scene_.view == ViewMode::SideBySide) return true;
  return slot == (scene_.view == ViewMode::Mvc ? 1 : 0);
}

bool Editor::wantsDistortion() const {
  return scene_.display.distortion || scene_.display.histogram;
}

double Editor::estimatedBindSeconds(bool gradients) const {
  const double faces =
      double(scene_.dim == 2 ? scene_.restCage2.numFaces() : scene_.restCage3.numFaces());
  const double pairs = faces * double(scene_.model.positions.size());
  // The costliest of the methods shown (the registry's costs are per thread).
  double seconds = 0.0;
  for (const MethodSlot& s : slots_) {
    const BindCost& cost = methodInfo(s.method).cost;
    seconds = std::max(seconds, pairs * cost.secondsPerPointFace / bindThreads_ *
                                    (gradients ? cost.gradientFactor : 1.0));
  }
  return seconds;
}

bool Editor::bindUsable(const MethodSlot& s) const {
  return s.deformation && s.boundModel == modelVersion_ && s.boundRest == restVersion_;
}

bool Editor::bindIsCurrent(const MethodSlot& s) const {
  return s.deformation && s.boundModel == modelVersion_ && s.boundRest == restVersion_ &&
         (s.boundGradients || !wantsDistortion());
}

bool Editor::useGpu() const {
  if (options_.deformOn == DeformOn::Gpu) return true;
  return options_.deformOn == DeformOn::Auto && !isSoftwareRenderer(options_.glRenderer);
}

void Editor::startBind(int k) {
  MethodSlot& s = slots_[k];
  s.job.reset();  // cancels a bind for an older cage
  s.failure.clear();
  Scene copy;
  copy.dim = scene_.dim;
  copy.model.positions = scene_.model.positions;
  copy.restCage2 = scene_.restCage2;
  copy.restCage3 = scene_.restCage3;
  copy.exitFaces = scene_.exitFaces;
  copy.scaleBlend = scene_.scaleBlend;
  s.job = std::make_unique<BindJob>(copy, s.method, wantsDistortion(), bindThreads_);
  s.jobModel = modelVersion_;
  s.jobRest = restVersion_;
}

void Editor::cancelBinds() {
  for (auto& s : slots_)
    if (s.job) {
      s.job->cancel();
      s.job.reset();
      s.cancelledModel = s.jobModel;
      s.cancelledRest = s.jobRest;
    }
}

void Editor::updateBinds(bool force) {
  // Take finished binds.
  for (auto& s : slots_) {
    if (!s.job || !s.job->done()) continue;
    std::unique_ptr<BindJob> job = std::move(s.job);
    const bool forCurrent = s.jobModel == modelVersion_ && s.jobRest == restVersion_;
    if (job->cancelled()) {
      s.cancelledModel = s.jobModel;
      s.cancelledRest = s.jobRest;
      log_.info("the " + methodInfo(s.method).shortLabel +
                " bind was cancelled; the previous binding is kept");
      continue;
    }
    if (!job->error().empty()) {
      s.failure = job->error();
      log_.error("binding " + s.method + " failed: " + job->error());
      s.boundModel = s.jobModel;  // do not retry the same cage in a loop
      s.boundRest = s.jobRest;
      s.deformation.reset();
      continue;
    }
    if (!forCurrent) continue;  // a newer cage is waiting for its own bind
    s.deformation = job->take();
    s.boundModel = s.jobModel;
    s.boundRest = s.jobRest;
    s.boundGradients = job->withDistortion();
    s.bindSeconds = job->seconds();
    s.outside = job->outsidePoints();
    if (s.outside > 0)
      log_.warning(
          std::to_string(s.outside) + " of " + std::to_string(scene_.model.positions.size()) +
          " model points lie outside the cage: Green without exit faces pulls them towards "
          "the origin. Enlarge the cage, or mark exit faces (E)");
    s.evaluatedDeform = ~0ull;
    s.model.positions.clear();
    s.gpu.reset();
    if (useGpu()) {
      const std::size_t coefficients = scene_.dim == 2
                                           ? s.deformation->deformer2()->numCoefficients()
                                           : s.deformation->deformer3()->numCoefficients();
      std::string why;
      if (GpuDeformer::fits(scene_.model.positions.size(), coefficients, &why)) {
        try {
          if (scene_.dim == 2)
            s.gpu = std::make_unique<GpuDeformer>(*s.deformation->deformer2());
          else
            s.gpu = std::make_unique<GpuDeformer>(*s.deformation->deformer3());
        } catch (const std::exception& e) {
          reportError("GPU deformation is not available; deforming on the CPU", e);
        }
      } else {
        log_.warning(why + "; deforming on the CPU");
      }
    }
    char line[160];
    std::snprintf(line, sizeof line, "bound %s in %.2f s (%zu points%s)",
                  methodInfo(s.method).shortLabel.c_str(), s.bindSeconds,
                  scene_.model.positions.size(), s.boundGradients ? ", with gradients" : "");
    log_.info(line);
  }
  if (!sceneHasCage(scene_)) return;
  // No binds while the rest cage is being dragged; the model is shown at rest then anyway.
  if (mode_ == EditMode::Rest && (transform_ || drag_ == Drag::Move)) return;
  const bool gradients = wantsDistortion();
  const bool automatic = autoBind_ && estimatedBindSeconds(gradients) <= kAutoBindSeconds;
  for (int k = 0; k < 2; ++k) {
    MethodSlot& s = slots_[k];
    if (!methodShown(k) || bindIsCurrent(s)) continue;
    if (s.job && s.jobModel == modelVersion_ && s.jobRest == restVersion_ &&
        (s.job->withDistortion() || !gradients))
      continue;  // the right bind is running
    if (!s.failure.empty() && s.boundModel == modelVersion_ && s.boundRest == restVersion_ &&
        !force)
      continue;
    const bool cancelled = s.cancelledModel == modelVersion_ && s.cancelledRest == restVersion_;
    if ((automatic && !cancelled) || force) startBind(k);
  }
}

bool Editor::binding() const {
  for (const auto& s : slots_)
    if (s.job) return true;
  return false;
}

void Editor::evaluate() {
  if (mode_ == EditMode::Rest || !sceneHasCage(scene_)) return;
  for (int k = 0; k < 2; ++k) {
    MethodSlot& s = slots_[k];
    // A binding without gradients (their bind cancelled or not yet done) still poses the model.
    if (!methodShown(k) || !bindUsable(s)) continue;
    const bool distortion = wantsDistortion() && s.boundGradients;
    if (s.deformation->scaleBlend() != scene_.scaleBlend) {
      s.deformation->setScaleBlend(scene_);
      s.evaluatedDeform = ~0ull;
    }
    const bool needDistortion =
        distortion && s.model.distortion.size() != scene_.model.positions.size();
    if (s.evaluatedDeform == deformVersion_ && !needDistortion) continue;
    try {
      const bool gpu = s.gpu != nullptr;
      // Partial update when the previous result is of this binding (paper section 5).
      const bool partial = !gpu && s.evaluatedDeform != ~0ull &&
                           s.model.positions.size() == scene_.model.positions.size();
      if (!distortion && !gpu) s.model.distortion.clear();
      if (gpu) {
        if (distortion) s.deformation->evaluateInto(scene_, s.model, false, false);
        renderer_->prepare(scene_);
        const unsigned buffer =
            renderer_->modelBuffers(k == 0 ? ViewMode::Green : ViewMode::Mvc).positionBuffer();
        if (scene_.dim == 2)
          s.gpu->deform(*s.deformation->deformer2(), scene_.deformedCage2, buffer);
        else
          s.gpu->deform(*s.deformation->deformer3(), scene_.deformedCage3, buffer);
        s.evaluatedOnGpu = true;
      } else {
        s.deformation->evaluateInto(scene_, s.model, partial, true, distortion);
        s.evaluatedOnGpu = false;
      }
      s.evaluatedDeform = deformVersion_;
    } catch (const std::exception& e) {
      reportError("the " + s.method + " deformation failed", e);
      s.evaluatedDeform = deformVersion_;
    }
  }
}

}  // namespace gc
