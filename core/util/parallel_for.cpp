// Thread-based parallel loop with dynamic chunk scheduling.
#include "core/util/parallel_for.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/util/errors.h"

namespace gc {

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
  auto worker = [&]() {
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
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (cancel && cancel->load() && next.load() < numChunks) throw Cancelled();
}

}  // namespace gc
