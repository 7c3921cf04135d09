// Distortion of a space map from its Jacobian: singular value ratio and 2D conformality residual.
#pragma once

#include <glm/glm.hpp>

namespace gc {

/// Singular values of J, largest first (one-sided Jacobi in 3D, closed form in 2D).
glm::dvec2 singularValues(const glm::dmat2& J);
glm::dvec3 singularValues(const glm::dmat3& J);

/// sigma_max / sigma_min of J; +inf where sigma_min is 0.
double distortionRatio(const glm::dmat2& J);
double distortionRatio(const glm::dmat3& J);

/// (|a - d| + |b + c|) / |J|_F for J = [[a, b], [c, d]] (rows); 0 for a conformal map.
double conformalityResidual(const glm::dmat2& J);

}  // namespace gc
