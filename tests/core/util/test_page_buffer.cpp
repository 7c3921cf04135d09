// Page buffers: large blocks come back from the cache for the next matrices of their size.
#include <catch2/catch.hpp>

#include <cstdint>

#include "core/util/page_buffer.h"

namespace gc {
namespace {

constexpr std::size_t kLarge = std::size_t(3) << 20;  // bytes: mapped and cached

TEST_CASE("page buffer: a released large block serves the next request of its size", "[pages]") {
  dropPageCache();
  const float* first = nullptr;
  {
    PageBuffer<float> a(kLarge / sizeof(float));
    first = a.data();
    a[0] = 1.0f;
    a[a.size() - 1] = 2.0f;  // the whole range is writable
    CHECK(reinterpret_cast<std::uintptr_t>(first) % (std::size_t(2) << 20) == 0);  // huge-page aligned
    CHECK(cachedPageBytes() == 0);
  }
  CHECK(cachedPageBytes() == kLarge);
  {
    PageBuffer<float> b(kLarge / sizeof(float) - 100);  // a little smaller still fits
    CHECK(b.data() == first);
    CHECK(cachedPageBytes() == 0);
    b[b.size() - 1] = 3.0f;
    PageBuffer<float> c(kLarge / sizeof(float));  // the cache is empty: a new block
    CHECK(c.data() != first);
  }
  CHECK(cachedPageBytes() == 2 * kLarge - 100 * sizeof(float));
  {
    // Far smaller requests do not take a large block (it would hold its pages for nothing).
    PageBuffer<double> small(kLarge / 16);
    CHECK(cachedPageBytes() == 2 * kLarge - 100 * sizeof(float));
  }
  dropPageCache();
  CHECK(cachedPageBytes() == 0);
}

TEST_CASE("page buffer: copies, moves and small buffers", "[pages]") {
  PageBuffer<double> a(kLarge / sizeof(double));
  for (std::size_t i = 0; i < a.size(); i += 4096) a[i] = double(i);
  const PageBuffer<double> copy = a;
  REQUIRE(copy.size() == a.size());
  CHECK(copy.data() != a.data());
  for (std::size_t i = 0; i < a.size(); i += 4096) CHECK(copy[i] == double(i));
  PageBuffer<double> moved = std::move(a);
  CHECK(a.size() == 0);
  CHECK(a.data() == nullptr);
  CHECK(moved[4096] == 4096.0);
  PageBuffer<int> small(10);
  for (int i = 0; i < 10; ++i) small[std::size_t(i)] = i;
  PageBuffer<int> smallCopy = small;
  CHECK(smallCopy[9] == 9);
  PageBuffer<int> none(0);
  CHECK(none.data() == nullptr);
}

}  // namespace
}  // namespace gc
