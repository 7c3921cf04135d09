// Fuzz target: .cage2 text through parseCage2, the loops validated as a 2D cage, and a valid cage
// written back (.cage2 and OBJ) and read again.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/cage_io.h"
#include "core/geometry/cage_validation.h"
#include "core/io/obj_io.h"
#include "fuzz_support.h"

using namespace gc;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CageFile file;
  if (!fuzz::acceptsInput([&] { file = parseCage2(fuzz::asText(data, size), "fuzz.cage2"); }))
    return 0;
  FUZZ_CHECK(file.dim == 2);
  std::size_t numbered = 0;  // .cage2 numbers the vertices 0, 1, 2, ... loop after loop
  for (const std::vector<int>& loop : file.loops)
    for (int v : loop) FUZZ_CHECK(v == int(numbered++));
  FUZZ_CHECK(numbered == file.vertices.size());
  for (const glm::dvec3& v : file.vertices) FUZZ_CHECK(fuzz::allFinite(&v.x, 3) && v.z == 0.0);

  // Validation: accepts it (maybe re-orienting loops) or refuses it with InvalidInput.
  std::vector<glm::dvec2> vertices;
  for (const glm::dvec3& v : file.vertices) vertices.emplace_back(v.x, v.y);
  Cage2 cage = cageFromLoops(vertices, file.loops);
  std::vector<std::string> warnings;
  const bool valid = fuzz::acceptsInput([&] {
    const std::vector<int> flipped = validateCage(cage, "fuzz.cage2", warnings);
    for (int f : flipped) FUZZ_CHECK(f >= 0 && std::size_t(f) < cage.numFaces());
  });
  // (An invalid loop may end on its first vertex, which the format then drops: no round trip.)
  if (!valid) return 0;

  // Written back as .cage2 it reads as the same cage.
  const std::string cage2Text = encodeCage(file, true);
  CageFile again;
  FUZZ_CHECK(fuzz::acceptsInput([&] { again = parseCage2(cage2Text, "again.cage2"); }));
  FUZZ_CHECK(again.vertices == file.vertices);
  FUZZ_CHECK(again.loops == file.loops);

  // As OBJ polylines, too.
  std::string objText;
  FUZZ_CHECK(fuzz::acceptsInput([&] { objText = encodeCage(file, false); }));
  ObjModel model;
  FUZZ_CHECK(fuzz::acceptsInput([&] { model = parseObj(objText, "again.obj"); }));
  CageFile fromObj;
  FUZZ_CHECK(fuzz::acceptsInput([&] { fromObj = cageFromObj(model); }));
  FUZZ_CHECK(fromObj.dim == 2 && fromObj.vertices == file.vertices);
  FUZZ_CHECK(fromObj.loops.size() == file.loops.size());
  return 0;
}
