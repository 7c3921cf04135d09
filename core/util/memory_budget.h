// Memory budgets: a job's estimated bytes checked, before it allocates, against --max-memory or
// the memory the system reports available.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gc {

/// Parses a size: a number of bytes with an optional unit K, M, G or T (powers of 1024, any
/// letter case, optionally followed by "B" or "iB"), e.g. "8G", "512M", "1.5g", "4096". Throws
/// InvalidInput "--max-memory: ..." for anything else or a size of 0.
double parseMemorySize(const std::string& text);

/// MemAvailable of /proc/meminfo in bytes; 0 when it cannot be read.
double availableMemoryBytes();

/// "1.5 GiB", "512 MiB", "800 bytes".
std::string formatBytes(double bytes);

/// The parts of a job's memory, each named, in bytes.
class MemoryEstimate {
 public:
  void add(const std::string& what, double bytes) { parts_.emplace_back(what, bytes); }
  double total() const;
  /// "12 MiB points, 3 GiB coordinates, ..." (parts of 0 bytes left out).
  std::string describe() const;

 private:
  std::vector<std::pair<std::string, double>> parts_;
};

/// Throws InvalidInput "JOB needs about TOTAL of memory (PARTS) but LIMIT ..." when the estimate
/// exceeds the limit: `maxMemory` parsed when not empty, else the available memory (no check
/// when that is unknown).
void checkMemory(const MemoryEstimate& estimate, const std::string& maxMemory,
                 const std::string& job);

}  // namespace gc
