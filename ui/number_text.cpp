// Numbers as the editor's panels and log write them.
#include "ui/number_text.h"

#include <cmath>
#include <cstdio>

namespace gc {

std::string formatCount(std::size_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

std::string formatFigure(double value) {
  if (std::isfinite(value) && value >= 0.0 && value < 1e15 && value == std::floor(value))
    return formatCount(std::size_t(value));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace gc
