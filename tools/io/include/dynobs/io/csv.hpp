// Comma-separated tables with a header row: columns are found by name (any order, extra columns
// ignored), fields are read through typed getters whose errors name the file, line and column.
// Quoting is not supported (the formats of README "File formats" never need it); writers refuse
// such text.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace dynobs::io {

/// The most data rows a CSV file may have (gt.csv, tracks.csv, frames.csv, scan patterns).
constexpr std::size_t kMaxCsvRows = 20000000;
/// The largest text file read whole (CSV, TUM): 2 GiB.
constexpr std::size_t kMaxTextBytes = std::size_t{2} << 30;

/// The bytes of the text file at `path`; refuses (naming it) a file above kMaxTextBytes.
std::string read_text_file(const std::string& path);

/// A parsed CSV file: the header names and the rows as strings, with their file line numbers.
class CsvTable {
 public:
  /// Parses `text` (LF or CRLF, blank lines skipped); `source` names the file in error messages.
  /// More than kMaxCsvRows data rows is an error.
  static CsvTable parse(const std::string& text, const std::string& source);
  /// Reads and parses the file at `path`.
  static CsvTable read(const std::string& path);

  /// The file name used in messages.
  const std::string& source() const { return source_; }
  /// The header's column names, in file order.
  const std::vector<std::string>& header() const { return header_; }
  /// Number of data rows.
  std::size_t rows() const { return rows_.size(); }
  /// True if the header has a column called `name`.
  bool has(const std::string& name) const;
  /// Index of column `name`; throws "FILE: missing column 'name'".
  std::size_t column(const std::string& name) const;
  /// The 1-based line number of data row `row` in the file.
  int line(std::size_t row) const { return lines_[row]; }

  /// The raw text of a field.
  const std::string& text(std::size_t row, std::size_t col) const { return rows_[row][col]; }
  /// A number; non-finite values ("nan", "inf") are accepted only if `allow_nonfinite`.
  double get_double(std::size_t row, std::size_t col, bool allow_nonfinite = false) const;
  /// An integer (decimal, fits in long).
  long get_int(std::size_t row, std::size_t col) const;
  /// A boolean written 0/1/true/false.
  bool get_bool(std::size_t row, std::size_t col) const;
  /// Throws "FILE:LINE: column 'NAME': expected WHAT, got 'TEXT'".
  [[noreturn]] void fail(std::size_t row, std::size_t col, const std::string& expected) const;
  /// Throws "FILE:LINE: MESSAGE".
  [[noreturn]] void fail_row(std::size_t row, const std::string& message) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
};

/// `v` printed with exactly `digits` decimals ("%.*f"); negative zero prints as zero, NaN as "nan".
std::string format_fixed(double v, int digits);

/// `v` in fixed notation with the fewest decimals that read back as exactly `v` ("0.1",
/// "0.30000000000000004", "12"); negative zero prints as zero, NaN as "nan". For times that a
/// replay must see bit for bit.
std::string format_exact(double v);

/// Throws std::invalid_argument unless `field` can be written unquoted in a CSV file.
void check_csv_text(const std::string& field, const std::string& what);

}  // namespace dynobs::io
