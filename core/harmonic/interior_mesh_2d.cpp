// The 2D interior mesh: CGAL's constrained Delaunay triangulation of the cage edges, refined by
// Delaunay_mesher_2 under an angle bound and a size field graded toward the cage vertices.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/harmonic/cage_edge_intersections.h"
#include "core/harmonic/interior_mesh.h"
#include "core/harmonic/mesh_size_field_2d.h"
#include "core/util/errors.h"

namespace gc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Point = Kernel::Point_2;

/// Delaunay_mesher_2's criteria with the size bound h(x) of a MeshSizeField at the triangle's
/// centroid: a triangle is imperatively bad when its longest edge exceeds h, bad when its
/// smallest angle's squared sine is under the aspect bound.
class GradedCriteria {
 public:
  using Quality = CGAL::Delaunay_mesh_size_criteria_2<Cdt>::Quality;

  GradedCriteria(double aspectBound, const MeshSizeField2* field)
      : aspectBound_(aspectBound), field_(field) {}

  class Is_bad {
   public:
    Is_bad(double aspectBound, const MeshSizeField2* field) : B_(aspectBound), field_(field) {}

    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < B_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

    CGAL::Mesh_2::Face_badness operator()(const Cdt::Face_handle& fh, Quality& q) const {
      const Point& pa = fh->vertex(0)->point();
      const Point& pb = fh->vertex(1)->point();
      const Point& pc = fh->vertex(2)->point();
      const double a = CGAL::to_double(CGAL::squared_distance(pb, pc));
      const double b = CGAL::to_double(CGAL::squared_distance(pc, pa));
      const double c = CGAL::to_double(CGAL::squared_distance(pa, pb));
      const double longest = std::max({a, b, c});
      const double second = a + b + c - longest - std::min({a, b, c});
      const glm::dvec2 centroid((pa.x() + pb.x() + pc.x()) / 3.0, (pa.y() + pb.y() + pc.y()) / 3.0);
      const double h = field_->size(centroid);
      q.second = longest / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area2 = 2.0 * CGAL::to_double(CGAL::area(pa, pb, pc));
      q.first = area2 * area2 / (longest * second);
      return q.sine() < B_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double B_;
    const MeshSizeField2* field_;
  };

  Is_bad is_bad_object() const { return Is_bad(aspectBound_, field_); }

 private:
  double aspectBound_;
  const MeshSizeField2* field_;
};

using Mesher = CGAL::Delaunay_mesher_2<Cdt, GradedCriteria>;

/// Marks the faces inside the cage: odd nesting depth, counted in constraint crossings from the
/// infinite face (outer loops and holes alike).
void markDomain(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(false);
  std::unordered_map<Cdt::Face_handle, int> depth;
  std::queue<Cdt::Face_handle> next;  // faces of the current depth's border, to flood from
  next.push(cdt.infinite_face());
  depth[cdt.infinite_face()] = 0;
  std::vector<Cdt::Face_handle> frontier;
  while (!next.empty()) {
    // Flood the region of next's faces without crossing constraints; faces across one go to the
    // frontier with depth + 1.
    while (!next.empty()) {
      const Cdt::Face_handle f = next.front();
      next.pop();
      const int d = depth[f];
      f->set_in_domain(d % 2 == 1);
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (depth.count(n)) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          frontier.push_back(n);
          continue;
        }
        depth[n] = d;
        next.push(n);
      }
    }
    for (const Cdt::Face_handle& f : frontier) {
      if (depth.count(f)) continue;
      // The face across a constraint from a face of depth d (the lowest neighbour's + 1).
      int d = std::numeric_limits<int>::max();
      for (int i = 0; i < 3; ++i) {
        const auto it = depth.find(f->neighbor(i));
        if (it != depth.end()) d = std::min(d, it->second);
      }
      depth[f] = d + 1;
      next.push(f);
    }
    frontier.clear();
  }
}

void checkCancel(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

}  // namespace

SimplexMesh<2> meshCageInterior(const Cage2& cage, const InteriorMeshOptions& options) {
  if (cage.numFaces() < 3)
    throw InvalidInput("the cage is not closed: harmonic coordinates need a cage interior");
  if (!(options.relativeSize > 0.0 && options.relativeSize <= 1.0))
    throw InvalidInput("the interior mesh size must lie in (0, 1] of the cage diameter");
  checkCageEdgesDisjoint(cage);
  checkCancel(options.cancel);

  const MeshSizeField2 field(cage, options.relativeSize);
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> cageVertex(cage.numVertices());
  for (std::size_t i = 0; i < cage.numVertices(); ++i)
    cageVertex[i] = cdt.insert(Point(cage.vertices[i].x, cage.vertices[i].y));
  for (const auto& f : cage.faces)
    cdt.insert_constraint(cageVertex[std::size_t(f[0])], cageVertex[std::size_t(f[1])]);
  markDomain(cdt);
  checkCancel(options.cancel);

  // Aspect bound 0.125: smallest angles above about 20.7 degrees (CGAL's default, which the
  // mesher guarantees to reach).
  Mesher mesher(cdt, GradedCriteria(0.125, &field));
  mesher.init(true);
  for (std::size_t step = 1; mesher.step_by_step_refine_mesh(); ++step)
    if (step % 512 == 0) checkCancel(options.cancel);
  checkCancel(options.cancel);

  // Nodes: the cage vertices first (node i is cage vertex i), then the others in use.
  SimplexMesh<2> mesh;
  std::unordered_map<Cdt::Vertex_handle, int> node;
  node.reserve(cdt.number_of_vertices());
  mesh.nodes.reserve(cdt.number_of_vertices());
  for (std::size_t i = 0; i < cage.numVertices(); ++i) {
    node.emplace(cageVertex[i], int(i));
    mesh.nodes.push_back(cage.vertices[i]);
  }
  mesh.cells.reserve(cdt.number_of_faces());
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    SimplexMesh<2>::Cell cell;
    for (int k = 0; k < 3; ++k) {
      const Cdt::Vertex_handle v = f->vertex(k);
      const auto [it, added] = node.emplace(v, int(mesh.nodes.size()));
      if (added) mesh.nodes.emplace_back(v->point().x(), v->point().y());
      cell[std::size_t(k)] = it->second;
    }
    mesh.cells.push_back(cell);
  }
  if (mesh.cells.empty()) throw InvalidInput("the cage encloses no area to mesh");
  return mesh;
}

}  // namespace gc
