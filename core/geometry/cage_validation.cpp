// Cage validation: topology, degeneracy, finiteness, orientation by nesting.
#include "core/geometry/cage_validation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/util/errors.h"
#include "core/geometry/union_find.h"
#include "core/geometry/winding_number.h"

namespace gc {
namespace {

template <int D>
void checkFinite(const Cage<D>& cage, const std::string& source) {
  if (cage.vertices.empty()) throw InvalidInput(source + ": the cage has no vertices");
  if (cage.faces.empty()) throw InvalidInput(source + ": the cage has no faces");
  for (std::size_t i = 0; i < cage.vertices.size(); ++i)
    for (int k = 0; k < D; ++k)
      if (!std::isfinite(cage.vertices[i][k]))
        throw InvalidInput(source + ": cage vertex " + std::to_string(i) +
                           " has a non-finite coordinate");
  const int nv = static_cast<int>(cage.vertices.size());
  for (std::size_t j = 0; j < cage.faces.size(); ++j)
    for (int k = 0; k < D; ++k)
      if (cage.faces[j][k] < 0 || cage.faces[j][k] >= nv)
        throw InvalidInput(source + ": face " + std::to_string(j) + " refers to vertex " +
                           std::to_string(cage.faces[j][k]) + " (the cage has " +
                           std::to_string(nv) + " vertices)");
}

std::string edgeName(int a, int b) { return std::to_string(a) + "-" + std::to_string(b); }

/// Union-find over face indices, with its sets listed.
struct Components : UnionFind {
  using UnionFind::UnionFind;
  std::vector<std::vector<int>> groups() {
    std::map<int, std::vector<int>> byRoot;
    for (std::size_t i = 0; i < size(); ++i) byRoot[find(int(i))].push_back(int(i));
    std::vector<std::vector<int>> out;
    for (auto& kv : byRoot) out.push_back(std::move(kv.second));
    std::sort(out.begin(), out.end());  // by smallest face index: deterministic numbering
    return out;
  }
};

/// Orients components by nesting depth; returns the flipped faces.
template <int D>
std::vector<int> orientComponents(Cage<D>& cage, const std::vector<std::vector<int>>& comps,
                                  const std::string& source, std::vector<std::string>& warnings) {
  const char* what = D == 3 ? "component" : "loop";
  const double diam = cageDiameter(cage);
  std::vector<int> flipped;
  for (std::size_t c = 0; c < comps.size(); ++c) {
    const double measure = signedMeasure(cage, comps[c]);
    if (!(std::abs(measure) > 1e-14 * std::pow(diam, D)))
      throw InvalidInput(source + ": cage " + what + " " + std::to_string(c) + " (face " +
                         std::to_string(comps[c][0]) + " and others) encloses no " +
                         (D == 3 ? "volume" : "area"));
    const auto probe = cage.vertices[cage.faces[comps[c][0]][0]];
    int depth = 0;
    for (std::size_t o = 0; o < comps.size(); ++o)
      if (o != c && std::abs(windingNumber(cage, probe, comps[o])) > 0.5) ++depth;
    const bool wantPositive = depth % 2 == 0;
    if ((measure > 0) != wantPositive) {
      for (int j : comps[c]) std::swap(cage.faces[j][D - 2], cage.faces[j][D - 1]);
      flipped.insert(flipped.end(), comps[c].begin(), comps[c].end());
      warnings.push_back(source + ": cage " + what + " " + std::to_string(c) + " (faces " +
                         std::to_string(comps[c].front()) + ".." + std::to_string(comps[c].back()) +
                         ") was oriented " + (D == 3 ? "inward" : "the wrong way round") +
                         "; reversed it");
    }
  }
  std::sort(flipped.begin(), flipped.end());
  return flipped;
}

}  // namespace

std::vector<int> validateCage(Cage3& cage, const std::string& source,
                              std::vector<std::string>& warnings) {
  checkFinite(cage, source);
  const double diam = cageDiameter(cage);
  const double lenTol = kOnCageRelativeTolerance * diam;
  // Directed edge -> faces using it; undirected edge -> count.
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (std::size_t j = 0; j < cage.faces.size(); ++j) {
    const auto& f = cage.faces[j];
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      if (a == b || glm::length(cage.vertices[a] - cage.vertices[b]) <= lenTol)
        throw InvalidInput(source + ": face " + std::to_string(j) + " has a zero-length edge " +
                           edgeName(a, b));
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(int(j));
    }
    if (!(faceMeasure(cage, j) > 1e-14 * diam * diam))
      throw InvalidInput(source + ": face " + std::to_string(j) + " has zero area");
  }
  Components comps(cage.faces.size());
  for (const auto& [edge, faces] : edgeFaces) {
    if (faces.size() == 1)
      throw InvalidInput(source + ": the cage is open: edge " + edgeName(edge.first, edge.second) +
                         " belongs to face " + std::to_string(faces[0]) + " only");
    if (faces.size() > 2)
      throw InvalidInput(source + ": non-manifold edge " + edgeName(edge.first, edge.second) +
                         " is shared by " + std::to_string(faces.size()) + " faces (" +
                         std::to_string(faces[0]) + ", " + std::to_string(faces[1]) + ", " +
                         std::to_string(faces[2]) + ")");
    // Opposite directions: exactly one of the two faces runs first -> second.
    // (The edge is passed in: C++17 lambdas cannot capture a structured binding.)
    auto runs = [&cage](int j, const std::pair<int, int>& e) {
      const auto& f = cage.faces[j];
      for (int k = 0; k < 3; ++k)
        if (f[k] == e.first && f[(k + 1) % 3] == e.second) return true;
      return false;
    };
    if (runs(faces[0], edge) == runs(faces[1], edge))
      throw InvalidInput(source + ": inconsistent orientation: faces " + std::to_string(faces[0]) +
                         " and " + std::to_string(faces[1]) + " run edge " +
                         edgeName(edge.first, edge.second) + " in the same direction");
    comps.unite(faces[0], faces[1]);
  }
  std::vector<bool> used(cage.vertices.size(), false);
  for (const auto& f : cage.faces)
    for (int v : f) used[v] = true;
  const auto unused = std::count(used.begin(), used.end(), false);
  if (unused > 0)
    warnings.push_back(source + ": " + std::to_string(unused) +
                       " cage vertices belong to no face (they get zero weight)");
  return orientComponents(cage, comps.groups(), source, warnings);
}

std::vector<int> validateCage(Cage2& cage, const std::string& source,
                              std::vector<std::string>& warnings) {
  checkFinite(cage, source);
  const double lenTol = kOnCageRelativeTolerance * cageDiameter(cage);
  const std::size_t nv = cage.vertices.size();
  std::vector<int> outEdge(nv, -1), inEdge(nv, -1);
  for (std::size_t j = 0; j < cage.faces.size(); ++j) {
    const int a = cage.faces[j][0], b = cage.faces[j][1];
    if (a == b || glm::length(cage.vertices[a] - cage.vertices[b]) <= lenTol)
      throw InvalidInput(source + ": edge " + std::to_string(j) + " (" + edgeName(a, b) +
                         ") has zero length");
    if (outEdge[a] >= 0 || inEdge[b] >= 0)
      throw InvalidInput(source + ": vertex " + std::to_string(outEdge[a] >= 0 ? a : b) +
                         " is shared by more than one loop corner (edges " +
                         std::to_string(outEdge[a] >= 0 ? outEdge[a] : inEdge[b]) + " and " +
                         std::to_string(j) + "): loops must be simple");
    outEdge[a] = int(j);
    inEdge[b] = int(j);
  }
  for (std::size_t v = 0; v < nv; ++v)
    if ((outEdge[v] < 0) != (inEdge[v] < 0))
      throw InvalidInput(source + ": the cage is open at vertex " + std::to_string(v));
  Components comps(cage.faces.size());
  for (std::size_t v = 0; v < nv; ++v)
    if (outEdge[v] >= 0) comps.unite(outEdge[v], inEdge[v]);
  const auto unused = std::count(outEdge.begin(), outEdge.end(), -1);
  if (unused > 0)
    warnings.push_back(source + ": " + std::to_string(unused) +
                       " cage vertices belong to no edge (they get zero weight)");
  return orientComponents(cage, comps.groups(), source, warnings);
}

Cage2 cageFromLoops(const std::vector<glm::dvec2>& vertices,
                    const std::vector<std::vector<int>>& loops) {
  Cage2 cage;
  cage.vertices = vertices;
  for (const auto& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k)
      cage.faces.push_back({loop[k], loop[(k + 1) % loop.size()]});
  return cage;
}

template <int D>
void flipFaces(Cage<D>& cage, const std::vector<int>& faces) {
  for (int j : faces) std::swap(cage.faces[j][D - 2], cage.faces[j][D - 1]);
}

template <int D>
void checkDeformedCage(const Cage<D>& rest, const Cage<D>& deformed,
                       const std::string& deformedSource) {
  if (deformed.vertices.size() != rest.vertices.size())
    throw InvalidInput(deformedSource + ": the deformed cage has " +
                       std::to_string(deformed.vertices.size()) + " vertices, the rest cage " +
                       std::to_string(rest.vertices.size()));
  if (deformed.faces.size() != rest.faces.size())
    throw InvalidInput(deformedSource + ": the deformed cage has " +
                       std::to_string(deformed.faces.size()) + " faces, the rest cage " +
                       std::to_string(rest.faces.size()));
  for (std::size_t j = 0; j < rest.faces.size(); ++j)
    if (deformed.faces[j] != rest.faces[j])
      throw InvalidInput(deformedSource + ": face " + std::to_string(j) +
                         " differs from the rest cage's face " + std::to_string(j));
  for (std::size_t i = 0; i < deformed.vertices.size(); ++i)
    for (int k = 0; k < D; ++k)
      if (!std::isfinite(deformed.vertices[i][k]))
        throw InvalidInput(deformedSource + ": cage vertex " + std::to_string(i) +
                           " has a non-finite coordinate");
}

template void flipFaces<2>(Cage2&, const std::vector<int>&);
template void flipFaces<3>(Cage3&, const std::vector<int>&);
template void checkDeformedCage<2>(const Cage2&, const Cage2&, const std::string&);
template void checkDeformedCage<3>(const Cage3&, const Cage3&, const std::string&);

}  // namespace gc
