// The tetrahedral mesh of a 3D cage's interior, made with Gmsh 4.8 (its C++ API, libgmsh): each
// cage vertex a geometric point, each cage edge a line, each cage face a plane surface of the
// built-in kernel, a volume per outer shell (with the cavities inside it as holes). The lines and
// faces are meshed first, then the volume by Gmsh's Delaunay mesher, which keeps the faces' mesh
// (boundary recovery), so each cage vertex is a mesh node and each cage face the union of the
// boundary facets on it by construction (checked below all the same). Graded toward the cage's
// vertices and edges by a sizing field that Gmsh queries through its size callback.
// (CGAL Mesh_3, used before, refused several real cages: boundary facets cutting across corners,
// flat cells left on long boxes.)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/union_find.h"
#include "core/geometry/winding_number.h"
#include "core/harmonic/interior_mesh.h"
#include "core/util/errors.h"

namespace gc {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// The grading: the target edge length is H (options.relativeSize * diameter) away from the cage;
// at a cage vertex it is kVertexSize * H (kReflexVertexSize at a vertex with a reflex edge), on a
// cage edge kEdgeSize * H, and it grows away from them by kGrowth per unit of distance, up to H.
// Toward a reflex edge (interior dihedral angle w above pi) the harmonic functions behave like
// r^l, l = pi / w, whose second derivatives grow like l (1 - l) r^(l - 2): the P1 error of a cell
// of size h at distance r, about h^2 l (1 - l) r^(l - 2), is that of the bulk (H^2) where
// h = H (r / R)^(1 - l / 2), R = kReflexRadius * diameter * (l (1 - l) / (2/9))^(1 / (2 - l))
// (2/9 is l (1 - l) for the right-angled reentrant edge, l = 2/3; R shrinks to 0 as w nears pi),
// down to kReflexEdgeSize * H on the edge itself.
// Measured on the L-shaped prism (scripts/harmonic_error_3d.py, README): with the edges at 0.5 H
// growing by 0.4 and no power law, the default size missed 5e-3 (1.3e-2 in the bulk, 2e-2 beside
// the reentrant edge at size 0.03); these constants meet it at 0.02.
constexpr double kVertexSize = 0.25;
constexpr double kReflexVertexSize = 0.15;
constexpr double kEdgeSize = 0.3;
constexpr double kReflexEdgeSize = 0.05;
constexpr double kGrowth = 0.3;
constexpr double kReflexRadius = 0.1;
// The mesh is refused before meshing when the cells away from the cage alone (its volume over
// the volume of a regular tetrahedron of edge H) would be more than this many: a guard against a
// size too small for memory.
constexpr double kMaxCells = 30e6;

/// The target edge length at a point: the smallest over the cage's vertices and edges f of
/// h_f + kGrowth * distance(p, f), or for a reflex edge max(h_f, H (distance / R_f)^a_f), and H;
/// evaluated through a grid of buckets holding the features whose graded zone (where the size is
/// below H) meets the bucket, so a query looks at a few features only.
class SizingField {
 public:
  SizingField(const Cage3& cage, double h) : h_(h) {
    const double diameter = cageDiameter(cage);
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
    // vertex lies on the outer side of the other face's plane); its interior angle is then pi
    // plus the angle between the faces' normals.
    std::vector<bool> reflexVertex(cage.numVertices(), false);
    std::vector<double> reflexAngle(edges.size(), 0.0);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (edgeFaces[e].size() != 2) continue;
      const std::size_t f0 = edgeFaces[e][0], f1 = edgeFaces[e][1];
      const glm::dvec3 n = faceNormalScaled(cage, f0);
      const glm::dvec3& a = cage.vertices[std::size_t(edges[e].first)];
      for (int k = 0; k < 3; ++k) {
        const int o = cage.faces[f1][std::size_t(k)];
        if (o == edges[e].first || o == edges[e].second) continue;
        if (glm::dot(n, cage.vertices[std::size_t(o)] - a) > 1e-9 * glm::length(n) * h) {
          const double c = glm::dot(faceNormal(cage, f0), faceNormal(cage, f1));
          reflexAngle[e] = kPi + std::acos(std::clamp(c, -1.0, 1.0));
          reflexVertex[std::size_t(edges[e].first)] = reflexVertex[std::size_t(edges[e].second)] = true;
        }
      }
    }
    for (std::size_t v = 0; v < cage.numVertices(); ++v)
      features_.push_back({cage.vertices[v], cage.vertices[v],
                           h * (reflexVertex[v] ? kReflexVertexSize : kVertexSize), 0.0, 1.0});
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const glm::dvec3 &a = cage.vertices[std::size_t(edges[e].first)],
                       &b = cage.vertices[std::size_t(edges[e].second)];
      features_.push_back({a, b, h * kEdgeSize, 0.0, 1.0});
      if (reflexAngle[e] > 0.0) {
        const double l = kPi / reflexAngle[e];
        const double radius = kReflexRadius * diameter *
                              std::pow(l * (1.0 - l) / (2.0 / 9.0), 1.0 / (2.0 - l));
        if (radius > 0.0) features_.push_back({a, b, h * kReflexEdgeSize, radius, 1.0 - 0.5 * l});
      }
    }
    buildGrid();
  }

  /// H, the size away from the cage.
  double largest() const { return h_; }

  double operator()(const glm::dvec3& p) const {
    glm::ivec3 c = glm::ivec3(glm::floor((p - lo_) / bucket_));
    if (glm::any(glm::lessThan(c, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(c, n_)))
      return h_;
    double size = h_;
    for (int f : buckets_[index(c)]) size = std::min(size, features_[std::size_t(f)].size(p, h_));
    return size;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;

  static double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
  }

  struct Feature {
    glm::dvec3 a, b;  // a segment (a == b for a vertex)
    double least;     // the size on the feature
    double radius;    // 0: the size grows linearly; else the distance where the power law gives H
    double power;
    double size(const glm::dvec3& p, double h) const {
      const double d = distanceToSegment(p, a, b);
      if (radius == 0.0) return least + kGrowth * d;
      return std::max(least, h * std::pow(d / radius, power));
    }
    /// The distance beyond which the size is H or more.
    double reach(double h) const { return radius == 0.0 ? (h - least) / kGrowth : radius; }
  };

  std::size_t index(const glm::ivec3& c) const {
    return (std::size_t(c.z) * std::size_t(n_.y) + std::size_t(c.y)) * std::size_t(n_.x) +
           std::size_t(c.x);
  }

  void buildGrid() {
    // The widest graded zone.
    double reach = 0.0;
    for (const auto& f : features_) reach = std::max(reach, f.reach(h_));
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
      const double r = f.reach(h_);
      if (!(r > 0.0)) continue;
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

void checkCancel(const InteriorMeshOptions& options) {
  if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed))
    throw Cancelled();
}

/// InvalidInput for a cage whose interior cannot be meshed: a non-manifold or open surface (found
/// by building it as a CGAL surface mesh, face k = cage face k), a degenerate face, faces that
/// intersect.
void checkMeshable(const Cage3& cage, double diameter) {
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

/// The cage's shells (connected sets of faces; closed, since the cage is a closed manifold), each
/// with its signed volume, and for each outer shell (positive volume) the cavities (negative)
/// whose nearest enclosing outer shell it is.
struct Shells {
  std::vector<std::vector<int>> faces;
  std::vector<double> volume;
  std::vector<std::vector<std::size_t>> cavities;  // indexed like faces; empty for cavities
};

Shells findShells(const Cage3& cage) {
  // The faces joined through their shared vertices (the surface is a manifold: two shells do not
  // share a vertex).
  UnionFind parts = vertexComponents(cage.numVertices(), cage.faces);
  Shells s;
  std::unordered_map<int, std::size_t> shellOf;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const int r = parts.find(cage.faces[j][0]);
    auto it = shellOf.find(r);
    if (it == shellOf.end()) {
      it = shellOf.emplace(r, s.faces.size()).first;
      s.faces.emplace_back();
    }
    s.faces[it->second].push_back(int(j));
  }
  for (const auto& faces : s.faces) s.volume.push_back(signedMeasure(cage, faces));
  s.cavities.assign(s.faces.size(), {});
  for (std::size_t c = 0; c < s.faces.size(); ++c) {
    if (s.volume[c] > 0) continue;
    // The smallest outer shell around one of the cavity's vertices (the shells do not cross).
    const glm::dvec3& p = cage.vertices[std::size_t(cage.faces[std::size_t(s.faces[c][0])][0])];
    std::size_t best = s.faces.size();
    for (std::size_t o = 0; o < s.faces.size(); ++o)
      if (s.volume[o] > 0 && windingNumber(cage, p, s.faces[o]) > 0.5 &&
          (best == s.faces.size() || s.volume[o] < s.volume[best]))
        best = o;
    if (best == s.faces.size())
      throw InvalidInput("the cage has an inward-facing shell that no outward-facing one encloses "
                         "(is the cage inside out?): the interior cannot be meshed");
    s.cavities[best].push_back(c);
  }
  return s;
}

/// Gmsh's state is global (one model at a time, options): meshes are made one at a time.
std::mutex& gmshMutex() {
  static std::mutex m;
  return m;
}

/// Clears Gmsh's model when leaving the scope (a mesh done, refused or cancelled).
struct GmshModelScope {
  GmshModelScope() {
    // Initialised for each mesh (and finalised after), so no state is left from an earlier mesh;
    // C's generator (which Gmsh uses) reseeded.
    gmsh::initialize(0, nullptr, false);
    std::srand(1);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    // One thread, so the mesh does not depend on the machine.
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
    // The sizes come from the callback only.
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    // Frontal-Delaunay on the faces, Delaunay in the volume, its quality optimisation on. (HXT,
    // Mesh.Algorithm3D 10, is 2 to 8 times faster but not deterministic: a second mesh of the same
    // cage in a process differs from the first, even after finalize and initialize.)
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    gmsh::option::setNumber("Mesh.Algorithm3D", 1);
    gmsh::option::setNumber("Mesh.Optimize", 1);
    // The lines' sizes integrated to 1e-3, not 1e-9: 20 times faster (0.65 s to 0.036 s for the
    // 216-face cage of `bench`), the same nodes but for a few.
    gmsh::option::setNumber("Mesh.LcIntegrationPrecision", 1e-3);
    gmsh::model::add("greencage");
  }
  ~GmshModelScope() {
    try {
      gmsh::finalize();
    } catch (...) {
    }
  }
  GmshModelScope(const GmshModelScope&) = delete;
  GmshModelScope& operator=(const GmshModelScope&) = delete;
};

/// The text of an exception Gmsh's API threw (it throws its last error message as a string).
std::string gmshFailure(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::string& s) {
    return s;
  } catch (const char* s) {
    return s;
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "unknown error";
  }
}

/// Builds the model and meshes it (every entity tag is its cage index + 1: points are vertices,
/// plane surfaces faces; lines are numbered in the order met); the tetrahedra, each positively
/// oriented, over the nodes they use, numbered in the order met.
SimplexMesh<3> meshWithGmsh(const Cage3& cage, const Shells& shells, const SizingField& field,
                            const InteriorMeshOptions& options) {
  namespace geo = gmsh::model::geo;
  for (std::size_t i = 0; i < cage.numVertices(); ++i)
    geo::addPoint(cage.vertices[i].x, cage.vertices[i].y, cage.vertices[i].z, 0.0, int(i) + 1);
  std::unordered_map<long long, int> lineOf;
  const long long nv = static_cast<long long>(cage.numVertices());
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const auto& f = cage.faces[j];
    std::vector<int> loop;
    for (int k = 0; k < 3; ++k) {
      const int a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
      const long long key = std::min(a, b) * nv + std::max(a, b);
      auto it = lineOf.find(key);
      if (it == lineOf.end())
        it = lineOf.emplace(key, geo::addLine(std::min(a, b) + 1, std::max(a, b) + 1)).first;
      loop.push_back(a < b ? it->second : -it->second);
    }
    geo::addPlaneSurface({geo::addCurveLoop(loop)}, int(j) + 1);
  }
  std::vector<int> shellLoop(shells.faces.size());
  for (std::size_t s = 0; s < shells.faces.size(); ++s) {
    std::vector<int> surfaces;
    for (int j : shells.faces[s]) surfaces.push_back(j + 1);
    shellLoop[s] = geo::addSurfaceLoop(surfaces);
  }
  std::vector<int> volumes;
  for (std::size_t s = 0; s < shells.faces.size(); ++s) {
    if (shells.volume[s] <= 0) continue;
    std::vector<int> loops{shellLoop[s]};
    for (std::size_t c : shells.cavities[s]) loops.push_back(shellLoop[c]);
    volumes.push_back(geo::addVolume(loops));
  }
  geo::synchronize();
  // Gmsh cannot be interrupted within a step (an exception from the size callback ends the
  // process): the flag is looked at between the steps (lines, faces, volume), and once it is set
  // the callback asks for cells much larger than the cage on the lines and faces, so those left
  // are done fast. Not in the volume: the refinement, left with small cells beside large ones,
  // then took longer than it would have (cube at size 0.012: 20 s after a cancel at 2 s, against
  // 13 s without one), so a cancel there waits for the volume's mesh.
  const double cancelledSize = 1e3 * field.largest();
  gmsh::model::mesh::setSizeCallback(
      [&field, &options, cancelledSize](int dim, int, double x, double y, double z) {
        if (dim < 3 && options.cancel != nullptr &&
            options.cancel->load(std::memory_order_relaxed))
          return cancelledSize;
        return field(glm::dvec3(x, y, z));
      });

  for (int dim = 1; dim <= 3; ++dim) {
    gmsh::model::mesh::generate(dim);
    checkCancel(options);
  }

  // The nodes: all of them, then those of each face projected onto its plane (Gmsh's are placed
  // through the face's parametrisation, off the plane by rounding).
  std::vector<std::size_t> tags;
  std::vector<double> xyz, parametric;
  gmsh::model::mesh::getNodes(tags, xyz, parametric, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> position;
  for (std::size_t i = 0; i < tags.size(); ++i) position.emplace(tags[i], i);
  std::vector<glm::dvec3> points(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i)
    points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  std::vector<std::size_t> faceTags;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    std::vector<double> faceXyz;
    gmsh::model::mesh::getNodes(faceTags, faceXyz, parametric, 2, int(j) + 1, false, false);
    const glm::dvec3 n = faceNormal(cage, j);
    const glm::dvec3& a = cage.vertices[std::size_t(cage.faces[j][0])];
    for (std::size_t t : faceTags) {
      glm::dvec3& p = points[position.at(t)];
      p -= glm::dot(p - a, n) * n;
    }
  }
  // The cage's vertices are the nodes of its points, exactly.
  std::vector<std::size_t> vertexTag(cage.numVertices());
  for (std::size_t i = 0; i < cage.numVertices(); ++i) {
    std::vector<double> pointXyz;
    gmsh::model::mesh::getNodes(faceTags, pointXyz, parametric, 0, int(i) + 1, false, false);
    if (faceTags.size() != 1)
      throw InvalidInput("Gmsh did not keep the cage's vertex " + std::to_string(i) +
                         " as a node of the interior mesh");
    vertexTag[i] = faceTags[0];
    points[position.at(vertexTag[i])] = cage.vertices[i];
  }

  SimplexMesh<3> out;
  std::unordered_map<std::size_t, int> node;
  auto nodeOf = [&](std::size_t tag) {
    auto it = node.find(tag);
    if (it == node.end()) {
      it = node.emplace(tag, int(out.nodes.size())).first;
      out.nodes.push_back(points[position.at(tag)]);
    }
    return it->second;
  };
  std::vector<std::size_t> elementTags, elementNodes;
  for (int v : volumes) {
    // (getElementsByType appends to its vectors.)
    elementTags.clear();
    elementNodes.clear();
    gmsh::model::mesh::getElementsByType(4, elementTags, elementNodes, v);
    for (std::size_t e = 0; e + 4 <= elementNodes.size(); e += 4) {
      SimplexMesh<3>::Cell cell;
      for (std::size_t k = 0; k < 4; ++k) cell[k] = nodeOf(elementNodes[e + k]);
      const glm::dvec3& a = out.nodes[std::size_t(cell[0])];
      if (glm::dot(out.nodes[std::size_t(cell[1])] - a,
                   glm::cross(out.nodes[std::size_t(cell[2])] - a, out.nodes[std::size_t(cell[3])] - a)) < 0)
        std::swap(cell[2], cell[3]);
      out.cells.push_back(cell);
    }
  }
  if (out.cells.empty())
    throw InvalidInput("the interior mesh of the cage is empty (is the cage inside out?)");
  for (std::size_t i = 0; i < cage.numVertices(); ++i) {
    if (node.find(vertexTag[i]) == node.end())
      throw InvalidInput("the cage's vertex " + std::to_string(i) +
                         " is not a node of Gmsh's interior mesh");
  }

  // The boundary facets of the cells (those of one cell) must be the triangles Gmsh made on the
  // cage's faces, each once.
  using Facet = std::array<int, 3>;
  struct FacetHash {
    std::size_t operator()(const Facet& f) const {
      return (std::size_t(f[0]) * 73856093u) ^ (std::size_t(f[1]) * 19349663u) ^
             (std::size_t(f[2]) * 83492791u);
    }
  };
  auto sorted = [](Facet f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  std::unordered_map<Facet, int, FacetHash> count;
  count.reserve(out.cells.size() * 3);
  for (const auto& c : out.cells)
    for (int skip = 0; skip < 4; ++skip) {
      Facet f;
      for (int i = 0, k = 0; i < 4; ++i)
        if (i != skip) f[std::size_t(k++)] = c[std::size_t(i)];
      ++count[sorted(f)];
    }
  std::size_t boundary = 0, overfull = 0;
  for (const auto& [f, n] : count) {
    if (n == 1) ++boundary;
    if (n > 2) ++overfull;
  }
  std::size_t onFaces = 0, missing = 0;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    elementTags.clear();
    elementNodes.clear();
    gmsh::model::mesh::getElementsByType(2, elementTags, elementNodes, int(j) + 1);
    for (std::size_t e = 0; e + 3 <= elementNodes.size(); e += 3) {
      Facet f;
      bool known = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const auto it = node.find(elementNodes[e + k]);
        if (it == node.end()) {
          known = false;
          break;
        }
        f[k] = it->second;
      }
      const auto it = known ? count.find(sorted(f)) : count.end();
      if (it != count.end() && it->second == 1)
        ++onFaces;
      else
        ++missing;
    }
  }
  if (overfull > 0 || missing > 0 || onFaces != boundary)
    throw InvalidInput("Gmsh's interior mesh does not conform to the cage (" +
                       std::to_string(boundary) + " boundary facets, " + std::to_string(onFaces) +
                       " of them on the cage's faces; " + std::to_string(missing) +
                       " face triangles not boundary facets, " + std::to_string(overfull) +
                       " facets of more than two cells)");
  return out;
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

  checkMeshable(cage, diameter);
  checkCancel(options);
  const Shells shells = findShells(cage);
  const double volume = signedMeasure(cage);
  if (!(volume > 0.0))
    throw InvalidInput("the interior mesh of the cage is empty (is the cage inside out?)");
  const double h = options.relativeSize * diameter;
  const double bulkCells = volume / (h * h * h / (6.0 * std::sqrt(2.0)));
  if (bulkCells > kMaxCells)
    throw InvalidInput("the interior mesh would have more than " +
                       std::to_string(static_cast<long long>(kMaxCells)) +
                       " cells: the mesh size " + std::to_string(options.relativeSize) +
                       " is too small for this cage");
  const SizingField field(cage, h);
  checkCancel(options);

  std::lock_guard<std::mutex> lock(gmshMutex());
  checkCancel(options);
  SimplexMesh<3> out;
  std::string failure;
  try {
    GmshModelScope scope;
    out = meshWithGmsh(cage, shells, field, options);
  } catch (const Error&) {
    throw;
  } catch (...) {
    failure = gmshFailure(std::current_exception());
  }
  if (!failure.empty())
    throw InvalidInput("Gmsh could not mesh the interior of this cage (" +
                       failure.substr(0, failure.find('\n')) + ")");
  const std::string flat = flatCell(out);
  if (!flat.empty())
    throw InvalidInput("Gmsh's interior mesh of this cage has a flat cell (" + flat + ")");
  return out;
}

}  // namespace gc
