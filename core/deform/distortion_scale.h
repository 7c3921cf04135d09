// The distortion colour scale, shared by every drawing of it (the model's colours, the legend, the
// histogram, the editor's panel): the clamp of its top, the log mapping of sigma_max / sigma_min
// ratios to [0, 1], the tick values, and the colour stops as data.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace gc {

/// The nine viridis control points, RGB in [0, 1]; the colour map is linear between them (stop i
/// at t = i / 8), so eight linear pieces, or the GLSL mix of two stops, reproduce it exactly.
const std::array<glm::vec3, 9>& distortionColourStops();

/// Colour of t in [0, 1] on the stops (t clamped; NaN gives the first stop).
glm::vec3 viridis(double t);

/// Ratios r >= 1 drawn on a log scale from 1 (position 0) to top (position 1).
class DistortionScale {
 public:
  /// The default top, used when the requested one is not a finite number above 1.
  static constexpr double kDefaultTop = 10.0;
  /// The smallest top (a narrower scale would divide by log(top) ~ 0).
  static constexpr double kMinTop = 1.01;

  /// top: NaN, inf or <= 1 give kDefaultTop; values in (1, kMinTop) give kMinTop.
  explicit DistortionScale(double top);

  /// The top as requested values are clamped (see the constructor).
  static double clampTop(double top);

  double top() const { return top_; }
  /// log(top), the divisor of every position (a shader uniform).
  double logTop() const { return logTop_; }
  /// log(ratio) / log(top) for ratio > 1, else 0; not clamped above 1 (callers clamp or bin).
  double position(double ratio) const;
  /// The colour of a ratio: viridis(position), inf at the top.
  glm::vec3 colour(double ratio) const;
  /// Tick values: 1, 3, 10, 30, ... up to the top, leaving out those closer to the top than 0.18
  /// of the scale's log length, then the top itself.
  std::vector<double> ticks() const;

 private:
  double top_;
  double logTop_;
};

}  // namespace gc
