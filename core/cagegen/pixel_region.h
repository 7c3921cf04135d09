// Regions of whole pixels around a picture's shape: the shape grown by a margin (an exact
// Euclidean distance transform), small holes filled, corner contacts resolved, and the region's
// boundary as loops of pixel corners.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/cagegen/picture_shape.h"

namespace gc {

/// A set of unit cells on a grid that extends a picture by `pad` cells on every side, in the
/// picture's world frame shifted by `pad`: cell (i, r) is the square [i, i+1] x [r, r+1] (r up),
/// world point = grid point - (pad, pad); the picture's pixel (x, y) (row y from the top) is the
/// cell (x + pad, pad + pictureHeight - 1 - y).
struct PixelRegion {
  int width = 0;   ///< cells per row: picture width + 2 pad
  int height = 0;  ///< rows: picture height + 2 pad
  int pad = 0;
  std::vector<std::uint8_t> cells;  ///< width * height, cell (i, r) at r * width + i, 1 inside

  bool at(int i, int r) const { return cells[std::size_t(r) * width + i] != 0; }
  std::size_t count() const;
};

/// The shape's pixels as cells of a grid padded by `pad` (>= 0).
PixelRegion shapeRegion(const PictureShape& shape, int pad);

/// The cells whose centre lies within `margin` + 1/2 of the centre of a shape pixel (so every
/// neighbour of a shape pixel, diagonal ones included, for margin >= 1), on a grid padded by
/// floor(margin + 1/2) + 2 so that the region keeps an empty ring of cells around it.
/// `margin` in [1, 1000] (not checked here).
PixelRegion grownShape(const PictureShape& shape, double margin);

/// Makes the region well-composed: wherever two inside cells meet only at a corner (a 2x2 block
/// with its two other cells outside), the lower left of those outside cells joins the region,
/// until no such block is left. The region only grows. Returns the cells added.
std::size_t resolveCornerContacts(PixelRegion& region);

/// Fills the holes of the region (4-connected pieces of outside cells that do not reach the
/// grid's edge) of fewer than `minPixels` cells. Keeps a region well-composed. Returns the holes
/// filled.
int fillSmallHoles(PixelRegion& region, std::size_t minPixels);

/// The boundary of a well-composed region (resolveCornerContacts) as closed loops of grid
/// corners, each with the region on its left (outer boundaries counter-clockwise, holes
/// clockwise), a corner only where the boundary turns. Loops are simple and pairwise disjoint.
/// Throws std::logic_error when the region is not well-composed.
std::vector<std::vector<glm::ivec2>> regionBoundaryLoops(const PixelRegion& region);

/// The pieces of a shape: 8-connected components of shape pixels, and holes (4-connected pieces
/// of other pixels that do not reach the picture's edge).
struct ShapeTopology {
  int components = 0;
  int holes = 0;
};
ShapeTopology shapeTopology(const PictureShape& shape);

}  // namespace gc
