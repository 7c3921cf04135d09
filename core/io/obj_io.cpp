// Wavefront OBJ parser (file:line errors, every element kept) and rewriter.
#include "core/io/obj_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/util/errors.h"
#include "core/io/points_io.h"
#include "core/io/text_lines.h"

namespace gc {
namespace {

/// One non-blank, non-comment line of an OBJ file.
struct Statement {
  std::string_view key;  ///< the first word ("v", "f", "usemtl", ...)
  const char* begin;     ///< start of the line (indentation included)
  const char* args;      ///< just after the key
  const char* end;       ///< end of the line, before "\r\n" / "\n"
  int line;              ///< 1-based line number
};

/// Calls fn(const Statement&) for every statement of `text`, in order. The parser, the rewriter
/// and the line finder all use this, so they agree on what a statement is.
template <class Fn>
void forEachStatement(const std::string& text, Fn&& fn) {
  forEachLine(text, [&](int line, const char* lineBegin, const char* e) {
    const char* c = lineBegin;
    while (c < e && isBlankChar(*c)) ++c;
    if (c == e || *c == '#') return;
    const char* k = c;
    while (c < e && !isBlankChar(*c) && *c != '#') ++c;
    fn(Statement{std::string_view(k, static_cast<std::size_t>(c - k)), lineBegin, c, e, line});
  });
}

/// Where the text after the first three arguments of a statement starts.
const char* afterThreeArgs(const Statement& s) {
  const char* c = s.args;
  for (int i = 0; i < 3; ++i) {
    while (c < s.end && isBlankChar(*c)) ++c;
    while (c < s.end && !isBlankChar(*c) && *c != '#') ++c;
  }
  return c;
}

/// Parses one OBJ text into an ObjModel.
class ObjParser {
 public:
  explicit ObjParser(ObjModel& m) : m_(m) {}

  void run() {
    reserve();
    forEachStatement(m_.text, [this](const Statement& s) {
      line_ = s.line;
      c_ = s.args;
      e_ = s.end;
      if (s.key == "v") {
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) v[i] = coordinate("vertex", 3);
        checkExtras();
        m_.positions.push_back(v);
      } else if (s.key == "vn") {
        glm::dvec3 n;
        for (int i = 0; i < 3; ++i) n[i] = coordinate("normal", 3);
        checkExtras();
        m_.normals.push_back(n);
      } else if (s.key == "vt") {
        coordinate("texture coordinate", 1);
        checkExtras();
        ++m_.numTexcoords;
      } else if (s.key == "f") {
        face();
      } else if (s.key == "l") {
        polyline();
      }
      // Everything else (o, g, s, usemtl, mtllib, p, unknown statements) is kept verbatim.
    });
    checkRanges();
    if (m_.positions.empty()) throw InvalidInput(m_.name + ": no vertices");
  }

 private:
  /// Counts the statements first so that the big arrays are allocated once, on huge pages where
  /// the system allows (growing them by doubling costs more than this pass on large files).
  void reserve() {
    std::size_t nv = 0, nvn = 0, nf = 0, nl = 0;
    const char* p = m_.text.data();
    const char* const end = p + m_.text.size();
    while (p < end) {
      while (p < end && isBlankChar(*p)) ++p;
      if (end - p >= 2 && isBlankChar(p[1])) {
        nv += p[0] == 'v';
        nf += p[0] == 'f';
        nl += p[0] == 'l';
      } else if (end - p >= 3 && p[0] == 'v' && p[1] == 'n' && isBlankChar(p[2])) {
        ++nvn;
      }
      const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      p = eol ? eol + 1 : end;
    }
    reserveBig(m_.positions, nv);
    reserveBig(m_.normals, nvn);
    reserveBig(m_.faceStart, nf + 1);
    reserveBig(m_.cornerV, 3 * nf);
    m_.lineStart.reserve(nl + 1);
    m_.lineLines.reserve(nl);
  }

  template <class T>
  static void reserveBig(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InvalidInput(m_.name + ":" + std::to_string(line_) + ": " + problem);
  }

  void skipBlanks() {
    while (c_ < e_ && isBlankChar(*c_)) ++c_;
  }
  bool atEnd() {
    skipBlanks();
    return c_ == e_ || *c_ == '#';
  }
  std::string_view token() {
    const char* t = c_;
    while (c_ < e_ && !isBlankChar(*c_) && *c_ != '#') ++c_;
    return {t, static_cast<std::size_t>(c_ - t)};
  }

  /// The next coordinate of a `what` that needs `needed` of them; must be a finite number.
  double coordinate(const char* what, int needed) {
    if (atEnd())
      fail(std::string(what) + " needs " + std::to_string(needed) +
           (needed == 1 ? " coordinate" : " coordinates"));
    const std::string_view t = token();
    double x = 0;
    if (parseDouble(t.data(), t.data() + t.size(), x) != t.data() + t.size())
      fail("bad number " + quoteToken(t) + " in " + what);
    if (!std::isfinite(x)) fail("coordinate is not a finite number " + quoteToken(t));
    return x;
  }

  /// What follows the coordinates of v/vn/vt must be finite numbers (w, colours) or a comment.
  void checkExtras() {
    while (!atEnd()) {
      const std::string_view t = token();
      double x = 0;
      if (parseDouble(t.data(), t.data() + t.size(), x) != t.data() + t.size())
        fail("unexpected text " + quoteToken(t));
      if (!std::isfinite(x)) fail("value is not a finite number " + quoteToken(t));
    }
  }

  /// Parses an OBJ index (possibly negative) from [p, q); false when there is no number.
  static bool parseIndex(const char*& p, const char* q, long long& out) {
    bool neg = false;
    if (p < q && (*p == '-' || *p == '+')) {
      neg = *p == '-';
      ++p;
    }
    if (p == q || *p < '0' || *p > '9') return false;
    long long v = 0;
    while (p < q && *p >= '0' && *p <= '9') {
      v = v * 10 + (*p - '0');
      if (v > std::numeric_limits<int>::max()) v = std::numeric_limits<int>::max() + 1LL;
      ++p;
    }
    out = neg ? -v : v;
    return true;
  }

  /// Resolves a 1-based or negative index against the `count` elements seen so far.
  int resolve(long long raw, std::size_t count, const char* what, const char* unit) const {
    if (raw == 0) fail(std::string(what) + " index 0 is not valid (OBJ indices start at 1)");
    if (raw > std::numeric_limits<int>::max() || raw < -static_cast<long long>(std::numeric_limits<int>::max()))
      fail(std::string(what) + " index " + std::to_string(raw) + " out of range");
    if (raw > 0) return static_cast<int>(raw - 1);  // forward references are checked at the end
    const long long r = static_cast<long long>(count) + raw;
    if (r < 0)
      fail(std::string(what) + " index " + std::to_string(raw) + " out of range (" +
           std::to_string(count) + " " + unit + " so far)");
    return static_cast<int>(r);
  }

  void face() {
    const std::size_t first = m_.cornerV.size();
    while (!atEnd()) {
      const std::string_view t = token();
      const char* p = t.data();
      const char* q = p + t.size();
      long long v = 0, vt = 0, vn = 0;
      bool ok = parseIndex(p, q, v);
      if (ok && p < q && *p == '/') {
        ++p;
        if (p < q && *p != '/') ok = parseIndex(p, q, vt);
        if (ok && p < q && *p == '/') {
          ++p;
          if (p < q) ok = parseIndex(p, q, vn);
        }
      }
      if (!ok || p != q) fail("bad face corner " + quoteToken(t));
      m_.cornerV.push_back(resolve(v, m_.positions.size(), "face", "vertices"));
      if (vt != 0) {
        if (m_.cornerVt.empty()) {
          m_.cornerVt.reserve(m_.cornerV.capacity());
          m_.cornerVt.assign(m_.cornerV.size() - 1, -1);
        }
        m_.cornerVt.push_back(resolve(vt, m_.numTexcoords, "texture coordinate", "vt"));
      } else if (!m_.cornerVt.empty()) {
        m_.cornerVt.push_back(-1);
      }
      if (vn != 0) {
        if (m_.cornerVn.empty()) {
          m_.cornerVn.reserve(m_.cornerV.capacity());
          m_.cornerVn.assign(m_.cornerV.size() - 1, -1);
        }
        m_.cornerVn.push_back(resolve(vn, m_.normals.size(), "normal", "vn"));
      } else if (!m_.cornerVn.empty()) {
        m_.cornerVn.push_back(-1);
      }
    }
    const std::size_t n = m_.cornerV.size() - first;
    if (n < 3)
      fail("face with " + std::to_string(n) + (n == 1 ? " vertex" : " vertices") +
           " (at least 3 needed)");
    m_.faceStart.push_back(m_.cornerV.size());
  }

  void polyline() {
    const std::size_t first = m_.lineV.size();
    while (!atEnd()) {
      const std::string_view t = token();
      const char* p = t.data();
      const char* q = p + t.size();
      long long v = 0, vt = 0;
      bool ok = parseIndex(p, q, v);
      if (ok && p < q && *p == '/') {
        ++p;
        if (p < q) ok = parseIndex(p, q, vt);
      }
      if (!ok || p != q) fail("bad line vertex " + quoteToken(t));
      m_.lineV.push_back(resolve(v, m_.positions.size(), "line", "vertices"));
      if (vt != 0) resolve(vt, m_.numTexcoords, "texture coordinate", "vt");
    }
    const std::size_t n = m_.lineV.size() - first;
    if (n < 2)
      fail("line element with " + std::to_string(n) + (n == 1 ? " vertex" : " vertices") +
           " (at least 2 needed)");
    m_.lineStart.push_back(m_.lineV.size());
    m_.lineLines.push_back(line_);
  }

  /// Positive indices may point forward; check them all once the file is read.
  void checkRanges() {
    const std::size_t nv = m_.positions.size(), nvt = m_.numTexcoords, nvn = m_.normals.size();
    for (std::size_t f = 0; f < m_.numFaces(); ++f) {
      for (std::size_t i = m_.faceStart[f]; i < m_.faceStart[f + 1]; ++i) {
        std::string problem;
        if (static_cast<std::size_t>(m_.cornerV[i]) >= nv)
          problem = "face index " + std::to_string(m_.cornerV[i] + 1) + " out of range (" +
                    std::to_string(nv) + " vertices)";
        else if (!m_.cornerVt.empty() && m_.cornerVt[i] >= 0 && static_cast<std::size_t>(m_.cornerVt[i]) >= nvt)
          problem = "texture coordinate index " + std::to_string(m_.cornerVt[i] + 1) + " out of range (" +
                    std::to_string(nvt) + " vt)";
        else if (!m_.cornerVn.empty() && m_.cornerVn[i] >= 0 && static_cast<std::size_t>(m_.cornerVn[i]) >= nvn)
          problem = "normal index " + std::to_string(m_.cornerVn[i] + 1) + " out of range (" +
                    std::to_string(nvn) + " vn)";
        if (problem.empty()) continue;
        std::vector<int> faceLines;
        findObjLines(m_, nullptr, &faceLines);
        line_ = faceLines[f];
        fail(problem);
      }
    }
    for (std::size_t l = 0; l < m_.numPolylines(); ++l)
      for (std::size_t i = m_.lineStart[l]; i < m_.lineStart[l + 1]; ++i)
        if (static_cast<std::size_t>(m_.lineV[i]) >= nv) {
          line_ = m_.lineLines[l];
          fail("line index " + std::to_string(m_.lineV[i] + 1) + " out of range (" +
               std::to_string(nv) + " vertices)");
        }
  }

  ObjModel& m_;
  int line_ = 0;
  const char* c_ = nullptr;
  const char* e_ = nullptr;
};

void appendCoords(std::string& out, const char* key, const glm::dvec3& v) {
  out += key;
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    appendDouble(out, v[i]);
  }
}

}  // namespace

void findObjLines(const ObjModel& model, std::vector<int>* vertexLines, std::vector<int>* faceLines) {
  if (vertexLines) {
    vertexLines->clear();
    vertexLines->reserve(model.positions.size());
  }
  if (faceLines) {
    faceLines->clear();
    faceLines->reserve(model.numFaces());
  }
  forEachStatement(model.text, [&](const Statement& s) {
    if (vertexLines && s.key == "v") vertexLines->push_back(s.line);
    if (faceLines && s.key == "f") faceLines->push_back(s.line);
  });
}

ObjModel parseObj(std::string text, const std::string& name) {
  ObjModel m;
  m.name = name;
  m.text = std::move(text);
  checkTextFile(m.text, name);
  ObjParser(m).run();
  return m;
}

ObjModel readObjFile(const std::string& path) { return parseObj(readTextFile(path), path); }

std::vector<std::array<int, 3>> triangulateObjFaces(const ObjModel& model,
                                                    std::vector<int>* faceOfTriangle) {
  std::vector<std::array<int, 3>> tris;
  tris.reserve(model.numTriangles());
  adviseHugePages(tris.data(), tris.capacity() * sizeof(tris[0]));
  if (faceOfTriangle) {
    faceOfTriangle->clear();
    faceOfTriangle->reserve(model.numTriangles());
  }
  for (std::size_t f = 0; f < model.numFaces(); ++f) {
    const std::size_t s = model.faceStart[f], n = model.faceStart[f + 1] - s;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      tris.push_back({model.cornerV[s], model.cornerV[s + i], model.cornerV[s + i + 1]});
      if (faceOfTriangle) faceOfTriangle->push_back(static_cast<int>(f));
    }
  }
  return tris;
}

std::vector<glm::dvec3> recomputeObjNormals(const ObjModel& model,
                                            const std::vector<glm::dvec3>& positions) {
  if (positions.size() != model.positions.size())
    throw std::invalid_argument("recomputeObjNormals: wrong number of positions");
  std::vector<glm::dvec3> sum(model.normals.size(), glm::dvec3(0.0));
  if (!model.cornerVn.empty()) {
    for (std::size_t f = 0; f < model.numFaces(); ++f) {
      const std::size_t s = model.faceStart[f], n = model.faceStart[f + 1] - s;
      const glm::dvec3& p0 = positions[model.cornerV[s]];
      glm::dvec3 fn(0.0);
      for (std::size_t i = 1; i + 1 < n; ++i)
        fn += glm::cross(positions[model.cornerV[s + i]] - p0, positions[model.cornerV[s + i + 1]] - p0);
      // Each face counts once for each distinct vn its corners reference.
      for (std::size_t i = 0; i < n; ++i) {
        const int k = model.cornerVn[s + i];
        if (k < 0) continue;
        bool seen = false;
        for (std::size_t j = 0; j < i && !seen; ++j) seen = model.cornerVn[s + j] == k;
        if (!seen) sum[k] += fn;
      }
    }
  }
  std::vector<glm::dvec3> result(model.normals.size());
  for (std::size_t k = 0; k < sum.size(); ++k) {
    const double len = glm::length(sum[k]);
    result[k] = (len > 0 && std::isfinite(len)) ? sum[k] / len : model.normals[k];
  }
  return result;
}

std::string encodeObj(const ObjModel& model, const std::vector<glm::dvec3>& positions) {
  if (positions.size() != model.positions.size())
    throw std::invalid_argument("encodeObj: " + std::to_string(positions.size()) + " positions for " +
                                std::to_string(model.positions.size()) + " vertices");
  const bool redoNormals = !model.cornerVn.empty() && !model.normals.empty();
  const std::vector<glm::dvec3> normals =
      redoNormals ? recomputeObjNormals(model, positions) : std::vector<glm::dvec3>();
  std::string out;
  out.reserve(model.text.size() + positions.size() * 45 + normals.size() * 45);
  adviseHugePages(out.data(), out.capacity());
  const char* const base = model.text.data();
  const char* prev = base;
  std::size_t iv = 0, in = 0;
  forEachStatement(model.text, [&](const Statement& s) {
    const bool isV = s.key == "v";
    if (!isV && !(redoNormals && s.key == "vn")) return;
    out.append(prev, static_cast<std::size_t>(s.begin - prev));
    if (isV)
      appendCoords(out, "v", positions[iv++]);
    else
      appendCoords(out, "vn", normals[in++]);
    const char* extras = afterThreeArgs(s);
    out.append(extras, static_cast<std::size_t>(s.end - extras));
    prev = s.end;
  });
  out.append(prev, static_cast<std::size_t>(base + model.text.size() - prev));
  return out;
}

std::string encodePlainObj(const std::vector<glm::dvec3>& positions,
                           const std::vector<std::array<int, 3>>& triangles,
                           const std::vector<glm::dvec3>& normals) {
  const bool withNormals = !normals.empty();
  if (withNormals && normals.size() != positions.size())
    throw std::invalid_argument("encodePlainObj: one normal per position expected");
  std::string out;
  out.reserve(positions.size() * (withNormals ? 130 : 65) + triangles.size() * (withNormals ? 60 : 30));
  adviseHugePages(out.data(), out.capacity());
  for (const glm::dvec3& p : positions) {
    appendCoords(out, "v", p);
    out += '\n';
  }
  for (const glm::dvec3& n : normals) {
    appendCoords(out, "vn", n);
    out += '\n';
  }
  char buf[16];
  for (const auto& t : triangles) {
    out += 'f';
    for (int i = 0; i < 3; ++i) {
      const int len = std::snprintf(buf, sizeof buf, "%d", t[i] + 1);
      out += ' ';
      out.append(buf, static_cast<std::size_t>(len));
      if (withNormals) {
        out += "//";
        out.append(buf, static_cast<std::size_t>(len));
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace gc
