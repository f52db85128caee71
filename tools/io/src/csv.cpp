#include "dynobs/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::io {

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxTextBytes)
    throw std::runtime_error(path + ": file of " + std::to_string(size) +
                             " bytes is larger than the limit (" + std::to_string(kMaxTextBytes) +
                             " bytes)");
  return util::read_file(path);
}

CsvTable CsvTable::parse(const std::string& data, const std::string& source) {
  CsvTable t;
  t.source_ = source;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_header = false;
  while (pos < data.size()) {
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) nl = data.size();
    std::string line = data.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (text::trim(line).empty()) continue;
    std::vector<std::string> fields = text::split(line, ',');
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty())
          throw std::runtime_error(source + ":" + std::to_string(line_no) +
                                   ": empty column name in header");
        for (std::size_t j = 0; j < i; ++j)
          if (fields[j] == fields[i])
            throw std::runtime_error(source + ":" + std::to_string(line_no) +
                                     ": duplicate column '" + fields[i] + "' in header");
      }
      t.header_ = std::move(fields);
      have_header = true;
      continue;
    }
    if (t.rows_.size() == kMaxCsvRows)
      throw std::runtime_error(source + ":" + std::to_string(line_no) + ": more than " +
                               std::to_string(kMaxCsvRows) + " rows (the limit of a CSV file)");
    if (fields.size() != t.header_.size())
      throw std::runtime_error(source + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(t.header_.size()) + " fields, got " +
                               std::to_string(fields.size()));
    t.rows_.push_back(std::move(fields));
    t.lines_.push_back(line_no);
  }
  if (!have_header) throw std::runtime_error(source + ": empty file (expected a CSV header line)");
  return t;
}

CsvTable CsvTable::read(const std::string& path) {
  return parse(read_text_file(path), path);
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& h : header_)
    if (h == name) return true;
  return false;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw std::runtime_error(source_ + ": missing column '" + name + "'");
}

void CsvTable::fail(std::size_t row, std::size_t col, const std::string& expected) const {
  text::fail(text::location(source_, lines_[row]) + ": column '" + header_[col] + "'", expected,
             rows_[row][col]);
}

void CsvTable::fail_row(std::size_t row, const std::string& message) const {
  throw std::runtime_error(source_ + ":" + std::to_string(lines_[row]) + ": " + message);
}

double CsvTable::get_double(std::size_t row, std::size_t col, bool allow_nonfinite) const {
  const auto v = text::to_double(rows_[row][col], true);
  if (!v) fail(row, col, "a number");
  if (!allow_nonfinite && !std::isfinite(*v)) fail(row, col, "a finite number");
  return *v;
}

long CsvTable::get_int(std::size_t row, std::size_t col) const {
  const auto v = text::to_int<long>(rows_[row][col]);
  if (!v) fail(row, col, "an integer");
  return *v;
}

bool CsvTable::get_bool(std::size_t row, std::size_t col) const {
  const std::string& s = rows_[row][col];
  if (s == "1" || s == "true") return true;
  if (s == "0" || s == "false") return false;
  fail(row, col, "0 or 1");
}

std::string format_fixed(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const int n = std::snprintf(nullptr, 0, "%.*f", digits, v);
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), "%.*f", digits, v);
  s.pop_back();
  // "-0.000" -> "0.000": the same value must always print the same bytes.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string format_exact(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0) return "0";  // and -0
  // The shortest round trip (std::to_chars) in fixed notation is under 330 characters (1e308 has
  // 309 digits, 5e-324 has 323 zeros after the point).
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (r.ec != std::errc()) throw std::logic_error("format_exact: buffer too small");
  return std::string(buf, r.ptr);
}

void check_csv_text(const std::string& field, const std::string& what) {
  if (field.find_first_of(",\"\r\n") != std::string::npos)
    throw std::invalid_argument(what + ": '" + field +
                                "' cannot be written to CSV (contains a comma, quote or newline)");
}

}  // namespace dynobs::io
