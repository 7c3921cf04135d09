// Frame-time reports of the editor.
#include "app/frame_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"

namespace gc {

namespace {

std::pair<double, double> medianAndWorst(std::vector<double> v) {
  if (v.empty()) return {0.0, 0.0};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.back()};
}

}  // namespace

std::string writeFrameReport(const std::string& path, const std::vector<Editor::FrameTimes>& frames,
                             std::size_t skip) {
  std::ostringstream csv;
  csv << "frame,total_ms,deform_ms,draw_ms,ui_ms\n";
  char row[160];
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    std::snprintf(row, sizeof row, "%zu,%.3f,%.3f,%.3f,%.3f\n", i, f.total, f.deform, f.scene,
                  f.ui);
    csv << row;
  }
  writeFileAtomically(path, csv.str());
  std::vector<double> total, deform, draw, ui;
  for (std::size_t i = std::min(skip, frames.size()); i < frames.size(); ++i) {
    total.push_back(frames[i].total);
    deform.push_back(frames[i].deform);
    draw.push_back(frames[i].scene);
    ui.push_back(frames[i].ui);
  }
  const auto [tm, tw] = medianAndWorst(total);
  const auto [dm, dw] = medianAndWorst(deform);
  const auto [rm, rw] = medianAndWorst(draw);
  const auto [um, uw] = medianAndWorst(ui);
  char line[320];
  std::snprintf(
      line, sizeof line,
      "%zu frames: total median %.1f ms, worst %.1f; deform %.1f / %.1f; draw %.1f / %.1f; "
      "UI %.1f / %.1f (median / worst)",
      total.size(), tm, tw, dm, dw, rm, rw, um, uw);
  return line;
}

}  // namespace gc
