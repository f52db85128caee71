// Internal helpers shared by the gt.csv and tracks.csv readers and writers.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <climits>
#include <map>
#include <string>
#include <utility>

#include "dynobs/io/csv.hpp"

namespace dynobs::io::detail {

/// Column index or -1 when the column is absent.
inline long optional_column(const CsvTable& t, const std::string& name) {
  return t.has(name) ? static_cast<long>(t.column(name)) : -1;
}

/// An int field that must fit in int.
inline int get_int32(const CsvTable& t, std::size_t row, std::size_t col) {
  const long v = t.get_int(row, col);
  if (v < INT_MIN || v > INT_MAX) t.fail(row, col, "a 32-bit integer");
  return static_cast<int>(v);
}

/// Three numeric columns (e.g. x,y,z) or `fallback` when the first is absent; all three or none.
inline Eigen::Vector3d get_vec3(const CsvTable& t, std::size_t row, const long cols[3],
                                const Eigen::Vector3d& fallback, bool allow_nonfinite) {
  if (cols[0] < 0) return fallback;
  Eigen::Vector3d v;
  for (int a = 0; a < 3; ++a)
    v[a] = t.get_double(row, static_cast<std::size_t>(cols[a]), allow_nonfinite);
  return v;
}

/// Looks up three columns by name; if any is present all must be ("FILE: missing column").
/// Columns of qw qx qy qz: all four when any is present (a missing one then throws), else -1.
inline void quat_columns(const CsvTable& t, long cols[4]) {
  const bool has_q = t.has("qw") || t.has("qx") || t.has("qy") || t.has("qz");
  const char* names[4] = {"qw", "qx", "qy", "qz"};
  for (int k = 0; k < 4; ++k) cols[k] = has_q ? static_cast<long>(t.column(names[k])) : -1;
}

inline void vec3_columns(const CsvTable& t, const char* a, const char* b, const char* c,
                         long out[3]) {
  const bool any = t.has(a) || t.has(b) || t.has(c);
  out[0] = any ? static_cast<long>(t.column(a)) : -1;
  out[1] = any ? static_cast<long>(t.column(b)) : -1;
  out[2] = any ? static_cast<long>(t.column(c)) : -1;
}

/// Rejects a second row with the same (frame, id); names both lines.
class DuplicateCheck {
 public:
  void check(const CsvTable& t, std::size_t row, std::size_t id_col, int frame, int id) {
    auto [it, fresh] = seen_.emplace(std::make_pair(frame, id), t.line(row));
    if (!fresh)
      t.fail_row(row, "column '" + t.header()[id_col] + "': duplicate id " + std::to_string(id) +
                          " in frame " + std::to_string(frame) + " (first on line " +
                          std::to_string(it->second) + ")");
  }

 private:
  std::map<std::pair<int, int>, int> seen_;
};

/// Appends ",v" with fixed decimals.
inline void put(std::string& out, double v, int digits) {
  out += ',';
  out += format_fixed(v, digits);
}

}  // namespace dynobs::io::detail
