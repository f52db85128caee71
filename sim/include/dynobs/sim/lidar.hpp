// The simulated LiDAR: fires the scan pattern's samples through a RayCaster from a moving sensor.
// Each sample k is cast from the sensor pose interpolated at its own firing time t_k (motion
// distortion: the point is expressed in the sensor frame at t_k), range-gated to
// [min_range, max_range] on the true distance, then perturbed by Gaussian range and angle noise and
// quantised to range_resolution. Noise comes from a counter-based hash of (seed, k), so the output
// does not depend on the thread count or on how a frame is split into scan() calls.
#pragma once

#include <cstdint>
#include <vector>

#include "dynobs/perception/types.hpp"
#include "dynobs/sim/lidar_config.hpp"
#include "dynobs/sim/raycaster.hpp"
#include "dynobs/sim/scan_pattern.hpp"

namespace dynobs::sim {

/// A LiDAR model: configuration, scan pattern and noise seed.
class Lidar {
 public:
  /// Validates `config` (std::invalid_argument) and builds its scan pattern.
  Lidar(const LidarConfig& config, std::uint64_t seed);

  /// Appends to `out` every sample fired in [t0, t1) that hits within range: the point (sensor
  /// frame at its own time), its time relative to out.stamp, its line and the label
  /// geom_label[geom] (an empty geom_label labels every point kGtStatic). Poses are interpolated
  /// linearly (position) and by slerp (rotation) between sensor_at_t0 and sensor_at_t1.
  void scan(double t0, double t1, const Pose& sensor_at_t0, const Pose& sensor_at_t1,
            const RayCaster& caster, const std::vector<std::int32_t>& geom_label, Scan& out) const;

  /// The configuration in use.
  const LidarConfig& config() const { return config_; }
  /// The scan pattern in use.
  const ScanPattern& pattern() const { return pattern_; }
  /// The noise seed.
  std::uint64_t seed() const { return seed_; }

 private:
  void scan_chunk(std::int64_t k0, std::int64_t k1, double t0, double t1, const Pose& pose0,
                  const Pose& pose1, const RayCaster& caster,
                  const std::vector<std::int32_t>& geom_label, bool labelled, Scan& out) const;

  LidarConfig config_;
  ScanPattern pattern_;
  std::uint64_t seed_;
};

/// Three independent standard normal draws for sample k under `seed` (range, azimuth, elevation).
void lidar_noise(std::uint64_t seed, std::int64_t k, double out[3]);

}  // namespace dynobs::sim
