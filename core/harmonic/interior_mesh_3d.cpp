// The tetrahedral mesh of a 3D cage's interior: CGAL Mesh_3 on a polyhedral domain whose every
// cage edge is a protected feature and every cage face its own surface patch, so each cage vertex
// is a mesh node and each boundary facet lies on one cage face; graded toward the cage's vertices
// and edges by a sizing field. Mesh_3 is instantiated in this translation unit only (it is the
// costliest one of the tree to compile).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/exceptions.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/geometry/cage_self_intersections.h"
#include "core/harmonic/interior_mesh.h"
#include "core/util/errors.h"

namespace gc {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<Kernel, SurfaceMesh>;
// Sequential: the parallel refinement (TBB) gives a different mesh from run to run.
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 =
    CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// The grading: the target edge length is H (options.relativeSize * diameter) away from the cage;
// at a cage vertex it is kVertexSize * H (kReflexVertexSize at a vertex with a reflex edge), on a
// cage edge kEdgeSize * H (kReflexEdgeSize on a reflex edge: interior dihedral angle above pi,
// where the harmonic functions are singular), and it grows away from them by kGrowth per unit of
// distance, up to H.
constexpr double kVertexSize = 0.25;
constexpr double kReflexVertexSize = 0.15;
constexpr double kEdgeSize = 0.5;
constexpr double kReflexEdgeSize = 0.3;
constexpr double kGrowth = 0.4;
// Mesh_3's bounds are radii: the Delaunay ball of a facet (an equilateral triangle of edge h has
// circumradius h / sqrt(3)) and the circumsphere of a cell (a regular tetrahedron of edge h:
// h sqrt(6) / 4). The grading test checks that cells far from the cage then have longest edges
// between 0.7 H and 2 H.
constexpr double kFacetRadiusPerEdge = 0.58;
constexpr double kCellRadiusPerEdge = 0.61;
// Refinement stops (and the mesh is refused) past this many vertices (about 30 million cells,
// several GB): a guard against a size too small for memory and a refinement that does not end.
constexpr std::size_t kMaxVertices = 5'000'000;
// Exudation targets the cells with a dihedral angle below this (degrees).
constexpr double kSliverBound = 8.0;
// Exudation stops after max(this, the refinement's time) seconds.
constexpr double kExudeMinSeconds = 2.0;
// Mesh_3 runs at most this many times (see meshCageInterior).
constexpr int kAttempts = 4;

/// The target edge length at a point: min(H, h_f + kGrowth * distance(p, f)) over the cage's
/// vertices and edges f, evaluated through a grid of buckets holding the features whose graded
/// zone (where h_f + kGrowth * d < H) meets the bucket, so a query looks at a few features only.
class SizingField {
 public:
  SizingField(const Cage3& cage, double h) : h_(h) {
    // The cage's edges, with the faces on each side.
    std::vector<std::pair<int, int>> edges;
    std::vector<std::vector<std::size_t>> edgeFaces;
    std::unordered_map<long long, std::size_t> edgeIndex;
    const long long nv = static_cast<long long>(cage.numVertices());
    for (std::size_t j = 0; j < cage.numFaces(); ++j) {
      const auto& f = cage.faces[j];
      for (int k = 0; k < 3; ++k) {
        const int a = std::min(f[k], f[(k + 1) % 3]), b = std::max(f[k], f[(k + 1) % 3]);
        auto it = edgeIndex.find(a * nv + b);
        if (it == edgeIndex.end()) {
          it = edgeIndex.emplace(a * nv + b, edges.size()).first;
          edges.emplace_back(a, b);
          edgeFaces.emplace_back();
        }
        edgeFaces[it->second].push_back(j);
      }
    }
    // An edge is reflex when the face on one side, seen from the other, bends outward (its third
    // vertex lies on the outer side of the other face's plane).
    std::vector<bool> reflexVertex(cage.numVertices(), false);
    std::vector<bool> reflexEdge(edges.size(), false);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (edgeFaces[e].size() != 2) continue;
      const std::size_t f0 = edgeFaces[e][0], f1 = edgeFaces[e][1];
      const glm::dvec3 n = faceNormalScaled(cage, f0);
      const glm::dvec3& a = cage.vertices[std::size_t(edges[e].first)];
      for (int k = 0; k < 3; ++k) {
        const int o = cage.faces[f1][std::size_t(k)];
        if (o == edges[e].first || o == edges[e].second) continue;
        if (glm::dot(n, cage.vertices[std::size_t(o)] - a) > 1e-9 * glm::length(n) * h) {
          reflexEdge[e] = true;
          reflexVertex[std::size_t(edges[e].first)] = reflexVertex[std::size_t(edges[e].second)] = true;
        }
      }
    }
    for (std::size_t v = 0; v < cage.numVertices(); ++v)
      features_.push_back({cage.vertices[v], cage.vertices[v],
                           h * (reflexVertex[v] ? kReflexVertexSize : kVertexSize)});
    for (std::size_t e = 0; e < edges.size(); ++e)
      features_.push_back({cage.vertices[std::size_t(edges[e].first)],
                           cage.vertices[std::size_t(edges[e].second)],
                           h * (reflexEdge[e] ? kReflexEdgeSize : kEdgeSize)});
    buildGrid();
  }

  double operator()(const glm::dvec3& p) const {
    glm::ivec3 c = glm::ivec3(glm::floor((p - lo_) / bucket_));
    if (glm::any(glm::lessThan(c, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(c, n_)))
      return h_;
    double size = h_;
    for (int f : buckets_[index(c)]) {
      const Feature& ft = features_[std::size_t(f)];
      size = std::min(size, ft.size + kGrowth * distanceToSegment(p, ft.a, ft.b));
    }
    return size;
  }

 private:
  struct Feature {
    glm::dvec3 a, b;  // a segment (a == b for a vertex)
    double size;
  };

  static double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
  }

  std::size_t index(const glm::ivec3& c) const {
    return (std::size_t(c.z) * std::size_t(n_.y) + std::size_t(c.y)) * std::size_t(n_.x) +
           std::size_t(c.x);
  }

  void buildGrid() {
    // The widest graded zone: where min(size) + kGrowth * d < H.
    double minSize = h_;
    for (const auto& f : features_) minSize = std::min(minSize, f.size);
    const double reach = (h_ - minSize) / kGrowth;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const auto& f : features_) {
      lo = glm::min(lo, glm::min(f.a, f.b));
      hi = glm::max(hi, glm::max(f.a, f.b));
    }
    lo -= glm::dvec3(reach);
    hi += glm::dvec3(reach);
    // Buckets about as wide as the graded zone, at most 64 per axis.
    const glm::dvec3 extent = glm::max(hi - lo, glm::dvec3(1e-300));
    n_ = glm::clamp(glm::ivec3(glm::ceil(extent / std::max(reach, 1e-300))), glm::ivec3(1),
                    glm::ivec3(64));
    bucket_ = extent / glm::dvec3(n_);
    lo_ = lo;
    buckets_.assign(std::size_t(n_.x) * std::size_t(n_.y) * std::size_t(n_.z), {});
    for (std::size_t i = 0; i < features_.size(); ++i) {
      const Feature& f = features_[i];
      const double r = (h_ - f.size) / kGrowth;
      const glm::ivec3 c0 = glm::clamp(glm::ivec3(glm::floor((glm::min(f.a, f.b) - r - lo_) / bucket_)),
                                       glm::ivec3(0), n_ - 1);
      const glm::ivec3 c1 = glm::clamp(glm::ivec3(glm::floor((glm::max(f.a, f.b) + r - lo_) / bucket_)),
                                       glm::ivec3(0), n_ - 1);
      for (int z = c0.z; z <= c1.z; ++z)
        for (int y = c0.y; y <= c1.y; ++y)
          for (int x = c0.x; x <= c1.x; ++x) buckets_[index({x, y, z})].push_back(int(i));
    }
  }

  double h_;
  std::vector<Feature> features_;
  glm::dvec3 lo_{0.0}, bucket_{1.0};
  glm::ivec3 n_{1};
  std::vector<std::vector<int>> buckets_;
};

/// A Mesh_3 sizing field (edges, facets or cells): the target edge length times a factor.
struct MeshSizing {
  using FT = Kernel::FT;
  const SizingField* field;
  double factor;
  FT operator()(const Point& p, const int /*dim*/, const Domain::Index& /*index*/) const {
    return factor * (*field)(glm::dvec3(p.x(), p.y(), p.z()));
  }
};

void checkCancel(const InteriorMeshOptions& options) {
  if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed))
    throw Cancelled();
}

/// The cage as a CGAL surface mesh (face k = cage face k); InvalidInput where Mesh_3 cannot take
/// it: a non-manifold or open surface, a degenerate face, faces that intersect.
SurfaceMesh toSurfaceMesh(const Cage3& cage, double diameter) {
  SurfaceMesh mesh;
  std::vector<SurfaceMesh::Vertex_index> vs;
  vs.reserve(cage.numVertices());
  for (const auto& v : cage.vertices) vs.push_back(mesh.add_vertex(Point(v.x, v.y, v.z)));
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const auto& f = cage.faces[j];
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || std::size_t(f[k]) >= cage.numVertices())
        throw InvalidInput("the cage's face " + std::to_string(j) + " has a vertex index out of range");
    if (glm::length(faceNormalScaled(cage, j)) <= 1e-14 * diameter * diameter)
      throw InvalidInput("the cage's face " + std::to_string(j) +
                         " is degenerate (zero area): the interior cannot be meshed");
    const auto face = mesh.add_face(vs[std::size_t(f[0])], vs[std::size_t(f[1])], vs[std::size_t(f[2])]);
    if (face == SurfaceMesh::null_face())
      throw InvalidInput("the cage is not a manifold surface at face " + std::to_string(j) +
                         " (an edge with more than two faces, or a vertex where two sheets touch): "
                         "the interior cannot be meshed");
  }
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h))
      throw InvalidInput("the cage is not closed (an edge with one face): the interior cannot be meshed");
  const SelfIntersections crossings = findSelfIntersections(cage, 1);
  if (crossings.any())
    throw InvalidInput("the cage's " + describeSelfIntersections(crossings, 3) +
                       ": the interior cannot be meshed");
  return mesh;
}

/// The distance from p to the triangle abc (not degenerate).
double distanceToTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                          const glm::dvec3& c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const double height = glm::dot(p - a, n);
  const glm::dvec3 q = p - height * n;
  if (glm::dot(glm::cross(b - a, q - a), n) >= 0 && glm::dot(glm::cross(c - b, q - b), n) >= 0 &&
      glm::dot(glm::cross(a - c, q - c), n) >= 0)
    return std::abs(height);
  auto toSegment = [&](const glm::dvec3& u, const glm::dvec3& v) {
    const double t = std::clamp(glm::dot(p - u, v - u) / glm::dot(v - u, v - u), 0.0, 1.0);
    return glm::length(p - (u + t * (v - u)));
  };
  return std::min({toSegment(a, b), toSegment(b, c), toSegment(c, a)});
}

/// One run of Mesh_3 (protection of the edges, refinement, exudation) with the sizes scaled by
/// `scale` and the generators seeded with `seed`; the cells of the complex and the vertices they
/// use, numbered in the order met.
SimplexMesh<3> refine(const Cage3& cage, const Domain& domain, const SizingField& field,
                      double scale, int seed, CGAL::Random& domainRandom,
                      const InteriorMeshOptions& options) {
  // Fixed seeds: the domain's random points and CGAL's default generator (used by Mesh_3's
  // initialisation), so the same cage gives the same mesh every time.
  domainRandom = CGAL::Random(unsigned(seed));
  CGAL::get_default_random() = CGAL::Random(unsigned(seed));
  namespace params = CGAL::parameters;
  const Criteria criteria(
      params::edge_size = MeshSizing{&field, scale}, params::facet_angle = 25.0,
      params::facet_size = MeshSizing{&field, scale * kFacetRadiusPerEdge},
      params::facet_topology = CGAL::FACET_VERTICES_ON_SAME_SURFACE_PATCH_WITH_ADJACENCY_CHECK,
      params::cell_radius_edge_ratio = 3.0,
      params::cell_size = MeshSizing{&field, scale * kCellRadiusPerEdge});

  CGAL::Mesh_error_code error = CGAL::CGAL_MESH_3_NO_ERROR;
  // Mesh_3 only reads the flag (its refinement loops test it between steps).
  auto* stop = const_cast<std::atomic<bool>*>(options.cancel);
  // No perturbation, and exudation below (on the slivers only): in make_mesh_3 both work until a
  // limit of the refinement's own duration, which would make the mesh depend on the machine.
  CGAL::Real_timer timer;
  timer.start();
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(
      domain, criteria, params::features(domain), params::no_perturb(),
      params::no_exude(),
      params::mesh_3_options(params::pointer_to_stop_atomic_boolean = stop,
                             params::maximal_number_of_vertices = kMaxVertices,
                             params::pointer_to_error_code = &error));
  checkCancel(options);
  if (error == CGAL::CGAL_MESH_3_MAXIMAL_NUMBER_OF_VERTICES_REACHED)
    throw InvalidInput("the interior mesh would have more than " + std::to_string(kMaxVertices) +
                       " vertices: the mesh size " + std::to_string(options.relativeSize) +
                       " is too small for this cage");
  // Exudation of the slivers only (cells with a dihedral angle under kSliverBound): it removes the
  // flat cells Mesh_3 leaves on planar faces at about 2% of the refinement's time (exuding every
  // cell, sliver_bound 0, took three times the refinement). Its time limit is only a guard: on
  // the 33 x 3.65 x 3.65 box of the shared data it ran in exact arithmetic for minutes; where it
  // stops early the mesh can depend on the machine's speed (flat cells left are caught below).
  const double refineSeconds = timer.time();
  CGAL::exude_mesh_3(c3t3, params::time_limit = std::max(kExudeMinSeconds, refineSeconds),
                     params::sliver_bound = kSliverBound);
  checkCancel(options);

  // The cells' boundary must be the restricted surface (facets on one patch each): near some
  // corners of real cages Mesh_3 leaves a cell facet that cuts across the corner instead.
  std::size_t offSurface = 0;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for (int i = 0; i < 4; ++i)
      if (!c3t3.is_in_complex(c->neighbor(i)) && !c3t3.is_in_complex(c, i)) ++offSurface;
  if (offSurface > 0)
    throw CGAL::Failure_exception("GreenCage", "", __FILE__, __LINE__,
                                  std::to_string(offSurface) +
                                      " boundary facets of the cells are off the cage's faces");

  // Surface patch -> cage face (each face is a patch of its own: see detect_features(0) above).
  // polyhedra() is the domain's copy of the surface (undocumented but public in CGAL 5.5).
  const SurfaceMesh& stored = domain.polyhedra().front();
  const auto patchOf = get(CGAL::face_patch_id_t<int>(), stored);
  std::unordered_map<int, int> patchFace;
  for (const auto f : stored.faces()) patchFace[get(patchOf, f)] = int(f.idx());
  // A vertex Mesh_3 put on a surface patch is constructed as the crossing of a Voronoi edge with
  // the face, which can be off the face's plane (seen: 7.5e-8 of the diameter, where the edge is
  // very long); it is projected back onto the plane, so boundary facets lie on the cage faces.
  auto onSurface = [&](const Tr::Vertex_handle v, glm::dvec3 p) {
    if (c3t3.in_dimension(v) != 2) return p;
    const auto it = patchFace.find(domain.surface_patch_index(c3t3.index(v)));
    if (it == patchFace.end()) return p;
    const glm::dvec3 n = faceNormal(cage, std::size_t(it->second));
    const glm::dvec3& a = cage.vertices[std::size_t(cage.faces[std::size_t(it->second)][0])];
    return p - glm::dot(p - a, n) * n;
  };

  const Tr& tr = c3t3.triangulation();
  SimplexMesh<3> out;
  std::unordered_map<Tr::Vertex_handle, int, CGAL::Handle_hash_function> node;
  out.cells.reserve(std::size_t(c3t3.number_of_cells_in_complex()));
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    SimplexMesh<3>::Cell cell;
    for (int k = 0; k < 4; ++k) {
      const Tr::Vertex_handle v = c->vertex(k);
      auto it = node.find(v);
      if (it == node.end()) {
        it = node.emplace(v, int(out.nodes.size())).first;
        const auto& p = tr.point(v).point();
        out.nodes.push_back(onSurface(v, glm::dvec3(p.x(), p.y(), p.z())));
      }
      cell[std::size_t(k)] = it->second;
    }
    out.cells.push_back(cell);
  }
  if (out.cells.empty())
    throw InvalidInput("the interior mesh of the cage is empty (is the cage inside out?)");

  // Every boundary facet must lie on the cage face of its patch: near some corners of real cages
  // Mesh_3 keeps a surface facet whose vertices are on different faces (cutting the corner).
  const double tolerance = 1e-9 * cageDiameter(cage);
  std::size_t offFace = 0;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for (int i = 0; i < 4; ++i) {
      if (c3t3.is_in_complex(c->neighbor(i))) continue;
      const auto it = patchFace.find(c3t3.surface_patch_index(c, i));
      if (it == patchFace.end()) {
        ++offFace;
        continue;
      }
      const auto& f = cage.faces[std::size_t(it->second)];
      for (int k = 1; k < 4; ++k) {
        const glm::dvec3& p = out.nodes[std::size_t(node.at(c->vertex((i + k) & 3)))];
        if (distanceToTriangle(p, cage.vertices[std::size_t(f[0])], cage.vertices[std::size_t(f[1])],
                               cage.vertices[std::size_t(f[2])]) > tolerance) {
          ++offFace;
          break;
        }
      }
    }
  if (offFace > 0)
    throw CGAL::Failure_exception("GreenCage", "", __FILE__, __LINE__,
                                  std::to_string(offFace) +
                                      " boundary facets are not on their cage face");
  return out;
}

/// A description of the first flat cell (volume below 1e-12 of its longest edge cubed), or "".
std::string flatCell(const SimplexMesh<3>& m) {
  for (std::size_t i = 0; i < m.numCells(); ++i) {
    const auto& c = m.cells[i];
    const glm::dvec3 a = m.nodes[std::size_t(c[0])], b = m.nodes[std::size_t(c[1])],
                     d = m.nodes[std::size_t(c[2])], e = m.nodes[std::size_t(c[3])];
    const double longest = std::sqrt(std::max({glm::dot(b - a, b - a), glm::dot(d - a, d - a),
                                               glm::dot(e - a, e - a), glm::dot(d - b, d - b),
                                               glm::dot(e - b, e - b), glm::dot(e - d, e - d)}));
    const double volume = std::abs(glm::dot(b - a, glm::cross(d - a, e - a))) / 6.0;
    if (!(volume > 1e-12 * longest * longest * longest))
      return "cell " + std::to_string(i) + " is flat";
  }
  return {};
}

}  // namespace

SimplexMesh<3> meshCageInterior(const Cage3& cage, const InteriorMeshOptions& options) {
  if (!(options.relativeSize > 0.0) || !std::isfinite(options.relativeSize))
    throw InvalidInput("the interior mesh size must be a positive number (relative to the cage "
                       "diameter), not " + std::to_string(options.relativeSize));
  if (cage.numFaces() < 4) throw InvalidInput("the cage has fewer than 4 faces");
  for (const auto& v : cage.vertices)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw InvalidInput("the cage has a vertex that is not a finite number");
  const double diameter = cageDiameter(cage);
  if (!(diameter > 0.0)) throw InvalidInput("the cage has zero size");
  checkCancel(options);

  const SurfaceMesh surface = toSurfaceMesh(cage, diameter);
  checkCancel(options);

  CGAL::Random random(0);
  Domain domain(surface, &random);
  // An angle bound of 0 makes every edge a feature, so every face is a surface patch of its own.
  domain.detect_features(0.0);
  checkCancel(options);

  const SizingField field(cage, options.relativeSize * diameter);
  // CGAL 5.5's Mesh_3 can stop on an inconsistency of its inexact constructions ("a facet is not
  // in conflict with its refinement point"; seen on the 110-vertex ellipsoid cage at size 0.04; a
  // related crash was fixed upstream in CGAL pull request 9005) or leave a flat cell;
  // then it is run again with slightly smaller sizes and another seed (each attempt deterministic).
  std::string failure;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    try {
      SimplexMesh<3> out = refine(cage, domain, field, 1.0 - 0.03 * attempt, attempt, random, options);
      const std::string flat = flatCell(out);
      if (flat.empty()) return out;
      failure = flat;
    } catch (const CGAL::Failure_exception& e) {
      failure = e.message().empty() ? std::string(e.what()) : e.message();
    }
    checkCancel(options);
  }
  throw InvalidInput("CGAL Mesh_3 could not mesh the interior of this cage (" +
                     failure.substr(0, failure.find('\n')) + ")");
}

}  // namespace gc
