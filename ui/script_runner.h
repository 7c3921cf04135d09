// Replays an input script through the editor: every command becomes the same InputEvents that a
// real window produces, with frames drawn in between.
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "ui/input_script.h"

namespace gc {

class Editor;

class ScriptRunner {
 public:
  /// `frameSize` gives the window's framebuffer size for each frame; `present` is called after
  /// each frame (a window shows it and polls its events; headless: nothing); `titleChanged`, when
  /// given, with the editor's window title at the start and after each frame that changed it.
  ScriptRunner(Editor& editor, std::function<glm::ivec2()> frameSize, std::function<void()> present,
               std::function<void(const std::string&)> titleChanged = nullptr);

  /// Runs the commands until the end, `quit`, or the editor quitting. A failing line (a vertex not
  /// visible, an unknown or disabled menu item, a screenshot that cannot be written) throws
  /// InvalidInput "NAME:LINE: problem".
  void run(const std::vector<ScriptCommand>& commands, const std::string& name);

  /// Frames drawn so far.
  long frames() const { return frames_; }

 private:
  void frame();
  void send(const InputEvent& e);
  void moveTo(glm::dvec2 p, unsigned modifiers);
  void press(MouseButton b, unsigned modifiers, bool down);
  void clickAt(glm::dvec2 p, MouseButton b, unsigned modifiers);
  void pressKey(Key key, unsigned modifiers);
  /// Draws frames until no bind is running (so screenshots and picks see the bound model).
  void waitUntilIdle();

  Editor& editor_;
  std::function<glm::ivec2()> frameSize_;
  std::function<void()> present_;
  std::function<void(const std::string&)> titleChanged_;
  std::string title_;
  bool titleSent_ = false;
  long frames_ = 0;
};

}  // namespace gc
