// Automatic 3D cages: a closed, manifold, outward-oriented, self-intersection-free triangle cage
// that strictly encloses any mesh (closed or open, several parts, inward-facing pieces), with
// about a requested number of vertices, following the shape (limbs get their own parts).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/cagegen/cage_fit.h"
#include "core/geometry/cage.h"

namespace gc {

/// The default and the range of MeshCageOptions::vertices.
constexpr int kDefaultCageVertices = 150;
constexpr int kMinCageVertices = 8;
constexpr int kMaxCageVertices = 5000;

/// How a cage is made: CGAL's alpha wrap simplified under checks (following the shape), or a
/// subdivided box around the model (the bounding box grown by the offset, cells about cubic).
enum class MeshCageMethod { Wrap, Box };

/// "wrap" or "box" (InvalidInput naming both otherwise).
MeshCageMethod meshCageMethodNamed(const std::string& name);

struct MeshCageOptions {
  MeshCageMethod method = MeshCageMethod::Wrap;
  /// About how many vertices the cage gets (kMinCageVertices..kMaxCageVertices). A model whose
  /// shape cannot be enclosed with so few keeps more (MeshCageReport says how many).
  int vertices = kDefaultCageVertices;
  /// The distance the cage keeps from the model, in model units; 0 chooses it from the model's
  /// bounding-box diagonal (kDefaultRelativeOffset of it, raised when the budget needs it).
  double offset = 0.0;
  /// Set from another thread to stop; generateMeshCage then throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// Called with the phase ("wrapping", "simplifying", "checking") and its fraction done.
  std::function<void(const std::string& phase, double fraction)> progress;
};

/// The default offset relative to the model's bounding-box diagonal.
constexpr double kDefaultRelativeOffset = 0.01;

struct MeshCageReport {
  double seconds = 0.0;            ///< the whole generation, checks included
  double wrapSeconds = 0.0;        ///< alpha wrapping (all attempts)
  double simplifySeconds = 0.0;    ///< edge collapses (all attempts)
  double checkSeconds = 0.0;       ///< the fit and self-intersection checks of the result
  double alpha = 0.0;              ///< the wrap's alpha (model units) of the chosen attempt
  double offset = 0.0;             ///< the wrap's offset (model units) of the chosen attempt
  double diagonal = 0.0;           ///< the model's bounding-box diagonal
  int attempts = 0;                ///< wraps tried (a coarser wrap when the budget was not met)
  std::size_t wrapVertices = 0;    ///< vertices of the chosen attempt's wrap before simplification
  std::size_t vertices = 0;
  std::size_t faces = 0;
  int genus = 0;                   ///< summed over the cage's components
  int components = 0;
  std::size_t modelComponents = 0;
  std::size_t selfIntersections = 0;  ///< intersecting face pairs of the cage (0 by construction)
  CageFit fit;
};

/// The one-line summary of a report ("152 vertices, 300 faces, genus 0, encloses: min winding
/// 1.000, 0 edge crossings; distance max 2.1% mean 1.3% of the diagonal; 0 self-intersections;
/// 1.42 s").
std::string describeMeshCageReport(const MeshCageReport& report);

/// A cage around the model given by its points and triangles (triangle indices into points).
/// Throws InvalidInput for no triangles, non-finite or out-of-range input, a model of zero size or
/// an option out of range; Cancelled when options.cancel is set.
Cage3 generateMeshCage(const std::vector<glm::dvec3>& points,
                       const std::vector<std::array<int, 3>>& triangles,
                       const MeshCageOptions& options, MeshCageReport* report = nullptr);

}  // namespace gc
