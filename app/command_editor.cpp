// `greencage [FILE...]`: the editor, in a GLFW window or headless, interactive or driven by an
// input script.
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/frame_report.h"
#include "app/glfw_context.h"
#include "app/glfw_input.h"
#include "app/image_size.h"
#include "core/util/errors.h"
#include "render/gl_context.h"
#include "render/offscreen_render.h"
#include "ui/editor.h"
#include "ui/input_script.h"
#include "ui/script_runner.h"

namespace gc {
namespace {

struct EditorCommandOptions {
  std::vector<std::string> files;
  std::string script, size = "1280x800", deformOn = "auto", glBackend = "auto", frameReport;
  bool headless = false;
  double autosaveSeconds = 60.0;
};

void reportFrames(const Editor& editor, const std::string& path) {
  if (path.empty()) return;
  const std::string summary = writeFrameReport(path, editor.frameTimes(), 2);
  std::fprintf(stderr, "greencage: %s -> %s\n", summary.c_str(), path.c_str());
}

int runScripted(Editor& editor, const std::vector<ScriptCommand>& commands, const std::string& name,
                std::function<glm::ivec2()> size, std::function<void()> present,
                const std::string& frameReport, std::function<void(const std::string&)> title) {
  // The window title (a '*' while something is unsaved) is echoed with the log.
  ScriptRunner runner(editor, std::move(size), std::move(present), [title](const std::string& t) {
    std::fprintf(stderr, "greencage: title: %s\n", t.c_str());
    if (title) title(t);
  });
  try {
    runner.run(commands, name);
  } catch (const InvalidInput& e) {
    std::fprintf(stderr, "greencage: %s\n", e.what());
    return 2;
  }
  reportFrames(editor, frameReport);
  return 0;
}

int runEditor(const EditorCommandOptions& opt) {
  const glm::ivec2 size = parseImageSize(opt.size);
  EditorOptions options;
  options.deformOn = parseDeformOn(opt.deformOn);
  options.autosaveSeconds = opt.autosaveSeconds;
  if (opt.headless && opt.script.empty())
    throw InvalidInput("--headless needs --script FILE (an interactive editor needs a window)");
  std::vector<ScriptCommand> commands;
  if (!opt.script.empty()) commands = readInputScript(opt.script);
  options.logToStderr = !opt.script.empty();
  options.recordFrames = !opt.frameReport.empty();

  if (opt.headless) {
    std::unique_ptr<GlContext> context = createHeadlessContext(opt.glBackend);
    options.glRenderer = loadGl(*context);
    Editor editor(options);
    editor.openInitial(opt.files);
    return runScripted(
        editor, commands, opt.script, [size] { return size; }, nullptr, opt.frameReport, nullptr);
  }

  std::unique_ptr<GlfwContext> window;
  try {
    window = std::make_unique<GlfwContext>(size.x, size.y, "GreenCage", true);
  } catch (const GlUnavailable& e) {
    throw GlUnavailable(std::string("the editor needs a display: ") + e.what() +
                        " (e.g. greencage render demo:l-checkerboard --out picture.png)");
  }
  options.glRenderer = loadGl(*window);
  window->setSwapInterval(1);
  GlfwInput input(window->window());
  options.uiScale = input.contentScale();
  options.wake = GlfwContext::wake;
  Editor editor(options);
  editor.openInitial(opt.files);
  auto frameSize = [&window] {
    int w = 0, h = 0;
    window->framebufferSize(w, h);
    return glm::ivec2(std::max(w, 1), std::max(h, 1));
  };
  auto present = [&] {
    const glm::ivec2 s = frameSize();
    editor.windowFramebuffer().blitTo(0, 0, 0, s.y);
    window->swapBuffers();
    window->pollEvents(0.0);
    input.take();  // a scripted run ignores the real input
  };
  if (!commands.empty() || !opt.script.empty())
    return runScripted(editor, commands, opt.script, frameSize, present, opt.frameReport,
                       [&window](const std::string& t) { window->setTitle(t); });

  std::string title;
  while (!editor.shouldQuit()) {
    for (const InputEvent& e : input.take()) editor.handle(e);
    if (editor.windowTitle() != title) {
      title = editor.windowTitle();
      window->setTitle(title);
    }
    if (window->closeRequested()) {
      window->clearCloseRequest();
      editor.requestQuit();
    }
    const glm::ivec2 s = frameSize();
    editor.frame(s.x, s.y);
    editor.windowFramebuffer().blitTo(0, 0, 0, s.y);
    window->swapBuffers();
    // Sleep until input (or a finished bind) when nothing is moving; while a bind runs, draw its
    // progress twice a second and leave the cores to it.
    window->pollEvents(editor.generatingCage() ? 0.1 : editor.binding() ? 0.5 : 0.25);
  }
  reportFrames(editor, opt.frameReport);
  return 0;
}

}  // namespace

Command addEditorOptions(CLI::App& app) {
  auto opt = std::make_shared<EditorCommandOptions>();
  app.add_option(
      "files", opt->files,
      "Open in the editor: a scene (.json or demo:NAME), a picture (.png/.jpg) for a 2D "
      "scene, or a mesh (.obj/.gltf/.glb) and optionally its cage (a second mesh or a .cage2)");
  app.add_option("--script", opt->script, "Drive the editor by an input script (see README)");
  app.add_flag("--headless", opt->headless,
               "With --script: no window; draw the whole window offscreen");
  app.add_option("--size", opt->size, "Window size WxH")->capture_default_str();
  app.add_option("--autosave-seconds", opt->autosaveSeconds,
                 "Autosave unsaved changes to the recovery file every N seconds (0: never)")
      ->capture_default_str();
  app.add_option("--deform-on", opt->deformOn, "auto, cpu or gpu")->capture_default_str();
  app.add_option("--frame-report", opt->frameReport,
                 "Write every frame's times (total, deform, draw, UI) as CSV to FILE at the end");
  app.add_option("--gl-backend", opt->glBackend, "Headless GL: auto, osmesa or egl")
      ->capture_default_str();
  return {&app, [opt] { return runEditor(*opt); }};
}

}  // namespace gc
