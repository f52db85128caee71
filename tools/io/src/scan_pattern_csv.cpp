#include "dynobs/io/scan_pattern_csv.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::io {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

sim::ScanPattern read_scan_pattern_csv(const std::string& path, int lines) {
  if (lines < 1) throw std::invalid_argument("read_scan_pattern_csv: lines must be >= 1");
  const std::string data = [&] {
    try {
      return read_text_file(path);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": cannot open scan pattern CSV");
    }
  }();
  std::size_t pos = 0;
  int line_no = 0;
  auto next_line = [&](std::string_view& out) {
    if (pos >= data.size()) return false;
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) nl = data.size();
    out = std::string_view(data).substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    return true;
  };
  auto where = [&](int col) {
    return text::location(path, line_no) + (col > 0 ? ": column " + std::to_string(col) : "");
  };
  std::string_view row;
  if (!next_line(row))
    throw std::runtime_error(path +
                             ":1: empty file, expected header Time/s,Azimuth/deg,Zenith/deg");
  const auto header = text::split(text::trim(row), ',');
  const char* expect[] = {"time", "azimuth", "zenith", "line"};
  if (header.size() < 3 || header.size() > 4)
    throw std::runtime_error(where(0) + ": expected header Time/s,Azimuth/deg,Zenith/deg[,line]");
  for (std::size_t c = 0; c < header.size(); ++c)
    if (lower(header[c]).rfind(expect[c], 0) != 0)
      throw std::runtime_error(where(static_cast<int>(c + 1)) +
                               ": expected a header starting with '" + expect[c] + "', got '" +
                               header[c] + "'");
  const bool has_line = header.size() == 4;

  std::vector<sim::ScanSample> samples;
  while (next_line(row)) {
    row = text::trim(row);
    if (row.empty()) continue;
    if (static_cast<std::int64_t>(samples.size()) == kMaxScanPatternRows)
      throw std::runtime_error(where(0) + ": more than " + std::to_string(kMaxScanPatternRows) +
                               " rows (the limit of a scan-pattern file)");
    const auto cells = text::split(row, ',');
    if (cells.size() != header.size())
      throw std::runtime_error(where(0) + ": expected " + std::to_string(header.size()) +
                               " columns, got " + std::to_string(cells.size()));
    double v[4] = {0, 0, 0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto x = text::to_double(cells[c]);
      if (!x)
        text::fail(where(static_cast<int>(c + 1)) + " (" + header[c] + ")", "a number", cells[c]);
      v[c] = *x;
    }
    if (!(v[1] >= -180.0 && v[1] <= 360.0))
      throw std::runtime_error(where(2) + " (" + header[1] + "): expected degrees in [-180, 360]");
    if (!(v[2] >= 0.0 && v[2] <= 180.0))
      throw std::runtime_error(where(3) + " (" + header[2] + "): expected degrees in [0, 180]");
    if (has_line && !(v[3] >= 0.0 && v[3] < lines && v[3] == std::floor(v[3])))
      throw std::runtime_error(where(4) + " (line): expected an integer in [0, " +
                               std::to_string(lines - 1) + "]");
    if (!samples.empty() && v[0] < samples.back().t)
      throw std::runtime_error(where(1) + " (" + header[0] + "): time decreases");
    sim::ScanSample s;
    s.t = v[0];
    s.az = v[1] * kDeg;
    s.el = (90.0 - v[2]) * kDeg;
    s.line = has_line ? static_cast<int>(v[3]) : static_cast<int>(samples.size() % lines);
    samples.push_back(s);
  }
  if (samples.size() < 2)
    throw std::runtime_error(path + ": expected at least 2 data rows, got " +
                             std::to_string(samples.size()));
  if (!(samples.back().t > samples.front().t))
    throw std::runtime_error(path + ": all rows have the same time");
  return sim::ScanPattern::from_table(std::move(samples), lines);
}

void write_scan_pattern_csv(const std::string& path, const sim::ScanPattern& pattern,
                            std::int64_t samples) {
  if (samples < 1) throw std::invalid_argument("write_scan_pattern_csv: samples must be >= 1");
  if (samples > kMaxScanPatternRows)
    throw std::invalid_argument(path + ": " + std::to_string(samples) +
                                " samples is more than a scan-pattern file may hold (" +
                                std::to_string(kMaxScanPatternRows) + " rows)");
  util::AtomicOfstream out(path);
  out.stream() << "Time/s,Azimuth/deg,Zenith/deg,line\n";
  char buf[128];
  for (std::int64_t k = 0; k < samples; ++k) {
    const sim::ScanSample s = pattern.sample(k);
    const int n = std::snprintf(buf, sizeof buf, "%.9f,%.6f,%.6f,%d\n", s.t, s.az / kDeg,
                                90.0 - s.el / kDeg, s.line);
    out.stream().write(buf, n);
  }
  out.commit();
}

}  // namespace dynobs::io
