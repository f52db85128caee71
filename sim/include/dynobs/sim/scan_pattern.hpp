// The AVIA scan pattern: direction, firing time and laser line of every sample, as a function of
// the ABSOLUTE sample index k (so the pattern never repeats frame to frame), either from the
// Risley-prism rosette model or from a CSV in the layout of Livox's Gazebo plugin.
//
// Rosette (two Risley prisms, DESIGN.md): sample k fires at t_k = k / rate on line l = k mod L.
// Line l evaluates the rosette at τ = t_k + l·τ0 (τ0 = line_time_offset, default 5 ms: in 5 ms the
// prisms turn 0.6 and 0.39 revolutions, so the six lines trace clearly distinct curves instead of
// six copies of one curve; the rosette repeats only every 30 s, so no two lines coincide):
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
// Livox CSV (livox_laser_simulation, scan_mode/*.csv): header `Time/s,Azimuth/deg,Zenith/deg`.
// The plugin builds each ray as Euler(roll 0, pitch = Zenith − 90°, yaw = Azimuth) applied to +x,
// i.e. direction (cos p cos y, cos p sin y, −sin p): so our az = Azimuth and el = 90° − Zenith.
// A loaded file repeats cyclically in time with period T = t_last − t_first + mean row spacing.
// An optional 4th column `line` gives the laser line (default: row index mod lines). Note the
// plugin itself only reads 3-column rows, so feed it a file without the `line` column.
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

/// The sample sequence of a LiDAR; cheap to copy for the rosette, holds the table for a CSV.
class ScanPattern {
 public:
  /// The rosette model with the parameters of `config` (rate, FOV, lines, ω1, ω2).
  static ScanPattern rosette(const LidarConfig& config);
  /// A Livox-layout CSV (see file comment); errors name the file, line and column.
  static ScanPattern load_csv(const std::string& path, int lines = 6);
  /// The CSV of config.pattern_csv if set, else the rosette.
  static ScanPattern from_config(const LidarConfig& config);
  /// Writes `frames` frames of the rosette of `preset` in the Livox layout plus a `line` column.
  /// Atomic: writes a temporary file next to `path`, then renames it.
  static void write_csv(const std::string& path, const LidarConfig& preset, int frames);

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
  /// True if the pattern comes from a CSV table.
  bool from_table() const { return !table_.empty(); }
  /// Table rows of a CSV pattern (empty for the rosette).
  std::size_t table_size() const { return table_.size(); }
  /// Period after which a CSV pattern repeats (s); 0 for the rosette.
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
  std::vector<ScanSample> table_;  // times relative to the first row
  double period_ = 0.0;
};

}  // namespace dynobs::sim
