// The editor's frame times while dragging.
#include "app/editor_bench.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "app/frame_report.h"
#include "app/render_bench.h"
#include "core/util/errors.h"
#include "ui/editor.h"
#include "ui/input_script.h"
#include "ui/script_runner.h"

namespace gc {

void benchEditorDrag(const std::string& prefix, Scene scene, int frames, glm::ivec2 size) {
  EditorOptions options;
  options.glRenderer = benchGlRenderer();
  options.autosaveSeconds = 0.0;
  options.recordFrames = true;
  Editor editor(options);
  editor.openScene(std::move(scene));
  ScriptRunner runner(
      editor, [size] { return size; }, nullptr);
  // Lay out and bind (a screenshot-less wait: frames until no bind runs).
  runner.run({}, "bench");
  while (editor.binding()) editor.frame(size.x, size.y);
  editor.frame(size.x, size.y);
  // The first cage vertex that can be clicked.
  int vertex = -1;
  glm::dvec2 at(0.0);
  for (int v = 0; v < 100000 && vertex < 0; ++v) {
    std::string why;
    const auto p = editor.cageVertexPixel(v, &why);
    if (p) {
      vertex = v;
      at = *p;
    } else if (why.find("has no vertex") != std::string::npos) {
      break;
    }
  }
  if (vertex < 0) throw InvalidInput("bench --editor: no cage vertex is visible");
  std::vector<ScriptCommand> commands;
  auto command = [&](ScriptCommand::Type type) {
    ScriptCommand c;
    c.type = type;
    c.line = int(commands.size()) + 1;
    commands.push_back(c);
    return &commands.back();
  };
  command(ScriptCommand::Type::ClickCageVertex)->count = vertex;
  command(ScriptCommand::Type::Key)->key = Key::G;
  for (int f = 0; f < frames; ++f) {
    ScriptCommand* c = command(ScriptCommand::Type::MouseMove);
    const double a = 2.0 * M_PI * f / frames;
    c->x0 = at.x + 40.0 * std::sin(a);
    c->y0 = at.y + 25.0 * (1.0 - std::cos(a));
  }
  command(ScriptCommand::Type::Key)->key = Key::Enter;
  const std::size_t before = editor.frameTimes().size();
  runner.run(commands, "bench");
  // The mouse-move frames only (one frame each, after the click and the G key's frames).
  const std::size_t first = before + 1 + 3 + 2;  // run's first frame, click, G
  const FrameSummary f = summarizeFrames(editor.frameTimes(), first, std::size_t(frames));
  const char* p = prefix.c_str();
  std::printf("%seditor_window: %dx%d\n", p, size.x, size.y);
  std::printf("%seditor_drag_frames: %zu\n", p, f.frames);
  std::printf("%seditor_drag_frame_ms: median %.1f worst %.1f\n", p, f.total.median, f.total.worst);
  std::printf("%seditor_drag_deform_ms: median %.1f worst %.1f\n", p, f.deform.median,
              f.deform.worst);
  std::printf("%seditor_drag_draw_ms: median %.1f worst %.1f\n", p, f.draw.median, f.draw.worst);
  std::printf("%seditor_drag_ui_ms: median %.1f worst %.1f\n", p, f.ui.median, f.ui.worst);
}

}  // namespace gc
