// Points files, table output, and the shared number parsing/formatting helpers.
#include "core/io/points_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <exception>

#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/util/errors.h"
#include "core/io/text_lines.h"

namespace gc {
namespace {

void checkDim(int dim) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("points dimension must be 2 or 3");
}

[[noreturn]] void fail(const std::string& name, int line, const std::string& problem) {
  throw InvalidInput(name + ":" + std::to_string(line) + ": " + problem);
}

}  // namespace

const char* parseDouble(const char* first, const char* last, double& value) {
  const char* p = first;
  if (p != last && *p == '+') {
    ++p;
    if (p != last && (*p == '+' || *p == '-')) return nullptr;
  }
  const auto result = std::from_chars(p, last, value, std::chars_format::general);
  if (result.ec == std::errc()) return result.ptr;
  if (result.ec != std::errc::result_out_of_range) return nullptr;
  // Overflow or underflow: let strtod give +-inf, 0 or the subnormal value.
  const std::size_t len = static_cast<std::size_t>(result.ptr - p);
  if (len > 1000) return nullptr;
  char buf[1001];
  std::memcpy(buf, p, len);
  buf[len] = '\0';
  value = std::strtod(buf, nullptr);
  return result.ptr;
}

void appendDouble(std::string& out, double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
  out.append(buf, result.ptr);
}

std::string formatDouble(double value) {
  std::string s;
  appendDouble(s, value);
  return s;
}

void checkTextFile(std::string_view text, const std::string& name) {
  int line = 1;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) continue;
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == '\t' || c == '\r' || c == '\f' || c == '\v') continue;
    fail(name, line, "binary data, not a text file");
  }
}

std::string quoteToken(std::string_view token) {
  std::string s = "'";
  const std::size_t n = std::min<std::size_t>(token.size(), 32);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > n) s += "...";
  s += "'";
  return s;
}

int parseNumberLine(const char* first, const char* last, double* values, int maxValues,
                    const std::string& name, int line) {
  const char* c = first;
  const char* const e = last;
  while (c < e && isBlankChar(*c)) ++c;
  if (c == e || *c == '#') return 0;
  int count = 0;
  for (;;) {
    const char* t = c;
    while (c < e && !isBlankChar(*c) && *c != ',' && *c != '#') ++c;
    const std::string_view token(t, static_cast<std::size_t>(c - t));
    if (token.empty()) fail(name, line, "expected a number, found " + quoteToken(std::string_view(c, 1)));
    double x = 0;
    if (parseDouble(t, c, x) != c) fail(name, line, "bad number " + quoteToken(token));
    if (!std::isfinite(x)) fail(name, line, "not a finite number " + quoteToken(token));
    if (count < maxValues) values[count] = x;
    ++count;
    while (c < e && isBlankChar(*c)) ++c;
    if (c < e && *c == ',') {
      ++c;
      while (c < e && isBlankChar(*c)) ++c;
      if (c == e || *c == '#') fail(name, line, "trailing comma");
      continue;
    }
    if (c == e || *c == '#') return count;
  }
}

std::vector<glm::dvec3> parsePoints(std::string_view text, const std::string& name, int dim) {
  checkDim(dim);
  checkTextFile(text, name);
  std::vector<glm::dvec3> points;
  forEachLine(text, [&](int line, const char* c, const char* e) {
    while (c < e && isBlankChar(*c)) ++c;
    if (c == e || *c == '#') return;
    double v[3] = {0, 0, 0};
    const int count = parseNumberLine(c, e, v, 3, name, line);
    if (count != dim)
      fail(name, line, "expected " + std::to_string(dim) + " numbers, found " + std::to_string(count));
    points.emplace_back(v[0], v[1], dim == 3 ? v[2] : 0.0);
  });
  if (points.empty()) throw InvalidInput(name + ": no points");
  return points;
}

std::vector<glm::dvec3> readPointsFile(const std::string& path, int dim) {
  checkDim(dim);
  return parsePoints(readTextFile(path), path, dim);
}

void appendRow(std::string& out, const double* values, std::size_t count, char separator) {
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out += separator;
    appendDouble(out, values[i]);
  }
  out += '\n';
}

namespace {

/// The longest %.17g text of a double ("-2.2250738585072014e-308" is 24 characters).
constexpr std::size_t kMaxDoubleChars = 25;

/// Formats rows [r0, r1) of a row-major table into `out` (replacing its contents).
void formatRows(std::string& out, const double* values, std::size_t r0, std::size_t r1,
                std::size_t columns, char separator) {
  out.resize((r1 - r0) * (columns * kMaxDoubleChars + 1));
  char* p = out.data();
  for (std::size_t r = r0; r < r1; ++r) {
    const double* row = values + r * columns;
    for (std::size_t c = 0; c < columns; ++c) {
      if (c > 0) *p++ = separator;
      p = std::to_chars(p, p + kMaxDoubleChars, row[c], std::chars_format::general, 17).ptr;
    }
    *p++ = '\n';
  }
  out.resize(static_cast<std::size_t>(p - out.data()));
}

}  // namespace

void writeTable(std::ostream& out, const double* values, std::size_t rows, std::size_t columns,
                char separator, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (rows * columns < 100000) threads = 1;
  // Chunks of about 64K values, `threads` of them formatted at a time, written in order.
  const std::size_t chunkRows = std::max<std::size_t>(1, (std::size_t{1} << 16) / std::max<std::size_t>(columns, 1));
  std::vector<std::string> buffers(threads);
  std::vector<std::exception_ptr> errors(threads);
  for (std::size_t r = 0; r < rows; r += chunkRows * threads) {
    std::vector<std::thread> pool;
    unsigned used = 1;
    for (unsigned k = 1; k < threads && r + k * chunkRows < rows; ++k, ++used) {
      const std::size_t a = r + k * chunkRows, b = std::min(rows, a + chunkRows);
      pool.emplace_back([&, k, a, b] {
        try {
          formatRows(buffers[k], values, a, b, columns, separator);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      });
    }
    formatRows(buffers[0], values, r, std::min(rows, r + chunkRows), columns, separator);
    for (std::thread& t : pool) t.join();
    for (unsigned k = 0; k < used; ++k) {
      if (errors[k]) std::rethrow_exception(errors[k]);
      out.write(buffers[k].data(), static_cast<std::streamsize>(buffers[k].size()));
    }
  }
}

void writeTableFile(const std::string& path, const double* values, std::size_t rows,
                    std::size_t columns, char separator, unsigned threads) {
  writeFileAtomically(path, [&](std::ostream& out) { writeTable(out, values, rows, columns, separator, threads); });
}

void writeCsv(std::ostream& out, const double* values, std::size_t rows, std::size_t columns,
              unsigned threads) {
  writeTable(out, values, rows, columns, ',', threads);
}

void writeCsvFile(const std::string& path, const double* values, std::size_t rows,
                  std::size_t columns, unsigned threads) {
  writeTableFile(path, values, rows, columns, ',', threads);
}

void writePoints(std::ostream& out, const std::vector<glm::dvec3>& points, int dim) {
  checkDim(dim);
  std::vector<double> flat;
  flat.reserve(points.size() * static_cast<std::size_t>(dim));
  for (const glm::dvec3& p : points)
    for (int k = 0; k < dim; ++k) flat.push_back(p[k]);
  writeTable(out, flat.data(), points.size(), static_cast<std::size_t>(dim), ' ');
}

void writePointsFile(const std::string& path, const std::vector<glm::dvec3>& points, int dim) {
  checkDim(dim);
  writeFileAtomically(path, [&](std::ostream& out) { writePoints(out, points, dim); });
}

}  // namespace gc
