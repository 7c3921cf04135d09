// Summary figures of per-point distortions.
#include "core/deform/distortion_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gc {

DistortionSummary summarizeDistortion(const std::vector<float>& ratios) {
  std::vector<float> values;
  values.reserve(ratios.size());
  for (float v : ratios)
    if (!std::isnan(v)) values.push_back(v);
  DistortionSummary s;
  s.points = values.size();
  if (values.empty()) return s;
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  s.median = double(*middle);
  s.max = double(*std::max_element(values.begin(), values.end()));
  return s;
}

std::string distortionSummaryLine(const std::string& method, const DistortionSummary& summary) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, ": max %.4g, median %.4g (%zu points)", summary.max,
                summary.median, summary.points);
  return "distortion " + method + buffer;
}

}  // namespace gc
