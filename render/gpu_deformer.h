// GPU deformation (the paper's suggestion for future work): the coordinates live in a buffer
// texture, uploaded once; a vertex shader forms each deformed position from the cage every frame
// and writes it by transform feedback into the vertex buffer the renderer draws from.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/deform/cage_deformer.h"
#include "render/shader_program.h"

namespace gc {

class GpuDeformer {
 public:
  /// Whether `points` x `coefficients` fit this GL's buffer-texture limit; when not, `why` says so.
  static bool fits(std::size_t points, std::size_t coefficients, std::string* why);

  /// Uploads the bound coordinates of `deformer` (as float32, once). Needs a current context with
  /// GL loaded; throws GlError when they do not fit (see fits()).
  template <int D>
  explicit GpuDeformer(const CageDeformer<D>& deformer);
  ~GpuDeformer();
  GpuDeformer(const GpuDeformer&) = delete;
  GpuDeformer& operator=(const GpuDeformer&) = delete;

  /// Deforms every point into `positionBuffer` (a GL buffer of numPoints() vec3 floats) for the
  /// deformed cage: only the cage coefficients (numCoefficients() vectors) are uploaded.
  template <int D>
  void deform(const CageDeformer<D>& deformer, const Cage<D>& deformedCage, unsigned positionBuffer);

  /// The same with the cage coefficients given directly (D = 2 vectors have z = 0).
  void deformWith(const std::vector<glm::vec3>& coefficients, unsigned positionBuffer);

  std::size_t numPoints() const { return numPoints_; }
  std::size_t numCoefficients() const { return numCoefficients_; }
  /// Bytes of coordinates held on the GPU.
  std::size_t gpuBytes() const { return numPoints_ * numCoefficients_ * sizeof(float); }

 private:
  void upload(const std::vector<float>& rowMajor);
  std::size_t numPoints_ = 0, numCoefficients_ = 0;
  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0;
  unsigned weightBuffer_ = 0, weightTexture_ = 0;
  unsigned cageBuffer_ = 0, cageTexture_ = 0;
};

}  // namespace gc
