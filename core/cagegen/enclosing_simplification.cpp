// Greedy simplification of enclosing loops: a priority queue of steps (vertex removal, edge
// collapse, hole drop), each checked with CGAL's filtered exact predicates against the kept cells
// (a per-row index of them) and the other loops (uniform buckets of vertices and of edges).
#include "core/cagegen/enclosing_simplification.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace gc {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

Point toPoint(const glm::dvec2& p) { return Point(p.x, p.y); }

CGAL::Orientation orient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return CGAL::orientation(toPoint(a), toPoint(b), toPoint(c));
}

/// b lies strictly between a and c on their common line (the three are collinear).
bool strictlyBetween(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return CGAL::collinear_are_strictly_ordered_along_line(toPoint(a), toPoint(b), toPoint(c));
}

double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

double triangleArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return 0.5 * std::abs(cross(b - a, c - a));
}

/// The cost of a step that adds the triangle whose apex `apex` leaves (or joins) the boundary
/// over its base (b0, b1): its area, or the squared height when larger, so that a long thin
/// spike costs what its reach does and not only its small area.
double addedCost(const glm::dvec2& b0, const glm::dvec2& apex, const glm::dvec2& b1) {
  const double area = triangleArea(b0, apex, b1);
  const double base = glm::length(b1 - b0);
  const double height = base > 0.0 ? 2.0 * area / base : glm::length(apex - b0);
  return std::max(area, height * height);
}

enum StepKind { kRemoveVertex = 0, kCollapseEdge = 1, kDropHole = 2 };

struct Step {
  double cost;
  int kind;
  int a;        ///< the vertex removed, the edge's first vertex, or the hole loop
  int b;        ///< the edge's second vertex (collapse)
  unsigned sa;  ///< stamps of a and b when the step was measured
  unsigned sb;
  bool operator>(const Step& o) const {
    if (cost != o.cost) return cost > o.cost;
    if (kind != o.kind) return kind > o.kind;
    return a > o.a;
  }
};

class Simplifier {
 public:
  Simplifier(const std::vector<std::vector<glm::ivec2>>& loops, const PixelRegion& keep,
             double freeArea)
      : keep_(keep), freeArea_(freeArea) {
    // Per row, the first kept cell at or right of each cell (width when none).
    const int w = keep.width;
    nextKeep_.assign(std::size_t(w + 1) * std::size_t(keep.height), w);
    for (int r = 0; r < keep.height; ++r) {
      int* row = &nextKeep_[std::size_t(r) * (w + 1)];
      for (int i = w - 1; i >= 0; --i) row[i] = keep.at(i, r) ? i : row[i + 1];
    }
    bw_ = std::max(1, int(std::ceil(keep.width / kBucket)));
    bh_ = std::max(1, int(std::ceil(keep.height / kBucket)));
    vertexBuckets_.resize(std::size_t(bw_) * bh_);
    edgeBuckets_.resize(std::size_t(bw_) * bh_);
    for (const auto& loop : loops) {
      if (loop.size() < 3)
        throw std::logic_error("simplifyEnclosing: a loop of fewer than 3 vertices");
      const int id = int(loopSize_.size());
      const int first = int(pos_.size());
      double twiceArea = 0.0;
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const glm::ivec2 p = loop[k], q = loop[(k + 1) % loop.size()];
        twiceArea += double(p.x) * q.y - double(q.x) * p.y;
        addVertex(glm::dvec2(p), id);
      }
      const int n = int(loop.size());
      for (int k = 0; k < n; ++k) {
        prev_[std::size_t(first + k)] = first + (k + n - 1) % n;
        next_[std::size_t(first + k)] = first + (k + 1) % n;
      }
      for (int k = 0; k < n; ++k) addEdge(first + k);
      loopSize_.push_back(n);
      loopStart_.push_back(first);
      loopHole_.push_back(twiceArea < 0.0);
      count_ += std::size_t(n);
    }
  }

  void run(std::size_t target) {
    evaluateAll();
    bool changedSincePass = false;
    for (;;) {
      if (heap_.empty()) {
        if (count_ <= target || !changedSincePass) break;
        evaluateAll();
        changedSincePass = false;
        continue;
      }
      const Step step = heap_.top();
      heap_.pop();
      if (!fresh(step)) continue;
      if (count_ <= target && step.cost > freeArea_) break;
      if (!apply(step)) continue;
      changedSincePass = true;
    }
  }

  EnclosingSimplification result() const {
    EnclosingSimplification out;
    for (std::size_t l = 0; l < loopSize_.size(); ++l) {
      if (loopSize_[l] == 0) {
        ++out.holesDropped;
        continue;
      }
      std::vector<glm::dvec2> loop;
      int v = loopStart_[l];
      do {
        loop.push_back(pos_[std::size_t(v)]);
        v = next_[std::size_t(v)];
      } while (v != loopStart_[l]);
      out.vertices += loop.size();
      out.loops.push_back(std::move(loop));
      out.isHole.push_back(loopHole_[l]);
    }
    return out;
  }

 private:
  static constexpr double kBucket = 8.0;

  // ---- vertices, edges and their buckets -------------------------------------------------------

  int addVertex(const glm::dvec2& p, int loop) {
    const int id = int(pos_.size());
    pos_.push_back(p);
    prev_.push_back(-1);
    next_.push_back(-1);
    loop_.push_back(loop);
    alive_.push_back(1);
    stamp_.push_back(0);
    mark_.push_back(0);
    vertexBuckets_[bucketOf(p)].push_back(id);
    return id;
  }

  int bucketX(double x) const {
    return int(std::clamp(std::floor(x / kBucket), 0.0, double(bw_ - 1)));
  }
  int bucketY(double y) const {
    return int(std::clamp(std::floor(y / kBucket), 0.0, double(bh_ - 1)));
  }
  std::size_t bucketOf(const glm::dvec2& p) const {
    return std::size_t(bucketY(p.y)) * bw_ + bucketX(p.x);
  }

  /// Calls f(bucket) for every bucket the closed segment (a, b) may touch (a cover with a little
  /// to spare; points beyond the grid belong to its outermost buckets).
  template <class F>
  void forEachBucketOnSegment(const glm::dvec2& a, const glm::dvec2& b, F&& f) const {
    const double minX = std::min(a.x, b.x), maxX = std::max(a.x, b.x);
    const int c0 = bucketX(minX), c1 = bucketX(maxX);
    for (int cx = c0; cx <= c1; ++cx) {
      const double xl = cx == c0 ? minX : cx * kBucket;
      const double xh = cx == c1 ? maxX : (cx + 1) * kBucket;
      double yl, yh;
      if (a.x == b.x) {
        yl = std::min(a.y, b.y);
        yh = std::max(a.y, b.y);
      } else {
        const double slope = (b.y - a.y) / (b.x - a.x);
        const double y0 = a.y + (xl - a.x) * slope, y1 = a.y + (xh - a.x) * slope;
        yl = std::min(y0, y1) - 1e-3;
        yh = std::max(y0, y1) + 1e-3;
      }
      for (int cy = bucketY(yl), cy1 = bucketY(yh); cy <= cy1; ++cy)
        if (f(std::size_t(cy) * bw_ + cx)) return;
    }
  }

  /// Registers the edge from v to its next vertex.
  void addEdge(int v) {
    const int w = next_[std::size_t(v)];
    forEachBucketOnSegment(pos_[std::size_t(v)], pos_[std::size_t(w)], [&](std::size_t cell) {
      edgeBuckets_[cell].push_back({v, w});
      return false;
    });
  }

  // ---- exact checks ------------------------------------------------------------------------------

  /// No live vertex other than the `exclude` ones lies in the closed triangle (a, b, c) of
  /// orientation o (not collinear).
  bool triangleIsEmpty(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                       CGAL::Orientation o, const std::array<int, 3>& exclude) const {
    const CGAL::Orientation outside = o == CGAL::LEFT_TURN ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN;
    const int x0 = bucketX(std::min({a.x, b.x, c.x})), x1 = bucketX(std::max({a.x, b.x, c.x}));
    const int y0 = bucketY(std::min({a.y, b.y, c.y})), y1 = bucketY(std::max({a.y, b.y, c.y}));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        for (int v : vertexBuckets_[std::size_t(cy) * bw_ + cx]) {
          if (!alive_[std::size_t(v)] || v == exclude[0] || v == exclude[1] || v == exclude[2])
            continue;
          const glm::dvec2& q = pos_[std::size_t(v)];
          if (orient(a, b, q) != outside && orient(b, c, q) != outside &&
              orient(c, a, q) != outside)
            return false;
        }
    return true;
  }

  /// Whether the open triangle (a, b, c), counter-clockwise, meets the interior of kept cell
  /// (i, r): they are apart when the cell's box or one of the triangle's edge lines separates them.
  static bool openTriangleMeetsCell(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                                    int i, int r) {
    if (std::max({a.x, b.x, c.x}) <= i || std::min({a.x, b.x, c.x}) >= i + 1 ||
        std::max({a.y, b.y, c.y}) <= r || std::min({a.y, b.y, c.y}) >= r + 1)
      return false;
    const glm::dvec2 corners[4] = {{i, r}, {i + 1, r}, {i + 1, r + 1}, {i, r + 1}};
    const glm::dvec2* t[3] = {&a, &b, &c};
    for (int e = 0; e < 3; ++e) {
      bool allOutside = true;
      for (const auto& q : corners)
        if (orient(*t[e], *t[(e + 1) % 3], q) == CGAL::LEFT_TURN) {
          allOutside = false;
          break;
        }
      if (allOutside) return false;
    }
    return true;
  }

  /// No kept cell meets the open counter-clockwise triangle (a, b, c): row by row, the cells in a
  /// generous range around the triangle's span in that row are found through nextKeep_ and
  /// tested exactly.
  bool keepFree(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) const {
    const int w = keep_.width;
    const double yMin = std::min({a.y, b.y, c.y}), yMax = std::max({a.y, b.y, c.y});
    const int r0 = int(std::max(0.0, std::floor(yMin)));
    const int r1 = int(std::min(double(keep_.height - 1), std::ceil(yMax) - 1.0));
    const glm::dvec2* t[3] = {&a, &b, &c};
    for (int r = r0; r <= r1; ++r) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2& p = *t[k];
        const glm::dvec2& q = *t[(k + 1) % 3];
        if (p.y >= r && p.y <= r + 1) {
          lo = std::min(lo, p.x);
          hi = std::max(hi, p.x);
        }
        if (p.y == q.y) continue;
        for (int line = r; line <= r + 1; ++line)
          if ((line - p.y) * (line - q.y) <= 0.0) {
            const double x = p.x + (line - p.y) * (q.x - p.x) / (q.y - p.y);
            lo = std::min(lo, x);
            hi = std::max(hi, x);
          }
      }
      if (!(lo <= hi)) continue;
      const int i0 = int(std::max(0.0, std::floor(lo) - 1.0));
      const int i1 = int(std::min(double(w - 1), std::floor(hi) + 1.0));
      const int* row = &nextKeep_[std::size_t(r) * (w + 1)];
      for (int i = row[i0]; i <= i1; i = row[i + 1])
        if (openTriangleMeetsCell(a, b, c, i, r)) return false;
    }
    return true;
  }

  /// The new edge (s, t) meets no live edge except at an end they share (s or t when its id is
  /// given, -1 for a point that is not a vertex yet), ignoring the edges starting at `removed`.
  bool segmentIsFree(const glm::dvec2& s, const glm::dvec2& t, int si, int ti,
                     const std::array<int, 3>& removed) {
    ++query_;
    bool free = true;
    const Segment st(toPoint(s), toPoint(t));
    forEachBucketOnSegment(s, t, [&](std::size_t cell) {
      for (const auto& [v, w] : edgeBuckets_[cell]) {
        if (!alive_[std::size_t(v)] || next_[std::size_t(v)] != w) continue;
        if (mark_[std::size_t(v)] == query_) continue;
        mark_[std::size_t(v)] = query_;
        if (v == removed[0] || v == removed[1] || v == removed[2]) continue;
        const glm::dvec2& P = pos_[std::size_t(v)];
        const glm::dvec2& Q = pos_[std::size_t(w)];
        const bool sharesS = si >= 0 && (v == si || w == si);
        const bool sharesT = ti >= 0 && (v == ti || w == ti);
        if (sharesS && sharesT) {
          free = false;
        } else if (sharesS || sharesT) {
          // One common end C: they overlap when the other ends lie on the same ray from C.
          const glm::dvec2& C = sharesS ? s : t;
          const glm::dvec2& X = (v == (sharesS ? si : ti)) ? Q : P;
          const glm::dvec2& Y = sharesS ? t : s;
          if (orient(X, C, Y) == CGAL::COLLINEAR && !strictlyBetween(X, C, Y)) free = false;
        } else if (CGAL::do_intersect(Segment(toPoint(P), toPoint(Q)), st)) {
          free = false;
        }
        if (!free) return true;
      }
      return false;
    });
    return free;
  }

  // ---- steps -------------------------------------------------------------------------------------

  bool removable(int v, double& cost) const {
    if (loopSize_[std::size_t(loop_[std::size_t(v)])] <= 3) return false;
    const int u = prev_[std::size_t(v)], w = next_[std::size_t(v)];
    const glm::dvec2 &U = pos_[std::size_t(u)], &V = pos_[std::size_t(v)], &W = pos_[std::size_t(w)];
    const CGAL::Orientation o = orient(U, V, W);
    if (o == CGAL::COLLINEAR) {
      cost = 0.0;
      return strictlyBetween(U, V, W);
    }
    if (!triangleIsEmpty(U, V, W, o, {u, v, w})) return false;
    if (o == CGAL::LEFT_TURN) {
      // The triangle leaves the region.
      if (!keepFree(U, V, W)) return false;
      cost = -triangleArea(U, V, W);
    } else {
      cost = addedCost(U, V, W);
    }
    return true;
  }

  /// The step a (pa) -> b (nb) => pa -> p -> nb, with p where the lines (pa, a) and (b, nb) meet
  /// beyond a and before b, outside the edge (a, b); on a 1/64 pixel grid, moved outwards when
  /// rounding left it inside either line.
  bool collapsible(int a, glm::dvec2& p, double& cost) {
    if (loopSize_[std::size_t(loop_[std::size_t(a)])] < 4) return false;
    const int b = next_[std::size_t(a)], pa = prev_[std::size_t(a)], nb = next_[std::size_t(b)];
    const glm::dvec2 A = pos_[std::size_t(a)], B = pos_[std::size_t(b)];
    const glm::dvec2 PA = pos_[std::size_t(pa)], NB = pos_[std::size_t(nb)];
    const glm::dvec2 d1 = A - PA, d2 = NB - B;
    const double den = cross(d1, d2);
    if (!(std::abs(den) > 0.0)) return false;
    const double t = cross(B - A, d2) / den, s = cross(d1, B - A) / den;
    if (!(t > 0.0 && s > 0.0)) return false;
    p = A + t * d1;
    // Far beyond the grid a point is no use and its coordinates lose their 1/64.
    const double reach = 2.0 * (keep_.width + keep_.height);
    if (!(std::abs(p.x) < reach && std::abs(p.y) < reach)) return false;
    // pa -> a -> p and p -> b -> nb must turn right (or run straight through a, b).
    const auto sliverOk = [&](const glm::dvec2& q) {
      const CGAL::Orientation oa = orient(PA, A, q), ob = orient(q, B, NB);
      return orient(A, B, q) == CGAL::RIGHT_TURN &&
             (oa == CGAL::RIGHT_TURN || (oa == CGAL::COLLINEAR && strictlyBetween(PA, A, q))) &&
             (ob == CGAL::RIGHT_TURN || (ob == CGAL::COLLINEAR && strictlyBetween(q, B, NB)));
    };
    // p on a grid of 1/64 pixel (exact in binary; an integer when the lines meet at one), moved
    // outwards along the bisector of the lines' normals until it lies outside both.
    const glm::dvec2 n1 = glm::dvec2(d1.y, -d1.x) / glm::length(d1);
    const glm::dvec2 n2 = glm::dvec2(d2.y, -d2.x) / glm::length(d2);
    const glm::dvec2 out = glm::normalize(n1 + n2);
    bool found = false;
    for (double step = 0.0; step <= 1.0 && !found; step = step == 0.0 ? 1.0 / 64 : 2.0 * step) {
      const glm::dvec2 q = glm::round((p + step * out) * 64.0) / 64.0;
      if (sliverOk(q)) {
        p = q;
        found = true;
      }
    }
    if (!found) return false;
    // The result pa -> p -> nb must not fold back on itself.
    const CGAL::Orientation turn = orient(PA, p, NB);
    if (turn == CGAL::COLLINEAR && !strictlyBetween(PA, p, NB)) return false;
    // What joins the region: the fan from p over pa -> a -> b -> nb.
    if (!triangleIsEmpty(A, p, B, orient(A, p, B), {a, b, -1})) return false;
    const CGAL::Orientation oa = orient(PA, A, p), ob = orient(p, B, NB);
    if (oa != CGAL::COLLINEAR && !triangleIsEmpty(PA, A, p, oa, {pa, a, -1})) return false;
    if (ob != CGAL::COLLINEAR && !triangleIsEmpty(p, B, NB, ob, {a, b, nb})) return false;
    if (!segmentIsFree(PA, p, pa, -1, {pa, a, b})) return false;
    if (!segmentIsFree(p, NB, -1, nb, {pa, a, b})) return false;
    cost = addedCost(A, p, B) + triangleArea(PA, A, p) + triangleArea(p, B, NB);
    return true;
  }

  bool holeDroppable(int loop, double& cost) const {
    if (!loopHole_[std::size_t(loop)] || loopSize_[std::size_t(loop)] != 3) return false;
    const int a = loopStart_[std::size_t(loop)], b = next_[std::size_t(a)], c = next_[std::size_t(b)];
    const glm::dvec2 &A = pos_[std::size_t(a)], &B = pos_[std::size_t(b)], &C = pos_[std::size_t(c)];
    const CGAL::Orientation o = orient(A, B, C);
    if (o == CGAL::COLLINEAR || !triangleIsEmpty(A, B, C, o, {a, b, c})) return false;
    cost = triangleArea(A, B, C);
    return true;
  }

  void push(double cost, int kind, int a, int b) {
    heap_.push({cost, kind, a, b, stamp_[std::size_t(a)], b >= 0 ? stamp_[std::size_t(b)] : 0u});
  }

  void evaluateRemove(int v) {
    double cost = 0.0;
    if (removable(v, cost)) push(cost, kRemoveVertex, v, -1);
  }
  void evaluateCollapse(int a) {
    glm::dvec2 p;
    double cost = 0.0;
    if (collapsible(a, p, cost)) push(cost, kCollapseEdge, a, next_[std::size_t(a)]);
  }
  void evaluateDrop(int loop) {
    double cost = 0.0;
    if (holeDroppable(loop, cost))
      heap_.push({cost, kDropHole, loop, -1, 0u, 0u});
  }

  void evaluateAll() {
    heap_ = {};
    for (std::size_t v = 0; v < pos_.size(); ++v)
      if (alive_[v]) {
        evaluateRemove(int(v));
        evaluateCollapse(int(v));
      }
    for (std::size_t l = 0; l < loopSize_.size(); ++l) evaluateDrop(int(l));
  }

  /// Re-measures the steps whose geometry involves the links of u and w, neighbours now.
  void evaluateAround(int u, int w) {
    evaluateRemove(u);
    evaluateRemove(w);
    evaluateCollapse(prev_[std::size_t(u)]);
    evaluateCollapse(u);
    evaluateCollapse(w);
    evaluateDrop(loop_[std::size_t(u)]);
  }

  bool fresh(const Step& s) const {
    if (s.kind == kDropHole) return loopSize_[std::size_t(s.a)] == 3;
    if (!alive_[std::size_t(s.a)] || stamp_[std::size_t(s.a)] != s.sa) return false;
    if (s.kind == kCollapseEdge)
      return alive_[std::size_t(s.b)] && stamp_[std::size_t(s.b)] == s.sb &&
             next_[std::size_t(s.a)] == s.b;
    return true;
  }

  void kill(int v) {
    alive_[std::size_t(v)] = 0;
    ++stamp_[std::size_t(v)];
    const int l = loop_[std::size_t(v)];
    --loopSize_[std::size_t(l)];
    --count_;
    if (loopStart_[std::size_t(l)] == v) loopStart_[std::size_t(l)] = next_[std::size_t(v)];
  }

  void link(int u, int w) {
    next_[std::size_t(u)] = w;
    prev_[std::size_t(w)] = u;
    ++stamp_[std::size_t(u)];
    ++stamp_[std::size_t(w)];
    addEdge(u);
  }

  /// Takes the step when it still holds; returns whether it did.
  bool apply(const Step& s) {
    double cost = 0.0;
    if (s.kind == kRemoveVertex) {
      if (!removable(s.a, cost)) return false;
      const int u = prev_[std::size_t(s.a)], w = next_[std::size_t(s.a)];
      kill(s.a);
      link(u, w);
      evaluateAround(u, w);
      return true;
    }
    if (s.kind == kCollapseEdge) {
      glm::dvec2 p;
      if (!collapsible(s.a, p, cost)) return false;
      const int pa = prev_[std::size_t(s.a)], nb = next_[std::size_t(s.b)];
      const int l = loop_[std::size_t(s.a)];
      kill(s.a);
      kill(s.b);
      const int q = addVertex(p, l);
      ++loopSize_[std::size_t(l)];
      ++count_;
      if (!alive_[std::size_t(loopStart_[std::size_t(l)])]) loopStart_[std::size_t(l)] = q;
      link(pa, q);
      link(q, nb);
      evaluateAround(pa, q);
      evaluateAround(q, nb);
      return true;
    }
    if (!holeDroppable(s.a, cost)) return false;
    int v = loopStart_[std::size_t(s.a)];
    for (int k = 0; k < 3; ++k) {
      const int n = next_[std::size_t(v)];
      kill(v);
      v = n;
    }
    return true;
  }

  const PixelRegion& keep_;
  double freeArea_;
  std::vector<int> nextKeep_;
  int bw_ = 1, bh_ = 1;
  std::vector<std::vector<int>> vertexBuckets_;
  std::vector<std::vector<std::pair<int, int>>> edgeBuckets_;

  std::vector<glm::dvec2> pos_;
  std::vector<int> prev_, next_, loop_;
  std::vector<char> alive_;
  std::vector<unsigned> stamp_, mark_;
  unsigned query_ = 0;
  std::vector<int> loopSize_, loopStart_;
  std::vector<char> loopHole_;
  std::size_t count_ = 0;

  std::priority_queue<Step, std::vector<Step>, std::greater<Step>> heap_;
};

}  // namespace

EnclosingSimplification simplifyEnclosing(const std::vector<std::vector<glm::ivec2>>& loops,
                                          const PixelRegion& keep, std::size_t targetVertices,
                                          double freeArea) {
  Simplifier simplifier(loops, keep, freeArea);
  simplifier.run(targetVertices);
  return simplifier.result();
}

}  // namespace gc
