// The distortion legend: its geometry (a column beside the views or a band below) and drawing.
#include "render/scene_drawing.h"

namespace gc {

using namespace scene_drawing;

SceneRenderer::LegendGeometry SceneRenderer::legendGeometry(const DistortionScale& scale,
                                                            glm::ivec2 frame,
                                                            bool horizontal) const {
  LegendGeometry g;
  g.fontSize = tickFontSize(frame.y);
  const int f = g.fontSize;
  const float s = uiScale(frame.y);
  g.ticks = scale.ticks();
  g.pad = std::round(5.0f * s);
  g.ascent = text_ ? std::ceil(text_->ascent(f)) : 0.0f;
  const float descent = text_ ? std::ceil(text_->descent(f)) : 0.0f;
  g.titleW = text_ ? std::ceil(text_->measure(kLegendTitle, f)) : 0.0f;
  float labelW = 0.0f;
  for (double t : g.ticks)
    labelW = std::max(labelW, text_ ? text_->measure(formatTick(t), f) : 0.0f);
  const float thickness = std::round(std::max(8.0f, f * 0.9f));
  g.tickLen = std::round(3.0f * s);
  const float pad = g.pad;
  if (!horizontal) {
    // Title on top, the bar below it on the right, tick labels to its left.
    const float barH = std::round(std::clamp(0.42f * frame.y, 40.0f, 320.0f));
    const float titleH = text_ ? g.ascent + pad : 0.0f;
    const float w = std::ceil(std::max(g.titleW, labelW + g.tickLen + 2.0f + thickness)) + 2 * pad;
    g.barX1 = w - pad;
    g.barX0 = g.barX1 - thickness;
    // Room under the title for the top tick's label, which reaches above the bar's top.
    g.barY0 = pad + titleH + std::round(0.5f * f);
    g.barY1 = g.barY0 + barH;
    const float h = g.barY1 + std::round(0.5f * f) + pad;
    g.title = {w - pad - g.titleW, pad + g.ascent};
    g.size = glm::ivec2(int(w), int(h));
  } else {
    // The title on the left, the bar right of it, the tick labels under the bar.
    const float barL = std::round(std::clamp(0.22f * frame.x, 80.0f, 300.0f));
    const float lastHalf =
        text_ ? std::ceil(0.5f * text_->measure(formatTick(g.ticks.back()), f)) : 0.0f;
    const float firstHalf =
        text_ ? std::ceil(0.5f * text_->measure(formatTick(g.ticks.front()), f)) : 0.0f;
    g.barX0 = pad + (text_ ? g.titleW + pad : 0.0f) + firstHalf;
    g.barX1 = g.barX0 + barL;
    g.barY0 = pad;
    g.barY1 = pad + thickness;
    const float below = g.barY1 + 1.0f + g.tickLen + (text_ ? 1.0f + g.ascent + descent : 0.0f);
    g.title = {pad, std::round(0.5f * (g.barY0 + g.barY1) + 0.36f * g.ascent)};
    g.size = glm::ivec2(int(std::ceil(g.barX1 + std::max(pad, lastHalf + 2.0f))),
                        int(std::ceil(below + pad)));
  }
  return g;
}

void SceneRenderer::drawLegend(const DistortionScale& scale, const Viewport& where, bool horizontal,
                               glm::ivec2 frame) {
  const LegendGeometry g = legendGeometry(scale, frame, horizontal);
  const float x0 = float(where.x), y0 = float(where.y);
  const float x1 = x0 + float(g.size.x), y1 = y0 + float(g.size.y);
  const float barX0 = x0 + g.barX0, barX1 = x0 + g.barX1;
  const float barY0 = y0 + g.barY0, barY1 = y0 + g.barY1;
  const glm::vec4 axis(0.25f, 0.27f, 0.32f, 1.0f);

  FlatBatch panel;
  panel.rect(x0, y0, x1, y1, glm::vec4(1.0f, 1.0f, 1.0f, 0.78f));
  panel.outline(x0, y0, x1, y1, 1.0f, glm::vec4(0.45f, 0.48f, 0.55f, 0.5f));
  // The map is linear between its nine stops, so eight gradient quads reproduce it exactly.
  for (int i = 0; i < 8; ++i) {
    const auto& stops = distortionColourStops();
    const glm::vec4 a = rgba(stops[std::size_t(i)], 1.0f),
                    b = rgba(stops[std::size_t(i) + 1], 1.0f);
    if (!horizontal) {
      const float ya = barY1 - (barY1 - barY0) * (i + 1) / 8.0f;
      const float yb = barY1 - (barY1 - barY0) * i / 8.0f;
      panel.rect(barX0, ya, barX1, yb, b, a);
    } else {
      // Left to right: a quad per stop interval, its left edge colour a and right edge b.
      const float xa = barX0 + (barX1 - barX0) * i / 8.0f;
      const float xb = barX0 + (barX1 - barX0) * (i + 1) / 8.0f;
      const unsigned base = unsigned(panel.points.size());
      panel.points.insert(panel.points.end(),
                          {{xa, barY0, 0}, {xb, barY0, 0}, {xb, barY1, 0}, {xa, barY1, 0}});
      panel.colours.insert(panel.colours.end(), {a, b, b, a});
      panel.indices.insert(panel.indices.end(),
                           {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  panel.outline(barX0 - 1, barY0 - 1, barX1 + 1, barY1 + 1, 1.0f, axis);
  std::vector<float> tickPos;
  for (double t : g.ticks) {
    const float f = float(scale.position(t));
    if (!horizontal) {
      const float y = std::round(barY1 - (barY1 - barY0) * f);
      tickPos.push_back(y);
      panel.rect(barX0 - 1 - g.tickLen, y - 0.5f, barX0 - 1, y + 0.5f, axis);
    } else {
      const float x = std::round(barX0 + (barX1 - barX0) * f);
      tickPos.push_back(x);
      panel.rect(x - 0.5f, barY1 + 1, x + 0.5f, barY1 + 1 + g.tickLen, axis);
    }
  }
  drawRects(panel, frame);
  if (!text_) return;
  const glm::vec4 ink = rgba(palette::kText, 1.0f);
  text_->draw(kLegendTitle, {std::round(x0 + g.title.x), std::round(y0 + g.title.y)}, g.fontSize,
              ink, frame);
  for (std::size_t i = 0; i < g.ticks.size(); ++i) {
    const std::string label = formatTick(g.ticks[i]);
    const float w = text_->measure(label, g.fontSize);
    if (!horizontal)
      text_->draw(
          label, {std::round(barX0 - 3 - g.tickLen - w), tickPos[i] + std::round(0.36f * g.ascent)},
          g.fontSize, ink, frame);
    else
      text_->draw(label, {std::round(tickPos[i] - 0.5f * w), barY1 + 2.0f + g.tickLen + g.ascent},
                  g.fontSize, ink, frame);
  }
}

}  // namespace gc
