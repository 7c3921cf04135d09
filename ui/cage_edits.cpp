// Cage editing: loops added by clicking, edges split, vertices deleted, exit faces toggled, 3D
// topology edits taken by rest and deformed cages together.
#include "ui/cage_edits.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

#include "core/geometry/cage_2d_topology.h"
#include "core/geometry/cage_validation.h"
#include "core/util/errors.h"
#include "core/geometry/winding_number.h"

namespace gc {
namespace {

double cross2(glm::dvec2 a, glm::dvec2 b) {
  return a.x * b.y - a.y * b.x;
}

double pointSegmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

/// Distance between the closed segments ab and cd (0 when they cross).
double segmentDistance(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double o1 = cross2(b - a, c - a), o2 = cross2(b - a, d - a);
  const double o3 = cross2(d - c, a - c), o4 = cross2(d - c, b - c);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                   pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
}

/// Whether the segments s->u and s->w, which share the end s, overlap beyond s.
bool foldsBack(glm::dvec2 s, glm::dvec2 u, glm::dvec2 w, double tol) {
  return pointSegmentDistance(u, s, w) <= tol || pointSegmentDistance(w, s, u) <= tol;
}

/// Whether segments (ia, ib) and (ic, id), given with the ids of their ends, meet anywhere but at
/// an end they share.
bool segmentsConflict(int ia, int ib, glm::dvec2 a, glm::dvec2 b, int ic, int id, glm::dvec2 c,
                      glm::dvec2 d, double tol) {
  if ((ia == ic && ib == id) || (ia == id && ib == ic)) return true;
  if (ia == ic) return foldsBack(a, b, d, tol);
  if (ia == id) return foldsBack(a, b, c, tol);
  if (ib == ic) return foldsBack(b, a, d, tol);
  if (ib == id) return foldsBack(b, a, c, tol);
  return segmentDistance(a, b, c, d) <= tol;
}

/// Diagonal of the bounding box of two point sets together (0 when both are empty).
double diameterOf(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b = {}) {
  bool any = false;
  glm::dvec2 lo(0.0), hi(0.0);
  for (const auto* set : {&a, &b})
    for (const auto& p : *set) {
      lo = any ? glm::min(lo, p) : p;
      hi = any ? glm::max(hi, p) : p;
      any = true;
    }
  return glm::length(hi - lo);
}

bool loopSelfIntersects(const std::vector<glm::dvec2>& points, double tol) {
  const int n = int(points.size());
  if (n < 2) return false;
  if (n == 2) return true;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const int i1 = (i + 1) % n, j1 = (j + 1) % n;
      if (segmentsConflict(i, i1, points[i], points[i1], j, j1, points[j], points[j1], tol))
        return true;
    }
  return false;
}

/// The edges of each loop in traversal order, each loop starting at the edge leaving its lowest
/// vertex, loops ordered by that vertex.
std::vector<std::vector<int>> loopEdges(const Cage2& cage) {
  checkFaceIndices(cage, "the cage");
  const std::size_t nv = cage.numVertices(), nf = cage.numFaces();
  std::vector<int> outEdge(nv, -1), inEdge(nv, -1);
  for (std::size_t j = 0; j < nf; ++j) {
    const int a = cage.faces[j][0], b = cage.faces[j][1];
    if (outEdge[a] >= 0)
      throw InvalidInput("the cage: vertex " + std::to_string(a) + " starts two edges (" +
                         std::to_string(outEdge[a]) + " and " + std::to_string(j) + ")");
    if (inEdge[b] >= 0)
      throw InvalidInput("the cage: vertex " + std::to_string(b) + " ends two edges (" +
                         std::to_string(inEdge[b]) + " and " + std::to_string(j) + ")");
    outEdge[a] = int(j);
    inEdge[b] = int(j);
  }
  for (std::size_t v = 0; v < nv; ++v)
    if ((outEdge[v] < 0) != (inEdge[v] < 0))
      throw InvalidInput("the cage is open at vertex " + std::to_string(v));
  std::vector<char> visited(nf, 0);
  std::vector<std::vector<int>> loops;
  for (std::size_t v = 0; v < nv; ++v) {
    if (outEdge[v] < 0 || visited[outEdge[v]]) continue;
    std::vector<int> loop;
    for (int e = outEdge[v]; !visited[e]; e = outEdge[cage.faces[e][1]]) {
      visited[e] = 1;
      loop.push_back(e);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

void assertSameFaces(const CagePair2& cage) {
  assert(cage.rest.vertices.size() == cage.deformed.vertices.size() &&
         cage.rest.faces == cage.deformed.faces && "rest and deformed cages must match");
  (void)cage;
}

/// Reverses, in rest and deformed, the loops that are not oriented by nesting (judged on rest).
void orientByNesting(CagePair2& cage) {
  if (cage.rest.faces.empty()) return;
  Cage2 probe = cage.rest;
  std::vector<std::string> warnings;
  const std::vector<int> flipped = validateCage(probe, "the cage", warnings);
  flipFaces(cage.rest, flipped);
  flipFaces(cage.deformed, flipped);
}

}  // namespace

bool loopSelfIntersects(const std::vector<glm::dvec2>& points) {
  return loopSelfIntersects(points, kOnCageRelativeTolerance * diameterOf(points));
}

bool segmentCrossesCage(const Cage2& cage, glm::dvec2 p, glm::dvec2 q) {
  checkFaceIndices(cage, "the cage");
  const double tol = kOnCageRelativeTolerance * diameterOf(cage.vertices, {p, q});
  for (const auto& f : cage.faces)
    if (segmentDistance(p, q, cage.vertices[f[0]], cage.vertices[f[1]]) <= tol) return true;
  return false;
}

std::vector<std::vector<int>> cageLoops(const Cage2& cage) {
  std::vector<std::vector<int>> loops = loopEdges(cage);
  for (auto& loop : loops)
    for (int& e : loop) e = cage.faces[e][0];
  return loops;
}

void addLoop(CagePair2& cage, const std::vector<glm::dvec2>& points) {
  assertSameFaces(cage);
  const int n = int(points.size());
  if (n < 3) throw InvalidInput("a cage loop needs at least 3 points, got " + std::to_string(n));
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      throw InvalidInput("loop point " + std::to_string(i) + " has a non-finite coordinate");
  const double diameter = diameterOf(cage.rest.vertices, points);
  const double tol = kOnCageRelativeTolerance * diameter;
  for (int i = 0; i < n; ++i)
    if (glm::length(points[(i + 1) % n] - points[i]) <= tol)
      throw InvalidInput("loop points " + std::to_string(i) + " and " +
                         std::to_string((i + 1) % n) + " are at the same place");
  if (loopSelfIntersects(points, tol)) throw InvalidInput("the loop crosses itself");
  double area2 = 0.0;
  for (int i = 0; i < n; ++i)
    area2 += cross2(points[i] - points[0], points[(i + 1) % n] - points[0]);
  if (!(std::abs(area2) / 2 > 1e-14 * diameter * diameter))
    throw InvalidInput("the loop encloses no area");
  loopEdges(cage.rest);  // the existing cage must be made of loops
  for (int i = 0; i < n; ++i)
    for (std::size_t j = 0; j < cage.rest.numFaces(); ++j) {
      const auto& f = cage.rest.faces[j];
      if (segmentDistance(points[i], points[(i + 1) % n], cage.rest.vertices[f[0]],
                          cage.rest.vertices[f[1]]) <= tol)
        throw InvalidInput("the loop crosses the cage: its segment from point " +
                           std::to_string(i) + " meets edge " + std::to_string(j));
    }

  CagePair2 out = cage;
  const int base = int(out.rest.numVertices()), firstEdge = int(out.rest.numFaces());
  for (const auto& p : points) {
    out.rest.vertices.push_back(p);
    out.deformed.vertices.push_back(p);
  }
  for (int i = 0; i < n; ++i) out.rest.faces.push_back({base + i, base + (i + 1) % n});
  Cage2 probe = out.rest;
  std::vector<std::string> warnings;
  std::vector<int> flipped = validateCage(probe, "the cage", warnings);
  if (!flipped.empty() && flipped.back() >= firstEdge) {
    // Clicked the wrong way round: run the loop backwards from its first point instead.
    for (int i = 0; i < n; ++i)
      out.rest.faces[firstEdge + i] = {base + (n - i) % n, base + (n - 1 - i)};
    flipped.erase(std::lower_bound(flipped.begin(), flipped.end(), firstEdge), flipped.end());
  }
  flipFaces(out.rest, flipped);
  out.deformed.faces = out.rest.faces;
  cage = std::move(out);
}

int insertVertexOnEdge(CagePair2& cage, int edge, double t) {
  assertSameFaces(cage);
  const int nf = int(cage.rest.numFaces()), nv = int(cage.rest.numVertices());
  if (edge < 0 || edge >= nf)
    throw InvalidInput("edge " + std::to_string(edge) + " is not an edge of the cage (it has " +
                       std::to_string(nf) + ")");
  if (!std::isfinite(t)) throw InvalidInput("the split parameter is not a finite number");
  checkFaceIndices(cage.rest, "the cage");
  t = std::clamp(t, 0.01, 0.99);
  CagePair2 out = cage;
  const auto [a, b] = out.rest.faces[edge];
  for (Cage2* c : {&out.rest, &out.deformed}) {
    c->vertices.push_back(glm::mix(c->vertices[a], c->vertices[b], t));
    c->faces[edge] = {a, nv};
    c->faces.push_back({nv, b});
  }
  if (std::binary_search(out.exitFaces.begin(), out.exitFaces.end(), edge))
    out.exitFaces.push_back(nf);
  cage = std::move(out);
  return nv;
}

std::vector<int> deleteVertices(CagePair2& cage, const std::vector<int>& vertices) {
  assertSameFaces(cage);
  const Cage2& rest = cage.rest;
  const int nv = int(rest.numVertices()), nf = int(rest.numFaces());
  std::vector<char> keep(nv, 1);
  for (int v : vertices) {
    if (v < 0 || v >= nv)
      throw InvalidInput("vertex " + std::to_string(v) + " is not a vertex of the cage (it has " +
                         std::to_string(nv) + ")");
    keep[v] = 0;
  }
  // For each surviving edge slot: its new ends (old numbers), whether it is an exit face, and
  // whether it joins several old edges.
  std::vector<Cage2::Face> newFace(nf, {-1, -1});
  std::vector<char> exit(nf, 0), joined(nf, 0);
  auto isExit = [&](int e) {
    return std::binary_search(cage.exitFaces.begin(), cage.exitFaces.end(), e);
  };
  for (const auto& loop : loopEdges(rest)) {
    const int m = int(loop.size());
    int kept = 0;
    for (int e : loop) kept += keep[rest.faces[e][0]];
    if (kept < 3) {
      for (int e : loop) keep[rest.faces[e][0]] = 0;
      continue;
    }
    for (int k = 0; k < m; ++k) {
      const int e = loop[k], a = rest.faces[e][0];
      if (!keep[a]) continue;
      bool allExit = isExit(e);
      int step = 1;
      for (; !keep[rest.faces[loop[(k + step) % m]][0]]; ++step)
        allExit = allExit && isExit(loop[(k + step) % m]);
      newFace[e] = {a, rest.faces[loop[(k + step) % m]][0]};
      exit[e] = allExit;
      joined[e] = step > 1;
    }
  }
  std::vector<int> newIndex(nv, -1), oldIndex;
  CagePair2 out;
  for (int v = 0; v < nv; ++v)
    if (keep[v]) {
      newIndex[v] = int(oldIndex.size());
      oldIndex.push_back(v);
      out.rest.vertices.push_back(rest.vertices[v]);
      out.deformed.vertices.push_back(cage.deformed.vertices[v]);
    }
  std::vector<int> joinedEdges;
  for (int e = 0; e < nf; ++e) {
    if (newFace[e][0] < 0) continue;
    const int j = int(out.rest.faces.size());
    out.rest.faces.push_back({newIndex[newFace[e][0]], newIndex[newFace[e][1]]});
    if (exit[e]) out.exitFaces.push_back(j);
    if (joined[e]) joinedEdges.push_back(j);
  }
  const double tol = kOnCageRelativeTolerance * cageDiameter(out.rest);
  for (int j : joinedEdges) {
    const auto [a, b] = out.rest.faces[j];
    for (std::size_t k = 0; k < out.rest.numFaces(); ++k) {
      const auto [c, d] = out.rest.faces[k];
      if (int(k) != j && segmentsConflict(a, b, out.rest.vertices[a], out.rest.vertices[b], c, d,
                                          out.rest.vertices[c], out.rest.vertices[d], tol))
        throw InvalidInput("cannot delete the vertices: the edge that would join vertices " +
                           std::to_string(oldIndex[a]) + " and " + std::to_string(oldIndex[b]) +
                           " crosses the cage");
    }
  }
  out.deformed.faces = out.rest.faces;
  orientByNesting(out);
  cage = std::move(out);
  return newIndex;
}

void applyTopologyEdit(CagePair3& cage, const Cage3Edit& edit) {
  Cage3 deformed = applyCage3Edit(edit, cage.deformed);  // throws before anything changes
  cage.exitFaces = mapExitFaces(edit, cage.exitFaces);
  cage.rest = edit.cage;
  cage.deformed = std::move(deformed);
}

template <int D>
void toggleExitFace(CagePair<D>& cage, int face) {
  const int nf = int(cage.rest.numFaces());
  if (face < 0 || face >= nf)
    throw InvalidInput("face " + std::to_string(face) + " is not a face of the cage (it has " +
                       std::to_string(nf) + ")");
  auto it = std::lower_bound(cage.exitFaces.begin(), cage.exitFaces.end(), face);
  if (it != cage.exitFaces.end() && *it == face)
    cage.exitFaces.erase(it);
  else
    cage.exitFaces.insert(it, face);
}

template void toggleExitFace<2>(CagePair2&, int);
template void toggleExitFace<3>(CagePair3&, int);

}  // namespace gc
