// Automatic 3D cages: CGAL's alpha wrap of the model at an offset (watertight, 2-manifold, free of
// self-intersections, enclosing every input triangle), then CGAL's edge-collapse simplification
// down to the vertex budget, where a collapse is made only if its new faces stay clear of the
// model and of the rest of the cage and no model part changes side.
#include "core/cagegen/mesh_cage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <unordered_map>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_profile.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/alpha_wrap_3.h>

#include "core/geometry/box_cage.h"
#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/winding_number.h"
#include "core/util/errors.h"
#include "core/geometry/union_find.h"

namespace gc {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using VertexIndex = SurfaceMesh::Vertex_index;
using FaceIndex = SurfaceMesh::Face_index;
using ModelTree = CGAL::AABB_tree<
    CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>>>;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

glm::dvec3 toGlm(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point toPoint(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

void throwIfCancelled(const MeshCageOptions& options) {
  if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

/// The model as CGAL sees it: its non-degenerate triangles in an AABB tree, and one vertex of each
/// connected part (the parts' sides of the cage are tracked through these).
struct Model {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> faces;  ///< non-degenerate triangles (for the wrap)
  std::vector<Triangle> triangles;                ///< the same as CGAL triangles
  std::vector<Point> partSeeds;                   ///< a vertex of each connected part
  ModelTree tree;
  double diagonal = 0.0;
};

void readModel(const std::vector<glm::dvec3>& points, const std::vector<std::array<int, 3>>& triangles,
               Model& model) {
  if (triangles.empty()) throw InvalidInput("the model has no triangles to make a cage around");
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  std::vector<char> used(points.size(), 0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = triangles[t][k];
      if (v < 0 || std::size_t(v) >= points.size())
        throw InvalidInput("triangle " + std::to_string(t) + " refers to point " + std::to_string(v) +
                           ", which does not exist");
      const glm::dvec3& p = points[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InvalidInput("point " + std::to_string(v) + " is not finite");
      used[v] = 1;
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  model.diagonal = glm::length(hi - lo);
  if (!(model.diagonal > 0.0)) throw InvalidInput("the model has zero size");

  model.points.reserve(points.size());
  for (const glm::dvec3& p : points) model.points.push_back(toPoint(p));
  for (const auto& t : triangles) {
    const Triangle tri(model.points[t[0]], model.points[t[1]], model.points[t[2]]);
    if (tri.is_degenerate()) continue;
    model.faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    model.triangles.push_back(tri);
  }
  if (model.triangles.empty()) throw InvalidInput("every triangle of the model is degenerate");
  UnionFind parts = vertexComponents(points.size(), triangles);
  std::vector<char> seeded(points.size(), 0);
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (!used[v]) continue;
    const int root = parts.find(int(v));
    if (seeded[root]) continue;
    seeded[root] = 1;
    model.partSeeds.push_back(model.points[v]);
  }
  model.tree.insert(model.triangles.begin(), model.triangles.end());
  model.tree.build();
  model.tree.accelerate_distance_queries();
}

/// Cage faces binned in a uniform grid, kept current while edges collapse: the faces around the
/// vertex an edge collapsed into are added again to the cells of their new boxes (stale entries
/// are harmless: every candidate is tested exactly).
class FaceGrid {
 public:
  FaceGrid(const SurfaceMesh& mesh, double cell) : mesh_(mesh), cell_(cell) {
    for (FaceIndex f : mesh.faces()) insert(f);
  }

  void insert(FaceIndex f) {
    const CGAL::Bbox_3 box = faceBox(f);
    forCells(box, [&](long long key) { cells_[key].push_back(f); });
  }

  /// Calls visit(face) once for each face binned in a cell `box` overlaps.
  template <class Visit>
  void query(const CGAL::Bbox_3& box, Visit visit) {
    ++stamp_;
    forCells(box, [&](long long key) {
      auto it = cells_.find(key);
      if (it == cells_.end()) return;
      for (FaceIndex f : it->second) {
        if (mesh_.is_removed(f)) continue;
        if (seen_.size() <= std::size_t(f)) seen_.resize(std::size_t(f) + 1, 0);
        if (seen_[f] == stamp_) continue;
        seen_[f] = stamp_;
        visit(f);
      }
    });
  }

  Triangle triangle(FaceIndex f) const {
    auto h = mesh_.halfedge(f);
    return Triangle(mesh_.point(mesh_.source(h)), mesh_.point(mesh_.target(h)),
                    mesh_.point(mesh_.target(mesh_.next(h))));
  }

 private:
  CGAL::Bbox_3 faceBox(FaceIndex f) const { return triangle(f).bbox(); }

  template <class Body>
  void forCells(const CGAL::Bbox_3& box, Body body) const {
    const long long x0 = cellOf(box.xmin()), x1 = cellOf(box.xmax());
    const long long y0 = cellOf(box.ymin()), y1 = cellOf(box.ymax());
    const long long z0 = cellOf(box.zmin()), z1 = cellOf(box.zmax());
    for (long long x = x0; x <= x1; ++x)
      for (long long y = y0; y <= y1; ++y)
        for (long long z = z0; z <= z1; ++z) body((x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL));
  }
  long long cellOf(double v) const { return (long long)std::floor(v / cell_); }

  const SurfaceMesh& mesh_;
  double cell_;
  std::unordered_map<long long, std::vector<FaceIndex>> cells_;
  std::vector<unsigned> seen_;
  unsigned stamp_ = 0;
};

/// Whether two triangles that share exactly the vertex `shared` of both (a[ia] == b[ib]) meet
/// anywhere else: one's opposite edge meets the other triangle.
bool meetBesidesVertex(const std::array<Point, 3>& a, int ia, const std::array<Point, 3>& b, int ib) {
  const Triangle ta(a[0], a[1], a[2]), tb(b[0], b[1], b[2]);
  const Segment ea(a[(ia + 1) % 3], a[(ia + 2) % 3]), eb(b[(ib + 1) % 3], b[(ib + 2) % 3]);
  return CGAL::do_intersect(ea, tb) || CGAL::do_intersect(eb, ta);
}

/// Whether two triangles sharing the edge (p, q) fold onto each other: their other vertices lie
/// in one plane with the edge, on the same side of it.
bool foldOnEdge(const Point& p, const Point& q, const Point& r, const Point& s) {
  if (CGAL::orientation(p, q, r, s) != CGAL::COPLANAR) return false;
  // Coplanar: the same side of line pq within the plane when the triangles' normals agree.
  const K::Vector_3 n1 = CGAL::cross_product(q - p, r - p), n2 = CGAL::cross_product(q - p, s - p);
  return n1 * n2 > 0;
}

/// The edge-collapse policies and their shared state: the placement validates its point when the
/// edge is the one popped for collapse (the visitor marks it), the cost uses Lindstrom-Turk.
struct SimplifyState {
  SurfaceMesh* mesh = nullptr;
  const Model* model = nullptr;
  FaceGrid* grid = nullptr;
  const MeshCageOptions* options = nullptr;
  double minClearance2 = 0.0;   ///< squared smallest distance of a new vertex to the model
  double minCosNormalChange = 0.0;
  std::size_t vertices = 0;     ///< current vertex count
  std::size_t target = 0;
  std::size_t initial = 0;
  SurfaceMesh::Halfedge_index selected;  ///< the edge popped for collapse
  bool validate = false;
  std::size_t collapses = 0;
};

template <class Profile>
bool collapseIsValid(SimplifyState& s, const Profile& profile, const Point& p) {
  const SurfaceMesh& mesh = *s.mesh;
  const VertexIndex v0 = profile.v0(), v1 = profile.v1();
  // Clearance of the new vertex.
  if (s.model->tree.squared_distance(p) < s.minClearance2) return false;

  // The new star: every star triangle but the two on the edge, with v0/v1 replaced by p, in the
  // mesh's orientation.
  struct StarFace {
    std::array<VertexIndex, 3> v;
    std::array<Point, 3> oldP, newP;
  };
  std::vector<StarFace> star;
  std::vector<std::array<Point, 3>> removed;  // the two faces on the edge (old geometry)
  auto collect = [&](VertexIndex c) {
    for (FaceIndex f : mesh.faces_around_target(mesh.halfedge(c))) {
      if (f == SurfaceMesh::null_face()) continue;
      auto h = mesh.halfedge(f);
      StarFace sf;
      sf.v = {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
      int onEdge = 0;
      for (int k = 0; k < 3; ++k) onEdge += (sf.v[k] == v0 || sf.v[k] == v1);
      for (int k = 0; k < 3; ++k) sf.oldP[k] = mesh.point(sf.v[k]);
      if (onEdge == 2) {
        if (c == v0) removed.push_back(sf.oldP);
        continue;
      }
      sf.newP = sf.oldP;
      for (int k = 0; k < 3; ++k)
        if (sf.v[k] == v0 || sf.v[k] == v1) sf.newP[k] = p;
      star.push_back(sf);
    }
  };
  collect(v0);
  collect(v1);

  // No new face degenerates or turns over.
  for (const StarFace& f : star) {
    const K::Vector_3 nOld = CGAL::cross_product(f.oldP[1] - f.oldP[0], f.oldP[2] - f.oldP[0]);
    const K::Vector_3 nNew = CGAL::cross_product(f.newP[1] - f.newP[0], f.newP[2] - f.newP[0]);
    const double lo = std::sqrt(nOld.squared_length()), ln = std::sqrt(nNew.squared_length());
    if (!(ln > 0.0) || !(lo > 0.0)) return false;
    if (nOld * nNew < s.minCosNormalChange * lo * ln) return false;
    if (Triangle(f.newP[0], f.newP[1], f.newP[2]).is_degenerate()) return false;
  }

  // No new face meets the model.
  for (const StarFace& f : star)
    if (s.model->tree.do_intersect(Triangle(f.newP[0], f.newP[1], f.newP[2]))) return false;

  // New faces meet neither each other nor the rest of the cage, except in shared vertices/edges.
  auto isStarVertex = [&](VertexIndex v) { return v == v0 || v == v1; };
  for (std::size_t a = 0; a < star.size(); ++a) {
    const std::array<Point, 3>& A = star[a].newP;
    auto vertexOf = [&](const std::array<VertexIndex, 3>& vs, int k) {
      // The collapsed vertex is one identity after the collapse.
      return isStarVertex(vs[k]) ? v0 : vs[k];
    };
    auto test = [&](const std::array<VertexIndex, 3>& bv, const std::array<Point, 3>& B) {
      int sharedA[3], sharedB[3], nShared = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (vertexOf(star[a].v, i) == vertexOf(bv, j)) {
            sharedA[nShared] = i;
            sharedB[nShared] = j;
            ++nShared;
          }
      if (nShared == 0) return CGAL::do_intersect(Triangle(A[0], A[1], A[2]), Triangle(B[0], B[1], B[2]));
      if (nShared == 1) return meetBesidesVertex(A, sharedA[0], B, sharedB[0]);
      if (nShared == 2) {
        const Point& r = A[3 - sharedA[0] - sharedA[1]];
        const Point& t = B[3 - sharedB[0] - sharedB[1]];
        return foldOnEdge(A[sharedA[0]], A[sharedA[1]], r, t);
      }
      return true;  // the same triangle twice: a duplicate face
    };
    for (std::size_t b = a + 1; b < star.size(); ++b)
      if (test(star[b].v, star[b].newP)) return false;
    bool hit = false;
    s.grid->query(Triangle(A[0], A[1], A[2]).bbox(), [&](FaceIndex g) {
      if (hit) return;
      auto h = mesh.halfedge(g);
      const std::array<VertexIndex, 3> gv = {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
      if (isStarVertex(gv[0]) || isStarVertex(gv[1]) || isStarVertex(gv[2])) return;  // in the star
      const std::array<Point, 3> G = {mesh.point(gv[0]), mesh.point(gv[1]), mesh.point(gv[2])};
      if (test(gv, G)) hit = true;
    });
    if (hit) return false;
  }

  // No model part changes side: the winding number, at each part's seed, of the closed surface
  // made of the old star and the new star reversed is 0.
  CGAL::Bbox_3 box;
  for (const StarFace& f : star)
    for (int k = 0; k < 3; ++k) box += f.oldP[k].bbox() + f.newP[k].bbox();
  Cage3 swept;
  auto addFace = [&](const std::array<Point, 3>& t, bool reversed) {
    const int base = int(swept.vertices.size());
    for (int k = 0; k < 3; ++k) swept.vertices.push_back(toGlm(t[k]));
    swept.faces.push_back(reversed ? std::array<int, 3>{base, base + 2, base + 1}
                                   : std::array<int, 3>{base, base + 1, base + 2});
  };
  for (const StarFace& f : star) {
    addFace(f.oldP, false);
    addFace(f.newP, true);
  }
  for (const auto& t : removed) addFace(t, false);
  for (const Point& seed : s.model->partSeeds) {
    if (!CGAL::do_overlap(box, seed.bbox())) continue;
    if (std::abs(windingNumber(swept, toGlm(seed))) > 0.5) return false;
  }
  return true;
}

/// Lindstrom-Turk placement, validated (with the midpoint and the two ends as fallbacks) when
/// the edge is the one about to be collapsed.
struct ValidatedPlacement {
  SimplifyState* state;
  SMS::LindstromTurk_placement<SurfaceMesh> lt;

  template <class Profile>
  boost::optional<Point> operator()(const Profile& profile) const {
    const boost::optional<Point> best = lt(profile);
    if (!state->validate || profile.v0_v1() != state->selected) {
      if (best) return best;
      return CGAL::midpoint(profile.p0(), profile.p1());
    }
    Point candidates[4];
    int n = 0;
    if (best) candidates[n++] = *best;
    candidates[n++] = CGAL::midpoint(profile.p0(), profile.p1());
    candidates[n++] = profile.p1();
    candidates[n++] = profile.p0();
    for (int k = 0; k < n; ++k)
      if (collapseIsValid(*state, profile, candidates[k])) return candidates[k];
    return boost::none;
  }
};

struct VertexBudgetStop {
  SimplifyState* state;
  template <class Profile>
  bool operator()(const double&, const Profile&, std::size_t, std::size_t) const {
    return state->vertices <= state->target;
  }
};

struct SimplifyVisitor : SMS::Edge_collapse_visitor_base<SurfaceMesh> {
  SimplifyState* state;
  explicit SimplifyVisitor(SimplifyState* s) : state(s) {}
  template <class Profile>
  void OnSelected(const Profile& profile, const boost::optional<double>&, std::size_t, std::size_t) {
    state->selected = profile.v0_v1();
    state->validate = true;
  }
  template <class Profile>
  void OnCollapsed(const Profile&, VertexIndex kept) {
    state->validate = false;
    --state->vertices;
    ++state->collapses;
    for (FaceIndex f : state->mesh->faces_around_target(state->mesh->halfedge(kept)))
      if (f != SurfaceMesh::null_face()) state->grid->insert(f);
    if ((state->collapses & 63) == 0) {
      throwIfCancelled(*state->options);
      if (state->options->progress && state->initial > state->target)
        state->options->progress("simplifying", double(state->initial - state->vertices) /
                                                    double(state->initial - state->target));
    }
  }
  template <class Profile>
  void OnNonCollapsable(const Profile&) {
    state->validate = false;
  }
};

Cage3 toCage(SurfaceMesh& mesh) {
  mesh.collect_garbage();
  Cage3 cage;
  cage.vertices.reserve(mesh.number_of_vertices());
  for (VertexIndex v : mesh.vertices()) cage.vertices.push_back(toGlm(mesh.point(v)));
  for (FaceIndex f : mesh.faces()) {
    auto h = mesh.halfedge(f);
    cage.faces.push_back({int(mesh.source(h)), int(mesh.target(h)), int(mesh.target(mesh.next(h)))});
  }
  return cage;
}

struct Attempt {
  Cage3 cage;
  double alpha = 0.0, offset = 0.0;
  std::size_t wrapVertices = 0;
};

Attempt wrapAndSimplify(const Model& model, double alpha, double offset, const MeshCageOptions& options,
                        MeshCageReport& report) {
  Attempt attempt;
  attempt.alpha = alpha;
  attempt.offset = offset;
  SurfaceMesh mesh;
  const Clock::time_point t0 = Clock::now();
  if (options.progress) options.progress("wrapping", 0.0);
  CGAL::alpha_wrap_3(model.points, model.faces, alpha, offset, mesh);
  report.wrapSeconds += secondsSince(t0);
  throwIfCancelled(options);
  attempt.wrapVertices = mesh.number_of_vertices();
  if (mesh.is_empty()) return attempt;

  const Clock::time_point t1 = Clock::now();
  FaceGrid grid(mesh, std::max(alpha, offset));
  SimplifyState state;
  state.mesh = &mesh;
  state.model = &model;
  state.grid = &grid;
  state.options = &options;
  state.minClearance2 = (0.25 * offset) * (0.25 * offset);
  state.minCosNormalChange = std::cos(80.0 * M_PI / 180.0);
  state.vertices = state.initial = mesh.number_of_vertices();
  state.target = std::size_t(options.vertices);
  if (state.vertices > state.target) {
    ValidatedPlacement placement{&state, {}};
    SMS::edge_collapse(mesh, VertexBudgetStop{&state},
                       CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>())
                           .get_placement(placement)
                           .visitor(SimplifyVisitor(&state)));
  }
  report.simplifySeconds += secondsSince(t1);
  attempt.cage = toCage(mesh);
  return attempt;
}

int eulerGenus(const Cage3& cage, int* components) {
  // Components by faces sharing vertices; genus from V - E + F = 2 (c - g).
  const int c = int(vertexComponents(cage.vertices.size(), cage.faces).count());
  if (components != nullptr) *components = c;
  const long long V = (long long)cage.vertices.size(), F = (long long)cage.faces.size(), E = 3 * F / 2;
  return int((2 * c - (V - E + F)) / 2);
}

/// First a wrap fine enough to follow limbs; when the budget cannot be met without cutting into
/// the model, a coarser and (unless the offset was given) wider one, keeping the closest result.
Attempt wrapWithinBudget(const Model& model, double offset, bool offsetGiven, const MeshCageOptions& options,
                         MeshCageReport& report) {
  // An alpha wrap has about 0.56 (diagonal / alpha)^2 vertices; aim at 4 times the budget, and
  // never coarser than diagonal / 25, which keeps limbs apart.
  const double wrapDivisions = std::clamp(std::sqrt(4.0 * options.vertices / 0.56), 25.0, 150.0);
  double alpha = model.diagonal / wrapDivisions;
  Attempt best;
  bool haveBest = false;
  for (int k = 0; k < 4; ++k) {
    Attempt a = wrapAndSimplify(model, alpha, offset, options, report);
    ++report.attempts;
    const bool better = !haveBest || best.cage.vertices.empty() ||
                        (!a.cage.vertices.empty() && a.cage.vertices.size() < best.cage.vertices.size());
    if (better) {
      best = std::move(a);
      haveBest = true;
    }
    if (best.cage.vertices.size() <= std::size_t(options.vertices * 1.2) + 4) break;
    alpha *= 1.5;
    if (!offsetGiven) offset *= 1.6;
  }
  return best;
}

/// A box cage of about `vertices` vertices with cells about cubic, `offset` outside the model's
/// bounding box.
Cage3 boxCage(const Model& model, const std::vector<glm::dvec3>& points,
              const std::vector<std::array<int, 3>>& triangles, int vertices, double offset) {
  std::vector<glm::dvec3> used;
  used.reserve(points.size());
  std::vector<char> seen(points.size(), 0);
  for (const auto& t : triangles)
    for (int v : t)
      if (!seen[v]) {
        seen[v] = 1;
        used.push_back(points[v]);
      }
  glm::dvec3 lo = used.front(), hi = used.front();
  for (const glm::dvec3& p : used) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 extent = hi - lo + glm::dvec3(2.0 * offset);
  // The cell size whose box has the vertex count nearest the budget (2 (ab + bc + ca) + 2).
  std::array<int, 3> best{1, 1, 1};
  long long bestError = -1;
  for (double cell = glm::length(extent); cell > glm::length(extent) / 200.0; cell *= 0.97) {
    std::array<int, 3> n;
    for (int k = 0; k < 3; ++k) n[k] = std::clamp(int(std::lround(extent[k] / cell)), 1, 64);
    const long long count = 2LL * (n[0] * n[1] + n[1] * n[2] + n[2] * n[0]) + 2;
    const long long error = std::llabs(count - vertices);
    if (bestError < 0 || error < bestError) {
      bestError = error;
      best = n;
    }
    if (count > 2LL * vertices) break;
  }
  return makeBoxCageAround(used, best, std::clamp(offset / model.diagonal, 1e-6, 1.0));
}

}  // namespace

MeshCageMethod meshCageMethodNamed(const std::string& name) {
  if (name == "wrap") return MeshCageMethod::Wrap;
  if (name == "box") return MeshCageMethod::Box;
  throw InvalidInput("the cage method must be wrap (following the shape) or box, not '" + name + "'");
}

std::string describeMeshCageReport(const MeshCageReport& r) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "%zu vertices, %zu faces, genus %d; %s: min winding %.3f, %zu vertices outside, %zu "
                "edge crossings; distance to the model max %.2f%% mean %.2f%% of the diagonal; %zu "
                "self-intersections; %.2f s",
                r.vertices, r.faces, r.genus, r.fit.encloses() ? "encloses the model" : "DOES NOT ENCLOSE",
                r.fit.minWinding, r.fit.verticesOutside, r.fit.edgeCrossings, 100.0 * r.fit.maxDistance,
                100.0 * r.fit.meanDistance, r.selfIntersections, r.seconds);
  return buffer;
}

Cage3 generateMeshCage(const std::vector<glm::dvec3>& points, const std::vector<std::array<int, 3>>& triangles,
                       const MeshCageOptions& options, MeshCageReport* reportOut) {
  const Clock::time_point t0 = Clock::now();
  if (options.vertices < kMinCageVertices || options.vertices > kMaxCageVertices)
    throw InvalidInput("the cage's vertex count must be between " + std::to_string(kMinCageVertices) +
                       " and " + std::to_string(kMaxCageVertices) + ", not " +
                       std::to_string(options.vertices));
  if (!std::isfinite(options.offset) || options.offset < 0.0)
    throw InvalidInput("the cage offset must be a finite number >= 0");
  MeshCageReport report;
  Model model;
  readModel(points, triangles, model);
  report.diagonal = model.diagonal;
  report.modelComponents = model.partSeeds.size();
  throwIfCancelled(options);

  const bool offsetGiven = options.offset > 0.0;
  double offset = offsetGiven ? options.offset : kDefaultRelativeOffset * model.diagonal;
  Attempt best;
  if (options.method == MeshCageMethod::Box) {
    best.cage = boxCage(model, points, triangles, options.vertices, offset);
    best.offset = offset;
    report.attempts = 1;
  } else {
    best = wrapWithinBudget(model, offset, offsetGiven, options, report);
  }

  if (best.cage.faces.empty()) throw InvalidInput("the model could not be wrapped (it is too thin or too small)");

  const Clock::time_point tc = Clock::now();
  if (options.progress) options.progress("checking", 0.0);
  Cage3& cage = best.cage;
  if (signedMeasure(cage) < 0.0)
    for (auto& f : cage.faces) std::swap(f[1], f[2]);
  report.fit = measureCageFit(cage, points, triangles);
  report.selfIntersections = findSelfIntersections(cage, 1).count;
  report.checkSeconds = secondsSince(tc);
  report.alpha = best.alpha;
  report.offset = best.offset;
  report.wrapVertices = best.wrapVertices;
  report.vertices = cage.vertices.size();
  report.faces = cage.faces.size();
  report.genus = eulerGenus(cage, &report.components);
  report.seconds = secondsSince(t0);
  if (reportOut != nullptr) *reportOut = report;
  return cage;
}

}  // namespace gc
