// Tests of memory sizes and the refusal of jobs that exceed the budget.
#include <catch2/catch.hpp>
#include <string>

#include "core/util/errors.h"
#include "core/util/memory_budget.h"

using namespace gc;

TEST_CASE("memory sizes parse with binary units", "[memory_budget]") {
  CHECK(parseMemorySize("4096") == 4096);
  CHECK(parseMemorySize("512M") == 512.0 * 1024 * 1024);
  CHECK(parseMemorySize("8G") == 8.0 * 1024 * 1024 * 1024);
  CHECK(parseMemorySize("8g") == 8.0 * 1024 * 1024 * 1024);
  CHECK(parseMemorySize("1.5GiB") == 1.5 * 1024 * 1024 * 1024);
  CHECK(parseMemorySize("64KB") == 64.0 * 1024);
  CHECK(parseMemorySize("2T") == 2.0 * 1024 * 1024 * 1024 * 1024);
  for (const std::string bad : {"", "G", "-1G", "0", "8X", "8 G", "1e400", "nan", "8GG"}) {
    INFO(bad);
    CHECK_THROWS_AS(parseMemorySize(bad), InvalidInput);
  }
  CHECK_THROWS_WITH(parseMemorySize("lots"), Catch::StartsWith("--max-memory: 'lots'"));
}

TEST_CASE("byte counts print in binary units", "[memory_budget]") {
  CHECK(formatBytes(800) == "800 bytes");
  CHECK(formatBytes(1536) == "1.5 KiB");
  CHECK(formatBytes(9.2 * 1024 * 1024 * 1024) == "9.2 GiB");
  CHECK(formatBytes(512.0 * 1024 * 1024) == "512 MiB");
}

TEST_CASE("the system reports the memory available", "[memory_budget]") {
  CHECK(availableMemoryBytes() > 1024.0 * 1024);
}

TEST_CASE("a job over the budget is refused with its sizes named", "[memory_budget]") {
  MemoryEstimate estimate;
  estimate.add("coordinates", 3.0 * 1024 * 1024 * 1024);
  estimate.add("input points", 24.0 * 1024 * 1024);
  estimate.add("nothing", 0);
  CHECK(estimate.total() == 3.0 * 1024 * 1024 * 1024 + 24.0 * 1024 * 1024);
  CHECK(estimate.describe() == "3.0 GiB coordinates, 24 MiB input points");
  CHECK_NOTHROW(checkMemory(estimate, "4G", "deform"));
  CHECK_THROWS_AS(checkMemory(estimate, "2G", "deform"), InvalidInput);
  CHECK_THROWS_WITH(checkMemory(estimate, "2G", "deform"),
                    "deform needs about 3.0 GiB of memory (3.0 GiB coordinates, 24 MiB input "
                    "points) but --max-memory allows 2.0 GiB");
  MemoryEstimate huge;
  huge.add("coordinates", 1e18);
  CHECK_THROWS_WITH(checkMemory(huge, "", "coords"), Catch::Contains("is available (MemAvailable"));
}
