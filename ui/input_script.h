// Input scripts (`greencage --script FILE`): a text file of mouse, key, menu and file commands,
// one per line, that drive the editor as a user would.
#pragma once

#include <string>
#include <vector>

#include "ui/input_event.h"

namespace gc {

/// One parsed script line. Only the fields its type uses are set; the rest keep their defaults.
struct ScriptCommand {
  enum class Type {
    MouseMove,
    MouseDown,
    MouseUp,
    Click,
    Drag,
    Key,
    TypeText,
    Wait,
    ClickCageVertex,
    Menu,
    Drop,
    Screenshot,
    Quit
  };
  Type type = Type::Quit;
  int line = 0;  ///< 1-based line in the script
  /// Window pixels from the top-left: MouseMove and Click use x0 y0, Drag all four.
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  MouseButton button = MouseButton::Left;
  Key key = Key::Unknown;
  unsigned modifiers = 0;          ///< Modifier bits
  int count = 0;                   ///< Wait: frames; ClickCageVertex: the vertex index
  std::string text;                ///< TypeText: the text; Menu: the item; Screenshot: the path
  std::vector<std::string> paths;  ///< Drop: the files; Menu: the optional PATH (0 or 1 entries)
};

/// Parses script text, one command per line (LF or CRLF; a UTF-8 byte-order mark is skipped):
///   mouse-move X Y | mouse-down [BUTTON] [MODIFIERS...] | mouse-up [BUTTON] [MODIFIERS...] |
///   click X Y [BUTTON] [MODIFIERS...] | drag X0 Y0 X1 Y1 [BUTTON] [MODIFIERS...] |
///   key KEY [MODIFIERS...] | type TEXT | wait FRAMES |
///   click-cage-vertex I [BUTTON] [MODIFIERS...] | menu ITEM [PATH] | drop PATH [PATH...] |
///   screenshot PATH | quit
/// Blank lines and lines whose first non-blank is '#' are skipped. Arguments are separated by
/// blanks; a double-quoted argument may hold blanks and the escapes \" and \\. Coordinates are
/// finite decimal numbers (window pixels), FRAMES and I integers >= 0. BUTTON is left, right or
/// middle (default left); MODIFIERS are CTRL, SHIFT, ALT (alias CONTROL), as separate words or
/// joined with '+'; key, button and modifier names are case-insensitive, and for `key` the
/// modifiers may come before the key ("key CTRL+SHIFT+Z"). `type` takes the rest of the line after
/// the single blank following the command, verbatim (unquoted when it is one quoted argument), and
/// it may not be empty. Throws InvalidInput "name:LINE: problem" for an unknown command, a missing
/// or extra argument, a bad number or quote, or an unknown key, button or modifier.
std::vector<ScriptCommand> parseInputScript(const std::string& text, const std::string& name);

/// Reads and parses the script file at `path` (named by `path` in messages); IoError when
/// unreadable, InvalidInput as parseInputScript.
std::vector<ScriptCommand> readInputScript(const std::string& path);

/// The command's source form for messages, e.g. "click 10 20", "click 5 6 right CTRL+SHIFT",
/// "key CTRL+Z", "menu \"File/Save scene as\" out.json"; parsing it gives the command back (but
/// for `line`).
std::string describe(const ScriptCommand& command);

}  // namespace gc
