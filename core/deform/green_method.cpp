// Green Coordinates deformation method.
#include "core/deform/green_method.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/point_face_distance.h"
#include "core/util/errors.h"
#include "core/coordinates/exit_face_extension.h"
#include "core/coordinates/green_coordinates_2d.h"
#include "core/coordinates/green_coordinates_3d.h"
#include "core/deform/stretch_factors.h"

namespace gc {

template <int D>
const MethodInfo& GreenMethod<D>::staticInfo() {
  static const MethodInfo info = [] {
    MethodInfo i;
    i.name = "green";
    i.label = "Green Coordinates";
    i.shortLabel = "Green";
    i.description =
        "Shape-preserving: conformal in 2D, quasi-conformal in 3D (vertices plus stretched face "
        "normals).";
    i.colour = {0.10f, 0.58f, 0.30f};
    i.coordinateColumns = "phi_0..phi_{nv-1} then psi_0..psi_{nf-1}";
    i.supportsScaleBlend = true;
    i.supportsExitFaces = true;
    i.outsideNeedsExitFaces = true;
    i.outsideNote = "without exit faces Green sends them towards 0";
    // Measured 5.9 ns per pair and thread in 3D and 4.5 in 2D, gradients 1.4 times that (README).
    i.cost.secondsPerPointFace = 8e-9;
    i.cost.gradientFactor = 1.5;
    return i;
  }();
  return info;
}

template <int D>
GreenMethod<D>::GreenMethod(const MethodOptions& options)
    : scaleBlend_(options.scaleBlend.value_or(1.0)), exitFaces_(options.exitFaces) {
  if (!(scaleBlend_ >= 0.0 && scaleBlend_ <= 1.0))
    throw InvalidInput("--scale-blend must lie in [0, 1]");
}

template <int D>
std::unique_ptr<CoordinateKernel<D>> GreenMethod<D>::makeKernel(const Cage<D>& rest,
                                                                 const KernelSetup&) const {
  std::unique_ptr<CoordinateKernel<D>> base;
  if constexpr (D == 2)
    base = std::make_unique<GreenCoordinates2D>(rest);
  else
    base = std::make_unique<GreenCoordinates3D>(rest);
  if (exitFaces_.empty()) return base;
  return std::make_unique<ExitFaceExtension<D>>(std::move(base), rest, exitFaces_);
}

template <int D>
void GreenMethod<D>::cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                                      std::vector<Vec>& C) const {
  const std::size_t nv = rest.numVertices(), nf = rest.numFaces();
  C.resize(nv + nf);
  for (std::size_t i = 0; i < nv; ++i) C[i] = deformed.vertices[i];
  const std::vector<double> s = blendedStretchFactors(rest, deformed, scaleBlend_);
  for (std::size_t j = 0; j < nf; ++j) C[nv + j] = s[j] * faceNormal(deformed, j);
}

template <int D>
void GreenMethod<D>::toInteriorLimit(const Cage<D>& rest, const Vec& eta, double* coeffs) const {
  // The face nearest eta (it lies on it) and eta's hat values on that face.
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < rest.numFaces(); ++j) {
    const double d = pointFaceDistance(rest, j, eta);
    if (d < best) {
      best = d;
      nearest = j;
    }
  }
  const auto& face = rest.faces[nearest];
  double hat[3] = {0.0, 0.0, 0.0};
  if constexpr (D == 2) {
    const glm::dvec2 a = rest.vertices[std::size_t(face[0])], b = rest.vertices[std::size_t(face[1])];
    const glm::dvec2 e = b - a;
    const double len2 = glm::dot(e, e);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(eta - a, e) / len2, 0.0, 1.0) : 0.0;
    hat[0] = 1.0 - t;
    hat[1] = t;
  } else {
    const glm::dvec3 a = rest.vertices[std::size_t(face[0])], b = rest.vertices[std::size_t(face[1])],
                     c = rest.vertices[std::size_t(face[2])];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double n2 = glm::dot(n, n);
    if (n2 > 0.0) {
      hat[1] = glm::dot(glm::cross(eta - a, c - a), n) / n2;
      hat[2] = glm::dot(glm::cross(b - a, eta - a), n) / n2;
      hat[0] = 1.0 - hat[1] - hat[2];
    } else {
      hat[0] = 1.0;
    }
    double sum = 0.0;
    for (double& h : hat) sum += (h = std::max(h, 0.0));
    for (double& h : hat) h /= sum;
  }
  const std::size_t nv = rest.numVertices();
  double w = 0.0;  // the principal value's sum of phi: eta's winding fraction
  for (std::size_t i = 0; i < nv; ++i) w += coeffs[i];
  for (int k = 0; k < D; ++k) coeffs[std::size_t(face[std::size_t(k)])] += (1.0 - w) * hat[k];
}

template class GreenMethod<2>;
template class GreenMethod<3>;

}  // namespace gc
