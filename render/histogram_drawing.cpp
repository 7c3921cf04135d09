// The distortion histogram panel: log-count bars and step outlines per method (paper figure 13).
#include <algorithm>

#include "core/deform/deformation_method.h"
#include "render/scene_drawing.h"

namespace gc {

using namespace scene_drawing;

void SceneRenderer::drawHistogram(const FrameInput& in, const Viewport& where, glm::ivec2 frame) {
  const Scene& scene = *in.scene;
  const DistortionScale scale(scene.display.distortionMax);
  const int fontSize = tickFontSize(frame.y);
  const float s = uiScale(frame.y);
  const float pad = std::round(5.0f * s);
  const float ascent = text_ ? std::ceil(text_->ascent(fontSize)) : 0.0f;
  const float x0 = float(where.x), x1 = float(where.x + where.width);
  const float y0 = float(where.y), y1 = float(where.y + where.height);

  struct Series {
    const std::vector<float>* values;
    glm::vec3 colour;
    const char* name;
  };
  std::vector<Series> series;
  // One series per method with a distortion: the shown ones in their order, then others by name.
  std::vector<std::string> names = scene.view;
  for (const auto& [name, frame] : in.methods)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  for (const std::string& name : names) {
    const MethodInfo& method = methodInfo(name);
    if (const std::vector<float>* values = frameOf(in, name).distortion)
      series.push_back({values, method.colour, method.shortLabel.c_str()});
  }

  // Axis label widths decide the plot rectangle.
  const float legendH = ascent + pad;
  const float plotX0 = x0 + pad + (text_ ? text_->measure("100k", fontSize) : 0.0f) + 4.0f * s;
  const float plotX1 = x1 - pad;
  const float plotY0 = y0 + pad + legendH + pad * 0.5f;
  const float plotY1 = y1 - pad - (text_ ? ascent + 3.0f * s : 0.0f);
  if (plotX1 - plotX0 < 10.0f || plotY1 - plotY0 < 10.0f) return;

  const int bins = std::clamp(int((plotX1 - plotX0) / (5.0f * s)), 8, 32);
  std::vector<std::vector<double>> counts(series.size(), std::vector<double>(bins, 0.0));
  double maxCount = 1.0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    for (float v : *series[k].values) {
      if (std::isnan(v)) continue;
      const double t = scale.position(double(v));
      const int b = std::clamp(int(std::min(t, 1.0) * bins), 0, bins - 1);  // inf: the top bin
      counts[k][b] += 1.0;
    }
    for (double c : counts[k]) maxCount = std::max(maxCount, c);
  }
  // Log counts: count c at height (1 + log10 c) / (1 + log10 top), top the decade above the max.
  const double decades = std::max(1.0, std::ceil(std::log10(maxCount) - 1e-9));
  auto countY = [&](double c) {
    return float(plotY1 - (plotY1 - plotY0) * (1.0 + std::log10(c)) / (1.0 + decades));
  };
  auto binX = [&](double b) { return float(plotX0 + (plotX1 - plotX0) * b / bins); };

  const glm::vec4 axis(0.30f, 0.32f, 0.38f, 1.0f);
  const glm::vec4 grid(0.30f, 0.32f, 0.38f, 0.15f);
  FlatBatch panel;
  panel.rect(x0, y0, x1, y1, glm::vec4(1.0f, 1.0f, 1.0f, 0.85f));
  panel.outline(x0, y0, x1, y1, 1.0f, glm::vec4(0.45f, 0.48f, 0.55f, 0.5f));
  std::vector<double> yTicks;
  for (int d = 0; d <= int(decades); ++d) yTicks.push_back(std::pow(10.0, d));
  for (double c : yTicks) {
    const float y = std::round(countY(c));
    panel.rect(plotX0, y, plotX1, y + 1.0f, grid);
    panel.rect(plotX0 - 3.0f * s, y, plotX0, y + 1.0f, axis);
  }
  const std::vector<double> xTicks = scale.ticks();
  for (double t : xTicks) {
    const float x = std::round(float(plotX0 + (plotX1 - plotX0) * scale.position(t)));
    panel.rect(x, plotY1, x + 1.0f, plotY1 + 3.0f * s, axis);
  }
  for (std::size_t k = 0; k < series.size(); ++k)
    for (int b = 0; b < bins; ++b)
      if (counts[k][b] > 0)
        panel.rect(binX(b), countY(counts[k][b]), binX(b + 1), plotY1,
                   rgba(series[k].colour, 0.28f));
  panel.rect(plotX0 - 1.0f, plotY0, plotX0, plotY1 + 1.0f, axis);
  panel.rect(plotX0 - 1.0f, plotY1, plotX1, plotY1 + 1.0f, axis);
  drawRects(panel, frame);

  // Step outlines of each method's histogram.
  for (std::size_t k = 0; k < series.size(); ++k) {
    LineBatch steps;
    float previous = plotY1;
    for (int b = 0; b < bins; ++b) {
      const float y = counts[k][b] > 0 ? countY(counts[k][b]) : plotY1;
      steps.add({binX(b), previous, 0}, {binX(b), y, 0});
      steps.add({binX(b), y, 0}, {binX(b + 1), y, 0});
      previous = y;
    }
    steps.add({binX(bins), previous, 0}, {binX(bins), plotY1, 0});
    drawLines(steps.points, steps.indices, pixelMatrix(frame), glm::vec2(frame), 0.6f * s,
              rgba(series[k].colour, 1.0f));
  }

  if (!text_) return;
  const glm::vec4 ink = rgba(palette::kText, 1.0f);
  const float lift = std::round(0.36f * ascent);
  std::size_t step = 1;
  while ((plotY1 - plotY0) / (1.0f + float(decades)) * float(step) < fontSize * 1.1f &&
         step < yTicks.size())
    ++step;
  for (std::size_t i = 0; i < yTicks.size(); i += step) {
    const std::string label = formatCount(yTicks[i]);
    const float w = text_->measure(label, fontSize);
    text_->draw(label,
                {std::round(plotX0 - 4.0f * s - 1.0f - w), std::round(countY(yTicks[i])) + lift},
                fontSize, ink, frame);
  }
  for (double t : xTicks) {
    const std::string label = formatTick(t);
    const float w = text_->measure(label, fontSize);
    const float x = float(plotX0 + (plotX1 - plotX0) * scale.position(t));
    const float left = std::clamp(std::round(x - 0.5f * w), x0 + 2.0f, x1 - 2.0f - w);
    text_->draw(label, {left, plotY1 + std::round(3.0f * s) + ascent}, fontSize, ink, frame);
  }
  // Legend along the top: a swatch and the method name for each series, and the axis name.
  float lx = plotX0;
  const float baseline = y0 + pad + ascent;
  FlatBatch swatches;
  for (const Series& sr : series) {
    const float sw = std::round(0.7f * ascent);
    swatches.rect(lx, baseline - sw, lx + sw, baseline, rgba(sr.colour, 1.0f));
    lx += sw + 3.0f * s + text_->measure(sr.name, fontSize) + 8.0f * s;
  }
  drawRects(swatches, frame);
  lx = plotX0;
  for (const Series& sr : series) {
    const float sw = std::round(0.7f * ascent);
    text_->draw(sr.name, {lx + sw + 3.0f * s, baseline}, fontSize, ink, frame);
    lx += sw + 3.0f * s + text_->measure(sr.name, fontSize) + 8.0f * s;
  }
  const std::string axisName = "σmax/σmin";
  const float axisW = text_->measure(axisName, fontSize);
  if (lx + axisW < x1 - pad)
    text_->draw(axisName, {std::round(x1 - pad - axisW), baseline}, fontSize,
                glm::vec4(palette::kText, 0.7f), frame);
}

}  // namespace gc
