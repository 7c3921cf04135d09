// Memory sizes, /proc/meminfo, and the refusal of jobs that would not fit.
#include "core/util/memory_budget.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/util/errors.h"
#include "core/util/page_buffer.h"

namespace gc {

double parseMemorySize(const std::string& text) {
  const auto bad = [&]() {
    return InvalidInput("--max-memory: '" + text +
                        "' is not a memory size (expected e.g. 8G, 512M, 4096)");
  };
  const char* begin = text.c_str();
  char* end = nullptr;
  if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '.'))
    throw bad();
  const double value = std::strtod(begin, &end);
  std::string unit(end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double scale = 1;
  if (!unit.empty() && std::string("KMGT").find(unit[0]) != std::string::npos) {
    scale = std::pow(1024.0, 1 + static_cast<double>(std::string("KMGT").find(unit[0])));
    unit.erase(0, 1);
    if (unit == "IB" || unit == "B") unit.clear();
  } else if (unit == "B") {
    unit.clear();
  }
  if (!unit.empty() || !std::isfinite(value) || value <= 0) throw bad();
  return value * scale;
}

double availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    double kib = 0;
    // Pages this process keeps for its next matrices count as available to it.
    if (fields >> kib) return kib * 1024.0 + double(cachedPageBytes());
  }
  return 0;
}

std::string formatBytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 5) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[64];
  if (u == 0)
    std::snprintf(buf, sizeof buf, "%.0f bytes", bytes);
  else
    std::snprintf(buf, sizeof buf, bytes < 10 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return buf;
}

double MemoryEstimate::total() const {
  double sum = 0;
  for (const auto& part : parts_) sum += part.second;
  return sum;
}

std::string MemoryEstimate::describe() const {
  std::string s;
  for (const auto& part : parts_) {
    if (part.second <= 0) continue;
    if (!s.empty()) s += ", ";
    s += formatBytes(part.second) + " " + part.first;
  }
  return s;
}

void checkMemory(const MemoryEstimate& estimate, const std::string& maxMemory,
                 const std::string& job) {
  const bool capped = !maxMemory.empty();
  const double limit = capped ? parseMemorySize(maxMemory) : availableMemoryBytes();
  if (limit <= 0 || estimate.total() <= limit) return;
  throw InvalidInput(job + " needs about " + formatBytes(estimate.total()) + " of memory (" +
                     estimate.describe() + ") but " +
                     (capped ? "--max-memory allows " + formatBytes(limit)
                             : "only " + formatBytes(limit) +
                                   " is available (MemAvailable; --max-memory SIZE overrides)"));
}

}  // namespace gc
