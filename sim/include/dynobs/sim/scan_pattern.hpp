// The AVIA scan pattern: direction, firing time and laser line of every sample, as a function of
// the ABSOLUTE sample index k (so the pattern never repeats frame to frame), either from the
// Risley-prism rosette model or from a table of samples (e.g. a CSV of Livox's Gazebo plugin,
// read by dynobs/io/scan_pattern_csv.hpp).
//
// Rosette (two Risley prisms, as public AVIA simulators model it): sample k fires at t_k = k / rate
// on line l = k mod L. Line l evaluates the rosette at τ = t_k + l·τ0 (τ0 = line_time_offset,
// default 5 ms: in 5 ms the prisms turn 0.6 and 0.39 revolutions, so the six lines trace clearly
// distinct curves instead of six copies of one curve; the rosette repeats only every 30 s, so no
// two lines coincide):
//   (a, b) = (cos ω1τ + cos ω2τ, sin ω1τ + sin ω2τ)       (a point of the disk of radius 2)
//   az = a/2 · fov_h/2,   el = b/2 · (fov_v/2 − s) + (l − (L−1)/2)·line_spacing
// where s = (L−1)/2·line_spacing keeps the stacked lines (line L−1 − line 0 = 5 x 1.03° = 5.15°)
// inside the vertical FOV.
//
// Evaluation (exact to a few ulp, ~1e-15 rad): k = q·M + r with M a multiple of L (1536 for
// L = 6); the phasor of τ(k) is the phasor of the block start q·M/rate (one sincos per block,
// reduced to one turn) times a table entry for (r/rate + l·τ0) built once with sincos. The same
// arithmetic serves sample() and samples(), so both give bit-identical samples for any k.
//
// A table repeats cyclically in time with period T = t_last − t_first + mean row spacing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dynobs/sim/lidar_config.hpp"

namespace dynobs::sim {

/// One sample of the pattern: firing time (s, absolute), direction angles (rad), laser line.
struct ScanSample {
  double t = 0.0;
  double az = 0.0;  ///< azimuth atan2(y, x), rad
  double el = 0.0;  ///< elevation atan2(z, hypot(x, y)), rad
  int line = 0;
};

/// Unit direction (x forward, y left, z up) of azimuth `az` and elevation `el` (rad).
Eigen::Vector3d direction_from_az_el(double az, double el);

/// The sample sequence of a LiDAR; cheap to copy (the tables are shared).
class ScanPattern {
 public:
  /// The rosette model with the parameters of `config` (rate, FOV, lines, ω1, ω2).
  static ScanPattern rosette(const LidarConfig& config);
  /// A table of samples fired by `lines` lasers, repeated cyclically (times non-decreasing, at
  /// least two rows spanning a positive time, lines in [0, lines)); times are taken relative to
  /// the first row. Throws std::invalid_argument naming the first bad row (0-based).
  static ScanPattern from_table(std::vector<ScanSample> rows, int lines);

  /// Sample k (any sign; k < 0 lies before t = 0).
  ScanSample sample(std::int64_t k) const;
  /// Samples k0 .. k0 + n − 1 into out[0 .. n − 1]: the same values as sample(k), faster.
  void samples(std::int64_t k0, int n, ScanSample* out) const;
  /// Firing time of sample k (s).
  double time(std::int64_t k) const;
  /// Smallest k with time(k) >= t - 1 ns (the slack absorbs rounding in frame boundaries such as
  /// 3 * 0.1, so consecutive intervals [t0, t1) neither drop nor repeat a sample).
  std::int64_t first_at_or_after(double t) const;
  /// Number of laser lines.
  int lines() const { return lines_; }
  /// True if the pattern comes from a table.
  bool is_table() const { return table_ != nullptr; }
  /// Rows of a table pattern (0 for the rosette).
  std::size_t table_size() const { return table_ ? table_->size() : 0; }
  /// Period after which a table pattern repeats (s); 0 for the rosette.
  double table_period() const { return period_; }

 private:
  ScanPattern() = default;
  // rosette
  double rate_ = 240000.0;  // samples per second
  double turns1_ = 0.0;     // ω1 in revolutions per second
  double turns2_ = 0.0;     // ω2 in revolutions per second
  double az_scale_ = 0.0;   // rad per unit of a/2
  double el_scale_ = 0.0;   // rad per unit of b/2
  double line_spacing_ = 0.0;
  double line_dt_ = 0.0;
  int lines_ = 6;
  // rosette phasor tables: entry r of block M = rosette_block()
  struct Phasors {
    std::vector<double> c1, s1, c2, s2;
    double block_turns1 = 0.0, block_turns2 = 0.0;  // ω·M/rate in revolutions
  };
  std::shared_ptr<const Phasors> phasors_;
  void rosette_block(std::int64_t q, int r0, int r1, std::int64_t k0, ScanSample* out) const;
  // table
  std::shared_ptr<const std::vector<ScanSample>> table_;  // times relative to the first row
  double period_ = 0.0;
};

}  // namespace dynobs::sim
