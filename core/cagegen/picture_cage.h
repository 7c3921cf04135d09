// Cages generated around the shape in a picture: the shape grown by a margin, the boundary of
// those pixels traced and simplified to a vertex budget, in the picture's world coordinates.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/cagegen/picture_shape.h"
#include "core/geometry/cage.h"
#include "core/io/image.h"

namespace gc {

/// What generatePictureCage makes.
struct PictureCageOptions {
  int vertices = 24;          ///< about this many vertices over all loops, 3..100000
  double margin = 4.0;        ///< pixels, 1..1000: how far the cage keeps from the shape
  PictureShapeOptions shape;  ///< what the shape is (alpha threshold, colour tolerance)
};

/// The figures of a generated cage.
struct PictureCageReport {
  bool shapeFromAlpha = false;             ///< the shape came from alpha (else from colour)
  std::array<int, 3> borderColour{{0, 0, 0}};  ///< the background colour (colour shapes only)
  std::size_t shapePixels = 0;             ///< pixels in the shape
  int shapeComponents = 0;                 ///< 8-connected pieces of the shape
  int shapeHoles = 0;                      ///< holes in the shape (of any size)
  int outerLoops = 0;                      ///< counter-clockwise loops of the cage
  int holeLoops = 0;                       ///< clockwise loops (holes wider than twice the margin)
  std::vector<int> loopVertices;           ///< vertices of each loop, in the cage's loop order
  std::size_t vertices = 0;                ///< over all loops
  int requestedVertices = 0;               ///< PictureCageOptions::vertices
  /// Whether vertices <= requestedVertices; false when the shape needs more (3 per loop at least,
  /// or more where a loop cannot cut closer without touching the margin around the shape).
  bool budgetMet = true;
  /// Distances in pixels from the cage (its edges sampled every half pixel or closer) to the
  /// nearest shape pixel (its whole square): the least, the largest and the mean.
  double minDistance = 0.0;
  double maxDistance = 0.0;
  double meanDistance = 0.0;
  double seconds = 0.0;  ///< time taken, the report's own measurements included
};

/// A cage around the shape of `picture` (pictureShape(picture, options.shape)), in the world
/// coordinates scenes give a picture (x in [0, width], y in [0, height], y up, the first row at
/// the top), so that it can be a 2D scene's cage as it is. Outer loops counter-clockwise, holes
/// clockwise, every loop simple, no two loops touching.
/// - Every shape pixel (its whole unit square) is strictly inside (winding number 1), and the
///   cage keeps about `margin` pixels from it (never less than margin - 1).
/// - Separate shapes get separate outer loops unless they lie closer than twice the margin (one
///   loop then goes round them); a hole of the shape gets a hole loop when it is wider than
///   about twice the margin; no shape pixel is left out, a one-pixel speck included.
/// - At most `options.vertices` vertices when the shape allows (see PictureCageReport::budgetMet);
///   fewer where more would not bring the cage closer than half a pixel of area each.
/// InvalidInput for options out of range, a picture without pixels, an empty shape (no pixel
/// reaches the alpha threshold, or none differs from the border colour) or a picture that is all
/// shape.
Cage2 generatePictureCage(const Image& picture, const PictureCageOptions& options,
                          PictureCageReport* report = nullptr);

/// The report as a few lines of text ("shape: ...", "cage: ...", "distance: ...", "time: ...").
std::string describePictureCageReport(const PictureCageReport& report);

}  // namespace gc
