// Clipping a 2D model to a cage with a constrained Delaunay triangulation (CGAL): the model's
// boundary and the cage's edges are constraints, so every triangle lies wholly inside or outside
// each, and the triangles inside both are kept.
#include "core/scene/picture_clip.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

#include "core/geometry/winding_number.h"
#include "core/scene/scene_from_files.h"
#include "core/scene/scene_models.h"
#include "core/util/errors.h"

namespace gc {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: constraints may cross (a cage edge across the picture's border); the
// crossing points are constructed in doubles.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Point = Kernel::Point_2;

/// Finds the model triangle holding a point, through a uniform grid of buckets over the model.
class TriangleLocator {
 public:
  explicit TriangleLocator(const SceneModel& m) : model_(m) {
    lo_ = glm::dvec2(std::numeric_limits<double>::max());
    hi_ = -lo_;
    for (const auto& p : m.positions) {
      lo_ = glm::min(lo_, glm::dvec2(p));
      hi_ = glm::max(hi_, glm::dvec2(p));
    }
    n_ = std::clamp(int(std::sqrt(double(m.triangles.size()) / 2.0)), 1, 512);
    size_ = glm::max((hi_ - lo_) / double(n_), glm::dvec2(1e-300));
    buckets_.resize(std::size_t(n_) * n_);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      glm::dvec2 a(std::numeric_limits<double>::max()), b = -a;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 p(m.positions[std::size_t(m.triangles[t][k])]);
        a = glm::min(a, p);
        b = glm::max(b, p);
      }
      const glm::ivec2 i0 = cell(a), i1 = cell(b);
      for (int y = i0.y; y <= i1.y; ++y)
        for (int x = i0.x; x <= i1.x; ++x) buckets_[std::size_t(y) * n_ + x].push_back(int(t));
    }
  }

  /// The triangle holding p (barycentrics within -tolerance of it) and its barycentrics; with
  /// `nearest`, the triangle nearest p when none holds it (barycentrics clamped); -1 otherwise.
  int locate(glm::dvec2 p, glm::dvec3& bary, bool nearest) const {
    const glm::ivec2 c = cell(p);
    int best = -1;
    double bestOutside = std::numeric_limits<double>::infinity();
    for (int ring = 0; ring <= (nearest ? n_ : 0); ++ring) {
      for (int y = c.y - ring; y <= c.y + ring; ++y)
        for (int x = c.x - ring; x <= c.x + ring; ++x) {
          if (x < 0 || y < 0 || x >= n_ || y >= n_) continue;
          if (std::max(std::abs(x - c.x), std::abs(y - c.y)) != ring) continue;
          for (int t : buckets_[std::size_t(y) * n_ + x]) {
            const glm::dvec3 b = barycentric(t, p);
            const double outside = -std::min({b.x, b.y, b.z, 0.0});
            if (outside < bestOutside) {
              bestOutside = outside;
              best = t;
              bary = b;
            }
          }
        }
      if (best >= 0 && bestOutside <= 1e-9) break;
      if (best >= 0 && ring > 0) break;  // the ring beyond cannot hold anything nearer enough
    }
    if (best < 0) return -1;
    if (bestOutside > 1e-9) {
      if (!nearest) return -1;
      bary = glm::max(bary, glm::dvec3(0.0));
      bary /= bary.x + bary.y + bary.z;
    }
    return best;
  }

 private:
  glm::ivec2 cell(glm::dvec2 p) const {
    const glm::dvec2 f = (p - lo_) / size_;
    return glm::clamp(glm::ivec2(int(std::floor(std::clamp(f.x, -1.0, double(n_)))),
                                 int(std::floor(std::clamp(f.y, -1.0, double(n_))))),
                      glm::ivec2(0), glm::ivec2(n_ - 1));
  }

  glm::dvec3 barycentric(int t, glm::dvec2 p) const {
    const auto& tri = model_.triangles[std::size_t(t)];
    const glm::dvec2 a(model_.positions[std::size_t(tri[0])]);
    const glm::dvec2 b(model_.positions[std::size_t(tri[1])]);
    const glm::dvec2 c(model_.positions[std::size_t(tri[2])]);
    const glm::dvec2 e0 = b - a, e1 = c - a, d = p - a;
    const double det = e0.x * e1.y - e0.y * e1.x;
    if (det == 0.0) return glm::dvec3(-1.0);
    const double u = (d.x * e1.y - d.y * e1.x) / det, v = (e0.x * d.y - e0.y * d.x) / det;
    return {1.0 - u - v, u, v};
  }

  const SceneModel& model_;
  glm::dvec2 lo_, hi_, size_;
  int n_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace

SceneModel clipModelToCage(const SceneModel& model, const Cage2& cage) {
  if (model.triangles.empty()) throw InvalidInput("the model has no triangles to clip");
  if (cage.numFaces() < 3) throw InvalidInput("the cage is not closed");
  const TriangleLocator locator(model);

  Cdt cdt;
  std::vector<Cdt::Vertex_handle> modelVertex(model.positions.size());
  for (std::size_t i = 0; i < model.positions.size(); ++i)
    modelVertex[i] = cdt.insert(Point(model.positions[i].x, model.positions[i].y));
  // The model's boundary: the edges of one triangle only.
  std::map<std::pair<int, int>, int> edgeUse;
  for (const auto& t : model.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edgeUse[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, uses] : edgeUse)
    if (uses == 1)
      cdt.insert_constraint(modelVertex[std::size_t(edge.first)],
                            modelVertex[std::size_t(edge.second)]);
  std::vector<Cdt::Vertex_handle> cageVertex(cage.numVertices());
  for (std::size_t i = 0; i < cage.numVertices(); ++i)
    cageVertex[i] = cdt.insert(Point(cage.vertices[i].x, cage.vertices[i].y));
  for (const auto& f : cage.faces)
    if (f[0] != f[1]) cdt.insert_constraint(cageVertex[std::size_t(f[0])], cageVertex[std::size_t(f[1])]);

  SceneModel out;
  out.texture = model.texture;
  out.placement = model.placement;
  out.clippedToCage = true;
  const bool uvs = model.texcoords.size() == model.positions.size() && !model.texcoords.empty();
  const bool colours = model.colours.size() == model.positions.size() && !model.colours.empty();
  std::unordered_map<const void*, int> index;
  auto vertexOf = [&](Cdt::Vertex_handle v) {
    const auto found = index.find(&*v);
    if (found != index.end()) return found->second;
    const glm::dvec2 p(v->point().x(), v->point().y());
    glm::dvec3 b(1.0, 0.0, 0.0);
    const int t = locator.locate(p, b, true);
    const auto& tri = model.triangles[std::size_t(t)];
    const double z = b.x * model.positions[std::size_t(tri[0])].z +
                     b.y * model.positions[std::size_t(tri[1])].z +
                     b.z * model.positions[std::size_t(tri[2])].z;
    out.positions.emplace_back(p.x, p.y, z);
    if (uvs)
      out.texcoords.push_back(glm::vec2(b.x * glm::dvec2(model.texcoords[std::size_t(tri[0])]) +
                                        b.y * glm::dvec2(model.texcoords[std::size_t(tri[1])]) +
                                        b.z * glm::dvec2(model.texcoords[std::size_t(tri[2])])));
    if (colours)
      out.colours.push_back(glm::vec3(b.x * glm::dvec3(model.colours[std::size_t(tri[0])]) +
                                      b.y * glm::dvec3(model.colours[std::size_t(tri[1])]) +
                                      b.z * glm::dvec3(model.colours[std::size_t(tri[2])])));
    const int i = int(out.positions.size()) - 1;
    index.emplace(&*v, i);
    return i;
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const Point& a = f->vertex(0)->point();
    const Point& b = f->vertex(1)->point();
    const Point& c = f->vertex(2)->point();
    const glm::dvec2 centroid((a.x() + b.x() + c.x()) / 3.0, (a.y() + b.y() + c.y()) / 3.0);
    if (windingNumber(cage, centroid) < 0.5) continue;
    glm::dvec3 bary;
    if (locator.locate(centroid, bary, false) < 0) continue;
    out.triangles.push_back({vertexOf(f->vertex(0)), vertexOf(f->vertex(1)), vertexOf(f->vertex(2))});
  }
  if (out.triangles.empty())
    throw InvalidInput("the cage does not overlap the picture (different units?)");
  return out;
}

bool applyPictureClip(Scene& scene, std::string* warning) {
  if (scene.dim != 2 || !scene.model.texture) return false;
  const bool clip = scene.clipPicture && sceneHasCage(scene);
  if (!clip && !scene.model.clippedToCage) return false;  // whole already (or a textured mesh)
  SceneModel grid = makeImageModel(scene.model.texture, scene.model.placement);
  const bool whole = !scene.model.clippedToCage && isImageGrid(scene.model, grid);
  if (!scene.model.clippedToCage && !whole) return false;  // a textured mesh, not a picture
  if (clip) {
    try {
      scene.model = clipModelToCage(grid, scene.restCage2);
      return true;
    } catch (const InvalidInput&) {
      if (warning)
        *warning =
            "the cage does not overlap the picture (other units?): the whole picture is kept; "
            "Cage > Fit cage to picture scales the cage onto it, Cage > Fit picture to cage the "
            "picture under it";
    } catch (const std::exception& e) {  // the triangulation's own checks (never seen so far)
      if (warning)
        *warning = std::string("the picture could not be clipped to the cage (") + e.what() +
                   "): the whole picture is kept";
    }
  }
  if (whole) return false;  // the cage missed the picture, which stays whole as it was
  scene.model = std::move(grid);
  return true;
}

}  // namespace gc
