// The deformation of a scene's model by its cages, per method: bound once, evaluated per frame
// (positions and, when wanted, per-vertex distortion sigma_max/sigma_min).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/deform/cage_deformer.h"
#include "core/scene/scene.h"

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

  /// The same into `out`, reusing its arrays. With `partial`, `out` must hold this deformation's
  /// previous result: only the cage coefficients that changed since are applied (paper section 5).
  /// Without `withPositions` the positions are left as they are (a GPU pass makes them); without
  /// `withDistortion` (or a bind without gradients) `distortion` is emptied.
  void evaluateInto(const Scene& scene, DeformedModel& out, bool partial, bool withPositions = true,
                    bool withDistortion = true);

  /// Whether the binding fits the scene's method options apart from the stretch blend (the same
  /// exit faces), i.e. setScaleBlend() can take the scene's blend without a new bind.
  bool bindingMatches(const Scene& scene) const;
  /// Takes the scene's stretch blend t (Green); the coordinates are kept.
  void setScaleBlend(const Scene& scene);
  double scaleBlend() const { return scaleBlend_; }

  const std::string& method() const { return method_; }
  /// The bind's figures (points on the cage, and outside it when the method counted them).
  const BindStats& bindStats() const { return d2_ ? d2_->stats() : d3_->stats(); }
  bool hasDistortion() const { return withDistortion_; }
  /// The underlying deformer (2D or 3D; the other is null).
  const CageDeformer<2>* deformer2() const { return d2_.get(); }
  const CageDeformer<3>* deformer3() const { return d3_.get(); }
  CageDeformer<2>* deformer2() { return d2_.get(); }
  CageDeformer<3>* deformer3() { return d3_.get(); }

 private:
  std::string method_;
  bool withDistortion_;
  std::vector<int> exitFaces_;
  double scaleBlend_ = 1.0;
  std::unique_ptr<CageDeformer<2>> d2_;
  std::unique_ptr<CageDeformer<3>> d3_;
  std::vector<glm::dvec2> planar_;  ///< 2D: the previous result, for partial updates
  /// The Jacobians of the last evaluation, kept so that a frame does not allocate them anew.
  std::vector<glm::dmat2> jacobians2_;
  std::vector<glm::dmat3> jacobians3_;
};

/// Model points outside the rest cage (winding number below 1/2; see countPointsOutside).
/// `threads` as in parallelFor (0: all).
std::size_t countModelPointsOutsideCage(const Scene& scene, int threads = 1);

/// Whether `method` with the scene's options misplaces model points outside the cage (see
/// warnsOutsideCage of the registry), so that callers count them and warn.
bool warnsOutsideCage(const Scene& scene, const std::string& method);

/// "N of M model points lie outside the cage; " and the method's outsideNote.
std::string outsideCageWarning(const std::string& method, std::size_t outside, std::size_t total);

/// The options of `method` taken from the scene (Green: scale blend and exit faces; MVC: none).
MethodOptions methodOptionsFor(const Scene& scene, const std::string& method);

}  // namespace gc
