// Temporary files: creation beside the target, a signal-safe registry, and the stale sweep.
#include "core/io/temporary_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstring>
#include <map>
#include <mutex>
#include <set>

#include "core/util/errors.h"

namespace gc {
namespace {

/// Live temporaries, readable from a signal handler: a slot's path is complete before its state
/// becomes kUsed and is not touched again until the state is back to kFree.
constexpr std::size_t kSlots = 64;
constexpr std::size_t kPathBytes = PATH_MAX;
enum SlotState : int { kFree = 0, kUsed = 1 };
std::array<std::atomic<int>, kSlots> slotStates{};
char slotPaths[kSlots][kPathBytes];
std::mutex registryMutex;

/// The signals whose default action ends the process and that a user or a pipe sends: SIGINT
/// (Ctrl-C), SIGTERM (kill), SIGHUP (the terminal closed), SIGPIPE (the reader of the output went
/// away). What each had before the handler was installed:
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
struct sigaction previousActions[4];

int signalIndex(int sig) {
  for (int i = 0; i < 4; ++i)
    if (kSignals[i] == sig) return i;
  return 0;
}

void removeLiveTemporaries() {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (slotStates[i].load() == kUsed) ::unlink(slotPaths[i]);
}

/// Async-signal-safe: unlink the live temporaries, then let the previous disposition act.
void onTerminatingSignal(int sig) {
  const int savedErrno = errno;
  removeLiveTemporaries();
  ::sigaction(sig, &previousActions[signalIndex(sig)], nullptr);
  errno = savedErrno;
  ::raise(sig);  // delivered when this handler returns: the default action ends the process
}

/// Puts the handler in place for kSignals unless the signal is ignored or the handler
/// is already there; remembers what it replaces. Called with registryMutex held.
void installHandlers() {
  for (const int sig : kSignals) {
    struct sigaction current {};
    if (::sigaction(sig, nullptr, &current) != 0) continue;
    if (current.sa_flags & SA_SIGINFO) {
      if (current.sa_sigaction == nullptr) continue;
    } else if (current.sa_handler == SIG_IGN || current.sa_handler == onTerminatingSignal) {
      continue;
    }
    struct sigaction action {};
    action.sa_handler = onTerminatingSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    previousActions[signalIndex(sig)] = current;
    ::sigaction(sig, &action, nullptr);
  }
}

/// The slot of each tracked temporary, by the path it was created under.
std::map<std::string, std::size_t>& slotOfPath() {
  static std::map<std::string, std::size_t> slots;
  return slots;
}

/// Tracks `path` (stored absolute for the handler); false when it cannot be tracked.
bool track(const std::string& path) {
  std::string absolute = path;
  if (path.empty() || path[0] != '/') {
    char cwd[PATH_MAX];
    if (::getcwd(cwd, sizeof cwd) == nullptr) return false;
    absolute = std::string(cwd) + "/" + path;
  }
  if (absolute.size() + 1 > kPathBytes) return false;
  std::lock_guard<std::mutex> lock(registryMutex);
  installHandlers();
  for (std::size_t i = 0; i < kSlots; ++i) {
    if (slotStates[i].load() != kFree) continue;
    std::memcpy(slotPaths[i], absolute.c_str(), absolute.size() + 1);
    slotStates[i].store(kUsed);
    slotOfPath()[path] = i;
    return true;
  }
  return false;
}

void untrack(const std::string& path) {
  std::lock_guard<std::mutex> lock(registryMutex);
  const auto it = slotOfPath().find(path);
  if (it == slotOfPath().end()) return;
  slotStates[it->second].store(kFree);
  slotOfPath().erase(it);
}

/// Sweeps `folder` the first time this process writes there.
void sweepOnce(const std::string& folder) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(folder).second) return;
  }
  sweepStaleTemporaries(folder);
}

}  // namespace

void splitPath(const std::string& path, std::string& folder, std::string& base) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) {
    folder = ".";
    base = path;
  } else {
    folder = slash == 0 ? "/" : path.substr(0, slash);
    base = path.substr(slash + 1);
  }
}

int createTemporaryBeside(const std::string& path, std::string& tmpPath) {
  static std::atomic<unsigned> counter{0};
  std::string folder, base;
  splitPath(path, folder, base);
  if (base.empty()) throw IoError(path + ": cannot write: the path names a folder");
  sweepOnce(folder);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto ticks = static_cast<unsigned long long>(
        std::chrono::steady_clock::now().time_since_epoch().count());
    tmpPath = (folder == "/" ? std::string("/") : folder + "/") + "." + base + ".tmp" +
              std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
              std::to_string(ticks % 1000000007ULL);
    // Tracked before it exists, so that no signal can come between its creation and tracking.
    track(tmpPath);
    const int fd = ::open(tmpPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    const int err = errno;
    untrack(tmpPath);
    if (err != EEXIST) throw IoError(path + ": cannot write: " + std::strerror(err));
  }
  throw IoError(path + ": cannot write: no free temporary name");
}

void forgetTemporary(const std::string& tmpPath) {
  untrack(tmpPath);
}

void removeTemporary(const std::string& tmpPath) {
  ::unlink(tmpPath.c_str());
  untrack(tmpPath);
}

long temporaryOwner(std::string_view name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  // The last ".tmp" followed by digits and '-' (a target's own name may hold ".tmp").
  long owner = 0;
  for (std::size_t at = 1; at + 4 < name.size(); ++at) {
    if (name.compare(at, 4, ".tmp") != 0) continue;
    std::size_t i = at + 4;
    long pid = 0;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && pid < 100000000) {
      pid = pid * 10 + (name[i] - '0');
      ++i;
    }
    if (i > at + 4 && i < name.size() && name[i] == '-' && pid > 0) owner = pid;
  }
  return owner;
}

std::size_t sweepStaleTemporaries(const std::string& folder) {
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) return 0;
  const int dirFd = ::dirfd(dir);
  std::size_t removed = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const long pid = temporaryOwner(entry->d_name);
    if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    struct stat st {};
    if (::fstatat(dirFd, entry->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode))
      continue;
    if (::unlinkat(dirFd, entry->d_name, 0) == 0) ++removed;
  }
  ::closedir(dir);
  return removed;
}

std::size_t liveTemporaryCount() {
  std::size_t n = 0;
  for (const auto& s : slotStates) n += s.load() == kUsed ? 1 : 0;
  return n;
}

}  // namespace gc
