// The editor's frame times while dragging.
#include "app/editor_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <cstdio>
#include <vector>

#include "app/frame_report.h"
#include "app/median.h"
#include "app/render_bench.h"
#include "core/scene/scene_deformation.h"
#include "core/util/errors.h"
#include "render/draw_floor.h"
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
  while (editor.binding() || editor.bindPending()) editor.frame(size.x, size.y);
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
  // The floor: the same mesh, deformed as the drag left it, drawn plain in the same context at
  // the first view's size.
  if (!editor.views().empty()) {
    const PickView& view = editor.views().front();
    std::vector<glm::dvec3> positions = editor.scene().model.positions;
    const DeformedModel& shown = editor.session().slot(editor.scene().view.front()).model();
    if (shown.positions.size() == positions.size()) positions = shown.positions;
    const double floor = plainDrawMilliseconds(positions, editor.scene().model.triangles, view.matrices,
                                               view.viewport.width, view.viewport.height, frames);
    std::printf("%seditor_view: %dx%d\n", p, view.viewport.width, view.viewport.height);
    std::printf("%splain_draw_ms: median %.1f\n", p, floor);
    std::printf("%seditor_draw_over_plain: %.2f\n", p, f.draw.median / floor);
  }
}

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void benchEditorBind(const std::string& prefix, Scene scene, glm::ivec2 size, int runs) {
  const std::string method = scene.view.front();
  for (const bool gradients : {false, true}) {
    scene.display.distortion = gradients;
    scene.display.histogram = false;
    std::vector<double> kernel, inEditor, editorJob;
    {
      // One bind first, untimed, so that the direct and the editor's binds below both reuse its
      // pages (the first bind of a process faults its storage in: bench's first_bind_seconds).
      BindOptions options;
      options.precision = Precision::Single;
      SceneDeformation warmUp(scene, method, gradients, options);
    }
    for (int r = 0; r < runs; ++r) {
      BindOptions options;
      options.threads = 0;
      options.precision = Precision::Single;
      auto t0 = std::chrono::steady_clock::now();
      { SceneDeformation direct(scene, method, gradients, options); }
      kernel.push_back(secondsSince(t0));

      std::mutex mutex;
      std::condition_variable woken;
      bool wake = false;
      EditorOptions editorOptions;
      editorOptions.glRenderer = benchGlRenderer();
      editorOptions.autosaveSeconds = 0.0;
      editorOptions.wake = [&] {
        std::lock_guard<std::mutex> lock(mutex);
        wake = true;
        woken.notify_all();
      };
      Editor editor(editorOptions);
      t0 = std::chrono::steady_clock::now();
      editor.openScene(scene);
      editor.frame(size.x, size.y);
      while (editor.binding() || editor.bindPending()) {
        std::unique_lock<std::mutex> lock(mutex);
        woken.wait_for(lock, std::chrono::milliseconds(500), [&] { return wake; });
        wake = false;
        lock.unlock();
        editor.frame(size.x, size.y);
      }
      inEditor.push_back(secondsSince(t0));
      editorJob.push_back(editor.session().slot(method).bindSeconds);
    }
    const std::string suffix = gradients ? "_with_gradients" : "";
    const double e = median(editorJob), open = median(inEditor), k = median(kernel);
    // The editor's bind as its log reports it (the background job, start to finish, while the
    // window draws), and from opening the scene until the bound model is posed (the first frame,
    // shaders and uploads included).
    std::printf("%seditor_bind_seconds%s: %.6g\n", prefix.c_str(), suffix.c_str(), e);
    std::printf("%seditor_open_to_posed_seconds%s: %.6g\n", prefix.c_str(), suffix.c_str(), open);
    std::printf("%skernel_bind_seconds%s: %.6g\n", prefix.c_str(), suffix.c_str(), k);
    std::printf("%seditor_bind_ratio%s: %.3g\n", prefix.c_str(), suffix.c_str(), e / k);
    std::fflush(stdout);
  }
}

}  // namespace gc
