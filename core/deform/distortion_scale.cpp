// The distortion colour scale: viridis stops, the log mapping, ticks.
#include "core/deform/distortion_scale.h"

#include <algorithm>
#include <cmath>

namespace gc {

const std::array<glm::vec3, 9>& distortionColourStops() {
  static const std::array<glm::vec3, 9> kStops = {{{0.267004f, 0.004874f, 0.329415f},
                                                   {0.282623f, 0.140926f, 0.457517f},
                                                   {0.253935f, 0.265254f, 0.529983f},
                                                   {0.206756f, 0.371758f, 0.553117f},
                                                   {0.163625f, 0.471133f, 0.558148f},
                                                   {0.127568f, 0.566949f, 0.550556f},
                                                   {0.134692f, 0.658636f, 0.517649f},
                                                   {0.266941f, 0.748751f, 0.440573f},
                                                   {0.993248f, 0.906157f, 0.143936f}}};
  return kStops;
}

glm::vec3 viridis(double t) {
  const auto& stops = distortionColourStops();
  if (!(t > 0.0)) return stops[0];  // also catches NaN
  if (t >= 1.0) return stops[8];
  const double x = t * 8.0;
  const int i = std::min(7, static_cast<int>(x));
  const float f = static_cast<float>(x - i);
  return stops[i] * (1.0f - f) + stops[i + 1] * f;
}

double DistortionScale::clampTop(double top) {
  if (!std::isfinite(top) || !(top > 1.0)) return kDefaultTop;
  return std::max(top, kMinTop);
}

DistortionScale::DistortionScale(double top) : top_(clampTop(top)), logTop_(std::log(top_)) {}

double DistortionScale::position(double ratio) const {
  return ratio > 1.0 ? std::log(ratio) / logTop_ : 0.0;
}

glm::vec3 DistortionScale::colour(double ratio) const {
  if (std::isinf(ratio)) return viridis(1.0);
  return viridis(position(ratio));
}

std::vector<double> DistortionScale::ticks() const {
  std::vector<double> ticks;
  for (double decade = 1.0; decade <= top_ * (1 + 1e-9); decade *= 10.0)
    for (double m : {1.0, 3.0}) {
      const double v = decade * m;
      if (v <= top_ * (1 + 1e-9) && std::log(top_ / v) > 0.18 * logTop_) ticks.push_back(v);
    }
  ticks.push_back(top_);
  return ticks;
}

}  // namespace gc
