// Key and modifier names: every key round-trips, aliases and case, keyCharacter on a US layout.
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "ui/key_names.h"

using gc::Key;

TEST_CASE("every named key round-trips through its name", "[ui][keys]") {
  std::set<std::string> names;
  int named = 0;
  for (int k = 1; k < static_cast<int>(Key::Count); ++k) {
    const Key key = static_cast<Key>(k);
    const std::string name = gc::keyName(key);
    if (name == "UNKNOWN") continue;
    ++named;
    CHECK(gc::parseKeyName(name) == key);
    CHECK(names.insert(name).second);
  }
  // 26 letters, 10 digits, SPACE, 19 keys from ENTER to SLASH, F1..F12, 6 modifier keys.
  CHECK(named == 26 + 10 + 1 + 19 + 12 + 6);
  CHECK(gc::keyName(Key::Unknown) == "UNKNOWN");
  CHECK(gc::keyName(static_cast<Key>(999)) == "UNKNOWN");
}

TEST_CASE("key names are the documented ones, case-insensitive, with aliases", "[ui][keys]") {
  CHECK(gc::keyName(Key::A) == "A");
  CHECK(gc::keyName(Key::Num7) == "7");
  CHECK(gc::keyName(Key::Enter) == "ENTER");
  CHECK(gc::keyName(Key::F5) == "F5");
  CHECK(gc::keyName(Key::F12) == "F12");
  CHECK(gc::keyName(Key::PageDown) == "PAGEDOWN");
  CHECK(gc::keyName(Key::Escape) == "ESCAPE");
  CHECK(gc::keyName(Key::Delete) == "DELETE");
  CHECK(gc::parseKeyName("z") == Key::Z);
  CHECK(gc::parseKeyName("f") == Key::F);
  CHECK(gc::parseKeyName("0") == Key::Num0);
  CHECK(gc::parseKeyName("9") == Key::Num9);
  CHECK(gc::parseKeyName("Return") == Key::Enter);
  CHECK(gc::parseKeyName("esc") == Key::Escape);
  CHECK(gc::parseKeyName("Del") == Key::Delete);
  CHECK(gc::parseKeyName("backspace") == Key::Backspace);
  CHECK(gc::parseKeyName("space") == Key::Space);
  CHECK(gc::parseKeyName("f1") == Key::F1);
  CHECK(gc::parseKeyName("F10") == Key::F10);
  CHECK(gc::parseKeyName("pageup") == Key::PageUp);
  CHECK(gc::parseKeyName("Slash") == Key::Slash);
  for (const char* bad :
       {"", "F0", "F13", "F01", "FF", "AB", "ctrl", "shift", "+", "-", "ENTERX", " A", "F1 "})
    CHECK(gc::parseKeyName(bad) == Key::Unknown);
}

TEST_CASE("modifier names", "[ui][keys]") {
  CHECK(gc::parseModifierName("CTRL") == gc::kModCtrl);
  CHECK(gc::parseModifierName("control") == gc::kModCtrl);
  CHECK(gc::parseModifierName("Shift") == gc::kModShift);
  CHECK(gc::parseModifierName("alt") == gc::kModAlt);
  CHECK(gc::parseModifierName("ctl") == 0u);
  CHECK(gc::parseModifierName("") == 0u);
  CHECK(gc::parseModifierName("A") == 0u);
  CHECK(gc::modifierNames(0) == "");
  CHECK(gc::modifierNames(gc::kModShift | gc::kModCtrl) == "CTRL+SHIFT");
  CHECK(gc::modifierNames(gc::kModAlt | gc::kModShift | gc::kModCtrl) == "CTRL+SHIFT+ALT");
  CHECK(gc::modifierNames(gc::kModAlt | 64u) == "ALT");
}

TEST_CASE("keyCharacter types as a US keyboard does", "[ui][keys]") {
  CHECK(gc::keyCharacter(Key::A, false) == 'a');
  CHECK(gc::keyCharacter(Key::A, true) == 'A');
  CHECK(gc::keyCharacter(Key::Z, false) == 'z');
  CHECK(gc::keyCharacter(Key::Num0, false) == '0');
  CHECK(gc::keyCharacter(Key::Num9, false) == '9');
  CHECK(gc::keyCharacter(Key::Num1, true) == '!');
  CHECK(gc::keyCharacter(Key::Num0, true) == ')');
  CHECK(gc::keyCharacter(Key::Space, false) == ' ');
  CHECK(gc::keyCharacter(Key::Space, true) == ' ');
  CHECK(gc::keyCharacter(Key::Minus, false) == '-');
  CHECK(gc::keyCharacter(Key::Minus, true) == '_');
  CHECK(gc::keyCharacter(Key::Equal, false) == '=');
  CHECK(gc::keyCharacter(Key::Equal, true) == '+');
  CHECK(gc::keyCharacter(Key::Period, false) == '.');
  CHECK(gc::keyCharacter(Key::Comma, false) == ',');
  CHECK(gc::keyCharacter(Key::Slash, false) == '/');
  CHECK(gc::keyCharacter(Key::Slash, true) == '?');
  for (const Key k : {Key::Enter, Key::Escape, Key::Tab, Key::Backspace, Key::Delete, Key::Left,
                      Key::Home, Key::F1, Key::LeftShift, Key::Unknown})
    CHECK(gc::keyCharacter(k, false) == 0);
  // Every letter: lower case without shift, upper with it.
  for (int k = 'A'; k <= 'Z'; ++k) {
    CHECK(gc::keyCharacter(static_cast<Key>(k), false) == static_cast<char>(k - 'A' + 'a'));
    CHECK(gc::keyCharacter(static_cast<Key>(k), true) == static_cast<char>(k));
  }
}
