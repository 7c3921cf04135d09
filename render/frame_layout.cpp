// Frame layout: the view grid and the panels in margins, chosen by how large the content shows.
#include "render/frame_layout.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace gc {

std::vector<glm::ivec2> viewGrids(int views) {
  switch (views) {
    case 2:
      return {{2, 1}, {1, 2}};
    case 3:
      return {{3, 1}, {1, 3}, {2, 2}};
    case 4:
      return {{2, 2}, {4, 1}, {1, 4}};
    default:
      return {{1, 1}};
  }
}

namespace {

/// Splits [start, start + length) into n parts: all length / n but the last, which takes the rest.
std::pair<int, int> part(int start, int length, int n, int k) {
  const int size = length / n;
  return {start + k * size, k == n - 1 ? length - k * size : size};
}

}  // namespace

FrameLayout arrangeFrame(const FramePanels& p,
                         const std::function<double(const Viewport&)>& contentScale) {
  const int width = p.width, height = p.height, gap = p.gap;
  const int n = std::clamp(p.views, 1, 4);
  const bool legend = p.legend, histogram = p.histogram;
  const bool labels = n > 1 && int(p.labels.size()) == n;
  int labelW = 0, labelH = 0;
  if (labels)
    for (const glm::ivec2& box : p.labels) {
      labelW = std::max(labelW, box.x);
      labelH = std::max(labelH, box.y);
    }
  const int stripH = labels ? labelH + 2 * gap : 0;
  const glm::ivec2 legendV = legend ? p.legendVertical : glm::ivec2(0);
  const glm::ivec2 legendH = legend ? p.legendHorizontal : glm::ivec2(0);
  const glm::ivec2 histSize = histogram ? p.histogramSize : glm::ivec2(0);

  struct Option {
    glm::ivec2 grid;
    bool labelColumn, legendInBand;
  };
  std::vector<Option> options;
  for (const glm::ivec2& grid : viewGrids(n))
    for (bool labelColumn : grid.y > 1 && grid.x == 1 && labels ? std::vector<bool>{true, false}
                                                                : std::vector<bool>{false})
      for (bool inBand :
           legend ? (histogram ? std::vector<bool>{true, false} : std::vector<bool>{false, true})
                  : std::vector<bool>{false})
        options.push_back({grid, labelColumn, inBand});

  const int minView = 24;
  auto build = [&](const Option& o, FrameLayout& out) {
    out = FrameLayout();
    out.columns = o.grid.x;
    out.rows = o.grid.y;
    out.stacked = o.grid.y > 1;
    // One row: the labels in a strip above it; several rows: a column of labels left of a single
    // column of views, or a strip at the top of each view's cell.
    const bool topStrip = n > 1 && o.grid.y == 1;
    const bool band = histogram || (legend && o.legendInBand);
    const int top = topStrip ? stripH : 0;
    const int left = o.labelColumn ? labelW + 2 * gap : 0;
    const int right = legend && !o.legendInBand ? legendV.x + 2 * gap : 0;
    const int bandH =
        band ? std::max(histSize.y, legend && o.legendInBand ? legendH.y : 0) + 2 * gap : 0;
    const Viewport area{left, top, width - left - right, height - top - bandH};
    if (area.width < minView || area.height < minView) return false;
    if (band && gap + (histogram ? histSize.x + gap : 0) +
                        (legend && o.legendInBand ? legendH.x + gap : 0) >
                    width)
      return false;
    if (legend && !o.legendInBand && legendV.y + 2 * gap > height - bandH) return false;

    for (int k = 0; k < n; ++k) {
      // The view's whole cell (with its label strip when the strip is per cell).
      const auto [cx, cw] = part(area.x, area.width, o.grid.x, k % o.grid.x);
      const auto [cy, ch] = part(area.y, area.height, o.grid.y, k / o.grid.x);
      const Viewport cell{cx, cy, cw, ch};
      Viewport v = cell;
      const bool cellStrip = labels && !topStrip && !o.labelColumn;
      if (cellStrip) {
        v.y += stripH;
        v.height -= stripH;
      }
      if (v.width < minView || v.height < minView) return false;
      out.views.push_back({"", v, {}, {}});
      if (!labels) continue;
      const glm::ivec2 box = p.labels[std::size_t(k)];
      if (topStrip)
        out.labels.push_back({v.x + (v.width - box.x) / 2, (stripH - box.y) / 2, box.x, box.y});
      else if (o.labelColumn)
        out.labels.push_back({gap, v.y + (v.height - box.y) / 2, box.x, box.y});
      else
        out.labels.push_back(
            {v.x + (v.width - box.x) / 2, cell.y + (stripH - box.y) / 2, box.x, box.y});
    }
    if (histogram)
      out.histogram = {gap, height - bandH + (bandH - histSize.y) / 2, histSize.x, histSize.y};
    if (legend && o.legendInBand) {
      const int x0 = histogram ? 2 * gap + histSize.x : 0;
      out.legend = {x0 + (width - (histogram ? gap : 0) - x0 - legendH.x) / 2,
                    height - bandH + (bandH - legendH.y) / 2, legendH.x, legendH.y};
      out.legendHorizontal = true;
    } else if (legend) {
      out.legend = {width - gap - legendV.x, (height - bandH - legendV.y) / 2, legendV.x,
                    legendV.y};
    }
    return true;
  };

  FrameLayout best;
  double bestScale = -1.0;
  for (const Option& o : options) {
    FrameLayout candidate;
    if (!build(o, candidate)) continue;
    double scale = std::numeric_limits<double>::infinity();
    for (const ViewLayout& v : candidate.views) scale = std::min(scale, contentScale(v.viewport));
    // A later arrangement must be clearly better to be taken.
    if (bestScale < 0.0 || scale > 1.02 * bestScale) {
      best = std::move(candidate);
      bestScale = scale;
    }
  }
  if (bestScale < 0.0) {
    // Too small for margins: the views take the frame in columns and the panels go over them.
    best = FrameLayout();
    best.overlapping = true;
    best.columns = n;
    for (int k = 0; k < n; ++k) {
      const auto [x, w] = part(0, width, n, k);
      best.views.push_back({"", Viewport{x, 0, w, height}, {}, {}});
    }
    if (labels)
      for (std::size_t k = 0; k < best.views.size(); ++k) {
        const Viewport& v = best.views[k].viewport;
        best.labels.push_back(
            {v.x + (v.width - p.labels[k].x) / 2, gap, p.labels[k].x, p.labels[k].y});
      }
    if (legend)
      best.legend = {width - gap - legendV.x, (height - legendV.y) / 2, legendV.x, legendV.y};
    if (histogram)
      best.histogram = {gap, height - gap - histSize.y, std::min(histSize.x, width - 2 * gap),
                        std::min(histSize.y, height - 2 * gap)};
  }
  return best;
}

}  // namespace gc
