// Pixel regions: the shape on a padded grid, grown by exact Euclidean distances (separable:
// columns, then intervals along rows), corner contacts, holes (pieces found by runs) and boundary
// tracing.
#include "core/cagegen/pixel_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gc {

namespace {

/// The connected pieces of the cells equal to `value`, found by runs: each row's maximal runs of
/// such cells, joined to the overlapping runs of the row below (with 8-connectivity also to those
/// touching diagonally) by union-find.
struct Pieces {
  struct Run {
    int row, x0, x1;  ///< cells x0 .. x1 - 1 of the row
  };
  std::vector<Run> runs;
  std::vector<int> piece;         ///< per run: its piece
  std::vector<std::size_t> size;  ///< per piece: cells
  std::vector<char> reachesEdge;  ///< per piece: holds a cell of the grid's outermost ring
};

Pieces labelPieces(const std::vector<std::uint8_t>& cells, int w, int h, std::uint8_t value,
                   bool eightConnected) {
  Pieces pieces;
  std::vector<std::size_t> rowStart(std::size_t(h) + 1, 0);
  for (int r = 0; r < h; ++r) {
    rowStart[std::size_t(r)] = pieces.runs.size();
    const std::uint8_t* row = &cells[std::size_t(r) * w];
    for (int x = 0; x < w;) {
      if (row[x] != value) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < w && row[x] == value) ++x;
      pieces.runs.push_back({r, x0, x});
    }
  }
  rowStart[std::size_t(h)] = pieces.runs.size();
  std::vector<int> parent(pieces.runs.size());
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = int(k);
  const auto find = [&](int k) {
    while (parent[std::size_t(k)] != k)
      k = parent[std::size_t(k)] = parent[std::size_t(parent[std::size_t(k)])];
    return k;
  };
  const int reach = eightConnected ? 1 : 0;
  for (int r = 1; r < h; ++r) {
    std::size_t a = rowStart[std::size_t(r) - 1], b = rowStart[std::size_t(r)];
    const std::size_t aEnd = rowStart[std::size_t(r)], bEnd = rowStart[std::size_t(r) + 1];
    while (a < aEnd && b < bEnd) {
      const Pieces::Run &ra = pieces.runs[a], &rb = pieces.runs[b];
      if (ra.x0 < rb.x1 + reach && rb.x0 < ra.x1 + reach) {
        const int pa = find(int(a)), pb = find(int(b));
        if (pa != pb) parent[std::size_t(std::max(pa, pb))] = std::min(pa, pb);
      }
      if (ra.x1 < rb.x1)
        ++a;
      else
        ++b;
    }
  }
  pieces.piece.resize(pieces.runs.size());
  std::vector<int> id(pieces.runs.size(), -1);
  for (std::size_t k = 0; k < pieces.runs.size(); ++k) {
    const int root = find(int(k));
    if (id[std::size_t(root)] < 0) {
      id[std::size_t(root)] = int(pieces.size.size());
      pieces.size.push_back(0);
      pieces.reachesEdge.push_back(0);
    }
    const int p = id[std::size_t(root)];
    pieces.piece[k] = p;
    const Pieces::Run& run = pieces.runs[k];
    pieces.size[std::size_t(p)] += std::size_t(run.x1 - run.x0);
    if (run.row == 0 || run.row == h - 1 || run.x0 == 0 || run.x1 == w)
      pieces.reachesEdge[std::size_t(p)] = 1;
  }
  return pieces;
}

/// Sets exactly the cells whose centre lies within sqrt(reach2) of an inside cell's centre: per
/// column the distance d to the nearest inside cell (clamped to `cap`, cap^2 > reach2: farther
/// ones cannot reach), then per row the union of the intervals [i - t, i + t] that each column
/// i reaches, t the largest integer with t^2 + d^2 <= reach2 (Euclidean distances exactly).
void growByDistance(PixelRegion& region, double reach2, int cap) {
  const int w = region.width, h = region.height;
  std::vector<std::int32_t> d(region.cells.size());
  std::vector<std::int32_t> last(std::size_t(w), -(cap + 1));
  for (int r = 0; r < h; ++r) {
    const std::uint8_t* row = &region.cells[std::size_t(r) * w];
    std::int32_t* out = &d[std::size_t(r) * w];
    for (int i = 0; i < w; ++i) {
      if (row[i]) last[std::size_t(i)] = r;
      out[i] = std::min(cap, r - last[std::size_t(i)]);
    }
  }
  std::fill(last.begin(), last.end(), h + cap + 1);
  for (int r = h - 1; r >= 0; --r) {
    const std::uint8_t* row = &region.cells[std::size_t(r) * w];
    std::int32_t* out = &d[std::size_t(r) * w];
    for (int i = 0; i < w; ++i) {
      if (row[i]) last[std::size_t(i)] = r;
      out[i] = std::min(out[i], std::min(cap, last[std::size_t(i)] - r));
    }
  }
  // halfWidth[k]: the largest t with t^2 + k^2 <= reach2, -1 when k^2 > reach2.
  std::vector<int> halfWidth(std::size_t(cap) + 1, -1);
  for (int k = 0; k <= cap; ++k) {
    const double room = reach2 - double(k) * k;
    if (room < 0.0) continue;
    int t = int(std::sqrt(room));
    while (double(t + 1) * (t + 1) <= room) ++t;
    while (t > 0 && double(t) * t > room) --t;
    halfWidth[std::size_t(k)] = t;
  }
  std::vector<int> change(std::size_t(w) + 1);
  for (int r = 0; r < h; ++r) {
    const std::int32_t* dist = &d[std::size_t(r) * w];
    std::fill(change.begin(), change.end(), 0);
    for (int i = 0; i < w; ++i) {
      const int t = halfWidth[std::size_t(dist[i])];
      if (t < 0) continue;
      ++change[std::size_t(std::max(0, i - t))];
      --change[std::size_t(std::min(w, i + t + 1))];
    }
    std::uint8_t* row = &region.cells[std::size_t(r) * w];
    int covering = 0;
    for (int i = 0; i < w; ++i) {
      covering += change[std::size_t(i)];
      row[i] = covering > 0 ? 1 : 0;
    }
  }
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
  growByDistance(region, (margin + 0.5) * (margin + 0.5), int(std::ceil(margin + 0.5)) + 1);
  return region;
}

std::size_t resolveCornerContacts(PixelRegion& region) {
  std::size_t added = 0;
  std::vector<int> work;  // lower-left cells of 2x2 blocks to look at again
  const auto fix = [&](int i, int r) {
    int fi = 0, fr = 0;
    if (!cornerContact(region, i, r, fi, fr)) return;
    region.cells[std::size_t(fr) * region.width + fi] = 1;
    ++added;
    for (int dr = -1; dr <= 0; ++dr)
      for (int di = -1; di <= 0; ++di) {
        const int bi = fi + di, br = fr + dr;
        if (bi >= 0 && br >= 0 && bi + 1 < region.width && br + 1 < region.height)
          work.push_back(br * region.width + bi);
      }
  };
  for (int r = 0; r + 1 < region.height; ++r) {
    const std::uint8_t* lo = &region.cells[std::size_t(r) * region.width];
    const std::uint8_t* hi = lo + region.width;
    for (int i = 0; i + 1 < region.width; ++i) {
      // Only blocks with exactly two cells inside, on a diagonal, need a look.
      if ((lo[i] ^ hi[i + 1]) | (lo[i + 1] ^ hi[i]) || lo[i] == lo[i + 1]) continue;
      fix(i, r);
      while (!work.empty()) {
        const int c = work.back();
        work.pop_back();
        fix(c % region.width, c / region.width);
      }
    }
  }
  return added;
}

PixelRegion shapeHoleCells(const PictureShape& shape, int pad) {
  PixelRegion holes = shapeRegion(shape, pad);
  const Pieces background = labelPieces(holes.cells, holes.width, holes.height, 0, false);
  std::fill(holes.cells.begin(), holes.cells.end(), std::uint8_t{0});
  for (std::size_t k = 0; k < background.runs.size(); ++k)
    if (!background.reachesEdge[std::size_t(background.piece[k])]) {
      const Pieces::Run& run = background.runs[k];
      std::fill_n(&holes.cells[std::size_t(run.row) * holes.width + run.x0], run.x1 - run.x0,
                  std::uint8_t{1});
    }
  return holes;
}

int fillHoles(PixelRegion& region, std::size_t minPixels, const PixelRegion* holesOnly) {
  const Pieces outside = labelPieces(region.cells, region.width, region.height, 0, false);
  std::vector<char> meetsHole(outside.size.size(), holesOnly == nullptr ? 1 : 0);
  if (holesOnly != nullptr)
    for (std::size_t k = 0; k < outside.runs.size(); ++k) {
      const Pieces::Run& run = outside.runs[k];
      const std::uint8_t* row = &holesOnly->cells[std::size_t(run.row) * region.width];
      if (std::find(row + run.x0, row + run.x1, std::uint8_t{1}) != row + run.x1)
        meetsHole[std::size_t(outside.piece[k])] = 1;
    }
  int filled = 0;
  std::vector<char> fill(outside.size.size(), 0);
  for (std::size_t p = 0; p < outside.size.size(); ++p)
    if (!outside.reachesEdge[p] && (outside.size[p] < minPixels || !meetsHole[p])) {
      fill[p] = 1;
      ++filled;
    }
  for (std::size_t k = 0; k < outside.runs.size(); ++k)
    if (fill[std::size_t(outside.piece[k])]) {
      const Pieces::Run& run = outside.runs[k];
      std::fill_n(&region.cells[std::size_t(run.row) * region.width + run.x0], run.x1 - run.x0,
                  std::uint8_t{1});
    }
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
  t.components = int(labelPieces(shape.mask, shape.width, shape.height, 1, true).size.size());
  const Pieces background = labelPieces(shape.mask, shape.width, shape.height, 0, false);
  for (char edge : background.reachesEdge) t.holes += edge ? 0 : 1;
  return t;
}

}  // namespace gc
