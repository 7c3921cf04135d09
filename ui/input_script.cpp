// Input-script parsing (one command per line, quoted arguments, key/button/modifier names) and the
// source form of a command for messages.
#include "ui/input_script.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/io/points_io.h"
#include "core/io/text_lines.h"
#include "ui/key_names.h"

namespace gc {
namespace {

using Type = ScriptCommand::Type;

struct CommandSpec {
  const char* name;
  Type type;
  const char* usage;  // the arguments after the name
};

constexpr CommandSpec kCommands[] = {
    {"mouse-move", Type::MouseMove, "X Y"},
    {"mouse-down", Type::MouseDown, "[BUTTON] [MODIFIERS...]"},
    {"mouse-up", Type::MouseUp, "[BUTTON] [MODIFIERS...]"},
    {"click", Type::Click, "X Y [BUTTON] [MODIFIERS...]"},
    {"drag", Type::Drag, "X0 Y0 X1 Y1 [BUTTON] [MODIFIERS...]"},
    {"key", Type::Key, "KEY [MODIFIERS...]"},
    {"type", Type::TypeText, "TEXT"},
    {"wait", Type::Wait, "FRAMES"},
    {"click-cage-vertex", Type::ClickCageVertex, "I [BUTTON] [MODIFIERS...]"},
    {"menu", Type::Menu, "ITEM [PATH]"},
    {"drop", Type::Drop, "PATH [PATH...]"},
    {"screenshot", Type::Screenshot, "PATH"},
    {"quit", Type::Quit, ""},
};

const CommandSpec& specOf(Type type) {
  for (const CommandSpec& c : kCommands)
    if (c.type == type) return c;
  return kCommands[sizeof kCommands / sizeof kCommands[0] - 1];
}

std::string knownCommands() {
  std::string s;
  for (const CommandSpec& c : kCommands) {
    if (!s.empty()) s += ", ";
    s += c.name;
  }
  return s;
}

std::string lower(std::string_view s) {
  std::string l(s);
  for (char& c : l)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return l;
}

/// Reads the quoted argument starting at p (on its opening quote) into out and moves p past the
/// closing quote; returns "" or the problem.
std::string readQuoted(const char*& p, const char* e, std::string& out) {
  ++p;
  while (p < e) {
    const char c = *p++;
    if (c == '"') return "";
    if (c == '\\') {
      if (p == e) break;
      const char n = *p++;
      if (n != '"' && n != '\\')
        return "bad escape " + quoteToken(std::string_view(p - 2, 2)) +
               " in a quoted argument (only \\\" and \\\\)";
      out += n;
    } else {
      out += c;
    }
  }
  return "unterminated quote";
}

/// One script line being parsed: its arguments and how to report a problem with them.
class LineParser {
 public:
  LineParser(const std::string& name, int line, const CommandSpec& spec)
      : name_(name), line_(line), spec_(spec) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw InvalidInput(name_ + ":" + std::to_string(line_) + ": " + problem);
  }
  [[noreturn]] void failUsage(const std::string& problem) const {
    fail(std::string(spec_.name) + ": " + problem + " (usage: " + usage() + ")");
  }
  std::string usage() const {
    std::string u = spec_.name;
    if (*spec_.usage) u += std::string(" ") + spec_.usage;
    return u;
  }

  /// Splits [p, e) into blank-separated, possibly quoted arguments.
  void split(const char* p, const char* e) {
    for (;;) {
      while (p < e && isBlankChar(*p)) ++p;
      if (p == e) return;
      std::string arg;
      if (*p == '"') {
        const std::string problem = readQuoted(p, e, arg);
        if (!problem.empty()) fail(std::string(spec_.name) + ": " + problem);
        if (p < e && !isBlankChar(*p))
          fail(std::string(spec_.name) + ": text after a closing quote");
      } else {
        while (p < e && !isBlankChar(*p)) arg += *p++;
      }
      args_.push_back(std::move(arg));
    }
  }

  const std::vector<std::string>& args() const { return args_; }

  /// Requires between min and max arguments (max < 0: no limit).
  void expectCount(std::size_t min, int max) const {
    if (args_.size() < min) failUsage("missing arguments");
    if (max >= 0 && args_.size() > static_cast<std::size_t>(max)) failUsage("too many arguments");
  }

  double number(std::size_t i) const {
    const std::string& a = args_[i];
    double v = 0;
    if (a.empty() || parseDouble(a.data(), a.data() + a.size(), v) != a.data() + a.size())
      failUsage("bad number " + quoteToken(a));
    if (!std::isfinite(v)) failUsage("not a finite number " + quoteToken(a));
    return v;
  }

  int nonNegativeInteger(std::size_t i, const char* what) const {
    const std::string& a = args_[i];
    int v = 0;
    const char* end = a.data() + a.size();
    if (a.empty() || a[0] < '0' || a[0] > '9')
      failUsage(std::string(what) + " must be an integer >= 0, not " + quoteToken(a));
    const auto r = std::from_chars(a.data(), end, v);
    if (r.ec == std::errc::result_out_of_range)
      failUsage(std::string(what) + " too large " + quoteToken(a));
    if (r.ec != std::errc() || r.ptr != end)
      failUsage(std::string(what) + " must be an integer >= 0, not " + quoteToken(a));
    return v;
  }

  /// The '+'-separated parts of argument i; an empty part is an error.
  std::vector<std::string> parts(std::size_t i) const {
    std::vector<std::string> out;
    const std::string& a = args_[i];
    std::size_t start = 0;
    for (;;) {
      const std::size_t plus = a.find('+', start);
      const std::string part =
          a.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
      if (part.empty()) fail(std::string(spec_.name) + ": empty name in " + quoteToken(a));
      out.push_back(part);
      if (plus == std::string::npos) return out;
      start = plus + 1;
    }
  }

  /// Reads an optional button (allowButton) and modifiers from the arguments from `first` on.
  void options(std::size_t first, bool allowButton, ScriptCommand& c) const {
    std::string buttonSeen;
    for (std::size_t i = first; i < args_.size(); ++i) {
      double unused = 0;
      const std::string& a = args_[i];
      if (!a.empty() && parseDouble(a.data(), a.data() + a.size(), unused) == a.data() + a.size())
        failUsage("too many arguments");
      for (const std::string& part : parts(i)) {
        if (const unsigned m = parseModifierName(part)) {
          c.modifiers |= m;
          continue;
        }
        const std::string l = lower(part);
        const bool isButton = l == "left" || l == "right" || l == "middle";
        if (!isButton || !allowButton) {
          fail(std::string(spec_.name) + ": unknown " +
               (allowButton ? "button or modifier " : "modifier ") + quoteToken(part) + " (" +
               (allowButton ? "buttons: left, right, middle; " : "") +
               "modifiers: CTRL, SHIFT, ALT)");
        }
        if (!buttonSeen.empty())
          fail(std::string(spec_.name) + ": two buttons " + quoteToken(buttonSeen) + " and " +
               quoteToken(part));
        buttonSeen = part;
        c.button = l == "left"    ? MouseButton::Left
                   : l == "right" ? MouseButton::Right
                                  : MouseButton::Middle;
      }
    }
  }

  /// `key`: one key and any modifiers, in any order, as words or joined with '+'.
  void keyAndModifiers(ScriptCommand& c) const {
    std::string keySeen;
    for (std::size_t i = 0; i < args_.size(); ++i) {
      for (const std::string& part : parts(i)) {
        if (const unsigned m = parseModifierName(part)) {
          c.modifiers |= m;
          continue;
        }
        const Key k = parseKeyName(part);
        if (k == Key::Unknown)
          fail("key: unknown key " + quoteToken(part) +
               " (keys: A-Z, 0-9, ENTER, ESCAPE, TAB, BACKSPACE, DELETE, SPACE, LEFT, RIGHT, UP, "
               "DOWN, "
               "HOME, END, PAGEUP, PAGEDOWN, INSERT, MINUS, EQUAL, PERIOD, COMMA, SLASH, F1-F12; "
               "modifiers: CTRL, SHIFT, ALT)");
        if (!keySeen.empty())
          fail("key: two keys " + quoteToken(keySeen) + " and " + quoteToken(part));
        keySeen = part;
        c.key = k;
      }
    }
    if (keySeen.empty()) failUsage("no key, only modifiers");
  }

  /// A path or menu item argument, which may not be empty.
  std::string nonEmpty(std::size_t i, const char* what) const {
    if (args_[i].empty()) failUsage(std::string("empty ") + what);
    return args_[i];
  }

 private:
  const std::string& name_;
  int line_;
  const CommandSpec& spec_;
  std::vector<std::string> args_;
};

/// `type`: the rest of the line after the single blank following the command name.
std::string typedText(const LineParser& parser, const char* p, const char* e) {
  if (p < e) ++p;  // the separating blank
  if (p == e) parser.failUsage("missing text");
  if (*p == '"') {
    const char* q = p;
    std::string unquoted;
    if (readQuoted(q, e, unquoted).empty()) {
      while (q < e && isBlankChar(*q)) ++q;
      if (q == e) {
        if (unquoted.empty()) parser.failUsage("empty text");
        return unquoted;
      }
    }
  }
  return std::string(p, e);
}

ScriptCommand parseLine(const std::string& name, int line, const char* p, const char* e) {
  const char* start = p;
  while (p < e && !isBlankChar(*p)) ++p;
  const std::string_view word(start, static_cast<std::size_t>(p - start));
  const CommandSpec* spec = nullptr;
  for (const CommandSpec& c : kCommands)
    if (word == c.name) spec = &c;
  if (!spec)
    throw InvalidInput(name + ":" + std::to_string(line) + ": unknown command " + quoteToken(word) +
                       " (known: " + knownCommands() + ")");

  ScriptCommand c;
  c.type = spec->type;
  c.line = line;
  LineParser parser(name, line, *spec);
  if (c.type == Type::TypeText) {
    c.text = typedText(parser, p, e);
    return c;
  }
  parser.split(p, e);
  switch (c.type) {
    case Type::MouseMove:
      parser.expectCount(2, 2);
      c.x0 = parser.number(0);
      c.y0 = parser.number(1);
      break;
    case Type::MouseDown:
    case Type::MouseUp:
      parser.options(0, true, c);
      break;
    case Type::Click:
      parser.expectCount(2, -1);
      c.x0 = parser.number(0);
      c.y0 = parser.number(1);
      parser.options(2, true, c);
      break;
    case Type::Drag:
      parser.expectCount(4, -1);
      c.x0 = parser.number(0);
      c.y0 = parser.number(1);
      c.x1 = parser.number(2);
      c.y1 = parser.number(3);
      parser.options(4, true, c);
      break;
    case Type::Key:
      parser.expectCount(1, -1);
      parser.keyAndModifiers(c);
      break;
    case Type::Wait:
      parser.expectCount(1, 1);
      c.count = parser.nonNegativeInteger(0, "FRAMES");
      break;
    case Type::ClickCageVertex:
      parser.expectCount(1, -1);
      c.count = parser.nonNegativeInteger(0, "I");
      parser.options(1, true, c);
      break;
    case Type::Menu:
      parser.expectCount(1, 2);
      c.text = parser.nonEmpty(0, "menu item");
      if (parser.args().size() == 2) c.paths.push_back(parser.nonEmpty(1, "path"));
      break;
    case Type::Drop:
      parser.expectCount(1, -1);
      for (std::size_t i = 0; i < parser.args().size(); ++i)
        c.paths.push_back(parser.nonEmpty(i, "path"));
      break;
    case Type::Screenshot:
      parser.expectCount(1, 1);
      c.text = parser.nonEmpty(0, "path");
      break;
    case Type::Quit:
      parser.expectCount(0, 0);
      break;
    case Type::TypeText:
      break;
  }
  return c;
}

std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// An argument as written in a script: quoted when empty, holding a blank, or starting with '"'.
std::string argument(const std::string& a) {
  bool quote = a.empty() || a[0] == '"';
  for (const char c : a) quote = quote || isBlankChar(c);
  if (!quote) return a;
  std::string q = "\"";
  for (const char c : a) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string buttonAndModifiers(const ScriptCommand& c) {
  std::string s;
  if (c.button == MouseButton::Right) s += " right";
  if (c.button == MouseButton::Middle) s += " middle";
  const std::string m = modifierNames(c.modifiers);
  if (!m.empty()) s += " " + m;
  return s;
}

}  // namespace

std::vector<ScriptCommand> parseInputScript(const std::string& text, const std::string& name) {
  std::vector<ScriptCommand> commands;
  forEachLine(text, [&](int line, const char* b, const char* e) {
    while (b < e && isBlankChar(*b)) ++b;
    if (b == e || *b == '#') return;
    commands.push_back(parseLine(name, line, b, e));
  });
  return commands;
}

std::vector<ScriptCommand> readInputScript(const std::string& path) {
  return parseInputScript(readFileBytes(path), path);
}

std::string describe(const ScriptCommand& c) {
  std::string s = specOf(c.type).name;
  switch (c.type) {
    case Type::MouseMove:
      s += " " + number(c.x0) + " " + number(c.y0);
      break;
    case Type::MouseDown:
    case Type::MouseUp:
      s += buttonAndModifiers(c);
      break;
    case Type::Click:
      s += " " + number(c.x0) + " " + number(c.y0) + buttonAndModifiers(c);
      break;
    case Type::Drag:
      s += " " + number(c.x0) + " " + number(c.y0) + " " + number(c.x1) + " " + number(c.y1) +
           buttonAndModifiers(c);
      break;
    case Type::Key: {
      const std::string m = modifierNames(c.modifiers);
      s += " " + (m.empty() ? "" : m + "+") + keyName(c.key);
      break;
    }
    case Type::TypeText:
      s += " " + (!c.text.empty() && c.text[0] == '"' ? argument(c.text) : c.text);
      break;
    case Type::Wait:
      s += " " + std::to_string(c.count);
      break;
    case Type::ClickCageVertex:
      s += " " + std::to_string(c.count) + buttonAndModifiers(c);
      break;
    case Type::Menu:
      s += " " + argument(c.text);
      for (const std::string& p : c.paths) s += " " + argument(p);
      break;
    case Type::Drop:
      for (const std::string& p : c.paths) s += " " + argument(p);
      break;
    case Type::Screenshot:
      s += " " + argument(c.text);
      break;
    case Type::Quit:
      break;
  }
  return s;
}

}  // namespace gc
