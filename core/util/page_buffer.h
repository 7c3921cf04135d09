// Large arrays of plain values whose pages are kept for reuse: the coordinate matrices.
#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

namespace gc {

/// `bytes` bytes of unspecified content. Small requests come from malloc. Large ones (2 MiB and
/// more) are anonymous mappings with transparent huge pages asked for, taken from a process-wide
/// cache of earlier ones when one fits: a page touched for the first time costs a fault that, on a
/// virtual machine, can take longer than binding the values written into it (about 2 ms per MiB
/// was measured), and each bind replaces matrices of the same size as the last.
/// Throws std::bad_alloc.
void* allocatePages(std::size_t bytes);
/// Returns what allocatePages(bytes) gave (nullptr: nothing): large blocks go to the cache
/// (kept up to kPageCacheBytes in all, the oldest unmapped first), small ones to free().
void releasePages(void* p, std::size_t bytes);
/// Bytes held by the cache now (counted as available by the memory checks).
std::size_t cachedPageBytes();
/// Unmaps every cached block.
void dropPageCache();

/// The most the cache keeps: 2 GiB.
constexpr std::size_t kPageCacheBytes = std::size_t(2) << 30;

/// n values of T, unspecified until written (every bind writes every value); copyable and
/// movable like a std::vector of fixed size.
template <typename T>
class PageBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "PageBuffer holds plain values");

 public:
  PageBuffer() = default;
  explicit PageBuffer(std::size_t n)
      : data_(n ? static_cast<T*>(allocatePages(n * sizeof(T))) : nullptr), size_(n) {}
  PageBuffer(const PageBuffer& other) : PageBuffer(other.size_) {
    if (size_) std::memcpy(data_, other.data_, size_ * sizeof(T));
  }
  PageBuffer(PageBuffer&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}
  PageBuffer& operator=(PageBuffer other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    return *this;
  }
  ~PageBuffer() { releasePages(data_, size_ * sizeof(T)); }

  std::size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace gc
