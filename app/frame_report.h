// The editor's frame times written out (`--frame-report FILE`): one CSV row per frame and a
// summary.
#pragma once

#include <string>
#include <vector>

#include "ui/editor.h"

namespace gc {

/// Median and worst of one part of the frame times, in milliseconds.
struct FramePartStats {
  double median = 0.0, worst = 0.0;
};

/// The parts of frames[first, first + count) (clipped to the frames there are).
struct FrameSummary {
  std::size_t frames = 0;
  FramePartStats total, deform, draw, ui;
};
FrameSummary summarizeFrames(const std::vector<Editor::FrameTimes>& frames, std::size_t first,
                             std::size_t count);

/// Writes `frames` as CSV (frame,total_ms,deform_ms,draw_ms,ui_ms) to `path`, atomically, and
/// returns a one-line summary: medians and worst of the total and of the UI part, skipping the
/// first `skip` frames (start-up).
std::string writeFrameReport(const std::string& path, const std::vector<Editor::FrameTimes>& frames,
                             std::size_t skip);

}  // namespace gc
