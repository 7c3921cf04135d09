// Figures of a set of per-point distortions sigma_max/sigma_min: how many, the largest, the median.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gc {

struct DistortionSummary {
  std::size_t points = 0;  ///< values counted (NaN left out)
  double max = 0.0;        ///< the largest (inf where some sigma_min is 0); 0 when points is 0
  double median = 0.0;  ///< the middle value (the upper one of an even count); 0 when points is 0
};

/// The summary of `ratios` (one per model point, as ModelFrame::distortion holds them); NaN
/// values are skipped, inf counts as the largest.
DistortionSummary summarizeDistortion(const std::vector<float>& ratios);

/// "distortion METHOD: max X, median Y (N points)" with X and Y to 4 significant digits.
std::string distortionSummaryLine(const std::string& method, const DistortionSummary& summary);

}  // namespace gc
