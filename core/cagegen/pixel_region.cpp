// Pixel regions: the shape on a padded grid, grown by an exact distance transform (Felzenszwalb
// and Huttenlocher's lower envelope of parabolas), corner contacts, holes and boundary tracing.
#include "core/cagegen/pixel_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gc {

namespace {

/// The connected pieces of the cells equal to `value`.
struct Pieces {
  std::vector<int> label;             ///< per cell: its piece, -1 for cells of the other value
  std::vector<std::size_t> size;      ///< per piece: cells
  std::vector<char> reachesEdge;      ///< per piece: holds a cell of the grid's outermost ring
};

Pieces labelPieces(const std::vector<std::uint8_t>& cells, int w, int h, std::uint8_t value,
                   bool eightConnected) {
  Pieces pieces;
  pieces.label.assign(cells.size(), -1);
  std::vector<int> stack;
  for (std::size_t start = 0; start < cells.size(); ++start) {
    if (cells[start] != value || pieces.label[start] >= 0) continue;
    const int id = int(pieces.size.size());
    std::size_t size = 0;
    bool edge = false;
    pieces.label[start] = id;
    stack.push_back(int(start));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++size;
      const int x = c % w, y = c / w;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) edge = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eightConnected && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t n = std::size_t(ny) * w + nx;
          if (cells[n] != value || pieces.label[n] >= 0) continue;
          pieces.label[n] = id;
          stack.push_back(int(n));
        }
    }
    pieces.size.push_back(size);
    pieces.reachesEdge.push_back(edge);
  }
  return pieces;
}

constexpr double kFar = 1e300;

/// Squared Euclidean distance from each cell's centre to the nearest inside cell's centre (kFar
/// when there is none): exact, two separable passes.
std::vector<double> squaredDistanceTransform(const PixelRegion& region) {
  const int w = region.width, h = region.height;
  std::vector<double> g(region.cells.size(), kFar);
  // Columns: distance to the nearest inside cell in the same column.
  for (int i = 0; i < w; ++i) {
    int last = -1;
    for (int r = 0; r < h; ++r) {
      if (region.at(i, r)) last = r;
      if (last >= 0) g[std::size_t(r) * w + i] = double(r - last);
    }
    last = -1;
    for (int r = h - 1; r >= 0; --r) {
      if (region.at(i, r)) last = r;
      double& d = g[std::size_t(r) * w + i];
      if (last >= 0) d = std::min(d, double(last - r));
      if (d < kFar) d *= d;
    }
  }
  // Rows: the lower envelope of the parabolas (x - q)^2 + g(q) over the row's finite sites.
  std::vector<double> out(g.size(), kFar);
  std::vector<int> v(std::size_t(w) + 1);
  std::vector<double> z(std::size_t(w) + 2);
  for (int r = 0; r < h; ++r) {
    const double* f = &g[std::size_t(r) * w];
    int k = -1;
    for (int q = 0; q < w; ++q) {
      if (f[q] >= kFar) continue;
      if (k < 0) {
        k = 0;
        v[0] = q;
        z[0] = -kFar;
        z[1] = kFar;
        continue;
      }
      // z[0] is below every intersection, so the loop stops at k = 0 at the latest.
      const auto meet = [&](int p) {
        return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      };
      double s = meet(v[std::size_t(k)]);
      while (s <= z[std::size_t(k)]) s = meet(v[std::size_t(--k)]);
      ++k;
      v[std::size_t(k)] = q;
      z[std::size_t(k)] = s;
      z[std::size_t(k) + 1] = kFar;
    }
    if (k < 0) continue;
    int j = 0;
    for (int q = 0; q < w; ++q) {
      while (z[std::size_t(j) + 1] < q) ++j;
      const int p = v[std::size_t(j)];
      out[std::size_t(r) * w + q] = double(q - p) * (q - p) + f[p];
    }
  }
  return out;
}

bool cornerContact(const PixelRegion& region, int i, int r, int& fillI, int& fillR) {
  const bool a = region.at(i, r), b = region.at(i + 1, r);
  const bool c = region.at(i, r + 1), d = region.at(i + 1, r + 1);
  if (a && d && !b && !c) {
    fillI = i + 1;
    fillR = r;
    return true;
  }
  if (b && c && !a && !d) {
    fillI = i;
    fillR = r;
    return true;
  }
  return false;
}

}  // namespace

std::size_t PixelRegion::count() const {
  return std::size_t(std::count(cells.begin(), cells.end(), std::uint8_t{1}));
}

PixelRegion shapeRegion(const PictureShape& shape, int pad) {
  PixelRegion region;
  region.pad = pad;
  region.width = shape.width + 2 * pad;
  region.height = shape.height + 2 * pad;
  region.cells.assign(std::size_t(region.width) * region.height, 0);
  for (int y = 0; y < shape.height; ++y) {
    const int r = pad + shape.height - 1 - y;
    for (int x = 0; x < shape.width; ++x)
      region.cells[std::size_t(r) * region.width + x + pad] = shape.at(x, y) ? 1 : 0;
  }
  return region;
}

PixelRegion grownShape(const PictureShape& shape, double margin) {
  const int pad = int(std::floor(margin + 0.5)) + 2;
  PixelRegion region = shapeRegion(shape, pad);
  const std::vector<double> d2 = squaredDistanceTransform(region);
  const double reach = (margin + 0.5) * (margin + 0.5);
  for (std::size_t c = 0; c < d2.size(); ++c) region.cells[c] = d2[c] <= reach ? 1 : 0;
  return region;
}

std::size_t resolveCornerContacts(PixelRegion& region) {
  std::vector<int> work;  // lower-left cells of 2x2 blocks to look at
  for (int r = 0; r + 1 < region.height; ++r)
    for (int i = 0; i + 1 < region.width; ++i) work.push_back(r * region.width + i);
  std::size_t added = 0;
  while (!work.empty()) {
    const int c = work.back();
    work.pop_back();
    int fi = 0, fr = 0;
    if (!cornerContact(region, c % region.width, c / region.width, fi, fr)) continue;
    region.cells[std::size_t(fr) * region.width + fi] = 1;
    ++added;
    for (int dr = -1; dr <= 0; ++dr)
      for (int di = -1; di <= 0; ++di) {
        const int i = fi + di, r = fr + dr;
        if (i >= 0 && r >= 0 && i + 1 < region.width && r + 1 < region.height)
          work.push_back(r * region.width + i);
      }
  }
  return added;
}

int fillSmallHoles(PixelRegion& region, std::size_t minPixels) {
  const Pieces outside = labelPieces(region.cells, region.width, region.height, 0, false);
  int filled = 0;
  std::vector<char> fill(outside.size.size(), 0);
  for (std::size_t p = 0; p < outside.size.size(); ++p)
    if (!outside.reachesEdge[p] && outside.size[p] < minPixels) {
      fill[p] = 1;
      ++filled;
    }
  if (filled == 0) return 0;
  for (std::size_t c = 0; c < region.cells.size(); ++c)
    if (outside.label[c] >= 0 && fill[std::size_t(outside.label[c])]) region.cells[c] = 1;
  return filled;
}

std::vector<std::vector<glm::ivec2>> regionBoundaryLoops(const PixelRegion& region) {
  const int w = region.width, h = region.height, cw = w + 1;
  // Each boundary corner's outgoing unit edge: 0 +x, 1 +y, 2 -x, 3 -y; -1 none.
  std::vector<std::int8_t> out(std::size_t(cw) * (h + 1), -1);
  const auto inside = [&](int i, int r) {
    return i >= 0 && r >= 0 && i < w && r < h && region.at(i, r);
  };
  const auto set = [&](int x, int y, std::int8_t d) {
    std::int8_t& o = out[std::size_t(y) * cw + x];
    if (o >= 0)
      throw std::logic_error("regionBoundaryLoops: the region is not well-composed at corner (" +
                             std::to_string(x) + ", " + std::to_string(y) + ")");
    o = d;
  };
  for (int r = 0; r < h; ++r)
    for (int i = 0; i < w; ++i) {
      if (!region.at(i, r)) continue;
      if (!inside(i, r - 1)) set(i, r, 0);
      if (!inside(i + 1, r)) set(i + 1, r, 1);
      if (!inside(i, r + 1)) set(i + 1, r + 1, 2);
      if (!inside(i - 1, r)) set(i, r + 1, 3);
    }
  static const int stepX[4] = {1, 0, -1, 0}, stepY[4] = {0, 1, 0, -1};
  std::vector<std::vector<glm::ivec2>> loops;
  std::vector<glm::ivec2> corners;
  std::vector<std::int8_t> dirs;
  for (std::size_t start = 0; start < out.size(); ++start) {
    if (out[start] < 0) continue;
    corners.clear();
    dirs.clear();
    int x = int(start % std::size_t(cw)), y = int(start / std::size_t(cw));
    for (;;) {
      std::int8_t& o = out[std::size_t(y) * cw + x];
      if (o < 0) break;  // back at the start
      corners.push_back({x, y});
      dirs.push_back(o);
      const int d = o;
      o = -1;
      x += stepX[d];
      y += stepY[d];
    }
    if (x != int(start % std::size_t(cw)) || y != int(start / std::size_t(cw)))
      throw std::logic_error("regionBoundaryLoops: a boundary does not close");
    std::vector<glm::ivec2> loop;
    for (std::size_t k = 0; k < corners.size(); ++k)
      if (dirs[k] != dirs[(k + corners.size() - 1) % corners.size()]) loop.push_back(corners[k]);
    loops.push_back(std::move(loop));
  }
  return loops;
}

ShapeTopology shapeTopology(const PictureShape& shape) {
  ShapeTopology t;
  t.components =
      int(labelPieces(shape.mask, shape.width, shape.height, 1, true).size.size());
  const Pieces background = labelPieces(shape.mask, shape.width, shape.height, 0, false);
  for (char edge : background.reachesEdge) t.holes += edge ? 0 : 1;
  return t;
}

}  // namespace gc
