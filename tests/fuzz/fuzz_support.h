// Shared helpers of the fuzz targets: the entry point's signature, checks that abort, and readers
// run so that only GreenCage's own errors (gc::Error) may escape.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/util/errors.h"

/// The libFuzzer entry point every target defines (also called by replay_main.cpp).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

/// Aborts (a crash the fuzzer reports) when `cond` is false, naming the check and its place.
#define FUZZ_CHECK(cond)                                                                 \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                      \
    }                                                                                    \
  } while (false)

namespace gc::fuzz {

/// The input as text (the readers take bytes as they are, NUL and binary bytes included).
inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs a reader on fuzz input: a gc::Error (bad input, as documented) is the expected way to
/// refuse it and ends the run quietly; any other exception escapes and crashes the target (a bug).
/// Returns true when the reader accepted the input.
template <typename F>
bool acceptsInput(F&& read) {
  try {
    read();
    return true;
  } catch (const gc::Error& e) {
    // GREENCAGE_FUZZ_VERBOSE=1 shows why an input was refused (to check what a seed reaches).
    static const bool verbose = std::getenv("GREENCAGE_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "refused: %s\n", e.what());
    return false;
  }
}

/// True when every one of the `count` values is finite.
inline bool allFinite(const double* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

}  // namespace gc::fuzz
