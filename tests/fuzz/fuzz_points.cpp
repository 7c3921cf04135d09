// Fuzz target: points text through parsePoints in 2D and 3D, and the points written back and read
// again.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/points_io.h"
#include "fuzz_support.h"

using namespace gc;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (int dim : {2, 3}) {
    std::vector<glm::dvec3> points;
    if (!fuzz::acceptsInput(
            [&] { points = parsePoints(fuzz::asText(data, size), "fuzz.txt", dim); }))
      continue;
    FUZZ_CHECK(!points.empty());
    for (const glm::dvec3& p : points)
      FUZZ_CHECK(fuzz::allFinite(&p.x, 3) && (dim == 3 || p.z == 0.0));
    std::ostringstream out;
    writePoints(out, points, dim);
    std::vector<glm::dvec3> again;
    FUZZ_CHECK(fuzz::acceptsInput([&] { again = parsePoints(out.str(), "again.txt", dim); }));
    FUZZ_CHECK(again == points);
  }
  return 0;
}
