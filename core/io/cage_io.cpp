// Cage file reading (.cage2, OBJ 2D/3D, glTF) into CageFile, and cage writing.
#include "core/io/cage_io.h"

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/util/errors.h"
#include "core/io/points_io.h"
#include "core/io/text_lines.h"

namespace gc {

namespace {

[[noreturn]] void fail(const std::string& name, int line, const std::string& problem) {
  if (line > 0) throw InvalidInput(name + ":" + std::to_string(line) + ": " + problem);
  throw InvalidInput(name + ": " + problem);
}

std::uint64_t edgeKey(int a, int b) {
  const std::uint32_t lo = static_cast<std::uint32_t>(a < b ? a : b);
  const std::uint32_t hi = static_cast<std::uint32_t>(a < b ? b : a);
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

/// 2D loops from `l` polylines: closed ones as they are, open ones chained end to end.
void loopsFromPolylines(const ObjModel& m, CageFile& cage) {
  struct Piece {
    std::vector<int> v;
    int line;
    bool used = false;
  };
  std::vector<Piece> pieces;
  // Loops and open pieces in file order: closed loops get their final slot right away.
  std::vector<std::pair<std::vector<int>, int>> ordered;  // (loop, line); empty loop: piece slot
  std::vector<int> slotPiece;
  for (std::size_t l = 0; l < m.numPolylines(); ++l) {
    std::vector<int> v(m.lineV.begin() + static_cast<std::ptrdiff_t>(m.lineStart[l]),
                       m.lineV.begin() + static_cast<std::ptrdiff_t>(m.lineStart[l + 1]));
    if (v.size() >= 3 && v.front() == v.back()) {
      v.pop_back();
      ordered.push_back({std::move(v), m.lineLines[l]});
      slotPiece.push_back(-1);
    } else {
      ordered.push_back({{}, m.lineLines[l]});
      slotPiece.push_back(static_cast<int>(pieces.size()));
      pieces.push_back({std::move(v), m.lineLines[l]});
    }
  }
  std::multimap<int, int> byFront, byBack;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    byFront.emplace(pieces[i].v.front(), static_cast<int>(i));
    byBack.emplace(pieces[i].v.back(), static_cast<int>(i));
  }
  auto takeUnused = [&](std::multimap<int, int>& map, int vertex, int& found) {
    int candidates = 0;
    auto range = map.equal_range(vertex);
    for (auto it = range.first; it != range.second; ++it)
      if (!pieces[it->second].used) {
        if (candidates == 0) found = it->second;
        ++candidates;
      }
    return candidates;
  };
  for (std::size_t slot = 0; slot < ordered.size(); ++slot) {
    const int p = slotPiece[slot];
    if (p < 0) {
      cage.loops.push_back(std::move(ordered[slot].first));
      cage.loopLines.push_back(ordered[slot].second);
      continue;
    }
    if (pieces[p].used) continue;
    pieces[p].used = true;
    std::vector<int> chain = pieces[p].v;
    int lastLine = pieces[p].line;
    while (chain.back() != chain.front()) {
      const int end = chain.back();
      int next = -1, nextReversed = -1;
      const int forward = takeUnused(byFront, end, next);
      const int backward = takeUnused(byBack, end, nextReversed);
      if (forward + backward > 1)
        fail(m.name, lastLine, "vertex " + std::to_string(end + 1) +
                                   " joins more than two polyline ends (the polylines branch)");
      if (forward + backward == 0)
        fail(m.name, lastLine, "open polyline: vertex " + std::to_string(end + 1) +
                                   " is not joined back to vertex " + std::to_string(chain.front() + 1));
      const bool reversed = forward == 0;
      Piece& q = pieces[reversed ? nextReversed : next];
      q.used = true;
      lastLine = q.line;
      if (reversed)
        chain.insert(chain.end(), q.v.rbegin() + 1, q.v.rend());
      else
        chain.insert(chain.end(), q.v.begin() + 1, q.v.end());
    }
    chain.pop_back();
    cage.loops.push_back(std::move(chain));
    cage.loopLines.push_back(pieces[p].line);
  }
}

/// 2D loops from the boundary edges of the faces, each directed as it appears in its face.
void loopsFromFaceBoundary(const ObjModel& m, const std::vector<int>& faceLines, CageFile& cage) {
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(m.cornerV.size());
  for (std::size_t f = 0; f < m.numFaces(); ++f) {
    const std::size_t s = m.faceStart[f], n = m.faceStart[f + 1] - s;
    for (std::size_t i = 0; i < n; ++i) ++count[edgeKey(m.cornerV[s + i], m.cornerV[s + (i + 1) % n])];
  }
  struct Edge {
    int a, b, line;
    bool used = false;
  };
  std::vector<Edge> edges;
  std::unordered_map<int, std::vector<int>> outgoing;
  for (std::size_t f = 0; f < m.numFaces(); ++f) {
    const std::size_t s = m.faceStart[f], n = m.faceStart[f + 1] - s;
    for (std::size_t i = 0; i < n; ++i) {
      const int a = m.cornerV[s + i], b = m.cornerV[s + (i + 1) % n];
      if (count[edgeKey(a, b)] != 1) continue;
      outgoing[a].push_back(static_cast<int>(edges.size()));
      edges.push_back({a, b, faceLines[f]});
    }
  }
  bool pinched = false;
  for (const auto& kv : outgoing) pinched = pinched || kv.second.size() > 1;
  if (pinched)
    cage.warnings.push_back(m.name + ": the faces' boundary touches itself at a vertex; loops split there");
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edges[e].used) continue;
    std::vector<int> loop;
    int cur = static_cast<int>(e);
    const int start = edges[e].a;
    for (;;) {
      edges[cur].used = true;
      loop.push_back(edges[cur].a);
      const int v = edges[cur].b;
      if (v == start) break;
      int next = -1;
      for (const int c : outgoing[v])
        if (!edges[c].used) {
          next = c;
          break;
        }
      if (next < 0)
        fail(m.name, edges[cur].line,
             "the faces' boundary does not close at vertex " + std::to_string(v + 1) +
                 " (inconsistently oriented faces?)");
      cur = next;
    }
    cage.loops.push_back(std::move(loop));
    cage.loopLines.push_back(edges[e].line);
  }
  if (cage.loops.empty()) fail(m.name, 0, "the faces have no boundary edges, so no 2D cage loops");
}

bool hasExtension(const std::string& path, const char* ext) { return lowerExtension(path) == ext; }

}  // namespace

CageFile parseCage2(std::string_view text, const std::string& name) {
  checkTextFile(text, name);
  CageFile cage;
  cage.name = name;
  cage.dim = 2;
  std::vector<int> loop;
  int loopLine = 0;
  auto closeLoop = [&]() {
    if (loop.empty()) return;
    if (loop.size() >= 2 && cage.vertices[loop.back()] == cage.vertices[loop.front()]) {
      loop.pop_back();
      cage.vertices.pop_back();
      cage.vertexLines.pop_back();
    }
    cage.loops.push_back(std::move(loop));
    cage.loopLines.push_back(loopLine);
    loop.clear();
  };
  forEachLine(text, [&](int line, const char* c, const char* e) {
    while (c < e && isBlankChar(*c)) ++c;
    if (c == e) {
      closeLoop();
      return;
    }
    double v[2] = {0, 0};
    const int n = parseNumberLine(c, e, v, 2, name, line);
    if (n == 0) return;  // a comment line
    if (n != 2) fail(name, line, "expected 2 numbers (x y), found " + std::to_string(n));
    if (loop.empty()) loopLine = line;
    loop.push_back(static_cast<int>(cage.vertices.size()));
    cage.vertices.emplace_back(v[0], v[1], 0.0);
    cage.vertexLines.push_back(line);
  });
  closeLoop();
  if (cage.vertices.empty()) fail(name, 0, "no vertices");
  return cage;
}

CageFile cageFromObj(const ObjModel& m) {
  CageFile cage;
  cage.name = m.name;
  cage.vertices = m.positions;
  std::vector<int> faceLines;
  findObjLines(m, &cage.vertexLines, &faceLines);
  bool flat = true;
  for (const glm::dvec3& v : m.positions) flat = flat && v.z == 0.0;
  if (flat) {
    cage.dim = 2;
    if (m.numPolylines() > 0) {
      if (m.numFaces() > 0)
        cage.warnings.push_back(m.name + ": faces ignored; the 2D cage's loops are its `l` polylines");
      loopsFromPolylines(m, cage);
    } else if (m.numFaces() > 0) {
      loopsFromFaceBoundary(m, faceLines, cage);
    } else {
      fail(m.name, 0, "a 2D cage (every z = 0) needs `l` polylines or faces");
    }
    for (glm::dvec3& v : cage.vertices) v.z = 0.0;  // no -0
    return cage;
  }
  cage.dim = 3;
  if (m.numFaces() == 0) fail(m.name, 0, "no faces (a 3D cage needs faces; a 2D cage needs every z = 0)");
  std::vector<int> faceOf;
  cage.triangles = triangulateObjFaces(m, &faceOf);
  cage.triangleLines.reserve(faceOf.size());
  for (const int f : faceOf) cage.triangleLines.push_back(faceLines[f]);
  if (m.numPolylines() > 0)
    cage.warnings.push_back(m.name + ": " + std::to_string(m.numPolylines()) +
                            " `l` polylines ignored in a 3D cage");
  return cage;
}

CageFile cageFromGltf(const GltfMesh& mesh) {
  CageFile cage;
  cage.name = mesh.name;
  cage.dim = 3;
  struct Hash {
    std::size_t operator()(const glm::dvec3& v) const {
      std::uint64_t h = 1469598103934665603ULL;
      for (int k = 0; k < 3; ++k) {
        double x = v[k] == 0.0 ? 0.0 : v[k];  // +0 and -0 weld
        std::uint64_t bits;
        std::memcpy(&bits, &x, 8);
        h = (h ^ bits) * 1099511628211ULL;
      }
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<glm::dvec3, int, Hash> index;
  std::vector<int> remap(mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const auto it = index.emplace(mesh.points[i], static_cast<int>(cage.vertices.size()));
    if (it.second) {
      cage.vertices.push_back(mesh.points[i]);
      cage.vertexLines.push_back(0);
    }
    remap[i] = it.first->second;
  }
  const std::size_t merged = mesh.points.size() - cage.vertices.size();
  if (merged > 0)
    cage.warnings.push_back(mesh.name + ": " + std::to_string(merged) + " duplicate vertices welded");
  for (const auto& t : mesh.triangles) {
    cage.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    cage.triangleLines.push_back(0);
  }
  if (cage.triangles.empty()) fail(mesh.name, 0, "no triangles (a 3D cage needs faces)");
  return cage;
}

CageFile readCageFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "cage2") return parseCage2(readTextFile(path), path);
  if (ext == "obj") return cageFromObj(readObjFile(path));
  if (ext == "gltf" || ext == "glb") return cageFromGltf(readGltfFile(path));
  throw InvalidInput(path + ": unsupported cage format (use .cage2, .obj, .gltf or .glb)");
}

std::string encodeCage(const CageFile& cage, bool asCage2) {
  std::string out;
  auto vertexLine = [&](const glm::dvec3& v, bool withZ) {
    out += withZ ? "v " : "";
    appendDouble(out, v.x);
    out += ' ';
    appendDouble(out, v.y);
    if (withZ) {
      out += ' ';
      appendDouble(out, cage.dim == 2 ? 0.0 : v.z);
    }
    out += '\n';
  };
  const int nv = static_cast<int>(cage.vertices.size());
  auto checkIndex = [&](int i) {
    if (i < 0 || i >= nv)
      fail(cage.name, 0, "vertex index " + std::to_string(i) + " out of range (" + std::to_string(nv) + " vertices)");
  };
  if (asCage2) {
    if (cage.dim != 2) fail(cage.name, 0, "a 3D cage cannot be written as .cage2");
    int expected = 0;
    for (const auto& loop : cage.loops)
      for (const int v : loop)
        if (v != expected++)
          fail(cage.name, 0, ".cage2 numbers vertices in loop order; this cage's numbering "
                             "differs (write it as .obj to keep it)");
    if (expected != nv)
      fail(cage.name, 0, ".cage2 cannot hold vertices outside the loops (write it as .obj)");
    out += "# 2D cage: " + std::to_string(nv) + " vertices, " + std::to_string(cage.loops.size()) + " loops\n";
    for (std::size_t l = 0; l < cage.loops.size(); ++l) {
      if (l > 0) out += '\n';
      for (const int v : cage.loops[l]) vertexLine(cage.vertices[v], false);
    }
    return out;
  }
  out += "# cage: " + std::to_string(nv) + " vertices\n";
  for (const glm::dvec3& v : cage.vertices) vertexLine(v, true);
  if (cage.dim == 2) {
    for (const auto& loop : cage.loops) {
      if (loop.empty()) continue;
      out += 'l';
      for (const int v : loop) {
        checkIndex(v);
        out += ' ' + std::to_string(v + 1);
      }
      out += ' ' + std::to_string(loop.front() + 1) + '\n';
    }
  } else {
    for (const auto& t : cage.triangles) {
      out += 'f';
      for (const int v : t) {
        checkIndex(v);
        out += ' ' + std::to_string(v + 1);
      }
      out += '\n';
    }
  }
  return out;
}

void writeCageFile(const std::string& path, const CageFile& cage) {
  const std::string ext = lowerExtension(path);
  if (ext != "cage2" && ext != "obj")
    throw InvalidInput(path + ": unsupported cage output format (use .cage2 or .obj)");
  CageFile named = cage;
  named.name = path;
  writeFileAtomically(path, encodeCage(named, ext == "cage2"));
}

void writeCageFile(const std::string& path, const Cage3& cage) {
  if (hasExtension(path, "cage2")) throw InvalidInput(path + ": a 3D cage cannot be written as .cage2");
  writeCageFile(path, cageFileFrom(cage));
}

void writeCageFile(const std::string& path, const Cage2& cage) {
  CageFile raw = cageFileFrom(cage);
  raw.name = path;
  writeCageFile(path, raw);
}

CageFile cageFileFrom(const Cage3& cage) {
  CageFile raw;
  raw.dim = 3;
  raw.vertices = cage.vertices;
  raw.triangles = cage.faces;
  return raw;
}

CageFile cageFileFrom(const Cage2& cage) {
  CageFile raw;
  raw.dim = 2;
  for (const glm::dvec2& v : cage.vertices) raw.vertices.emplace_back(v.x, v.y, 0.0);
  const std::size_t ne = cage.faces.size();
  std::unordered_map<int, std::vector<int>> outgoing;
  for (std::size_t j = 0; j < ne; ++j) outgoing[cage.faces[j][0]].push_back(static_cast<int>(j));
  std::vector<char> used(ne, 0);
  for (std::size_t j = 0; j < ne; ++j) {
    if (used[j]) continue;
    std::vector<int> loop;
    std::size_t cur = j;
    const int start = cage.faces[j][0];
    for (;;) {
      used[cur] = 1;
      loop.push_back(cage.faces[cur][0]);
      const int v = cage.faces[cur][1];
      if (v == start) break;
      int next = -1;
      if (cur + 1 < ne && !used[cur + 1] && cage.faces[cur + 1][0] == v) {
        next = static_cast<int>(cur + 1);
      } else {
        for (const int c : outgoing[v])
          if (!used[c]) {
            next = c;
            break;
          }
      }
      if (next < 0) throw InvalidInput("2D cage edges do not form closed loops (vertex " + std::to_string(v) + ")");
      cur = static_cast<std::size_t>(next);
    }
    raw.loops.push_back(std::move(loop));
  }
  return raw;
}

}  // namespace gc
