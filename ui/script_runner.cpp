// Input scripts replayed as input events.
#include "ui/script_runner.h"

#include <chrono>

#include "core/util/errors.h"
#include "ui/editor.h"
#include "ui/key_names.h"

namespace gc {

namespace {

/// Mouse positions a drag passes through between its ends (as a hand would move it).
constexpr int kDragSteps = 12;
/// Frames drawn after a menu command, so that a dialog it opens is ready for keys.
constexpr int kSettleFrames = 3;
/// The longest a script waits for a bind before giving up on the line.
constexpr double kIdleTimeoutSeconds = 600.0;

}  // namespace

ScriptRunner::ScriptRunner(Editor& editor, std::function<glm::ivec2()> frameSize,
                           std::function<void()> present,
                           std::function<void(const std::string&)> titleChanged)
    : editor_(editor),
      frameSize_(std::move(frameSize)),
      present_(std::move(present)),
      titleChanged_(std::move(titleChanged)) {}

void ScriptRunner::frame() {
  const glm::ivec2 size = frameSize_();
  editor_.frame(size.x, size.y);
  if (titleChanged_) {
    const std::string title = editor_.windowTitle();
    if (!titleSent_ || title != title_) titleChanged_(title);
    title_ = title;
    titleSent_ = true;
  }
  if (present_) present_();
  ++frames_;
}

void ScriptRunner::send(const InputEvent& e) {
  editor_.handle(e);
}

void ScriptRunner::moveTo(glm::dvec2 p, unsigned modifiers) {
  InputEvent e;
  e.type = InputEvent::Type::MouseMove;
  e.x = p.x;
  e.y = p.y;
  e.modifiers = modifiers;
  send(e);
  frame();
}

void ScriptRunner::press(MouseButton b, unsigned modifiers, bool down) {
  InputEvent e;
  e.type = down ? InputEvent::Type::MouseDown : InputEvent::Type::MouseUp;
  e.button = b;
  e.modifiers = modifiers;
  send(e);
  frame();
}

void ScriptRunner::clickAt(glm::dvec2 p, MouseButton b, unsigned modifiers) {
  moveTo(p, modifiers);
  press(b, modifiers, true);
  press(b, modifiers, false);
}

void ScriptRunner::pressKey(Key key, unsigned modifiers) {
  InputEvent e;
  e.type = InputEvent::Type::KeyDown;
  e.key = key;
  e.modifiers = modifiers;
  send(e);
  // A printable key types its character too, as a keyboard does (not with Ctrl or Alt).
  if (!(modifiers & (kModCtrl | kModAlt))) {
    if (const char c = keyCharacter(key, (modifiers & kModShift) != 0)) {
      InputEvent ch;
      ch.type = InputEvent::Type::Char;
      ch.codepoint = static_cast<unsigned char>(c);
      send(ch);
    }
  }
  frame();
  // The key is let go with its modifiers: what follows (`type`, say) is not typed with Ctrl held,
  // which ImGui's text fields would ignore.
  e.type = InputEvent::Type::KeyUp;
  e.modifiers = 0;
  send(e);
  frame();
}

void ScriptRunner::waitUntilIdle() {
  const auto start = std::chrono::steady_clock::now();
  while (editor_.binding() || editor_.bindPending() || editor_.generatingCage()) {
    frame();
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        kIdleTimeoutSeconds)
      throw InvalidInput("a bind or cage generation is still running after " +
                         std::to_string(int(kIdleTimeoutSeconds)) + " s");
  }
}

void ScriptRunner::run(const std::vector<ScriptCommand>& commands, const std::string& name) {
  frame();  // the first frame lays out the window
  using T = ScriptCommand::Type;
  for (const ScriptCommand& c : commands) {
    if (editor_.shouldQuit()) return;
    try {
      switch (c.type) {
        case T::MouseMove:
          moveTo({c.x0, c.y0}, c.modifiers);
          break;
        case T::MouseDown:
          press(c.button, c.modifiers, true);
          break;
        case T::MouseUp:
          press(c.button, c.modifiers, false);
          break;
        case T::Click:
          clickAt({c.x0, c.y0}, c.button, c.modifiers);
          break;
        case T::Drag: {
          moveTo({c.x0, c.y0}, c.modifiers);
          press(c.button, c.modifiers, true);
          for (int k = 1; k <= kDragSteps; ++k) {
            const double t = double(k) / kDragSteps;
            moveTo({c.x0 + (c.x1 - c.x0) * t, c.y0 + (c.y1 - c.y0) * t}, c.modifiers);
          }
          press(c.button, c.modifiers, false);
          break;
        }
        case T::Key:
          pressKey(c.key, c.modifiers);
          break;
        case T::TypeText:
          for (unsigned char ch : c.text) {
            InputEvent e;
            e.type = InputEvent::Type::Char;
            e.codepoint = ch;
            send(e);
          }
          frame();
          break;
        case T::Wait:
          for (int k = 0; k < c.count; ++k) frame();
          break;
        case T::ClickCageVertex: {
          waitUntilIdle();
          std::string why;
          const std::optional<glm::dvec2> p = editor_.cageVertexPixel(c.count, &why);
          if (!p) throw InvalidInput(why);
          clickAt(*p, c.button, c.modifiers);
          break;
        }
        case T::Menu:
          editor_.runMenuItem(c.text, c.paths.empty() ? "" : c.paths[0]);
          // A dialog the item opens takes a frame to appear and one to focus its field, as it
          // would before a person could type into it.
          for (int k = 0; k < kSettleFrames; ++k) frame();
          break;
        case T::Drop: {
          InputEvent e;
          e.type = InputEvent::Type::Drop;
          e.paths = c.paths;
          send(e);
          frame();
          break;
        }
        case T::Screenshot:
          waitUntilIdle();
          frame();  // auto-sized windows settle over two frames
          frame();
          editor_.saveScreenshot(c.text);
          break;
        case T::Quit:
          editor_.quitNow();
          return;
      }
    } catch (const Error& e) {
      throw InvalidInput(name + ":" + std::to_string(c.line) + ": " + describe(c) + ": " +
                         e.what());
    }
  }
}

}  // namespace gc
