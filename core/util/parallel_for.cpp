// Thread-based parallel loop with dynamic chunk scheduling.
#include "core/util/parallel_for.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/util/errors.h"

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace gc {

namespace {

#if defined(__linux__)
/// Holds the calling thread on one CPU of the process's set (the k-th, when there are more than
/// k) for its lifetime, then gives the thread its CPUs back. A loop's threads started together
/// were seen to share one CPU for their first 15 ms while the other stood idle (a new thread is
/// placed beside its parent, and the scheduler leaves a thread that just ran where it is), which
/// made a 10 ms bind take 15.
class OneCpu {
 public:
  OneCpu(const cpu_set_t& allowed, int k) {
    if (pthread_getaffinity_np(pthread_self(), sizeof saved_, &saved_) != 0) return;
    int seen = 0;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (!CPU_ISSET(cpu, &allowed) || seen++ != k) continue;
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      held_ = pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0;
      return;
    }
  }
  ~OneCpu() {
    if (held_) pthread_setaffinity_np(pthread_self(), sizeof saved_, &saved_);
  }
  OneCpu(const OneCpu&) = delete;
  OneCpu& operator=(const OneCpu&) = delete;

 private:
  cpu_set_t saved_{};
  bool held_ = false;
};
#endif

}  // namespace

int hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

int resolveThreads(int requested) { return requested > 0 ? requested : hardwareThreads(); }

void parallelFor(std::size_t count, std::size_t chunk, int threads,
                 const std::function<void(std::size_t, std::size_t)>& body,
                 const std::function<void(double)>& progress, const std::atomic<bool>* cancel) {
  if (count == 0) return;
  chunk = std::max<std::size_t>(1, chunk);
  const std::size_t numChunks = (count + chunk - 1) / chunk;
  const int n = static_cast<int>(std::min<std::size_t>(std::max(1, threads), numChunks));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards error, done and progress calls
  std::exception_ptr error;
  std::size_t done = 0;
#if defined(__linux__)
  // Each of the loop's threads on a CPU of its own, when there are enough of them.
  cpu_set_t allowed;
  const bool spread = n > 1 && sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) >= n;
#endif
  auto worker = [&](int k) {
#if defined(__linux__)
    std::optional<OneCpu> held;
    if (spread) held.emplace(allowed, k);
#else
    (void)k;
#endif
    for (;;) {
      if (stop.load(std::memory_order_relaxed)) return;
      if (cancel && cancel->load(std::memory_order_relaxed)) return;
      const std::size_t c = next.fetch_add(1);
      if (c >= numChunks) return;
      const std::size_t begin = c * chunk, end = std::min(count, begin + chunk);
      try {
        body(begin, end);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
      if (progress) {
        std::lock_guard<std::mutex> lock(mutex);
        done += end - begin;
        progress(static_cast<double>(done) / static_cast<double>(count));
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (cancel && cancel->load() && next.load() < numChunks) throw Cancelled();
}

}  // namespace gc
