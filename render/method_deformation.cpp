// The deformation of one method from binding to drawn frame, on the CPU or the GPU.
#include "render/method_deformation.h"

#include "core/util/errors.h"

namespace gc {

DeformOn parseDeformOn(const std::string& name) {
  if (name == "auto") return DeformOn::Auto;
  if (name == "cpu") return DeformOn::Cpu;
  if (name == "gpu") return DeformOn::Gpu;
  throw InvalidInput("--deform-on must be auto, cpu or gpu (not '" + name + "')");
}

bool isSoftwareRenderer(const std::string& rendererString) {
  for (const char* name : {"llvmpipe", "softpipe", "Software", "swrast"})
    if (rendererString.find(name) != std::string::npos) return true;
  return false;
}

bool wantsGpu(DeformOn deformOn, const std::string& rendererString) {
  return deformOn == DeformOn::Gpu ||
         (deformOn == DeformOn::Auto && !isSoftwareRenderer(rendererString));
}

MethodDeformation::MethodDeformation(std::unique_ptr<SceneDeformation> binding, const Scene& scene,
                                     bool tryGpu, std::string* note)
    : binding_(std::move(binding)) {
  if (!binding_) throw InvalidInput("render: no binding to deform with");
  if (!tryGpu) return;
  const std::size_t coefficients = scene.dim == 2 ? binding_->deformer2()->numCoefficients()
                                                  : binding_->deformer3()->numCoefficients();
  std::string why;
  if (!GpuDeformer::fits(scene.model.positions.size(), coefficients, &why)) {
    if (note) *note = why + "; deforming on the CPU instead";
    return;
  }
  try {
    if (scene.dim == 2)
      gpu_ = std::make_unique<GpuDeformer>(*binding_->deformer2());
    else
      gpu_ = std::make_unique<GpuDeformer>(*binding_->deformer3());
  } catch (const std::exception& e) {
    if (note)
      *note = std::string("GPU deformation is not available (") + e.what() +
              "); deforming on the CPU instead";
  }
}

void MethodDeformation::evaluate(const Scene& scene, SceneRenderer* renderer, bool partial,
                                 bool withDistortion) {
  const bool distortion = withDistortion && binding_->hasDistortion();
  if (!gpu_) {
    const bool samePoints = model_.positions.size() == scene.model.positions.size();
    binding_->evaluateInto(scene, model_, partial && samePoints, true, distortion);
    evaluatedOnGpu_ = false;
    return;
  }
  if (distortion)
    binding_->evaluateInto(scene, model_, false, false);
  else
    model_.distortion.clear();
  if (!renderer) throw InvalidInput("render: the GPU deformation needs the renderer's buffers");
  renderer->prepare(scene);
  const unsigned buffer = renderer->modelBuffers(method()).positionBuffer();
  if (scene.dim == 2)
    gpu_->deform(*binding_->deformer2(), scene.deformedCage2, buffer);
  else
    gpu_->deform(*binding_->deformer3(), scene.deformedCage3, buffer);
  evaluatedOnGpu_ = true;
}

bool MethodDeformation::fill(ModelFrame& frame, std::size_t modelPoints,
                             bool withDistortion) const {
  if (!evaluatedOnGpu_ && model_.positions.size() == modelPoints)
    frame.positions = &model_.positions;
  if (withDistortion && model_.distortion.size() == modelPoints)
    frame.distortion = &model_.distortion;
  return evaluatedOnGpu_;
}

DeformedModel MethodDeformation::poseOnCpu(const Scene& scene) {
  DeformedModel m;
  binding_->evaluateInto(scene, m, false);
  return m;
}

}  // namespace gc
