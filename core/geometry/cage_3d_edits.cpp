// Topology edits of closed 3D cages: each builds the edited cage with the sources of its vertices
// and faces, then checks the result (validation, 2-manifold vertices, no doubled faces, no new
// self-intersections) before handing it back.
#include "core/geometry/cage_3d_edits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/cage_validation.h"
#include "core/geometry/vertex_triangles.h"
#include "core/util/errors.h"

namespace gc {
namespace {

std::string edgeName(int a, int b) {
  return std::to_string(a) + "-" + std::to_string(b);
}

std::uint64_t edgeKey(int a, int b) {
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

/// The faces of a cage by directed edge: (a, b) -> the face running a -> b.
class DirectedEdges {
 public:
  explicit DirectedEdges(const Cage3& cage) {
    map_.reserve(3 * cage.numFaces());
    for (std::size_t j = 0; j < cage.numFaces(); ++j)
      for (int k = 0; k < 3; ++k)
        map_.emplace(edgeKey(cage.faces[j][k], cage.faces[j][(k + 1) % 3]), int(j));
  }
  int face(int a, int b) const {
    const auto it = map_.find(edgeKey(a, b));
    return it == map_.end() ? -1 : it->second;
  }
  bool joined(int a, int b) const { return face(a, b) >= 0 || face(b, a) >= 0; }

 private:
  std::unordered_map<std::uint64_t, int> map_;
};

/// The vertex of face `f` after the directed edge a -> b in it.
int thirdVertex(const Cage3::Face& f, int a, int b) {
  for (const int v : f)
    if (v != a && v != b) return v;
  return -1;
}

void checkIndices(const Cage3& cage, const std::string& what) {
  if (cage.numFaces() < 4) throw InvalidInput(what + ": the cage is not a closed surface");
  for (std::size_t j = 0; j < cage.numFaces(); ++j)
    for (const int v : cage.faces[j])
      if (v < 0 || std::size_t(v) >= cage.numVertices())
        throw InvalidInput(what + ": the cage's face " + std::to_string(j) +
                           " has a vertex index out of range");
}

void checkVertex(const Cage3& cage, int v, const std::string& what) {
  if (v < 0 || std::size_t(v) >= cage.numVertices())
    throw InvalidInput(what + ": the cage has no vertex " + std::to_string(v) + " (it has " +
                       std::to_string(cage.numVertices()) + ")");
}

void checkPoint(const std::optional<glm::dvec3>& at, const std::string& what) {
  if (at && !(std::isfinite(at->x) && std::isfinite(at->y) && std::isfinite(at->z)))
    throw InvalidInput(what + ": the point is not finite");
}

/// The two faces beside edge ab: (a, b, c) and (b, a, d), with c and d.
struct EdgeFaces {
  int ab = -1, ba = -1, c = -1, d = -1;
};

EdgeFaces edgeFaces(const Cage3& cage, const DirectedEdges& edges, int a, int b,
                    const std::string& what) {
  checkVertex(cage, a, what);
  checkVertex(cage, b, what);
  EdgeFaces e;
  e.ab = edges.face(a, b);
  e.ba = edges.face(b, a);
  if (a == b || (e.ab < 0 && e.ba < 0))
    throw InvalidInput(what + ": vertices " + std::to_string(a) + " and " + std::to_string(b) +
                       " are not joined by an edge of the cage");
  if (e.ab < 0 || e.ba < 0)
    throw InvalidInput(what + ": the cage is not closed and consistently oriented at this edge");
  e.c = thirdVertex(cage.faces[std::size_t(e.ab)], a, b);
  e.d = thirdVertex(cage.faces[std::size_t(e.ba)], a, b);
  return e;
}

/// The neighbours of v in order around it, faces (v, ring[i], ring[i + 1]) = faces[i].
struct Ring {
  std::vector<int> vertices, faces;
};

Ring ringOf(const Cage3& cage, const VertexTriangles& incidence, int v, const std::string& what) {
  std::unordered_map<int, std::pair<int, int>> next;  // x -> (y, face (v, x, y))
  const std::size_t begin = incidence.first[std::size_t(v)],
                    end = incidence.first[std::size_t(v) + 1];
  for (std::size_t i = begin; i < end; ++i) {
    const auto& f = cage.faces[std::size_t(incidence.faces[i])];
    const int k = f[0] == v ? 0 : f[1] == v ? 1 : 2;
    if (!next.emplace(f[(k + 1) % 3], std::make_pair(f[(k + 2) % 3], incidence.faces[i])).second)
      throw InvalidInput(what + ": the cage is not 2-manifold at vertex " + std::to_string(v));
  }
  Ring ring;
  if (next.empty()) throw InvalidInput(what + ": vertex " + std::to_string(v) + " is on no face");
  // Start at the smallest neighbour, so that the order does not depend on the hash map.
  int x = next.begin()->first;
  for (const auto& kv : next) x = std::min(x, kv.first);
  for (std::size_t n = 0; n < next.size(); ++n) {
    const auto it = next.find(x);
    if (it == next.end()) break;
    ring.vertices.push_back(x);
    ring.faces.push_back(it->second.second);
    x = it->second.first;
  }
  if (ring.vertices.size() != next.size() || x != ring.vertices.front())
    throw InvalidInput(what + ": the cage is not 2-manifold at vertex " + std::to_string(v) +
                       " (its faces do not form one fan)");
  return ring;
}

/// The number of vertices in v's connected component (through the faces).
std::size_t componentSize(const Cage3& cage, const VertexTriangles& incidence, int v) {
  std::vector<char> seen(cage.numVertices(), 0);
  std::vector<int> stack{v};
  seen[std::size_t(v)] = 1;
  std::size_t count = 0;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    ++count;
    for (std::size_t i = incidence.first[std::size_t(u)]; i < incidence.first[std::size_t(u) + 1];
         ++i)
      for (const int w : cage.faces[std::size_t(incidence.faces[i])])
        if (!seen[std::size_t(w)]) {
          seen[std::size_t(w)] = 1;
          stack.push_back(w);
        }
  }
  return count;
}

/// The edited cage as it is built: faces with their origins, vertices with their sources.
struct Builder {
  const Cage3& before;
  std::vector<Cage3::Face> faces;
  std::vector<std::vector<int>> origins;
  std::vector<char> changed;
  std::vector<glm::dvec3> vertices;
  std::vector<Cage3Edit::VertexSource> sources;

  explicit Builder(const Cage3& cage) : before(cage), faces(cage.faces), vertices(cage.vertices) {
    origins.resize(faces.size());
    changed.assign(faces.size(), 0);
    for (std::size_t j = 0; j < faces.size(); ++j) origins[j] = {int(j)};
    sources.resize(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) sources[i].terms = {{int(i), 1.0}};
  }

  /// A vertex from `terms` of the cage before, at their combination plus `offset`.
  static Cage3Edit::VertexSource source(std::vector<std::pair<int, double>> terms,
                                        const Cage3& cage, const std::optional<glm::dvec3>& at,
                                        glm::dvec3* position) {
    Cage3Edit::VertexSource s;
    s.terms = std::move(terms);
    glm::dvec3 p(0.0);
    for (const auto& [i, w] : s.terms) p += w * cage.vertices[std::size_t(i)];
    if (at) s.offset = *at - p;
    *position = p + s.offset;
    return s;
  }
  int addVertex(Cage3Edit::VertexSource s, const glm::dvec3& position) {
    vertices.push_back(position);
    sources.push_back(std::move(s));
    return int(vertices.size()) - 1;
  }
  void setFace(int j, const Cage3::Face& f) {
    faces[std::size_t(j)] = f;
    changed[std::size_t(j)] = 1;
  }
  void addFace(const Cage3::Face& f, std::vector<int> from) {
    faces.push_back(f);
    origins.push_back(std::move(from));
    changed.push_back(1);
  }
  /// Drops the faces (keeping the others' order).
  void removeFaces(std::vector<int> gone) {
    std::sort(gone.begin(), gone.end());
    std::size_t out = 0;
    for (std::size_t j = 0; j < faces.size(); ++j) {
      if (std::binary_search(gone.begin(), gone.end(), int(j))) continue;
      faces[out] = faces[j];
      origins[out] = std::move(origins[j]);
      changed[out] = changed[j];
      ++out;
    }
    faces.resize(out);
    origins.resize(out);
    changed.resize(out);
  }
  /// Drops vertex v (on no face by now); later vertices move down by one.
  void removeVertex(int v) {
    vertices.erase(vertices.begin() + v);
    sources.erase(sources.begin() + v);
    for (auto& f : faces)
      for (int& u : f)
        if (u > v) --u;
  }
};

/// The signed volume enclosed by the component of vertex v (positive when facing out).
double componentVolume(const Cage3& cage, const VertexTriangles& incidence, int v) {
  std::vector<char> seenVertex(cage.numVertices(), 0), seenFace(cage.numFaces(), 0);
  std::vector<int> stack{v};
  seenVertex[std::size_t(v)] = 1;
  const glm::dvec3 origin = cage.vertices[std::size_t(v)];
  double six = 0.0;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    for (std::size_t i = incidence.first[std::size_t(u)]; i < incidence.first[std::size_t(u) + 1];
         ++i) {
      const int j = incidence.faces[i];
      if (seenFace[std::size_t(j)]) continue;
      seenFace[std::size_t(j)] = 1;
      const auto& f = cage.faces[std::size_t(j)];
      six += glm::dot(cage.vertices[std::size_t(f[0])] - origin,
                      glm::cross(cage.vertices[std::size_t(f[1])] - origin,
                                 cage.vertices[std::size_t(f[2])] - origin));
      for (const int w : f)
        if (!seenVertex[std::size_t(w)]) {
          seenVertex[std::size_t(w)] = 1;
          stack.push_back(w);
        }
    }
  }
  return six / 6.0;
}

/// Checks the built cage and makes the edit: validation (closed, edge-manifold, oriented, no
/// zero-length edge or zero-area face, not inside out), 2-manifold vertices at the changed faces,
/// no two faces on the same three vertices, and no intersection of a changed face that the faces
/// it replaces did not have already. InvalidInput "what: reason" otherwise.
Cage3Edit finish(Builder& b, const std::string& what, const std::string& description,
                 std::vector<int> focus) {
  Cage3Edit edit;
  edit.cage.vertices = std::move(b.vertices);
  edit.cage.faces = std::move(b.faces);
  edit.oldVertexCount = b.before.numVertices();
  edit.vertices = std::move(b.sources);
  edit.faceOrigins = std::move(b.origins);
  for (std::size_t j = 0; j < b.changed.size(); ++j)
    if (b.changed[j]) edit.changedFaces.push_back(int(j));
  edit.focus = std::move(focus);
  edit.description = description;
  const Cage3& cage = edit.cage;

  {
    // Its re-orientation by nesting is not checked here: the edit keeps the nesting (it adds no
    // intersection), and a cage that intersects itself has none to speak of.
    Cage3 copy = cage;
    std::vector<std::string> warnings;
    try {
      validateCage(copy, "the edited cage", warnings);
    } catch (const InvalidInput& e) {
      throw InvalidInput(what + ": " + e.what());
    }
  }
  // No two faces on the same three vertices (a tetrahedron folded flat).
  std::set<std::array<int, 3>> triples;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    std::array<int, 3> t = cage.faces[j];
    std::sort(t.begin(), t.end());
    if (!triples.insert(t).second)
      throw InvalidInput(what + ": two faces would have the same three vertices " +
                         std::to_string(t[0]) + ", " + std::to_string(t[1]) + " and " +
                         std::to_string(t[2]));
  }
  // Every vertex of a changed face has its faces in one fan.
  const VertexTriangles incidence(cage.faces, cage.numVertices());
  std::unordered_set<int> around;
  for (const int j : edit.changedFaces)
    for (const int v : cage.faces[std::size_t(j)]) around.insert(v);
  for (const int v : around) ringOf(cage, incidence, v, what);
  // The edited part keeps the side it faces: the volume of its component keeps its sign.
  if (!edit.changedFaces.empty()) {
    const int j = edit.changedFaces.front();
    const int o = edit.faceOrigins[std::size_t(j)].front();
    const VertexTriangles oldIncidence(b.before.faces, b.before.numVertices());
    const double now = componentVolume(cage, incidence, cage.faces[std::size_t(j)][0]);
    const double was = componentVolume(b.before, oldIncidence, b.before.faces[std::size_t(o)][0]);
    if ((now > 0) != (was > 0))
      throw InvalidInput(what + ": the edited cage would be turned inside out");
  }

  // New intersections: pairs with a changed face, unless the faces they come from intersected.
  constexpr std::size_t kAll = std::numeric_limits<std::size_t>::max();
  const SelfIntersections after = findSelfIntersectionsOf(cage, edit.changedFaces, kAll);
  if (!after.any()) return edit;
  std::vector<int> from;
  for (const int j : edit.changedFaces)
    from.insert(from.end(), edit.faceOrigins[std::size_t(j)].begin(),
                edit.faceOrigins[std::size_t(j)].end());
  const SelfIntersections had = findSelfIntersectionsOf(b.before, from, kAll);
  const std::set<std::pair<int, int>> old(had.pairs.begin(), had.pairs.end());
  for (const auto& [p, q] : after.pairs) {
    bool known = false;
    for (const int o1 : edit.faceOrigins[std::size_t(p)])
      for (const int o2 : edit.faceOrigins[std::size_t(q)])
        known = known || (o1 != o2 && old.count({std::min(o1, o2), std::max(o1, o2)}) > 0);
    if (!known)
      throw InvalidInput(what + ": the cage would intersect itself (faces " + std::to_string(p) +
                         " and " + std::to_string(q) + " of the edited cage)");
  }
  return edit;
}

/// The parameter of `at` projected on the line ab (0.5 without a point).
double edgeParameter(const Cage3& cage, int a, int b, const std::optional<glm::dvec3>& at) {
  if (!at) return 0.5;
  const glm::dvec3 pa = cage.vertices[std::size_t(a)], d = cage.vertices[std::size_t(b)] - pa;
  return glm::dot(*at - pa, d) / glm::dot(d, d);
}

}  // namespace

Cage3Edit splitEdge(const Cage3& cage, int a, int b, std::optional<glm::dvec3> at) {
  const std::string what = "edge " + edgeName(a, b) + " cannot be split";
  checkIndices(cage, what);
  checkPoint(at, what);
  const DirectedEdges edges(cage);
  const EdgeFaces e = edgeFaces(cage, edges, a, b, what);
  Builder build(cage);
  const double t = edgeParameter(cage, a, b, at);
  glm::dvec3 position;
  const int m =
      build.addVertex(Builder::source({{a, 1.0 - t}, {b, t}}, cage, at, &position), position);
  build.setFace(e.ab, {a, m, e.c});
  build.addFace({m, b, e.c}, {e.ab});
  build.setFace(e.ba, {b, m, e.d});
  build.addFace({m, a, e.d}, {e.ba});
  return finish(build, what,
                "split edge " + edgeName(a, b) + " (new vertex " + std::to_string(m) + ")", {m});
}

Cage3Edit splitFace(const Cage3& cage, int face, std::optional<glm::dvec3> at) {
  const std::string what = "face " + std::to_string(face) + " cannot be split";
  checkIndices(cage, what);
  checkPoint(at, what);
  if (face < 0 || std::size_t(face) >= cage.numFaces())
    throw InvalidInput(what + ": the cage has no face " + std::to_string(face) + " (it has " +
                       std::to_string(cage.numFaces()) + ")");
  const Cage3::Face f = cage.faces[std::size_t(face)];
  double w[3] = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
  if (at) {
    // Barycentric coordinates of the point's projection on the face's plane.
    const glm::dvec3 p0 = cage.vertices[std::size_t(f[0])];
    const glm::dvec3 e1 = cage.vertices[std::size_t(f[1])] - p0,
                     e2 = cage.vertices[std::size_t(f[2])] - p0, q = *at - p0;
    const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    const double det = d11 * d22 - d12 * d12;
    if (!(det > 0.0)) throw InvalidInput(what + ": the face has zero area");
    w[1] = (d22 * glm::dot(q, e1) - d12 * glm::dot(q, e2)) / det;
    w[2] = (d11 * glm::dot(q, e2) - d12 * glm::dot(q, e1)) / det;
    w[0] = 1.0 - w[1] - w[2];
  }
  Builder build(cage);
  glm::dvec3 position;
  const int m = build.addVertex(
      Builder::source({{f[0], w[0]}, {f[1], w[1]}, {f[2], w[2]}}, cage, at, &position), position);
  build.setFace(face, {f[0], f[1], m});
  build.addFace({f[1], f[2], m}, {face});
  build.addFace({f[2], f[0], m}, {face});
  return finish(build, what,
                "split face " + std::to_string(face) + " (new vertex " + std::to_string(m) + ")",
                {m});
}

Cage3Edit collapseEdge(const Cage3& cage, int a, int b, std::optional<glm::dvec3> at) {
  const std::string what = "edge " + edgeName(a, b) + " cannot be collapsed";
  checkIndices(cage, what);
  checkPoint(at, what);
  const DirectedEdges edges(cage);
  const EdgeFaces e = edgeFaces(cage, edges, a, b, what);
  const VertexTriangles incidence(cage.faces, cage.numVertices());
  if (componentSize(cage, incidence, a) <= 4)
    throw InvalidInput(what + ": it is an edge of a tetrahedron, which has no edge to spare");
  // The link condition: a and b may share only the two vertices across the edge.
  const Ring ra = ringOf(cage, incidence, a, what), rb = ringOf(cage, incidence, b, what);
  std::vector<int> shared;
  for (const int x : ra.vertices)
    if (x != e.c && x != e.d &&
        std::find(rb.vertices.begin(), rb.vertices.end(), x) != rb.vertices.end())
      shared.push_back(x);
  if (!shared.empty()) {
    std::sort(shared.begin(), shared.end());
    std::string list;
    for (std::size_t i = 0; i < shared.size(); ++i)
      list += (i == 0 ? "" : i + 1 == shared.size() ? " and " : ", ") + std::to_string(shared[i]);
    throw InvalidInput(what + ": its ends share the neighbour" + (shared.size() > 1 ? "s " : " ") +
                       list + " besides the two across it, so the cage would pinch there");
  }
  const int keep = std::min(a, b), gone = std::max(a, b);
  Builder build(cage);
  const double t = edgeParameter(cage, a, b, at);
  glm::dvec3 position;
  build.sources[std::size_t(keep)] = Builder::source({{a, 1.0 - t}, {b, t}}, cage, at, &position);
  build.vertices[std::size_t(keep)] = position;
  for (std::size_t j = 0; j < build.faces.size(); ++j) {
    bool touches = false;
    for (int& v : build.faces[j]) {
      if (v == gone) v = keep;
      touches = touches || v == keep;
    }
    if (touches) build.changed[j] = 1;
  }
  build.removeFaces({e.ab, e.ba});
  build.removeVertex(gone);
  return finish(build, what,
                "collapsed edge " + edgeName(a, b) + " into vertex " + std::to_string(keep),
                {keep});
}

namespace {

/// Triangulations of the hole left by a vertex's fan (ring order), best first: the one whose
/// worst fold (the largest angle between the normals of two neighbouring faces, the faces
/// around the hole included) is least, of least area among those (Liepa's hole filling), using no
/// diagonal that is an edge of the cage already; then the fans from each ring vertex that
/// qualify. Each is a list of triangles of ring positions (i, j, k), i < j < k cyclically, so
/// that they run the hole's boundary the way the fan did.
std::vector<std::vector<std::array<int, 3>>> holeFillings(const Cage3& cage,
                                                          const DirectedEdges& edges,
                                                          const std::vector<int>& ring) {
  const int k = int(ring.size());
  const auto at = [&](int i) { return cage.vertices[std::size_t(ring[std::size_t(i % k)])]; };
  auto allowed = [&](int i, int j) {  // positions i < j
    return j == i + 1 || (i == 0 && j == k - 1) ||
           !edges.joined(ring[std::size_t(i)], ring[std::size_t(j)]);
  };
  auto normal = [&](int i, int j, int m) { return glm::cross(at(j) - at(i), at(m) - at(i)); };
  auto angle = [](const glm::dvec3& n, const glm::dvec3& o) {
    const double l = glm::length(n) * glm::length(o);
    return l > 0.0 ? std::acos(std::clamp(glm::dot(n, o) / l, -1.0, 1.0)) : 3.2;
  };
  // The normal of the face outside the hole across its edge from position i to i + 1.
  std::vector<glm::dvec3> outside(std::size_t(k), glm::dvec3(0.0));
  for (int i = 0; i < k; ++i) {
    const int f = edges.face(ring[std::size_t((i + 1) % k)], ring[std::size_t(i)]);
    if (f >= 0) {
      const auto& t = cage.faces[std::size_t(f)];
      const glm::dvec3 p = cage.vertices[std::size_t(t[0])];
      outside[std::size_t(i)] =
          glm::cross(cage.vertices[std::size_t(t[1])] - p, cage.vertices[std::size_t(t[2])] - p);
    }
  }
  struct Cost {
    double fold = std::numeric_limits<double>::infinity(), area = 0.0;
    bool operator<(const Cost& o) const {
      return fold < o.fold - 1e-9 || (fold <= o.fold + 1e-9 && area < o.area);
    }
  };
  std::vector<Cost> cost(std::size_t(k * k));
  std::vector<int> split(std::size_t(k * k), -1);
  auto index = [k](int i, int j) { return std::size_t(i * k + j); };
  for (int i = 0; i + 1 < k; ++i) cost[index(i, i + 1)].fold = 0.0;
  // The normal beside edge (i, j) of a sub-polygon's triangle: the face outside across a hole
  // edge, else the triangle chosen for the sub-polygon i..j.
  auto beside = [&](int i, int j) {
    if (j == i + 1) return outside[std::size_t(i)];
    const int m = split[index(i, j)];
    return normal(i, m, j);
  };
  for (int len = 2; len < k; ++len)
    for (int i = 0; i + len < k; ++i) {
      const int j = i + len;
      if (!allowed(i, j)) continue;
      for (int m = i + 1; m < j; ++m) {
        const Cost& left = cost[index(i, m)];
        const Cost& right = cost[index(m, j)];
        if (!std::isfinite(left.fold) || !std::isfinite(right.fold)) continue;
        const glm::dvec3 n = normal(i, m, j);
        Cost c;
        c.fold = std::max({left.fold, right.fold, angle(n, beside(i, m)), angle(n, beside(m, j))});
        if (i == 0 && j == k - 1) c.fold = std::max(c.fold, angle(n, outside[std::size_t(k - 1)]));
        c.area = left.area + right.area + 0.5 * glm::length(n);
        if (c < cost[index(i, j)]) {
          cost[index(i, j)] = c;
          split[index(i, j)] = m;
        }
      }
    }
  std::vector<std::vector<std::array<int, 3>>> out;
  if (std::isfinite(cost[index(0, k - 1)].fold)) {
    std::vector<std::array<int, 3>> tris;
    std::vector<std::pair<int, int>> todo{{0, k - 1}};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (j - i < 2) continue;
      const int m = split[index(i, j)];
      tris.push_back({i, m, j});
      todo.push_back({i, m});
      todo.push_back({m, j});
    }
    out.push_back(std::move(tris));
  }
  // Fans from each ring vertex s: (s, s + i, s + i + 1).
  for (int s = 0; s < k; ++s) {
    bool ok = true;
    for (int i = 2; i + 1 < k && ok; ++i) {
      const int p = s, q = (s + i) % k;
      ok = allowed(std::min(p, q), std::max(p, q));
    }
    if (!ok) continue;
    std::vector<std::array<int, 3>> tris;
    for (int i = 1; i + 1 < k; ++i) tris.push_back({s, (s + i) % k, (s + i + 1) % k});
    out.push_back(std::move(tris));
  }
  return out;
}

}  // namespace

Cage3Edit deleteVertex(const Cage3& cage, int v) {
  const std::string what = "vertex " + std::to_string(v) + " cannot be deleted";
  checkIndices(cage, what);
  checkVertex(cage, v, what);
  const VertexTriangles incidence(cage.faces, cage.numVertices());
  if (componentSize(cage, incidence, v) <= 4)
    throw InvalidInput(what + ": it is a vertex of a tetrahedron, which has none to spare");
  const Ring ring = ringOf(cage, incidence, v, what);
  const DirectedEdges edges(cage);
  const auto fillings = holeFillings(cage, edges, ring.vertices);
  if (fillings.empty())
    throw InvalidInput(what +
                       ": every way of filling its hole needs an edge between two of its "
                       "neighbours that the cage has already");
  std::string firstReason;
  for (const auto& tris : fillings) {
    Builder build(cage);
    build.removeFaces(ring.faces);
    for (const auto& t : tris)
      build.addFace({ring.vertices[std::size_t(t[0])], ring.vertices[std::size_t(t[1])],
                     ring.vertices[std::size_t(t[2])]},
                    ring.faces);
    build.removeVertex(v);
    try {
      return finish(build, what,
                    "deleted vertex " + std::to_string(v) + " (its hole filled with " +
                        std::to_string(tris.size()) + " faces)",
                    {});
    } catch (const InvalidInput& e) {
      if (firstReason.empty()) firstReason = e.what();
    }
  }
  throw InvalidInput(firstReason);
}

Cage3Edit flipEdge(const Cage3& cage, int a, int b) {
  const std::string what = "edge " + edgeName(a, b) + " cannot be flipped";
  checkIndices(cage, what);
  const DirectedEdges edges(cage);
  const EdgeFaces e = edgeFaces(cage, edges, a, b, what);
  if (e.c == e.d || edges.joined(e.c, e.d))
    throw InvalidInput(what + ": the cage has edge " + edgeName(e.c, e.d) + " already");
  Builder build(cage);
  build.setFace(e.ab, {e.c, a, e.d});
  build.setFace(e.ba, {e.d, b, e.c});
  build.origins[std::size_t(e.ab)] = {e.ab, e.ba};
  build.origins[std::size_t(e.ba)] = {e.ab, e.ba};
  return finish(build, what, "flipped edge " + edgeName(a, b) + " to " + edgeName(e.c, e.d),
                {e.c, e.d});
}

Cage3 applyCage3Edit(const Cage3Edit& edit, const Cage3& other) {
  if (other.numVertices() != edit.oldVertexCount)
    throw InvalidInput("the cage edit was made on a cage of " +
                       std::to_string(edit.oldVertexCount) + " vertices, not " +
                       std::to_string(other.numVertices()));
  Cage3 out;
  out.faces = edit.cage.faces;
  out.vertices.reserve(edit.vertices.size());
  for (const auto& s : edit.vertices) {
    glm::dvec3 p = s.offset;
    for (const auto& [i, w] : s.terms) p += w * other.vertices[std::size_t(i)];
    out.vertices.push_back(p);
  }
  return out;
}

std::vector<int> mapExitFaces(const Cage3Edit& edit, const std::vector<int>& exitFaces) {
  std::vector<int> sorted = exitFaces;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> out;
  for (std::size_t j = 0; j < edit.faceOrigins.size(); ++j) {
    const auto& from = edit.faceOrigins[j];
    if (from.empty()) continue;
    bool all = true;
    for (const int o : from) all = all && std::binary_search(sorted.begin(), sorted.end(), o);
    if (all) out.push_back(int(j));
  }
  return out;
}

int findCageFace(const Cage3& cage, int a, int b, int c) {
  std::array<int, 3> want{a, b, c};
  std::sort(want.begin(), want.end());
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    std::array<int, 3> f = cage.faces[j];
    std::sort(f.begin(), f.end());
    if (f == want) return int(j);
  }
  return -1;
}

bool hasCageEdge(const Cage3& cage, int a, int b) {
  if (a == b) return false;
  for (const auto& f : cage.faces)
    for (int k = 0; k < 3; ++k)
      if ((f[k] == a && f[(k + 1) % 3] == b) || (f[k] == b && f[(k + 1) % 3] == a)) return true;
  return false;
}

}  // namespace gc
