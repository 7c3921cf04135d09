// Buffer-texture coordinates and a transform-feedback vertex shader that deforms on the GPU.
#include "render/gpu_deformer.h"

#include "render/gl.h"
#include "render/gl_context.h"
#include "render/shader_program.h"
#include "render/shader_sources.h"

namespace gc {

bool GpuDeformer::fits(std::size_t points, std::size_t coefficients, std::string* why) {
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  const double need = double(points) * double(coefficients);
  if (need <= double(maxTexels) && coefficients <= std::size_t(maxTexels)) return true;
  if (why)
    *why = "the coordinates (" + std::to_string(points) + " x " + std::to_string(coefficients) +
           " = " + std::to_string(static_cast<long long>(need)) +
           " floats) exceed this GL's buffer-texture limit of " + std::to_string(maxTexels) +
           " texels";
  return false;
}

template <int D>
GpuDeformer::GpuDeformer(const CageDeformer<D>& deformer)
    : numPoints_(deformer.numPoints()), numCoefficients_(deformer.numCoefficients()) {
  std::string why;
  if (!fits(numPoints_, numCoefficients_, &why)) throw GlError(why);
  std::vector<float> rowMajor(numPoints_ * numCoefficients_);
  std::vector<double> row(numCoefficients_);
  for (std::size_t p = 0; p < numPoints_; ++p) {
    deformer.coordinateRow(p, row.data());
    for (std::size_t c = 0; c < numCoefficients_; ++c)
      rowMajor[p * numCoefficients_ + c] = static_cast<float>(row[c]);
  }
  upload(rowMajor);
}

void GpuDeformer::upload(const std::vector<float>& rowMajor) {
  ShaderSources sources = shaderFiles("gpu_deform.vert", "", "");
  sources.feedbackVaryings = {"deformed"};
  program_ = std::make_unique<ShaderProgram>("gpu deformation", sources);
  program_->use();
  program_->setInt("weights", 0);
  program_->setInt("cage", 1);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &weightBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, weightBuffer_);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(rowMajor.size() * sizeof(float)), rowMajor.data(),
               GL_STATIC_DRAW);
  glGenTextures(1, &weightTexture_);
  glBindTexture(GL_TEXTURE_BUFFER, weightTexture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, weightBuffer_);
  glGenBuffers(1, &cageBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, cageBuffer_);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(numCoefficients_ * 3 * sizeof(float)), nullptr,
               GL_DYNAMIC_DRAW);
  glGenTextures(1, &cageTexture_);
  glBindTexture(GL_TEXTURE_BUFFER, cageTexture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGB32F, cageBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glUseProgram(0);
  if (glGetError() != GL_NO_ERROR) throw GlError("uploading the coordinates to the GPU failed");
}

GpuDeformer::~GpuDeformer() {
  glDeleteTextures(1, &cageTexture_);
  glDeleteBuffers(1, &cageBuffer_);
  glDeleteTextures(1, &weightTexture_);
  glDeleteBuffers(1, &weightBuffer_);
  glDeleteVertexArrays(1, &vao_);
}

void GpuDeformer::deformWith(const std::vector<glm::vec3>& coefficients, unsigned positionBuffer) {
  if (coefficients.size() != numCoefficients_)
    throw GlError("GPU deformation: wrong number of cage coefficients");
  glBindBuffer(GL_TEXTURE_BUFFER, cageBuffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(coefficients.size() * sizeof(glm::vec3)),
                  coefficients.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  program_->use();
  program_->setInt("numCoefficients", static_cast<int>(numCoefficients_));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, weightTexture_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_BUFFER, cageTexture_);
  glBindVertexArray(vao_);
  glEnable(GL_RASTERIZER_DISCARD);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, positionBuffer);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(numPoints_));
  glEndTransformFeedback();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glDisable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glUseProgram(0);
}

template <int D>
void GpuDeformer::deform(const CageDeformer<D>& deformer, const Cage<D>& deformedCage,
                         unsigned positionBuffer) {
  std::vector<typename Cage<D>::Vec> C;
  deformer.method().cageCoefficients(deformer.restCage(), deformedCage, C);
  std::vector<glm::vec3> c3(C.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < C.size(); ++i)
    for (int k = 0; k < D; ++k) c3[i][k] = static_cast<float>(C[i][k]);
  deformWith(c3, positionBuffer);
}

template GpuDeformer::GpuDeformer(const CageDeformer<2>&);
template GpuDeformer::GpuDeformer(const CageDeformer<3>&);
template void GpuDeformer::deform<2>(const CageDeformer<2>&, const Cage2&, unsigned);
template void GpuDeformer::deform<3>(const CageDeformer<3>&, const Cage3&, unsigned);

}  // namespace gc
