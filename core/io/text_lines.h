// Line splitting shared by the text readers (OBJ, points, .cage2): UTF-8 BOM, CRLF, line numbers.
#pragma once

#include <cstring>
#include <string_view>

namespace gc {

/// Space, tab, form feed or vertical tab.
inline bool isBlankChar(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

/// Calls fn(line, begin, end) for every line of `text`: `line` counts from 1, [begin, end) is the
/// line without its "\n" or "\r\n"; a leading UTF-8 byte-order mark is skipped.
template <class Fn>
void forEachLine(std::string_view text, Fn&& fn) {
  const char* p = text.data();
  const char* const end = p + text.size();
  if (text.size() >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
  int line = 0;
  while (p < end) {
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!eol) eol = end;
    const char* e = eol;
    if (e > p && e[-1] == '\r') --e;
    fn(line, p, e);
    p = eol + (eol < end ? 1 : 0);
  }
}

}  // namespace gc
