// Fuzz target: OBJ text through parseObj, then what the tools do with a model (triangulation,
// normals, lossless rewrite read back, the cage in it).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/cage_io.h"
#include "core/io/obj_io.h"
#include "fuzz_support.h"

using namespace gc;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ObjModel model;
  if (!fuzz::acceptsInput(
          [&] { model = parseObj(std::string(fuzz::asText(data, size)), "fuzz.obj"); }))
    return 0;
  FUZZ_CHECK(!model.positions.empty());
  for (const glm::dvec3& p : model.positions) FUZZ_CHECK(fuzz::allFinite(&p.x, 3));
  for (int v : model.cornerV) FUZZ_CHECK(v >= 0 && std::size_t(v) < model.positions.size());
  for (int v : model.lineV) FUZZ_CHECK(v >= 0 && std::size_t(v) < model.positions.size());

  std::vector<int> vertexLines, faceLines;
  findObjLines(model, &vertexLines, &faceLines);
  FUZZ_CHECK(vertexLines.size() == model.positions.size());
  FUZZ_CHECK(faceLines.size() == model.numFaces());
  std::vector<int> faceOfTriangle;
  const std::vector<std::array<int, 3>> triangles = triangulateObjFaces(model, &faceOfTriangle);
  FUZZ_CHECK(triangles.size() == model.numTriangles());
  FUZZ_CHECK(faceOfTriangle.size() == triangles.size());

  // The rewrite keeps every byte but the numbers and reads back with the same positions.
  const std::string rewritten = encodeObj(model, model.positions);
  ObjModel again;
  FUZZ_CHECK(fuzz::acceptsInput([&] { again = parseObj(rewritten, "rewritten.obj"); }));
  FUZZ_CHECK(again.positions == model.positions);
  FUZZ_CHECK(again.cornerV == model.cornerV);

  // The cage in the model (2D loops or 3D triangles); refusing it is fine, crashing is not.
  fuzz::acceptsInput([&] {
    const CageFile cage = cageFromObj(model);
    for (const auto& t : cage.triangles)
      for (int v : t) FUZZ_CHECK(v >= 0 && std::size_t(v) < cage.vertices.size());
    for (const auto& loop : cage.loops)
      for (int v : loop) FUZZ_CHECK(v >= 0 && std::size_t(v) < cage.vertices.size());
  });
  return 0;
}
