// Procedural cages, meshes and point sets: the generated benchmark cases, box cages, the twisted bar.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// A closed genus-0 triangle mesh on the ellipsoid with the given radii: north pole, `rings`
/// latitude rings of `segments` vertices, south pole; 2 + rings * segments vertices and
/// 2 * segments * rings faces, outward. rings = 9, segments = 12 gives the paper's Armadillo cage
/// size (110 / 216); rings = 2, segments = 7 the Raptor's (16 / 28).
Cage3 makeUvSphereCage(int rings, int segments, const glm::dvec3& radii);

/// The surface of the box [lo, hi] split into n[0] x n[1] x n[2] cells per axis, each boundary
/// square cut into two triangles; outward. Vertices are shared (a closed manifold).
Cage3 makeBoxCage(const glm::dvec3& lo, const glm::dvec3& hi, const std::array<int, 3>& n);

/// `count` points uniformly distributed inside the ellipsoid with the given radii (seeded).
std::vector<glm::dvec3> samplePointsInEllipsoid(std::size_t count, const glm::dvec3& radii,
                                                std::uint32_t seed);

/// A star polygon about the origin: 2 * spikes vertices, alternately at radius `outer` and
/// `inner`, counter-clockwise (concave for inner < outer cos(pi / spikes)).
Cage2 makeStarCage(int spikes, double inner, double outer);

/// `count` points uniformly distributed inside the 2D cage (winding number 1; seeded).
std::vector<glm::dvec2> samplePointsInCage(const Cage2& cage, std::size_t count, std::uint32_t seed);

/// Twists points about the x axis: a point at x is turned by angle(x) = turns * 2 pi *
/// (x - x0) / (x1 - x0), clamped to [x0, x1].
void twistAboutX(std::vector<glm::dvec3>& points, double x0, double x1, double turns);

}  // namespace gc
