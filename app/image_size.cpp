// WxH size parsing.
#include "app/image_size.h"

#include <charconv>

#include "core/util/errors.h"

namespace gc {

glm::ivec2 parseImageSize(const std::string& text) {
  const auto x = text.find('x');
  glm::ivec2 size(0);
  bool ok = x != std::string::npos;
  if (ok) {
    const char* end = text.data() + text.size();
    auto a = std::from_chars(text.data(), text.data() + x, size.x);
    auto b = std::from_chars(text.data() + x + 1, end, size.y);
    ok = a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() && b.ptr == end;
  }
  if (!ok || size.x <= 0 || size.y <= 0)
    throw InvalidInput("--size '" + text + "': expected WxH with positive integers, e.g. 640x480");
  return size;
}

}  // namespace gc
