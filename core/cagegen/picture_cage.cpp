// The picture cage: shape mask, grown region, traced loops, simplification, world coordinates,
// and the report's figures (distances from the cage to the shape's pixel squares).
#include "core/cagegen/picture_cage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/cagegen/enclosing_simplification.h"
#include "core/cagegen/pixel_region.h"
#include "core/geometry/cage_validation.h"
#include "core/util/errors.h"

namespace gc {

namespace {

/// Distances from points to the union of a shape's pixel squares (world frame), through buckets
/// of the shape's boundary pixels searched in growing rings.
class ShapeDistance {
 public:
  explicit ShapeDistance(const PictureShape& shape) {
    bw_ = std::max(1, (shape.width + kBucket - 1) / kBucket);
    bh_ = std::max(1, (shape.height + kBucket - 1) / kBucket);
    buckets_.resize(std::size_t(bw_) * bh_);
    const auto in = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < shape.width && y < shape.height && shape.at(x, y);
    };
    for (int y = 0; y < shape.height; ++y)
      for (int x = 0; x < shape.width; ++x) {
        if (!in(x, y) || (in(x - 1, y) && in(x + 1, y) && in(x, y - 1) && in(x, y + 1))) continue;
        const glm::ivec2 lowerLeft(x, shape.height - 1 - y);
        buckets_[std::size_t(lowerLeft.y / kBucket) * bw_ + lowerLeft.x / kBucket].push_back(
            lowerLeft);
      }
  }

  double operator()(const glm::dvec2& p) const {
    const double fx = std::floor(p.x / kBucket), fy = std::floor(p.y / kBucket);
    const double limit = 1e6;
    const int cx = int(std::clamp(fx, -limit, limit)), cy = int(std::clamp(fy, -limit, limit));
    // Rings nearer than the grid are empty.
    const int k0 = std::max({0, -cx, cx - (bw_ - 1), -cy, cy - (bh_ - 1)});
    const int kMax = k0 + std::max(bw_, bh_);
    double best = std::numeric_limits<double>::infinity();
    for (int k = k0; k <= kMax; ++k) {
      const auto visit = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= bw_ || y >= bh_) return;
        for (const glm::ivec2& s : buckets_[std::size_t(y) * bw_ + x]) {
          const double dx = std::max({0.0, s.x - p.x, p.x - (s.x + 1)});
          const double dy = std::max({0.0, s.y - p.y, p.y - (s.y + 1)});
          best = std::min(best, dx * dx + dy * dy);
        }
      };
      for (int y = std::max(0, cy - k); y <= std::min(bh_ - 1, cy + k); ++y) {
        if (std::abs(y - cy) == k) {
          for (int x = std::max(0, cx - k); x <= std::min(bw_ - 1, cx + k); ++x) visit(x, y);
        } else {
          visit(cx - k, y);
          visit(cx + k, y);
        }
      }
      // Buckets of ring k + 1 and beyond are at least k buckets away.
      if (best <= double(k) * kBucket * double(k) * kBucket) break;
    }
    return std::sqrt(best);
  }

 private:
  static constexpr int kBucket = 16;
  int bw_ = 1, bh_ = 1;
  std::vector<std::vector<glm::ivec2>> buckets_;
};

double signedArea(const std::vector<glm::dvec2>& loop) {
  double twice = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) twice += (loop[k].x * loop[(k + 1) % loop.size()].y -
                                                          loop[(k + 1) % loop.size()].x * loop[k].y);
  return 0.5 * twice;
}

std::string emptyShapeMessage(const PictureShape& shape, const PictureShapeOptions& options,
                              bool all) {
  if (shape.fromAlpha)
    return std::string("picture cage: ") +
           (all ? "every pixel of the picture is shape (alpha at least "
                : "the picture has no shape: no pixel has alpha at least ") +
           std::to_string(options.alphaThreshold) +
           (all ? "), so there is no outline to put a cage around" : "");
  char colour[64];
  std::snprintf(colour, sizeof colour, "(%d, %d, %d)", shape.borderColour[0], shape.borderColour[1],
                shape.borderColour[2]);
  return std::string("picture cage: ") +
         (all ? "every pixel of the picture differs from its border colour "
              : "the picture has no shape: no pixel differs from its border colour ") +
         colour + " by more than " + std::to_string(options.colourTolerance) +
         (all ? ", so there is no outline to put a cage around" : "");
}

}  // namespace

Cage2 generatePictureCage(const Image& picture, const PictureCageOptions& options,
                          PictureCageReport* report) {
  const auto start = std::chrono::steady_clock::now();
  if (options.vertices < 3 || options.vertices > 100000)
    throw InvalidInput("picture cage: the vertex count must be 3..100000, got " +
                       std::to_string(options.vertices));
  if (!(options.margin >= 1.0 && options.margin <= 1000.0))
    throw InvalidInput("picture cage: the margin must be 1..1000 pixels, got " +
                       std::to_string(options.margin));
  const PictureShape shape = pictureShape(picture, options.shape);
  if (shape.pixelCount == 0) throw InvalidInput(emptyShapeMessage(shape, options.shape, false));
  if (shape.pixelCount == shape.mask.size())
    throw InvalidInput(emptyShapeMessage(shape, options.shape, true));

  PixelRegion region = grownShape(shape, options.margin);
  resolveCornerContacts(region);
  const std::size_t minHole =
      std::max<std::size_t>(4, std::size_t(std::ceil(options.margin * options.margin)));
  fillSmallHoles(region, minHole);
  const EnclosingSimplification simple =
      simplifyEnclosing(regionBoundaryLoops(region), region, std::size_t(options.vertices));

  // Outer loops first, each kind by decreasing area; grid to world coordinates.
  std::vector<std::size_t> order(simple.loops.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> areas(simple.loops.size());
  for (std::size_t l = 0; l < areas.size(); ++l) areas[l] = signedArea(simple.loops[l]);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (simple.isHole[a] != simple.isHole[b]) return !simple.isHole[a];
    return std::abs(areas[a]) > std::abs(areas[b]);
  });
  const glm::dvec2 shift(region.pad, region.pad);
  std::vector<glm::dvec2> vertices;
  std::vector<std::vector<int>> loops;
  PictureCageReport r;
  for (std::size_t l : order) {
    std::vector<int> loop;
    for (const glm::dvec2& p : simple.loops[l]) {
      loop.push_back(int(vertices.size()));
      vertices.push_back(p - shift);
    }
    r.loopVertices.push_back(int(loop.size()));
    (simple.isHole[l] ? r.holeLoops : r.outerLoops) += 1;
    loops.push_back(std::move(loop));
  }
  Cage2 cage = cageFromLoops(vertices, loops);
  std::vector<std::string> warnings;
  validateCage(cage, "picture cage", warnings);
  if (!warnings.empty())
    throw std::logic_error("picture cage: a generated loop has the wrong orientation: " +
                           warnings.front());

  if (report != nullptr) {
    r.shapeFromAlpha = shape.fromAlpha;
    r.borderColour = shape.borderColour;
    r.shapePixels = shape.pixelCount;
    const ShapeTopology topology = shapeTopology(shape);
    r.shapeComponents = topology.components;
    r.shapeHoles = topology.holes;
    r.vertices = cage.vertices.size();
    r.requestedVertices = options.vertices;
    r.budgetMet = r.vertices <= std::size_t(options.vertices);
    const ShapeDistance distance(shape);
    double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    std::size_t samples = 0;
    for (const auto& face : cage.faces) {
      const glm::dvec2 a = cage.vertices[std::size_t(face[0])], b = cage.vertices[std::size_t(face[1])];
      const int n = std::max(1, int(std::ceil(glm::length(b - a) / 0.5)));
      for (int k = 0; k < n; ++k) {
        const double d = distance(a + (b - a) * (double(k) / n));
        sum += d;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
        ++samples;
      }
    }
    r.minDistance = lo;
    r.maxDistance = hi;
    r.meanDistance = samples > 0 ? sum / double(samples) : 0.0;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    *report = std::move(r);
  }
  return cage;
}

std::string describePictureCageReport(const PictureCageReport& r) {
  char line[512];
  std::string text;
  if (r.shapeFromAlpha)
    std::snprintf(line, sizeof line, "shape: %zu pixels (from alpha), %d component%s, %d hole%s\n",
                  r.shapePixels, r.shapeComponents, r.shapeComponents == 1 ? "" : "s",
                  r.shapeHoles, r.shapeHoles == 1 ? "" : "s");
  else
    std::snprintf(line, sizeof line,
                  "shape: %zu pixels (colour away from the border's (%d, %d, %d)), %d component%s, "
                  "%d hole%s\n",
                  r.shapePixels, r.borderColour[0], r.borderColour[1], r.borderColour[2],
                  r.shapeComponents, r.shapeComponents == 1 ? "" : "s", r.shapeHoles,
                  r.shapeHoles == 1 ? "" : "s");
  text += line;
  std::string perLoop;
  for (std::size_t l = 0; l < r.loopVertices.size(); ++l)
    perLoop += (l ? " " : "") + std::to_string(r.loopVertices[l]);
  std::snprintf(line, sizeof line,
                "cage: %zu vertices (%d asked%s), %d outer loop%s, %d hole loop%s; vertices per "
                "loop: ",
                r.vertices, r.requestedVertices, r.budgetMet ? "" : "; the shape needs more",
                r.outerLoops, r.outerLoops == 1 ? "" : "s", r.holeLoops,
                r.holeLoops == 1 ? "" : "s");
  text += line + perLoop + "\n";
  std::snprintf(line, sizeof line,
                "distance from the cage to the shape: min %.2f, max %.2f, mean %.2f pixels\n",
                r.minDistance, r.maxDistance, r.meanDistance);
  text += line;
  std::snprintf(line, sizeof line, "time: %.3f s\n", r.seconds);
  text += line;
  return text;
}

}  // namespace gc
