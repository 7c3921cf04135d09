// Scratch for the kernels' vectorised batches, kept by each thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gc {

/// At least `doubles` doubles, 64-byte aligned, from a buffer the calling thread keeps (contents
/// unspecified, valid until the thread's next call): a batch of points allocates and clears
/// nothing. Not for nested use.
inline double* threadLaneBuffer(std::size_t doubles) {
  thread_local std::vector<double> storage;
  if (storage.size() < doubles + 8) storage.resize(doubles + 8);
  const std::uintptr_t raw = reinterpret_cast<std::uintptr_t>(storage.data());
  return reinterpret_cast<double*>((raw + 63) & ~std::uintptr_t(63));
}

}  // namespace gc
