// Key and modifier names as written in input scripts and messages ("A", "F5", "CTRL"), and the
// character a key types on a US keyboard.
#pragma once

#include <string>

#include "ui/input_event.h"

namespace gc {

/// The key named `name`, case-insensitively: a letter "A".."Z", a digit "0".."9", ENTER (alias
/// RETURN), ESCAPE (ESC), TAB, BACKSPACE, DELETE (DEL), SPACE, LEFT, RIGHT, UP, DOWN, HOME, END,
/// PAGEUP, PAGEDOWN, INSERT, MINUS, EQUAL, PERIOD, COMMA, SLASH, F1..F12, LEFTSHIFT, RIGHTSHIFT,
/// LEFTCTRL, RIGHTCTRL, LEFTALT, RIGHTALT. Key::Unknown when `name` is not a key name.
Key parseKeyName(const std::string& name);

/// The canonical (upper-case) name of `key`: "A", "7", "ENTER", "F5", "PAGEUP", ...; parseKeyName
/// gives the key back. "UNKNOWN" for Key::Unknown and for values that are no named key.
std::string keyName(Key key);

/// Modifier bit for "CTRL" / "SHIFT" / "ALT" / "CONTROL" (any case), 0 when not a modifier.
unsigned parseModifierName(const std::string& name);

/// The modifier bits as names joined with '+' in the order CTRL, SHIFT, ALT ("CTRL+SHIFT"); ""
/// for none. Bits other than kModShift, kModCtrl and kModAlt are ignored.
std::string modifierNames(unsigned modifiers);

/// The character a key types (as a real keyboard would: letters lower case, upper with shift;
/// digits; space; - = . , /), 0 for keys that type nothing. (US layout: with shift the digits give
/// ")!@#$%^&*(" and - = . , / give _ + > < ?; space stays a space.)
char keyCharacter(Key key, bool shift);

}  // namespace gc
