// The editor's log: every message, warning and error, with the time it was made.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace gc {

enum class LogLevel { Info, Warning, Error };

struct LogEntry {
  LogLevel level = LogLevel::Info;
  std::string text;
  std::string time;  ///< local "HH:MM:SS"
};

/// An append-only list of messages; the last one is what the status bar shows.
class MessageLog {
 public:
  void add(LogLevel level, const std::string& text);
  void info(const std::string& text) { add(LogLevel::Info, text); }
  void warning(const std::string& text) { add(LogLevel::Warning, text); }
  void error(const std::string& text) { add(LogLevel::Error, text); }
  const std::vector<LogEntry>& entries() const { return entries_; }
  /// The last entry (an empty Info entry when there is none).
  const LogEntry& last() const;
  /// Counts of warnings and errors so far.
  int warnings() const { return warnings_; }
  int errors() const { return errors_; }
  /// Where printed copies go: each entry is also written to stderr when set (scripted runs).
  void echoToStderr(bool on) { echo_ = on; }

 private:
  std::vector<LogEntry> entries_;
  int warnings_ = 0, errors_ = 0;
  bool echo_ = false;
};

}  // namespace gc
