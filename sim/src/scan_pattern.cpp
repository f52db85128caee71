#include "dynobs/sim/scan_pattern.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dynobs::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
/// Times closer than this (s) count as equal, so boundaries like 3 * 0.1 != 0.3 stay exact.
constexpr double kTimeEps = 1e-9;
/// Rosette samples per line in one phasor-table block.
constexpr int kBlockPerLine = 256;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

/// cos and sin of 2π·turns·t, reduced to one turn first so large absolute times stay exact.
void unit_phasor(double turns_per_s, double t, double& c, double& s) {
  double x = turns_per_s * t;
  x -= std::floor(x);
  c = std::cos(2.0 * kPi * x);
  s = std::sin(2.0 * kPi * x);
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(s);
  while (std::getline(is, cell, ',')) out.push_back(trim(cell));
  if (!s.empty() && s.back() == ',') out.push_back("");
  return out;
}

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

Eigen::Vector3d direction_from_az_el(double az, double el) {
  const double ce = std::cos(el);
  return {ce * std::cos(az), ce * std::sin(az), std::sin(el)};
}

ScanPattern ScanPattern::rosette(const LidarConfig& config) {
  validate(config);
  ScanPattern p;
  p.rate_ = config.rate();
  p.turns1_ = config.omega1_rpm / 60.0;
  p.turns2_ = config.omega2_rpm / 60.0;
  p.lines_ = config.lines;
  p.line_spacing_ = config.line_spacing_deg * kDeg;
  p.line_dt_ = config.line_time_offset;
  const double stack_half = 0.5 * (config.lines - 1) * p.line_spacing_;
  p.az_scale_ = 0.5 * config.fov_h_deg * kDeg;
  p.el_scale_ = 0.5 * config.fov_v_deg * kDeg - stack_half;
  // Phasor tables of one block of M samples (M a multiple of the line count, so the line of
  // sample q·M + r is r mod L): entry r holds the phasor of r/rate + l·τ0.
  auto ph = std::make_shared<Phasors>();
  const int M = kBlockPerLine * p.lines_;
  for (auto* v : {&ph->c1, &ph->s1, &ph->c2, &ph->s2}) v->resize(static_cast<std::size_t>(M));
  for (int r = 0; r < M; ++r) {
    const double tau = static_cast<double>(r) / p.rate_ + (r % p.lines_) * p.line_dt_;
    unit_phasor(p.turns1_, tau, ph->c1[r], ph->s1[r]);
    unit_phasor(p.turns2_, tau, ph->c2[r], ph->s2[r]);
  }
  ph->block_turns1 = p.turns1_ * M / p.rate_;
  ph->block_turns2 = p.turns2_ * M / p.rate_;
  p.phasors_ = std::move(ph);
  return p;
}

void ScanPattern::rosette_block(std::int64_t q, int r0, int r1, std::int64_t k0,
                                ScanSample* out) const {
  const Phasors& ph = *phasors_;
  const int M = static_cast<int>(ph.c1.size());
  // phasors of the block start q·M/rate, reduced to one turn (exact for large |q| too)
  double a1c, a1s, a2c, a2s;
  unit_phasor(ph.block_turns1, static_cast<double>(q), a1c, a1s);
  unit_phasor(ph.block_turns2, static_cast<double>(q), a2c, a2s);
  const double line_mid = 0.5 * (lines_ - 1);
  for (int r = r0; r < r1; ++r) {
    const std::int64_t k = q * M + r;
    ScanSample& s = out[k - k0];
    s.t = static_cast<double>(k) / rate_;
    s.line = r % lines_;
    const double c1 = a1c * ph.c1[r] - a1s * ph.s1[r], s1 = a1c * ph.s1[r] + a1s * ph.c1[r];
    const double c2 = a2c * ph.c2[r] - a2s * ph.s2[r], s2 = a2c * ph.s2[r] + a2s * ph.c2[r];
    const double a = 0.5 * (c1 + c2), b = 0.5 * (s1 + s2);  // in the unit disk
    s.az = a * az_scale_;
    s.el = b * el_scale_ + (s.line - line_mid) * line_spacing_;
  }
}

void ScanPattern::samples(std::int64_t k0, int n, ScanSample* out) const {
  if (n <= 0) return;
  if (!table_.empty()) {
    for (int i = 0; i < n; ++i) out[i] = sample(k0 + i);
    return;
  }
  const auto M = static_cast<std::int64_t>(phasors_->c1.size());
  const std::int64_t k1 = k0 + n;
  for (std::int64_t q = floor_div(k0, M); q * M < k1; ++q) {
    const std::int64_t b0 = std::max(k0, q * M), b1 = std::min(k1, (q + 1) * M);
    rosette_block(q, static_cast<int>(b0 - q * M), static_cast<int>(b1 - q * M), k0, out);
  }
}

ScanPattern ScanPattern::from_config(const LidarConfig& config) {
  if (config.pattern_csv.empty()) return rosette(config);
  return load_csv(config.pattern_csv, config.lines);
}

double ScanPattern::time(std::int64_t k) const {
  if (table_.empty()) return static_cast<double>(k) / rate_;
  const auto n = static_cast<std::int64_t>(table_.size());
  const std::int64_t cycle = floor_div(k, n);
  return static_cast<double>(cycle) * period_ + table_[static_cast<std::size_t>(k - cycle * n)].t;
}

ScanSample ScanPattern::sample(std::int64_t k) const {
  if (!table_.empty()) {
    const auto n = static_cast<std::int64_t>(table_.size());
    ScanSample s = table_[static_cast<std::size_t>(k - floor_div(k, n) * n)];
    s.t = time(k);
    return s;
  }
  ScanSample s;
  samples(k, 1, &s);
  return s;
}

std::int64_t ScanPattern::first_at_or_after(double t) const {
  std::int64_t k;
  if (table_.empty()) {
    k = static_cast<std::int64_t>(std::ceil(t * rate_));
  } else {
    const auto n = static_cast<std::int64_t>(table_.size());
    const auto cycle = static_cast<std::int64_t>(std::floor(t / period_));
    const double local = t - static_cast<double>(cycle) * period_;
    auto it = std::lower_bound(table_.begin(), table_.end(), local,
                               [](const ScanSample& s, double v) { return s.t < v; });
    k = cycle * n + (it - table_.begin());
  }
  // Correct the rounding of the closed forms above against time() itself, with kTimeEps slack.
  const double te = t - kTimeEps;
  while (time(k - 1) >= te) --k;
  while (time(k) < te) ++k;
  return k;
}

ScanPattern ScanPattern::load_csv(const std::string& path, int lines) {
  if (lines < 1) throw std::invalid_argument("load_csv: lines must be >= 1");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open scan pattern CSV");
  std::string text;
  int line_no = 0;
  auto where = [&](int col) {
    return path + ":" + std::to_string(line_no) +
           (col > 0 ? ": column " + std::to_string(col) : "");
  };
  if (!std::getline(in, text))
    throw std::runtime_error(path +
                             ":1: empty file, expected header Time/s,Azimuth/deg,Zenith/deg");
  line_no = 1;
  const auto header = split(trim(text));
  const char* expect[] = {"time", "azimuth", "zenith", "line"};
  if (header.size() < 3 || header.size() > 4)
    throw std::runtime_error(where(0) + ": expected header Time/s,Azimuth/deg,Zenith/deg[,line]");
  for (std::size_t c = 0; c < header.size(); ++c)
    if (lower(header[c]).rfind(expect[c], 0) != 0)
      throw std::runtime_error(where(static_cast<int>(c + 1)) +
                               ": expected a header starting with '" + expect[c] + "', got '" +
                               header[c] + "'");
  const bool has_line = header.size() == 4;

  ScanPattern p;
  p.lines_ = lines;
  double t_first = 0.0, t_prev = 0.0;
  while (std::getline(in, text)) {
    ++line_no;
    const std::string row = trim(text);
    if (row.empty()) continue;
    const auto cells = split(row);
    if (cells.size() != header.size())
      throw std::runtime_error(where(0) + ": expected " + std::to_string(header.size()) +
                               " columns, got " + std::to_string(cells.size()));
    double v[4] = {0, 0, 0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      errno = 0;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || errno != 0 || !std::isfinite(v[c]))
        throw std::runtime_error(where(static_cast<int>(c + 1)) + " (" + header[c] +
                                 "): expected a number, got '" + cells[c] + "'");
    }
    if (!(v[1] >= -180.0 && v[1] <= 360.0))
      throw std::runtime_error(where(2) + " (" + header[1] + "): expected degrees in [-180, 360]");
    if (!(v[2] >= 0.0 && v[2] <= 180.0))
      throw std::runtime_error(where(3) + " (" + header[2] + "): expected degrees in [0, 180]");
    if (has_line && !(v[3] >= 0.0 && v[3] < lines && v[3] == std::floor(v[3])))
      throw std::runtime_error(where(4) + " (line): expected an integer in [0, " +
                               std::to_string(lines - 1) + "]");
    if (p.table_.empty()) {
      t_first = v[0];
    } else if (v[0] < t_prev) {
      throw std::runtime_error(where(1) + " (" + header[0] + "): time decreases");
    }
    t_prev = v[0];
    ScanSample s;
    s.t = v[0] - t_first;
    s.az = v[1] * kDeg;
    s.el = (90.0 - v[2]) * kDeg;
    s.line = has_line ? static_cast<int>(v[3]) : static_cast<int>(p.table_.size() % lines);
    p.table_.push_back(s);
  }
  if (p.table_.size() < 2)
    throw std::runtime_error(path + ": expected at least 2 data rows, got " +
                             std::to_string(p.table_.size()));
  const double span = p.table_.back().t;
  if (!(span > 0.0)) throw std::runtime_error(path + ": all rows have the same time");
  p.period_ = span + span / static_cast<double>(p.table_.size() - 1);
  return p;
}

void ScanPattern::write_csv(const std::string& path, const LidarConfig& preset, int frames) {
  if (frames < 1) throw std::invalid_argument("write_csv: frames must be >= 1");
  const ScanPattern p = from_config(preset);
  const std::int64_t n = p.first_at_or_after(frames * preset.frame_period);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error(path + ": cannot open '" + tmp + "' for writing");
    bool ok = std::fprintf(f, "Time/s,Azimuth/deg,Zenith/deg,line\n") > 0;
    for (std::int64_t k = 0; k < n && ok; ++k) {
      const ScanSample s = p.sample(k);
      ok = std::fprintf(f, "%.9f,%.6f,%.6f,%d\n", s.t, s.az / kDeg, 90.0 - s.el / kDeg, s.line) > 0;
    }
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename temporary file: " + ec.message());
  }
}

}  // namespace dynobs::sim
