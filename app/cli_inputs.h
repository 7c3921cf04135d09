// Command-line helpers shared by the commands: model points, exit-face lists, warnings.
#pragma once

#include <string>
#include <vector>

#include "core/cage_deformer.h"
#include "core/cage_loading.h"

namespace gc {

/// The points of a model: a mesh (.obj, .gltf, .glb) or else a points file of dimension 3.
std::vector<glm::dvec3> loadModelPoints(const std::string& path);

/// x and y of each point.
std::vector<glm::dvec2> toPlanar(const std::vector<glm::dvec3>& points);

/// "3,7" -> {3, 7}; "" -> {}. Throws InvalidInput for anything but comma-separated integers >= 0.
std::vector<int> parseExitFaces(const std::string& list);

/// Prints each warning to stderr as "greencage: warning: ...".
void printWarnings(const std::vector<std::string>& warnings);

/// Warns about points on the cage (valid input, principal value) and, for Green without exit
/// faces, about exterior points (the plain formula sends them to 0 at rest).
template <int D>
void reportBindWarnings(const CageDeformer<D>& deformer, const MethodOptions& options);

}  // namespace gc
