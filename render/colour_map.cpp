// Viridis colour map sampled at nine control points.
#include "render/colour_map.h"

#include <algorithm>
#include <cmath>

namespace gc {

glm::vec3 viridis(double t) {
  static const glm::vec3 kStops[9] = {
      {0.267004f, 0.004874f, 0.329415f}, {0.282623f, 0.140926f, 0.457517f},
      {0.253935f, 0.265254f, 0.529983f}, {0.206756f, 0.371758f, 0.553117f},
      {0.163625f, 0.471133f, 0.558148f}, {0.127568f, 0.566949f, 0.550556f},
      {0.134692f, 0.658636f, 0.517649f}, {0.266941f, 0.748751f, 0.440573f},
      {0.993248f, 0.906157f, 0.143936f}};
  if (!(t > 0.0)) return kStops[0];  // also catches NaN
  if (t >= 1.0) return kStops[8];
  const double x = t * 8.0;
  const int i = std::min(7, static_cast<int>(x));
  const float f = static_cast<float>(x - i);
  return kStops[i] * (1.0f - f) + kStops[i + 1] * f;
}

glm::vec3 distortionColour(double ratio, double maxRatio) {
  if (std::isinf(ratio)) return viridis(1.0);
  if (!(ratio > 1.0)) return viridis(0.0);
  return viridis(std::log(ratio) / std::log(maxRatio));
}

}  // namespace gc
