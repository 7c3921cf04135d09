// Cage files to validated cages.
#include "core/io/cage_loading.h"

#include "core/io/cage_io.h"
#include "core/geometry/cage_validation.h"
#include "core/util/errors.h"

namespace gc {
namespace {

LoadedCage fromFile(const CageFile& file) {
  LoadedCage out;
  out.dim = file.dim;
  out.source = file.name;
  if (file.dim == 2) {
    std::vector<glm::dvec2> v2;
    v2.reserve(file.vertices.size());
    for (const auto& v : file.vertices) v2.emplace_back(v.x, v.y);
    out.cage2 = cageFromLoops(v2, file.loops);
  } else {
    out.cage3.vertices = file.vertices;
    out.cage3.faces = file.triangles;
  }
  return out;
}

}  // namespace

LoadedCage loadCage(const std::string& path, std::vector<std::string>& warnings) {
  const CageFile file = readCageFile(path);
  warnings.insert(warnings.end(), file.warnings.begin(), file.warnings.end());
  LoadedCage cage = fromFile(file);
  cage.flipped = cage.dim == 2 ? validateCage(cage.cage2, path, warnings)
                               : validateCage(cage.cage3, path, warnings);
  return cage;
}

LoadedCage loadDeformedCage(const LoadedCage& rest, const std::string& path) {
  LoadedCage cage = fromFile(readCageFile(path));
  if (cage.dim != rest.dim)
    throw InvalidInput(path + ": the deformed cage is " + std::to_string(cage.dim) +
                       "D but the rest cage " + rest.source + " is " + std::to_string(rest.dim) + "D");
  cage.flipped = rest.flipped;
  if (cage.dim == 2) {
    flipFaces(cage.cage2, rest.flipped);
    checkDeformedCage(rest.cage2, cage.cage2, path);
  } else {
    flipFaces(cage.cage3, rest.flipped);
    checkDeformedCage(rest.cage3, cage.cage3, path);
  }
  return cage;
}

}  // namespace gc
