// Configuration of the simulated Livox AVIA LiDAR: scan pattern, range gate, noise, presets.
// Facts: the Livox AVIA spec sheet (FOV 70.4° x 77.2°, 240,000 points/s, range precision 2 cm 1σ,
// angular precision < 0.05°, 6 lines); the paper's Table 1 (0.2–12 m, 300 x 40 samples per 0.1 s
// frame, range resolution 0.002 m); Risley rosette ω1 = 7294 rpm, ω2 = −4664 rpm.
#pragma once

#include <string>
#include <vector>

#include "dynobs/util/param_table.hpp"

namespace dynobs::sim {

/// Every parameter of the LiDAR model, with the `avia` preset's values as defaults.
struct LidarConfig {
  std::string preset = "avia";           ///< name of the preset these values started from
  int points_per_frame = 24000;          ///< samples fired per frame (AVIA: 240,000 /s x 0.1 s)
  double frame_period = 0.1;             ///< s, one frame (10 Hz)
  double min_range = 0.2;                ///< m, closer hits are dropped (blind zone)
  double max_range = 12.0;               ///< m, farther hits are dropped (paper's 12 m)
  double range_resolution = 0.002;       ///< m, ranges are quantised to this step (Table 1)
  double range_noise_sigma = 0.02;       ///< m, Gaussian 1σ range noise (spec: 2 cm)
  double angle_noise_sigma_deg = 0.025;  ///< deg, 1σ on az and el (spec "< 0.05°" taken as 2σ)
  double fov_h_deg = 70.4;               ///< deg, full horizontal FOV (azimuth ±35.2°)
  double fov_v_deg = 77.2;               ///< deg, full vertical FOV (elevation ±38.6°)
  int lines = 6;                         ///< laser lines firing interleaved (line = k mod lines)
  double line_spacing_deg = 1.03;        ///< deg, elevation offset between neighbouring lines
  double line_time_offset = 0.005;       ///< s, line l evaluates the rosette at t + l·this
  double omega1_rpm = 7294.0;            ///< ω1, first prism speed (rpm)
  double omega2_rpm = -4664.0;           ///< ω2, second prism speed (rpm, opposite sense)
  /// Ray-casting threads (TBB); 0: every hardware thread. The output is the same for any value.
  int threads = 0;

  /// threads with 0 resolved to the machine's hardware threads (at least 1).
  int resolved_threads() const;
  /// Samples per second (points_per_frame / frame_period).
  double rate() const { return points_per_frame / frame_period; }
};

/// The named presets: "paper" (Table 1: 12,000 samples per 0.1 s) and "avia" (24,000 per 0.1 s).
LidarConfig lidar_preset(const std::string& name);

/// Names accepted by lidar_preset().
std::vector<std::string> lidar_preset_names();

/// Every field of `config` as a parameter key (points_per_frame, min_range, ...), bound to it.
params::ParamTable lidar_params(LidarConfig& config);

/// Keys accepted by set_lidar_param(), in declaration order.
std::vector<std::string> lidar_param_keys();

/// Overrides one field from text; throws std::invalid_argument naming the key and what was
/// expected. Cross-field checks (min_range < max_range) use the values already in `config`.
void set_lidar_param(LidarConfig& config, const std::string& key, const std::string& value);

/// Throws std::invalid_argument naming the first field holding an impossible value.
void validate(const LidarConfig& config);

}  // namespace dynobs::sim
