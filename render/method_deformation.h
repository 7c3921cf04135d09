// One method's deformation of a scene on its way to the screen, the same for `greencage render`
// and the editor: a finished binding, the choice of CPU or GPU, and the posed model for a frame.
#pragma once

#include <memory>
#include <string>

#include "core/scene/scene.h"
#include "core/scene/scene_deformation.h"
#include "render/gpu_deformer.h"
#include "render/scene_renderer.h"

namespace gc {

enum class DeformOn { Auto, Cpu, Gpu };

/// "auto", "cpu", "gpu" -> DeformOn (InvalidInput otherwise).
DeformOn parseDeformOn(const std::string& name);

/// Software GL (llvmpipe, softpipe) runs vertex shaders on one thread: there the CPU deformation
/// plus an upload is faster than the GPU path (measured on the reference machine: about 100-130
/// ms for the vertex stage of 173K points against about 20 ms on the CPU with two threads).
bool isSoftwareRenderer(const std::string& rendererString);

/// Whether `deformOn` asks for the GPU on this GL (Auto: on hardware GL, not on software GL).
bool wantsGpu(DeformOn deformOn, const std::string& rendererString);

/// Binds one method for the scene's model and rest cage, then poses the model for each frame.
class MethodDeformation {
 public:
  /// Takes a finished binding (its method's). With `tryGpu` the coordinates go to the GPU when
  /// they fit its limits (a current context with GL loaded is needed); otherwise, or when the
  /// upload fails, the model is posed on the CPU and `note` (when not null) says why.
  MethodDeformation(std::unique_ptr<SceneDeformation> binding, const Scene& scene, bool tryGpu,
                    std::string* note);

  /// Poses the model for the scene's deformed cage. On the GPU the positions go into
  /// renderer->modelBuffers(method) (prepare() is called first; a null renderer is an error only on
  /// the GPU path); on the CPU into model(), only the
  /// cage coefficients changed since the last call applied when `partial` (paper section 5). The
  /// distortion is computed on the CPU when `withDistortion` and the binding has gradients.
  void evaluate(const Scene& scene, SceneRenderer* renderer, bool partial, bool withDistortion);

  /// Points `frame` at the last evaluation (positions only from the CPU path, distortion when it
  /// was computed); returns whether the positions are in the GPU buffers instead.
  bool fill(ModelFrame& frame, std::size_t modelPoints, bool withDistortion) const;

  const std::string& method() const { return binding_->method(); }
  bool onGpu() const { return gpu_ != nullptr; }
  /// Gives up the GPU path (its coordinates are freed); the next evaluate() is on the CPU.
  void deformOnCpu() { gpu_.reset(); }
  /// Whether the last evaluate() posed the model on the GPU.
  bool evaluatedOnGpu() const { return evaluatedOnGpu_; }
  SceneDeformation& binding() { return *binding_; }
  const SceneDeformation& binding() const { return *binding_; }
  const DeformedModel& model() const { return model_; }
  /// The model posed on the CPU now, whatever path the frames take (for exports).
  DeformedModel poseOnCpu(const Scene& scene);

 private:
  std::unique_ptr<SceneDeformation> binding_;
  std::unique_ptr<GpuDeformer> gpu_;
  DeformedModel model_;
  bool evaluatedOnGpu_ = false;
};

}  // namespace gc
