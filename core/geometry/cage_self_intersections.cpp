// Self-intersections of 2D and 3D cages: candidate pairs from the faces' boxes (CGAL's
// box_intersection_d), each decided exactly (CGAL's filtered predicates), with the faces' shared
// vertices and edges taken out.
#include "core/geometry/cage_self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/util/errors.h"

namespace gc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Point2 = Kernel::Point_2;

/// A face's bounding box, identified by the face's index.
template <int D>
struct FaceBox : CGAL::Box_intersection_d::Box_d<double, D, CGAL::Box_intersection_d::ID_NONE> {
  using Base = CGAL::Box_intersection_d::Box_d<double, D, CGAL::Box_intersection_d::ID_NONE>;
  using ID = std::size_t;
  FaceBox(double lo[D], double hi[D], std::size_t f) : Base(lo, hi), face(f) {}
  ID id() const { return face; }
  std::size_t face;
};

/// The first `limit` pairs in order and the count of all, fed in any order.
class PairCollector {
 public:
  explicit PairCollector(std::size_t limit) : limit_(limit) {}
  void add(std::size_t a, std::size_t b) {
    ++count_;
    const std::pair<int, int> p(int(std::min(a, b)), int(std::max(a, b)));
    if (heap_.size() < limit_) {
      heap_.push(p);
    } else if (limit_ > 0 && p < heap_.top()) {
      heap_.pop();
      heap_.push(p);
    }
  }
  SelfIntersections result() {
    SelfIntersections out;
    out.count = count_;
    out.pairs.reserve(heap_.size());
    for (; !heap_.empty(); heap_.pop()) out.pairs.push_back(heap_.top());
    std::reverse(out.pairs.begin(), out.pairs.end());
    return out;
  }

 private:
  std::size_t limit_, count_ = 0;
  std::priority_queue<std::pair<int, int>> heap_;  ///< the smallest pairs, the largest on top
};

/// Checks indices and coordinates, the faces' boxes.
template <int D>
std::vector<FaceBox<D>> faceBoxes(const Cage<D>& cage) {
  for (std::size_t i = 0; i < cage.numVertices(); ++i)
    for (int k = 0; k < D; ++k)
      if (!std::isfinite(cage.vertices[i][k]))
        throw InvalidInput("the cage's vertex " + std::to_string(i) + " is not finite");
  std::vector<FaceBox<D>> boxes;
  boxes.reserve(cage.numFaces());
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    double lo[D], hi[D];
    std::fill(lo, lo + D, HUGE_VAL);
    std::fill(hi, hi + D, -HUGE_VAL);
    for (const int v : cage.faces[j]) {
      if (v < 0 || std::size_t(v) >= cage.numVertices())
        throw InvalidInput("the cage's " + std::string(D == 2 ? "edge " : "face ") +
                           std::to_string(j) + " has a vertex index out of range");
      for (int k = 0; k < D; ++k) {
        lo[k] = std::min(lo[k], cage.vertices[std::size_t(v)][k]);
        hi[k] = std::max(hi[k], cage.vertices[std::size_t(v)][k]);
      }
    }
    boxes.emplace_back(lo, hi, j);
  }
  return boxes;
}

/// Runs `decide(a, b)` on every pair of faces whose closed boxes meet and collects the pairs it
/// accepts.
template <int D, typename Decide>
SelfIntersections collect(const Cage<D>& cage, std::size_t maxPairs, Decide decide) {
  std::vector<FaceBox<D>> boxes = faceBoxes(cage);
  PairCollector pairs(maxPairs);
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(),
                                [&](const FaceBox<D>& a, const FaceBox<D>& b) {
                                  if (decide(a.face, b.face)) pairs.add(a.face, b.face);
                                });
  return pairs.result();
}

/// The same for the pairs that hold one of `faces` at least: their boxes against every face's.
template <int D, typename Decide>
SelfIntersections collectAmong(const Cage<D>& cage, std::vector<int> faces, std::size_t maxPairs,
                               Decide decide) {
  std::vector<FaceBox<D>> all = faceBoxes(cage);
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::vector<FaceBox<D>> some;
  some.reserve(faces.size());
  for (const int j : faces) {
    if (j < 0 || std::size_t(j) >= cage.numFaces())
      throw InvalidInput("the cage has no " + std::string(D == 2 ? "edge " : "face ") +
                         std::to_string(j));
    some.push_back(all[std::size_t(j)]);
  }
  // A pair of two listed faces comes twice (once from each side).
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  CGAL::box_intersection_d(some.begin(), some.end(), all.begin(), all.end(),
                           [&](const FaceBox<D>& a, const FaceBox<D>& b) {
                             if (a.face != b.face)
                               candidates.emplace_back(std::min(a.face, b.face),
                                                       std::max(a.face, b.face));
                           });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  PairCollector pairs(maxPairs);
  for (const auto& [a, b] : candidates)
    if (decide(a, b)) pairs.add(a, b);
  return pairs.result();
}

// ---- 3D ------------------------------------------------------------------------------------

/// The point set of a triangle as the simplex it spans: a triangle, or the segment or point a
/// degenerate one is (CGAL's intersection tests take non-degenerate simplices only).
struct Simplex3 {
  int dim = 0;  ///< 2: triangle p[0..2]; 1: segment p[0..1]; 0: point p[0]
  Point3 p[3];
};

Simplex3 point(const Point3& a) {
  Simplex3 s;
  s.p[0] = a;
  return s;
}

Simplex3 segment(const Point3& a, const Point3& b) {
  if (a == b) return point(a);
  Simplex3 s;
  s.dim = 1;
  s.p[0] = a;
  s.p[1] = b;
  return s;
}

Simplex3 span(const Point3& a, const Point3& b, const Point3& c) {
  if (!CGAL::collinear(a, b, c)) {
    Simplex3 s;
    s.dim = 2;
    s.p[0] = a;
    s.p[1] = b;
    s.p[2] = c;
    return s;
  }
  // Collinear: the segment between the two outer points.
  if (CGAL::collinear_are_ordered_along_line(a, c, b)) return segment(a, b);
  if (CGAL::collinear_are_ordered_along_line(b, a, c)) return segment(b, c);
  return segment(a, c);
}

bool meets(const Simplex3& x, const Simplex3& y) {
  if (x.dim < y.dim) return meets(y, x);
  if (x.dim == 2) {
    const Kernel::Triangle_3 t(x.p[0], x.p[1], x.p[2]);
    if (y.dim == 2) return CGAL::do_intersect(t, Kernel::Triangle_3(y.p[0], y.p[1], y.p[2]));
    if (y.dim == 1) return CGAL::do_intersect(t, Kernel::Segment_3(y.p[0], y.p[1]));
    return CGAL::do_intersect(t, y.p[0]);
  }
  if (x.dim == 1) {
    const Kernel::Segment_3 s(x.p[0], x.p[1]);
    if (y.dim == 1) return CGAL::do_intersect(s, Kernel::Segment_3(y.p[0], y.p[1]));
    return CGAL::do_intersect(s, y.p[0]);
  }
  return x.p[0] == y.p[0];
}

/// A face seen from one of its vertices s: the part of it away from s (a triangle at s, or a
/// segment from s) with its far side (the edge opposite s, or the segment's other end). A face
/// meets another face at s in more than s exactly when the far side of a part of one meets a part
/// of the other (their intersection is convex and holds s; its point farthest from s lies on a
/// far side).
struct Part {
  Simplex3 body, far;
};

/// The parts of face (s, u, v) away from s: one triangle, or up to two segments when degenerate.
int partsAt(const Point3& s, const Point3& u, const Point3& v, Part out[2]) {
  if (!CGAL::collinear(s, u, v)) {
    out[0] = {span(s, u, v), segment(u, v)};
    return 1;
  }
  int n = 0;
  for (const Point3* x : {&u, &v})
    if (*x != s) out[n++] = {segment(s, *x), point(*x)};
  return n;
}

/// Faces (s, u, v) and (s, p, q), sharing vertex s (by index), meet elsewhere.
bool meetBeyondVertex(const Point3& s, const Point3& u, const Point3& v, const Point3& p,
                      const Point3& q) {
  Part a[2], b[2];
  const int na = partsAt(s, u, v, a), nb = partsAt(s, p, q, b);
  for (int i = 0; i < na; ++i)
    for (int k = 0; k < nb; ++k)
      if (meets(a[i].far, b[k].body) || meets(b[k].far, a[i].body)) return true;
  return false;
}

/// Faces (s, t, a) and (s, t, b), sharing edge st (by index), meet elsewhere: both flat on the
/// same side of st (folded), or, when both are degenerate, reaching past the same end of st.
bool meetBeyondEdge(const Point3& s, const Point3& t, const Point3& a, const Point3& b) {
  if (s == t) return meetBeyondVertex(s, t, a, t, b);
  const bool flatA = CGAL::collinear(s, t, a), flatB = CGAL::collinear(s, t, b);
  if (flatA && flatB)
    return (CGAL::collinear_are_strictly_ordered_along_line(s, t, a) &&
            CGAL::collinear_are_strictly_ordered_along_line(s, t, b)) ||
           (CGAL::collinear_are_strictly_ordered_along_line(t, s, a) &&
            CGAL::collinear_are_strictly_ordered_along_line(t, s, b));
  // A degenerate face lies on the line st, which meets the other face in st only.
  if (flatA || flatB) return false;
  return CGAL::coplanar(s, t, a, b) && CGAL::coplanar_orientation(s, t, a, b) == CGAL::POSITIVE;
}

// ---- 2D ------------------------------------------------------------------------------------

/// Edges (s, x) and (s, y), sharing vertex s (by index), meet elsewhere: collinear, the same way.
bool meetBeyondVertex(const Point2& s, const Point2& x, const Point2& y) {
  if (x == s || y == s || !CGAL::collinear(s, x, y)) return false;
  return CGAL::collinear_are_ordered_along_line(s, x, y) ||
         CGAL::collinear_are_ordered_along_line(s, y, x);
}

bool segmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (a == b && c == d) return a == c;
  if (a == b) return CGAL::do_intersect(a, Kernel::Segment_2(c, d));
  if (c == d) return CGAL::do_intersect(c, Kernel::Segment_2(a, b));
  return CGAL::do_intersect(Kernel::Segment_2(a, b), Kernel::Segment_2(c, d));
}

/// Whether faces i and j of a 3D cage meet anywhere but in the vertices and edge they share.
struct Faces3Meet {
  const Cage3& cage;
  std::vector<Point3> pts;
  explicit Faces3Meet(const Cage3& c) : cage(c) {
    pts.reserve(c.numVertices());
    for (const auto& v : c.vertices) pts.emplace_back(v.x, v.y, v.z);
  }
  bool operator()(std::size_t i, std::size_t j) const {
    const auto& f = cage.faces[i];
    const auto& g = cage.faces[j];
    const auto P = [&](int v) -> const Point3& { return pts[std::size_t(v)]; };
    const auto repeats = [](const Cage3::Face& h) {
      return h[0] == h[1] || h[1] == h[2] || h[2] == h[0];
    };
    if (repeats(f) || repeats(g)) {
      // A face with a repeated vertex (no valid cage has one) is taken as the segment or point it
      // is, and not reported with a face it shares a vertex with.
      for (const int v : f)
        if (v == g[0] || v == g[1] || v == g[2]) return false;
      return meets(span(P(f[0]), P(f[1]), P(f[2])), span(P(g[0]), P(g[1]), P(g[2])));
    }
    // Which corners of g hold f's vertices (-1: none).
    int at[3], shared = 0;
    for (int k = 0; k < 3; ++k) {
      at[k] = -1;
      for (int m = 0; m < 3; ++m)
        if (f[k] == g[m]) at[k] = m;
      shared += at[k] >= 0 ? 1 : 0;
    }
    if (shared == 0) return meets(span(P(f[0]), P(f[1]), P(f[2])), span(P(g[0]), P(g[1]), P(g[2])));
    if (shared >= 3) return true;  // the same triangle twice
    if (shared == 1) {
      const int k = at[0] >= 0 ? 0 : at[1] >= 0 ? 1 : 2, m = at[k];
      return meetBeyondVertex(P(f[k]), P(f[(k + 1) % 3]), P(f[(k + 2) % 3]), P(g[(m + 1) % 3]),
                              P(g[(m + 2) % 3]));
    }
    // Two shared: f's unshared corner k, g's unshared corner.
    const int k = at[0] < 0 ? 0 : at[1] < 0 ? 1 : 2;
    const int s = f[(k + 1) % 3], t = f[(k + 2) % 3];
    int other = g[0];
    for (const int v : g)
      if (v != s && v != t) other = v;
    return meetBeyondEdge(P(s), P(t), P(f[k]), P(other));
  }
};

/// Whether edges i and j of a 2D cage meet anywhere but in the vertices they share.
struct Edges2Meet {
  const Cage2& cage;
  std::vector<Point2> pts;
  explicit Edges2Meet(const Cage2& c) : cage(c) {
    pts.reserve(c.numVertices());
    for (const auto& v : c.vertices) pts.emplace_back(v.x, v.y);
  }
  bool operator()(std::size_t i, std::size_t j) const {
    const auto& f = cage.faces[i];
    const auto& g = cage.faces[j];
    const auto P = [&](int v) -> const Point2& { return pts[std::size_t(v)]; };
    const bool same0 = f[0] == g[0] || f[0] == g[1], same1 = f[1] == g[0] || f[1] == g[1];
    if (f[0] == f[1] || g[0] == g[1]) {
      // An edge from a vertex to itself is that point; shared, it meets nothing else.
      if (same0 || same1) return false;
      return segmentsMeet(P(f[0]), P(f[1]), P(g[0]), P(g[1]));
    }
    if (same0 && same1) return true;  // the same segment twice
    if (same0 || same1) {
      const int s = same0 ? f[0] : f[1];
      const int x = same0 ? f[1] : f[0];
      const int y = g[0] == s ? g[1] : g[0];
      return meetBeyondVertex(P(s), P(x), P(y));
    }
    return segmentsMeet(P(f[0]), P(f[1]), P(g[0]), P(g[1]));
  }
};

}  // namespace

SelfIntersections findSelfIntersections(const Cage3& cage, std::size_t maxPairs) {
  return collect(cage, maxPairs, Faces3Meet(cage));
}

SelfIntersections findSelfIntersections(const Cage2& cage, std::size_t maxPairs) {
  return collect(cage, maxPairs, Edges2Meet(cage));
}

SelfIntersections findSelfIntersectionsOf(const Cage3& cage, const std::vector<int>& faces,
                                          std::size_t maxPairs) {
  return collectAmong(cage, faces, maxPairs, Faces3Meet(cage));
}

SelfIntersections findSelfIntersectionsOf(const Cage2& cage, const std::vector<int>& edges,
                                          std::size_t maxPairs) {
  return collectAmong(cage, edges, maxPairs, Edges2Meet(cage));
}

std::string describeSelfIntersections(const SelfIntersections& found, int dim) {
  const std::string faces = dim == 2 ? "edges" : "faces";
  if (!found.any()) return "no " + faces + " intersect";
  const std::string count = std::to_string(found.count) + " intersecting pairs";
  if (found.pairs.empty()) return count + " of " + faces;
  const auto& first = found.pairs.front();
  std::string out = faces + " " + std::to_string(first.first) + " and " +
                    std::to_string(first.second) + " intersect";
  if (found.count > 1) out += " (" + count + ")";
  return out;
}

}  // namespace gc
