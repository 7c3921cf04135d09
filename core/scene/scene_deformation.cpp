// Binding and evaluating a scene's model for one method.
#include "core/scene/scene_deformation.h"

#include "core/deform/distortion.h"
#include "core/util/errors.h"
#include "core/util/parallel_for.h"
#include "core/geometry/winding_number.h"

namespace gc {

MethodOptions methodOptionsFor(const Scene& scene, const std::string& method) {
  MethodOptions options;
  for (const auto& info : deformationMethods()) {
    if (info.name != method) continue;
    if (info.supportsScaleBlend && scene.scaleBlend != 1.0) options.scaleBlend = scene.scaleBlend;
    if (info.supportsExitFaces) options.exitFaces = scene.exitFaces;
    if (info.supportsMeshSize) options.meshSize = scene.meshSize;
  }
  return options;
}

std::size_t countModelPointsOutsideCage(const Scene& scene, int threads) {
  const auto& points = scene.model.positions;
  if (scene.dim == 3)
    return countPointsOutside(scene.restCage3, points.data(), points.size(), threads);
  std::vector<glm::dvec2> planar;
  planar.reserve(points.size());
  for (const auto& p : points) planar.emplace_back(p.x, p.y);
  return countPointsOutside(scene.restCage2, planar.data(), planar.size(), threads);
}

bool warnsOutsideCage(const Scene& scene, const std::string& method) {
  return warnsOutsideCage(methodInfo(method), !scene.exitFaces.empty());
}

std::string outsideCageWarning(const std::string& method, std::size_t outside, std::size_t total) {
  const MethodInfo& info = methodInfo(method);
  return std::to_string(outside) + " of " + std::to_string(total) +
         " model points lie outside the cage; " + info.outsideNote;
}

SceneDeformation::SceneDeformation(const Scene& scene, const std::string& method,
                                   bool withDistortion, const BindOptions& options)
    : method_(method), withDistortion_(withDistortion) {
  BindOptions bind = options;
  bind.gradients = withDistortion;
  // A model point on the cage (a picture clipped to it) moves with the inside of the cage.
  bind.interiorOnCage = true;
  const MethodOptions mopt = methodOptionsFor(scene, method);
  exitFaces_ = mopt.exitFaces;
  scaleBlend_ = mopt.scaleBlend.value_or(1.0);
  if (scene.dim == 2) {
    std::vector<glm::dvec2> pts;
    pts.reserve(scene.model.positions.size());
    for (const auto& p : scene.model.positions) pts.emplace_back(p.x, p.y);
    d2_ = std::make_unique<CageDeformer<2>>(makeDeformationMethod<2>(method, mopt));
    d2_->bind(scene.restCage2, pts, bind);
  } else {
    d3_ = std::make_unique<CageDeformer<3>>(makeDeformationMethod<3>(method, mopt));
    d3_->bind(scene.restCage3, scene.model.positions, bind);
  }
}

DeformedModel SceneDeformation::evaluate(const Scene& scene) {
  DeformedModel out;
  evaluateInto(scene, out, false);
  return out;
}

void SceneDeformation::evaluateInto(const Scene& scene, DeformedModel& out, bool partial,
                                    bool withPositions, bool withDistortion) {
  const bool distortion = withDistortion && withDistortion_;
  const std::size_t n = scene.model.positions.size();
  if (out.positions.size() != n) {
    out.positions = scene.model.positions;
    partial = false;
  }
  if (d2_) {
    if (withPositions) {
      std::vector<glm::dvec2>& p = planar_;
      if (!partial || p.size() != n) {
        p.resize(n);
        d2_->deform(scene.deformedCage2, p.data());
      } else {
        d2_->deformPartial(scene.deformedCage2, p.data());
      }
      for (std::size_t i = 0; i < n; ++i)
        out.positions[i] = {p[i].x, p[i].y, scene.model.positions[i].z};
    }
    if (distortion) {
      std::vector<glm::dmat2>& J = jacobians2_;
      J.resize(n);
      d2_->jacobians(scene.deformedCage2, J.data());
      out.distortion.resize(n);
      for (std::size_t i = 0; i < n; ++i) out.distortion[i] = float(distortionRatio(J[i]));
    }
  } else {
    if (withPositions) {
      if (partial)
        d3_->deformPartial(scene.deformedCage3, out.positions.data());
      else
        d3_->deform(scene.deformedCage3, out.positions.data());
    }
    if (distortion) {
      std::vector<glm::dmat3>& J = jacobians3_;
      J.resize(n);
      d3_->jacobians(scene.deformedCage3, J.data());
      out.distortion.resize(n);
      for (std::size_t i = 0; i < n; ++i) out.distortion[i] = float(distortionRatio(J[i]));
    }
  }
  if (!distortion) out.distortion.clear();
}

bool SceneDeformation::bindingMatches(const Scene& scene) const {
  return methodOptionsFor(scene, method_).exitFaces == exitFaces_;
}

void SceneDeformation::setScaleBlend(const Scene& scene) {
  const MethodOptions mopt = methodOptionsFor(scene, method_);
  if (mopt.exitFaces != exitFaces_)
    throw InvalidInput("setScaleBlend: the exit faces changed; the scene needs a new bind");
  scaleBlend_ = mopt.scaleBlend.value_or(1.0);
  if (d2_) d2_->setMethod(makeDeformationMethod<2>(method_, mopt));
  if (d3_) d3_->setMethod(makeDeformationMethod<3>(method_, mopt));
}

}  // namespace gc
