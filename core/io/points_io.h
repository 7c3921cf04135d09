// Points files (one point per line), CSV/points table output, and the number parsing and
// formatting shared by GreenCage's text formats (OBJ, .cage2, points).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace gc {

/// Parses a decimal floating-point number (optional sign, digits, '.', exponent; also "inf" and
/// "nan") starting exactly at `first`. Returns the end of the number, or nullptr when none starts
/// there. Values too large for a double become +-inf, too small ones 0 or a subnormal (callers
/// reject non-finite values with std::isfinite).
const char* parseDouble(const char* first, const char* last, double& value);

/// Appends `value` formatted exactly as printf("%.17g") (round-trips every double).
void appendDouble(std::string& out, double value);

/// `value` formatted as printf("%.17g").
std::string formatDouble(double value);

/// Throws InvalidInput "name:LINE: binary data, not a text file" when `text` holds a NUL or another
/// control byte (other than tab, CR, LF, FF, VT), naming the line of the first one.
void checkTextFile(std::string_view text, const std::string& name);

/// A token quoted for an error message: at most 32 characters, unprintable bytes shown as '?'.
std::string quoteToken(std::string_view token);

/// Parses the numbers of one text line [first, last) (no line break): numbers separated by
/// whitespace and/or single commas, up to a '#' comment. Stores up to `maxValues` of them in
/// `values` and returns how many there were (0 for a blank or comment line). Throws InvalidInput
/// "name:line: problem" for a non-number, NaN/inf, or a stray comma.
int parseNumberLine(const char* first, const char* last, double* values, int maxValues,
                    const std::string& name, int line);

/// Parses points text: one point per line, exactly `dim` (2 or 3) numbers separated by whitespace
/// and/or commas; '#' starts a comment; blank lines are skipped. z = 0 for dim 2. Throws
/// InvalidInput "name:LINE: problem" for a wrong count, a non-number, NaN/inf or trailing text, and
/// "name: no points" when there is none.
std::vector<glm::dvec3> parsePoints(std::string_view text, const std::string& name, int dim);

/// Reads a points file (see parsePoints); IoError when it cannot be read.
std::vector<glm::dvec3> readPointsFile(const std::string& path, int dim);

/// Appends one row of `count` values formatted as %.17g, separated by `separator`, then '\n'.
void appendRow(std::string& out, const double* values, std::size_t count, char separator);

/// Writes a row-major table of `rows` x `columns` values, one row per line, values as %.17g
/// separated by `separator` (',' for CSV, ' ' for points), no header. Large tables are formatted
/// on `threads` threads (0: all hardware threads), written in order.
void writeTable(std::ostream& out, const double* values, std::size_t rows, std::size_t columns,
                char separator, unsigned threads = 0);

/// writeTable to `path`, atomically.
void writeTableFile(const std::string& path, const double* values, std::size_t rows,
                    std::size_t columns, char separator, unsigned threads = 0);

/// The `coords` CSV output: one row per point, comma-separated %.17g, no header.
void writeCsv(std::ostream& out, const double* values, std::size_t rows, std::size_t columns,
              unsigned threads = 0);

/// writeCsv to `path`, atomically.
void writeCsvFile(const std::string& path, const double* values, std::size_t rows,
                  std::size_t columns, unsigned threads = 0);

/// The `deform --points` output: one point per line, `dim` (2 or 3) coordinates as %.17g separated
/// by one space.
void writePoints(std::ostream& out, const std::vector<glm::dvec3>& points, int dim);

/// writePoints to `path`, atomically.
void writePointsFile(const std::string& path, const std::vector<glm::dvec3>& points, int dim);

}  // namespace gc
