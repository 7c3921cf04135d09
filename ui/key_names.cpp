// Key and modifier names for input scripts and messages, and the characters keys type (US layout).
#include "ui/key_names.h"

#include <cctype>
#include <cstddef>

namespace gc {
namespace {

struct NamedKey {
  const char* name;
  Key key;
};

// The named keys other than letters and digits; the first entry for a key is its canonical name.
constexpr NamedKey kNamedKeys[] = {
    {"SPACE", Key::Space},
    {"ENTER", Key::Enter},
    {"RETURN", Key::Enter},
    {"ESCAPE", Key::Escape},
    {"ESC", Key::Escape},
    {"TAB", Key::Tab},
    {"BACKSPACE", Key::Backspace},
    {"DELETE", Key::Delete},
    {"DEL", Key::Delete},
    {"LEFT", Key::Left},
    {"RIGHT", Key::Right},
    {"UP", Key::Up},
    {"DOWN", Key::Down},
    {"HOME", Key::Home},
    {"END", Key::End},
    {"PAGEUP", Key::PageUp},
    {"PAGEDOWN", Key::PageDown},
    {"INSERT", Key::Insert},
    {"MINUS", Key::Minus},
    {"EQUAL", Key::Equal},
    {"PERIOD", Key::Period},
    {"COMMA", Key::Comma},
    {"SLASH", Key::Slash},
    {"LEFTSHIFT", Key::LeftShift},
    {"RIGHTSHIFT", Key::RightShift},
    {"LEFTCTRL", Key::LeftControl},
    {"RIGHTCTRL", Key::RightControl},
    {"LEFTALT", Key::LeftAlt},
    {"RIGHTALT", Key::RightAlt},
};

std::string upper(const std::string& s) {
  std::string u = s;
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace

Key parseKeyName(const std::string& name) {
  const std::string u = upper(name);
  if (u.size() == 1 && ((u[0] >= 'A' && u[0] <= 'Z') || (u[0] >= '0' && u[0] <= '9')))
    return static_cast<Key>(u[0]);
  if (u.size() >= 2 && u.size() <= 3 && u[0] == 'F') {
    int n = 0;
    for (std::size_t i = 1; i < u.size(); ++i) {
      if (u[i] < '0' || u[i] > '9') return Key::Unknown;
      n = n * 10 + (u[i] - '0');
    }
    if (u[1] != '0' && n >= 1 && n <= 12)
      return static_cast<Key>(static_cast<int>(Key::F1) + n - 1);
    return Key::Unknown;
  }
  for (const NamedKey& k : kNamedKeys)
    if (u == k.name) return k.key;
  return Key::Unknown;
}

std::string keyName(Key key) {
  const int k = static_cast<int>(key);
  if ((k >= 'A' && k <= 'Z') || (k >= '0' && k <= '9')) return std::string(1, static_cast<char>(k));
  if (k >= static_cast<int>(Key::F1) && k <= static_cast<int>(Key::F12))
    return "F" + std::to_string(k - static_cast<int>(Key::F1) + 1);
  for (const NamedKey& n : kNamedKeys)
    if (n.key == key) return n.name;
  return "UNKNOWN";
}

unsigned parseModifierName(const std::string& name) {
  const std::string u = upper(name);
  if (u == "CTRL" || u == "CONTROL") return kModCtrl;
  if (u == "SHIFT") return kModShift;
  if (u == "ALT") return kModAlt;
  return 0;
}

std::string modifierNames(unsigned modifiers) {
  std::string s;
  const auto add = [&s](const char* name) {
    if (!s.empty()) s += '+';
    s += name;
  };
  if (modifiers & kModCtrl) add("CTRL");
  if (modifiers & kModShift) add("SHIFT");
  if (modifiers & kModAlt) add("ALT");
  return s;
}

char keyCharacter(Key key, bool shift) {
  const int k = static_cast<int>(key);
  if (k >= 'A' && k <= 'Z') return static_cast<char>(shift ? k : k - 'A' + 'a');
  if (k >= '0' && k <= '9') return shift ? ")!@#$%^&*("[k - '0'] : static_cast<char>(k);
  switch (key) {
    case Key::Space:
      return ' ';
    case Key::Minus:
      return shift ? '_' : '-';
    case Key::Equal:
      return shift ? '+' : '=';
    case Key::Period:
      return shift ? '>' : '.';
    case Key::Comma:
      return shift ? '<' : ',';
    case Key::Slash:
      return shift ? '?' : '/';
    default:
      return 0;
  }
}

}  // namespace gc
