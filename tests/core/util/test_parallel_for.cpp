// Tests of the parallel loop: every index once, exceptions, cancellation, and its threads on CPUs
// of their own.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/util/errors.h"
#include "core/util/parallel_for.h"

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

using namespace gc;

TEST_CASE("parallelFor visits every index once, on up to the threads asked for", "[parallel]") {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> visits(1000);
    std::mutex mutex;
    std::set<std::thread::id> ids;
    parallelFor(visits.size(), 7, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) ++visits[i];
      std::lock_guard<std::mutex> lock(mutex);
      ids.insert(std::this_thread::get_id());
    });
    for (const auto& v : visits) REQUIRE(v.load() == 1);
    CHECK(ids.size() <= std::size_t(threads));
  }
}

TEST_CASE("parallelFor rethrows a body's exception and throws Cancelled when cancelled", "[parallel]") {
  CHECK_THROWS_AS(parallelFor(100, 1, 2, [](std::size_t begin, std::size_t) {
                    if (begin == 50) throw std::runtime_error("chunk 50");
                  }),
                  std::runtime_error);
  std::atomic<bool> cancel{true};
  CHECK_THROWS_AS(parallelFor(100, 1, 2, [](std::size_t, std::size_t) {}, {}, &cancel), Cancelled);
}

#if defined(__linux__)
TEST_CASE("parallelFor holds each of its threads on a CPU of its own, and gives them back", "[parallel]") {
  cpu_set_t allowed;
  REQUIRE(sched_getaffinity(0, sizeof allowed, &allowed) == 0);
  if (CPU_COUNT(&allowed) < 2) {
    WARN("one CPU: nothing to spread over");
    return;
  }
  std::mutex mutex;
  std::vector<std::pair<std::thread::id, int>> seen;  // (thread, CPU) of each chunk
  std::atomic<int> unheld{0};                         // chunks run by a thread allowed more than one CPU
  parallelFor(64, 1, 2, [&](std::size_t, std::size_t) {
    cpu_set_t mine;
    if (pthread_getaffinity_np(pthread_self(), sizeof mine, &mine) != 0 || CPU_COUNT(&mine) != 1) ++unheld;
    const int cpu = sched_getcpu();
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // both threads take chunks
    std::lock_guard<std::mutex> lock(mutex);
    seen.push_back({std::this_thread::get_id(), cpu});
  });
  std::set<std::thread::id> threads;
  std::set<int> cpus;
  for (const auto& [id, cpu] : seen) {
    threads.insert(id);
    cpus.insert(cpu);
  }
  REQUIRE(threads.size() == 2);
  CHECK(unheld.load() == 0);
  CHECK(cpus.size() == 2);  // the two threads on different CPUs
  cpu_set_t after;
  REQUIRE(pthread_getaffinity_np(pthread_self(), sizeof after, &after) == 0);
  CHECK(CPU_EQUAL(&after, &allowed));  // the caller has all its CPUs again
}
#endif
