// Loading a validated cage (2D or 3D) from a file, and a deformed cage that matches it.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// A validated cage of either dimension, as read from `source`.
struct LoadedCage {
  int dim = 3;
  std::string source;
  Cage2 cage2;               ///< when dim == 2
  Cage3 cage3;               ///< when dim == 3
  std::vector<int> flipped;  ///< faces re-oriented by validation (applied to deformed cages too)

  std::size_t numVertices() const { return dim == 2 ? cage2.numVertices() : cage3.numVertices(); }
  std::size_t numFaces() const { return dim == 2 ? cage2.numFaces() : cage3.numFaces(); }
};

/// Reads and validates a cage file (.cage2, OBJ 2D or 3D, glTF); warnings (re-orientation, file
/// remarks) are appended. Throws InvalidInput / IoError with file, line and problem.
LoadedCage loadCage(const std::string& path, std::vector<std::string>& warnings);

/// Reads a deformed pose of `rest`: same dimension, vertex count and faces (the rest cage's
/// re-orientation is applied to it too); it is not validated on its own (a deformed cage may fold).
LoadedCage loadDeformedCage(const LoadedCage& rest, const std::string& path);

}  // namespace gc
