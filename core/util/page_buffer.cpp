// Large allocations as huge-page mappings, kept in a cache for the next matrices of their size.
#include "core/util/page_buffer.h"

#include <cstdint>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gc {
namespace {

/// From this size on, allocations are mapped and cached.
constexpr std::size_t kMappedBytes = std::size_t(2) << 20;
constexpr std::size_t kHugePage = std::size_t(2) << 20;

/// A cached block can serve a request down to this fraction of its size.
constexpr double kSmallestFit = 0.5;

struct Block {
  void* p;
  std::size_t bytes;  // as requested (what releasePages is told)
};

/// Blocks given back, oldest first.
struct PageCache {
  std::mutex mutex;
  std::deque<Block> blocks;
  std::size_t bytes = 0;
};

PageCache& cache() {
  static PageCache* c = new PageCache;  // never destroyed: buffers may outlive static destructors
  return *c;
}

#if defined(__linux__)
/// The mapping behind a block: whole huge pages from a huge-page boundary (transparent huge pages
/// are only used for aligned ranges), so the block may start past the mapping's start.
struct Mapping {
  void* base;
  std::size_t length;
};

std::size_t rounded(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

void* mapAligned(std::size_t bytes) {
  const std::size_t length = rounded(bytes) + kHugePage;
  void* base = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(base);
  const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
  // Trim the unaligned head and the tail past the rounded size.
  if (aligned > start) munmap(base, aligned - start);
  const std::uintptr_t end = start + length, used = aligned + rounded(bytes);
  if (end > used) munmap(reinterpret_cast<void*>(used), end - used);
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, rounded(bytes), MADV_HUGEPAGE);  // advice only: without it the mapping still works
  return p;
}

void unmap(const Block& b) { munmap(b.p, rounded(b.bytes)); }
#endif

}  // namespace

void* allocatePages(std::size_t bytes) {
#if defined(__linux__)
  if (bytes >= kMappedBytes) {
    PageCache& c = cache();
    {
      std::lock_guard<std::mutex> lock(c.mutex);
      // The smallest cached block that holds the request (and is not much larger than it).
      auto best = c.blocks.end();
      for (auto it = c.blocks.begin(); it != c.blocks.end(); ++it)
        if (rounded(it->bytes) >= bytes && double(bytes) >= kSmallestFit * double(it->bytes) &&
            (best == c.blocks.end() || it->bytes < best->bytes))
          best = it;
      if (best != c.blocks.end()) {
        const Block b = *best;
        c.bytes -= b.bytes;
        c.blocks.erase(best);
        // The caller will give back `bytes`: the block's pages past rounded(bytes) go now.
        if (rounded(b.bytes) > rounded(bytes))
          munmap(static_cast<char*>(b.p) + rounded(bytes), rounded(b.bytes) - rounded(bytes));
        return b.p;
      }
    }
    return mapAligned(bytes);
  }
#endif
  void* p = std::malloc(bytes ? bytes : 1);
  if (!p) throw std::bad_alloc();
  return p;
}

void releasePages(void* p, std::size_t bytes) {
  if (!p) return;
#if defined(__linux__)
  if (bytes >= kMappedBytes) {
    PageCache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    c.blocks.push_back({p, bytes});
    c.bytes += bytes;
    while (c.bytes > kPageCacheBytes && !c.blocks.empty()) {
      unmap(c.blocks.front());
      c.bytes -= c.blocks.front().bytes;
      c.blocks.pop_front();
    }
    return;
  }
#endif
  std::free(p);
}

std::size_t cachedPageBytes() {
  PageCache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.bytes;
}

void dropPageCache() {
  PageCache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
#if defined(__linux__)
  for (const Block& b : c.blocks) unmap(b);
#endif
  c.blocks.clear();
  c.bytes = 0;
}

}  // namespace gc
