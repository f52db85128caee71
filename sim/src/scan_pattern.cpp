#include "dynobs/sim/scan_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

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
  if (table_) {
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

ScanPattern ScanPattern::from_table(std::vector<ScanSample> rows, int lines) {
  if (lines < 1) throw std::invalid_argument("scan pattern table: lines must be >= 1");
  if (rows.size() < 2)
    throw std::invalid_argument("scan pattern table: expected at least 2 rows, got " +
                                std::to_string(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ScanSample& r = rows[i];
    const auto bad = [&](const std::string& what) {
      throw std::invalid_argument("scan pattern table: row " + std::to_string(i) + ": " + what);
    };
    if (!std::isfinite(r.t) || !std::isfinite(r.az) || !std::isfinite(r.el)) bad("not finite");
    if (i > 0 && r.t < rows[i - 1].t) bad("time decreases");
    if (r.line < 0 || r.line >= lines) bad("line outside [0, " + std::to_string(lines) + ")");
  }
  const double t0 = rows.front().t;
  for (ScanSample& r : rows) r.t -= t0;
  const double span = rows.back().t;
  if (!(span > 0.0)) throw std::invalid_argument("scan pattern table: all rows have the same time");
  ScanPattern p;
  p.lines_ = lines;
  p.period_ = span + span / static_cast<double>(rows.size() - 1);
  p.table_ = std::make_shared<const std::vector<ScanSample>>(std::move(rows));
  return p;
}

double ScanPattern::time(std::int64_t k) const {
  if (!table_) return static_cast<double>(k) / rate_;
  const std::vector<ScanSample>& table = *table_;
  const auto n = static_cast<std::int64_t>(table.size());
  const std::int64_t cycle = floor_div(k, n);
  return static_cast<double>(cycle) * period_ + table[static_cast<std::size_t>(k - cycle * n)].t;
}

ScanSample ScanPattern::sample(std::int64_t k) const {
  if (table_) {
    const auto n = static_cast<std::int64_t>(table_->size());
    ScanSample s = (*table_)[static_cast<std::size_t>(k - floor_div(k, n) * n)];
    s.t = time(k);
    return s;
  }
  ScanSample s;
  samples(k, 1, &s);
  return s;
}

std::int64_t ScanPattern::first_at_or_after(double t) const {
  std::int64_t k;
  if (!table_) {
    k = static_cast<std::int64_t>(std::ceil(t * rate_));
  } else {
    const std::vector<ScanSample>& table = *table_;
    const auto n = static_cast<std::int64_t>(table.size());
    const auto cycle = static_cast<std::int64_t>(std::floor(t / period_));
    const double local = t - static_cast<double>(cycle) * period_;
    auto it = std::lower_bound(table.begin(), table.end(), local,
                               [](const ScanSample& s, double v) { return s.t < v; });
    k = cycle * n + (it - table.begin());
  }
  // Correct the rounding of the closed forms above against time() itself, with kTimeEps slack.
  const double te = t - kTimeEps;
  while (time(k - 1) >= te) --k;
  while (time(k) < te) ++k;
  return k;
}

}  // namespace dynobs::sim
