// Frame-time reports of the editor.
#include "app/frame_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/io/atomic_file.h"

namespace gc {

namespace {

FramePartStats statsOf(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.back()};
}

}  // namespace

FrameSummary summarizeFrames(const std::vector<Editor::FrameTimes>& frames, std::size_t first,
                             std::size_t count) {
  std::vector<double> total, deform, draw, ui;
  const std::size_t end = std::min(frames.size(), first + std::min(count, frames.size()));
  for (std::size_t i = std::min(first, frames.size()); i < end; ++i) {
    total.push_back(frames[i].total);
    deform.push_back(frames[i].deform);
    draw.push_back(frames[i].scene);
    ui.push_back(frames[i].ui);
  }
  return {total.size(), statsOf(total), statsOf(deform), statsOf(draw), statsOf(ui)};
}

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
  const FrameSummary f = summarizeFrames(frames, skip, frames.size());
  char line[320];
  std::snprintf(
      line, sizeof line,
      "%zu frames: total median %.1f ms, worst %.1f; deform %.1f / %.1f; draw %.1f / %.1f; "
      "UI %.1f / %.1f (median / worst)",
      f.frames, f.total.median, f.total.worst, f.deform.median, f.deform.worst, f.draw.median,
      f.draw.worst, f.ui.median, f.ui.worst);
  return line;
}

}  // namespace gc
