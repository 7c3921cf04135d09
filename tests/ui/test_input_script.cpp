// Input scripts: every command form, quoting, comments, CRLF, describe() round trips, and every
// kind of bad line reported with its line number.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "support/error_message.h"
#include "support/temp_folder.h"
#include "ui/input_script.h"

using gc::Key;
using gc::MouseButton;
using gc::ScriptCommand;
using Type = gc::ScriptCommand::Type;

namespace {

ScriptCommand one(const std::string& line) {
  const auto commands = gc::parseInputScript(line, "t.txt");
  REQUIRE(commands.size() == 1);
  return commands[0];
}

std::string error(const std::string& text) {
  return gc::test::invalidInputMessage([&] { gc::parseInputScript(text, "script.txt"); });
}

}  // namespace

TEST_CASE("script: mouse commands", "[ui][script]") {
  ScriptCommand c = one("mouse-move 10.5 -3");
  CHECK(c.type == Type::MouseMove);
  CHECK(c.line == 1);
  CHECK(c.x0 == Approx(10.5).margin(1e-12));
  CHECK(c.y0 == Approx(-3.0).margin(1e-12));

  c = one("mouse-down");
  CHECK(c.type == Type::MouseDown);
  CHECK(c.button == MouseButton::Left);
  CHECK(c.modifiers == 0u);
  c = one("mouse-down right shift");
  CHECK(c.button == MouseButton::Right);
  CHECK(c.modifiers == gc::kModShift);
  c = one("mouse-up MIDDLE ctrl+alt");
  CHECK(c.type == Type::MouseUp);
  CHECK(c.button == MouseButton::Middle);
  CHECK(c.modifiers == (gc::kModCtrl | gc::kModAlt));
  c = one("mouse-up ctrl");
  CHECK(c.button == MouseButton::Left);
  CHECK(c.modifiers == gc::kModCtrl);

  c = one("click 100 200");
  CHECK(c.type == Type::Click);
  CHECK(c.x0 == Approx(100.0).margin(1e-12));
  CHECK(c.y0 == Approx(200.0).margin(1e-12));
  CHECK(c.button == MouseButton::Left);
  c = one("click 1e2 0.25 right CONTROL SHIFT");
  CHECK(c.x0 == Approx(100.0).margin(1e-12));
  CHECK(c.y0 == Approx(0.25).margin(1e-12));
  CHECK(c.button == MouseButton::Right);
  CHECK(c.modifiers == (gc::kModCtrl | gc::kModShift));

  c = one("drag 1 2 3.5 4 middle alt");
  CHECK(c.type == Type::Drag);
  CHECK(c.x0 == Approx(1.0).margin(1e-12));
  CHECK(c.y0 == Approx(2.0).margin(1e-12));
  CHECK(c.x1 == Approx(3.5).margin(1e-12));
  CHECK(c.y1 == Approx(4.0).margin(1e-12));
  CHECK(c.button == MouseButton::Middle);
  CHECK(c.modifiers == gc::kModAlt);

  c = one("click-cage-vertex 7 shift");
  CHECK(c.type == Type::ClickCageVertex);
  CHECK(c.count == 7);
  CHECK(c.button == MouseButton::Left);
  CHECK(c.modifiers == gc::kModShift);
  c = one("click-cage-vertex 0 right");
  CHECK(c.count == 0);
  CHECK(c.button == MouseButton::Right);
}

TEST_CASE("script: keys with modifiers in all three spellings", "[ui][script]") {
  for (const char* line : {"key Z CTRL SHIFT", "key z ctrl+shift", "key CTRL+SHIFT+Z",
                           "key Shift Ctrl z", "key control+SHIFT z", "key ctrl z+shift"}) {
    INFO(line);
    const ScriptCommand c = one(line);
    CHECK(c.type == Type::Key);
    CHECK(c.key == Key::Z);
    CHECK(c.modifiers == (gc::kModCtrl | gc::kModShift));
  }
  ScriptCommand c = one("key esc");
  CHECK(c.key == Key::Escape);
  CHECK(c.modifiers == 0u);
  c = one("key F12 alt");
  CHECK(c.key == Key::F12);
  CHECK(c.modifiers == gc::kModAlt);
  c = one("key 5");
  CHECK(c.key == Key::Num5);
  c = one("key Return");
  CHECK(c.key == Key::Enter);
}

TEST_CASE("script: type, wait, menu, drop, screenshot, quit", "[ui][script]") {
  ScriptCommand c = one("type hello world  # not a comment ");
  CHECK(c.type == Type::TypeText);
  CHECK(c.text == "hello world  # not a comment ");
  CHECK(one("type  two leading").text == " two leading");
  CHECK(one("type \"quoted \\\" text\"").text == "quoted \" text");
  CHECK(one("type \"a\\\\b\"  ").text == "a\\b");
  CHECK(one("type \"not\" fully quoted").text == "\"not\" fully quoted");
  CHECK(one("type \"unterminated").text == "\"unterminated");
  CHECK(one("type x").text == "x");
  CHECK(one("\ttype\tx\ty").text == "x\ty");

  c = one("wait 0");
  CHECK(c.type == Type::Wait);
  CHECK(c.count == 0);
  CHECK(one("wait 120").count == 120);

  c = one("menu \"File/Save scene as\" \"/tmp/my scene.json\"");
  CHECK(c.type == Type::Menu);
  CHECK(c.text == "File/Save scene as");
  CHECK(c.paths == std::vector<std::string>{"/tmp/my scene.json"});
  c = one("menu View/Reset");
  CHECK(c.text == "View/Reset");
  CHECK(c.paths.empty());

  c = one("drop a.obj \"b c.png\" d\"e");
  CHECK(c.type == Type::Drop);
  CHECK(c.paths == std::vector<std::string>{"a.obj", "b c.png", "d\"e"});

  c = one("screenshot out/shot.png");
  CHECK(c.type == Type::Screenshot);
  CHECK(c.text == "out/shot.png");

  CHECK(one("quit").type == Type::Quit);
  CHECK(one("   quit   ").type == Type::Quit);
}

TEST_CASE("script: comments, blank lines, CRLF and line numbers", "[ui][script]") {
  const std::string text =
      "\xEF\xBB\xBF# a comment\r\n"
      "\r\n"
      "   \t\r\n"
      "  # indented comment\r\n"
      "click 1 2\r\n"
      "type abc\r\n"
      "\n"
      "quit";
  const auto commands = gc::parseInputScript(text, "s.txt");
  REQUIRE(commands.size() == 3);
  CHECK(commands[0].type == Type::Click);
  CHECK(commands[0].line == 5);
  CHECK(commands[1].type == Type::TypeText);
  CHECK(commands[1].text == "abc");
  CHECK(commands[1].line == 6);
  CHECK(commands[2].type == Type::Quit);
  CHECK(commands[2].line == 8);
  CHECK(gc::parseInputScript("", "e.txt").empty());
  CHECK(gc::parseInputScript("# only\n\n", "e.txt").empty());
}

TEST_CASE("script: errors name the script, the line and the problem", "[ui][script]") {
  CHECK(error("quit\n\nclik 1 2") ==
        "script.txt:3: unknown command 'clik' (known: mouse-move, mouse-down, mouse-up, click, "
        "drag, key, type, wait, click-cage-vertex, menu, drop, screenshot, quit)");
  CHECK(error("Click 1 2").rfind("script.txt:1: unknown command 'Click'", 0) == 0);
  CHECK(error("click 1") ==
        "script.txt:1: click: missing arguments (usage: click X Y [BUTTON] [MODIFIERS...])");
  CHECK(error("\nmouse-move 1 2 3") ==
        "script.txt:2: mouse-move: too many arguments (usage: mouse-move X Y)");
  CHECK(error("click 1 2 3") ==
        "script.txt:1: click: too many arguments (usage: click X Y [BUTTON] [MODIFIERS...])");
  CHECK(error("click 1 x") ==
        "script.txt:1: click: bad number 'x' (usage: click X Y [BUTTON] [MODIFIERS...])");
  CHECK(error("mouse-move 1 nan") ==
        "script.txt:1: mouse-move: not a finite number 'nan' (usage: mouse-move X Y)");
  CHECK(error("drag 1 2 3") ==
        "script.txt:1: drag: missing arguments (usage: drag X0 Y0 X1 Y1 [BUTTON] [MODIFIERS...])");
  CHECK(error("click 1 2 up") ==
        "script.txt:1: click: unknown button or modifier 'up' (buttons: left, right, middle; "
        "modifiers: CTRL, SHIFT, ALT)");
  CHECK(error("mouse-down left right") ==
        "script.txt:1: mouse-down: two buttons 'left' and 'right'");
  CHECK(error("mouse-down ctrl+") == "script.txt:1: mouse-down: empty name in 'ctrl+'");
  CHECK(error("key") == "script.txt:1: key: missing arguments (usage: key KEY [MODIFIERS...])");
  CHECK(error("key ctrl shift") ==
        "script.txt:1: key: no key, only modifiers (usage: key KEY [MODIFIERS...])");
  CHECK(error("key CTRL+Q+W") == "script.txt:1: key: two keys 'Q' and 'W'");
  CHECK(error("key F13").rfind("script.txt:1: key: unknown key 'F13' (keys: A-Z, 0-9, ENTER", 0) ==
        0);
  CHECK(error("key hyper+a").rfind("script.txt:1: key: unknown key 'hyper'", 0) == 0);
  CHECK(error("type") == "script.txt:1: type: missing text (usage: type TEXT)");
  CHECK(error("type ") == "script.txt:1: type: missing text (usage: type TEXT)");
  CHECK(error("type \"\"") == "script.txt:1: type: empty text (usage: type TEXT)");
  CHECK(error("wait") == "script.txt:1: wait: missing arguments (usage: wait FRAMES)");
  CHECK(error("wait -1") ==
        "script.txt:1: wait: FRAMES must be an integer >= 0, not '-1' (usage: wait FRAMES)");
  CHECK(error("wait 1.5") ==
        "script.txt:1: wait: FRAMES must be an integer >= 0, not '1.5' (usage: wait FRAMES)");
  CHECK(error("wait 99999999999") ==
        "script.txt:1: wait: FRAMES too large '99999999999' (usage: wait FRAMES)");
  CHECK(error("wait 1 2") == "script.txt:1: wait: too many arguments (usage: wait FRAMES)");
  CHECK(error("click-cage-vertex x")
            .rfind("script.txt:1: click-cage-vertex: I must be an integer >= 0, not 'x'", 0) == 0);
  CHECK(error("click-cage-vertex 1 2")
            .rfind("script.txt:1: click-cage-vertex: too many arguments", 0) == 0);
  CHECK(error("menu") == "script.txt:1: menu: missing arguments (usage: menu ITEM [PATH])");
  CHECK(error("menu a b c") == "script.txt:1: menu: too many arguments (usage: menu ITEM [PATH])");
  CHECK(error("menu \"\"") == "script.txt:1: menu: empty menu item (usage: menu ITEM [PATH])");
  CHECK(error("drop") == "script.txt:1: drop: missing arguments (usage: drop PATH [PATH...])");
  CHECK(error("drop a \"\"") == "script.txt:1: drop: empty path (usage: drop PATH [PATH...])");
  CHECK(error("screenshot") ==
        "script.txt:1: screenshot: missing arguments (usage: screenshot PATH)");
  CHECK(error("screenshot a b") ==
        "script.txt:1: screenshot: too many arguments (usage: screenshot PATH)");
  CHECK(error("quit now") == "script.txt:1: quit: too many arguments (usage: quit)");
  CHECK(error("drop \"abc") == "script.txt:1: drop: unterminated quote");
  CHECK(error("drop \"abc\\") == "script.txt:1: drop: unterminated quote");
  CHECK(error("drop \"a\"b") == "script.txt:1: drop: text after a closing quote");
  CHECK(error("drop \"a\\nb\"") ==
        "script.txt:1: drop: bad escape '\\n' in a quoted argument (only \\\" and \\\\)");
  // The first bad line is reported, with its number counted over CRLF, blank and comment lines.
  CHECK(error("# c\r\n\r\nquit\r\nwait x\r\nbogus\r\n").rfind("script.txt:4: wait:", 0) == 0);
}

TEST_CASE("script: 'key left' is the arrow key, not a button", "[ui][script]") {
  const ScriptCommand c = one("key left shift");
  CHECK(c.key == Key::Left);
  CHECK(c.modifiers == gc::kModShift);
}

TEST_CASE("script: describe gives the source form, which parses back", "[ui][script]") {
  const std::string text =
      "mouse-move 10 20.5\n"
      "mouse-down\n"
      "mouse-up right ctrl\n"
      "click 10 20\n"
      "click 1.25 -2 middle shift alt\n"
      "drag 0 0 30 40 right\n"
      "key z ctrl shift\n"
      "key F5\n"
      "type hello \"world\"\n"
      "type \"\\\"quoted\\\" start\"\n"
      "wait 3\n"
      "click-cage-vertex 12 right ctrl\n"
      "menu \"File/Save scene as\" \"out dir/scene.json\"\n"
      "menu View/Reset\n"
      "drop a.obj \"b c.png\"\n"
      "screenshot shot.png\n"
      "quit\n";
  const std::vector<std::string> expected = {
      "mouse-move 10 20.5",
      "mouse-down",
      "mouse-up right CTRL",
      "click 10 20",
      "click 1.25 -2 middle SHIFT+ALT",
      "drag 0 0 30 40 right",
      "key CTRL+SHIFT+Z",
      "key F5",
      "type hello \"world\"",
      "type \"\\\"quoted\\\" start\"",
      "wait 3",
      "click-cage-vertex 12 right CTRL",
      "menu \"File/Save scene as\" \"out dir/scene.json\"",
      "menu View/Reset",
      "drop a.obj \"b c.png\"",
      "screenshot shot.png",
      "quit",
  };
  const auto commands = gc::parseInputScript(text, "d.txt");
  REQUIRE(commands.size() == expected.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const ScriptCommand& c = commands[i];
    const std::string d = gc::describe(c);
    CHECK(d == expected[i]);
    const ScriptCommand back = one(d);
    CHECK(back.type == c.type);
    CHECK(back.x0 == c.x0);
    CHECK(back.y0 == c.y0);
    CHECK(back.x1 == c.x1);
    CHECK(back.y1 == c.y1);
    CHECK(back.button == c.button);
    CHECK(back.key == c.key);
    CHECK(back.modifiers == c.modifiers);
    CHECK(back.count == c.count);
    CHECK(back.text == c.text);
    CHECK(back.paths == c.paths);
  }
  CHECK(commands[9].text == "\"quoted\" start");
  ScriptCommand odd;
  odd.type = Type::MouseMove;
  odd.x0 = 0.1;
  odd.y0 = 1.0 / 3.0;
  CHECK(one(gc::describe(odd)).y0 == odd.y0);  // shortest form, exact round trip
  CHECK(gc::describe(odd) == "mouse-move 0.1 0.3333333333333333");
}

TEST_CASE("script: readInputScript reads a file and names it in messages", "[ui][script]") {
  gc::test::TempFolder dir("script");
  const std::string good = dir.write("good.txt", "click 1 2\nquit\n");
  const auto commands = gc::readInputScript(good);
  REQUIRE(commands.size() == 2);
  CHECK(commands[1].type == Type::Quit);
  const std::string bad = dir.write("bad.txt", "click 1 2\nclik\n");
  CHECK(gc::test::invalidInputMessage([&] {
          gc::readInputScript(bad);
        }).rfind(bad + ":2: unknown command 'clik'", 0) == 0);
  CHECK_THROWS_AS(gc::readInputScript(dir.file("missing.txt")), gc::IoError);
  CHECK_THROWS_AS(gc::readInputScript(dir.path.string()), gc::IoError);
}
