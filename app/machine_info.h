// What the benchmark reports about the machine it ran on.
#pragma once

#include <string>

namespace gc {

/// The CPU model name from /proc/cpuinfo ("unknown" when unavailable).
std::string cpuModel();

}  // namespace gc
