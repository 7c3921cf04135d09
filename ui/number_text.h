// Numbers as the editor's panels and log write them.
#pragma once

#include <cstddef>
#include <string>

namespace gc {

/// 1234567 -> "1,234,567".
std::string formatCount(std::size_t n);

/// A figure of any size: whole numbers as formatCount, others with three significant digits.
std::string formatFigure(double value);

}  // namespace gc
