// The deformation of a scene's model by its cages, per method: bound once, evaluated per frame
// (positions and, when wanted, per-vertex distortion sigma_max/sigma_min).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/cage_deformer.h"
#include "core/scene.h"

namespace gc {

/// The deformed model for one method.
struct DeformedModel {
  std::vector<glm::dvec3> positions;  ///< one per model vertex (2D: z kept from the model)
  std::vector<float> distortion;      ///< sigma_max/sigma_min per vertex; empty without gradients
};

/// Binds the model of a scene for one method (Green with the scene's blend and exit faces, or MVC).
class SceneDeformation {
 public:
  /// Binds `method` for the scene's model and rest cage; gradients when `withDistortion`.
  SceneDeformation(const Scene& scene, const std::string& method, bool withDistortion,
                   const BindOptions& options);

  /// The model deformed by the scene's deformed cage.
  DeformedModel evaluate(const Scene& scene);

  const std::string& method() const { return method_; }
  bool hasDistortion() const { return withDistortion_; }
  /// The underlying deformer (2D or 3D; the other is null).
  const CageDeformer<2>* deformer2() const { return d2_.get(); }
  const CageDeformer<3>* deformer3() const { return d3_.get(); }

 private:
  std::string method_;
  bool withDistortion_;
  std::unique_ptr<CageDeformer<2>> d2_;
  std::unique_ptr<CageDeformer<3>> d3_;
};

/// Model points outside the rest cage (winding number below 1/2). Green without exit faces sends
/// them to 0 at rest, so the commands warn about them.
std::size_t countModelPointsOutsideCage(const Scene& scene);

/// The options of `method` taken from the scene (Green: scale blend and exit faces; MVC: none).
MethodOptions methodOptionsFor(const Scene& scene, const std::string& method);

}  // namespace gc
