// Cage types: 2D polygon loops and 3D closed triangle meshes, with their face geometry.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace gc {

/// A cage in D dimensions (D = 2 or 3).
/// D = 2: faces are directed edges (a, b); outer loops counter-clockwise, holes clockwise, so the
///        outward normal of edge a->b is (b - a) rotated by -90 degrees: (dy, -dx) / |b - a|.
/// D = 3: faces are triangles (a, b, c), counter-clockwise seen from outside; outward normal is
///        normalize(cross(b - a, c - a)).
template <int D>
struct Cage {
  using Vec = glm::vec<D, double, glm::defaultp>;
  using Face = std::array<int, D>;
  std::vector<Vec> vertices;
  std::vector<Face> faces;

  std::size_t numVertices() const { return vertices.size(); }
  std::size_t numFaces() const { return faces.size(); }
};

using Cage2 = Cage<2>;
using Cage3 = Cage<3>;

/// Non-normalised outward normal of face j: 2D (dy, -dx) (length = edge length); 3D cross product
/// (length = twice the area).
glm::dvec2 faceNormalScaled(const Cage2& cage, std::size_t j);
glm::dvec3 faceNormalScaled(const Cage3& cage, std::size_t j);

/// Unit outward normal of face j; the zero vector when the face is degenerate (zero length/area).
template <int D>
typename Cage<D>::Vec faceNormal(const Cage<D>& cage, std::size_t j);

/// Measure of face j: edge length in 2D, triangle area in 3D.
template <int D>
double faceMeasure(const Cage<D>& cage, std::size_t j);

/// Diagonal of the axis-aligned bounding box of the cage vertices (0 for an empty cage).
template <int D>
double cageDiameter(const Cage<D>& cage);

/// Centre of the axis-aligned bounding box of the cage vertices (the origin for an empty cage).
template <int D>
typename Cage<D>::Vec cageCenter(const Cage<D>& cage);

/// Relative tolerance under which a point counts as lying on the cage: 1e-12 of the diameter.
constexpr double kOnCageRelativeTolerance = 1e-12;

}  // namespace gc
