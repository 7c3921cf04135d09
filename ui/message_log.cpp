// The editor's message log.
#include "ui/message_log.h"

#include <cstdio>
#include <ctime>

namespace gc {

void MessageLog::add(LogLevel level, const std::string& text) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[16];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &local);
  entries_.push_back({level, text, stamp});
  if (level == LogLevel::Warning) ++warnings_;
  if (level == LogLevel::Error) ++errors_;
  if (echo_) {
    const char* tag = level == LogLevel::Error     ? "error: "
                      : level == LogLevel::Warning ? "warning: "
                                                   : "";
    std::fprintf(stderr, "greencage: %s%s\n", tag, text.c_str());
  }
}

const LogEntry& MessageLog::last() const {
  static const LogEntry empty{};
  return entries_.empty() ? empty : entries_.back();
}

}  // namespace gc
