// A minimal parallel loop over chunks with dynamic scheduling, cancellation and progress.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace gc {

/// Number of hardware threads (at least 1).
int hardwareThreads();

/// Resolves a requested thread count: 0 or negative means all hardware threads.
int resolveThreads(int requested);

/// Calls body(begin, end) over [0, count) in chunks of `chunk`, on `threads` threads (the caller
/// included). Chunks are claimed dynamically; the result must not depend on which thread ran a
/// chunk. progress(fraction) is called (serialised, from any of the threads) after each chunk with
/// a non-decreasing fraction. When *cancel becomes true, no new chunk starts and Cancelled is
/// thrown after the running ones finish. An exception thrown by body stops the loop and is
/// rethrown on the calling thread.
void parallelFor(std::size_t count, std::size_t chunk, int threads,
                 const std::function<void(std::size_t, std::size_t)>& body,
                 const std::function<void(double)>& progress = {},
                 const std::atomic<bool>* cancel = nullptr);

}  // namespace gc
