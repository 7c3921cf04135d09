// Command-line helpers shared by the commands: model points, exit-face lists, warnings, memory
// and block options.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/deform/cage_deformer.h"
#include "core/io/cage_loading.h"

namespace gc {

/// The points of a model: a mesh (.obj, .gltf, .glb) or else a points file of dimension 3.
std::vector<glm::dvec3> loadModelPoints(const std::string& path);

/// x and y of each point.
std::vector<glm::dvec2> toPlanar(const std::vector<glm::dvec3>& points);

/// "3,7" -> {3, 7}; "" -> {}. Throws InvalidInput for anything but comma-separated integers >= 0.
std::vector<int> parseExitFaces(const std::string& list);

/// Prints each warning to stderr as "greencage: warning: ...".
void printWarnings(const std::vector<std::string>& warnings);

/// "SOURCE: faces 189 and 465 intersect (21 intersecting pairs): the cage intersects or touches
/// itself (...)" for a cage whose faces (3D) or edges (2D) cross or touch, "" for one whose do not:
/// the coordinates are still defined on it, so it is a warning, not a refusal.
template <int D>
std::string selfIntersectionWarning(const Cage<D>& cage, const std::string& source);

/// Appends selfIntersectionWarning of the loaded cage, if any, to `warnings`.
void addSelfIntersectionWarning(const LoadedCage& cage, const std::string& source,
                                std::vector<std::string>& warnings);

/// What a bind found worth a warning, summed over the blocks of a job.
struct BindWarningCounts {
  std::size_t onCage = 0;   ///< points on the cage
  std::size_t outside = 0;  ///< winding below 1/2, not on the cage (when warnsOutsideCage only)
  std::string outsideNote;  ///< the method's MethodInfo::outsideNote
};

/// Adds the points of `deformer`'s current binding (`points`, `count` of them) that lie on the
/// cage and, when the method misplaces them (warnsOutsideCage), outside it, to `counts`.
template <int D>
void countBindWarnings(const CageDeformer<D>& deformer, const MethodOptions& options,
                       const typename Cage<D>::Vec* points, std::size_t count,
                       BindWarningCounts& counts);

/// Warns about points on the cage (valid input, principal value) and, when the method misplaces
/// them, about exterior points (with the method's outsideNote).
void reportBindWarnings(const BindWarningCounts& counts);

/// The number of coefficients per point of `method` for the cage `rest` (green: nv + nf, mvc: nv).
template <int D>
std::size_t coefficientCount(const DeformationMethod<D>& method, const Cage<D>& rest);

/// Flushes standard output and throws IoError when anything written to it failed (call it before
/// committing files, so that a job whose printed report failed leaves no new file).
void checkStandardOutput();

/// The `--max-memory SIZE` option (into `value`).
void addMaxMemoryOption(CLI::App* cmd, std::string& value);

/// The `--mesh-size R` option (into `value`): harmonic coordinates' interior mesh size.
void addMeshSizeOption(CLI::App* cmd, std::optional<double>& value);

/// The hidden `--block-points N` option (points bound at a time by streaming commands; tests use
/// it to check that blocked results equal unblocked ones).
void addBlockPointsOption(CLI::App* cmd, std::size_t& value);

}  // namespace gc
