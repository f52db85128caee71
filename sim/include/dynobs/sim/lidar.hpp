// The simulated LiDAR: fires the scan pattern's samples through a RayCaster from a moving sensor.
// Each sample k is cast from the sensor pose interpolated at its own firing time t_k (motion
// distortion: the point is expressed in the sensor frame at t_k), range-gated to
// [min_range, max_range] on the true distance, then perturbed by Gaussian range and angle noise and
// quantised to range_resolution. Noise comes from a counter-based hash of (seed, k), so the output
// does not depend on the thread count or on how a frame is split into scan() calls.
//
// Speed (all per sample, so still independent of threads and splits): the rotation is slerp
// evaluated as R0 · Rot(axis, a·θ) by Rodrigues' formula (no division or square root per ray);
// direction trig, the slerp half-angle and the noise's log/sin/cos use polynomial kernels exact to
// < 3e-13 (|x| <= 1 rad, beyond which libm is used); the rosette's phasors come from a table (see
// scan_pattern.hpp). Work is cut into fixed 256-sample chunks (relative to the first sample of the
// call; within a chunk, rays are packed into Embree packets by laser line for coherence) and, with
// config.threads > 1, the chunks run in parallel in a TBB arena.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dynobs/perception/types.hpp"
#include "dynobs/sim/lidar_config.hpp"
#include "dynobs/sim/raycaster.hpp"
#include "dynobs/sim/scan_pattern.hpp"

namespace dynobs::sim {

/// A LiDAR model: configuration, scan pattern and noise seed.
class Lidar {
 public:
  /// Validates `config` (std::invalid_argument); fires the rosette of `config`.
  Lidar(const LidarConfig& config, std::uint64_t seed);
  /// Validates `config` (std::invalid_argument); fires `pattern` instead of the rosette.
  Lidar(const LidarConfig& config, std::uint64_t seed, ScanPattern pattern);

  /// Appends to `out` every sample fired in [t0, t1) that hits within range: the point (sensor
  /// frame at its own time), its time relative to out.stamp, its line and the label
  /// geom_label[geom] (an empty geom_label labels every point kGtStatic). Poses are interpolated
  /// linearly (position) and by slerp (rotation) between sensor_at_t0 and sensor_at_t1.
  void scan(double t0, double t1, const Pose& sensor_at_t0, const Pose& sensor_at_t1,
            const RayCaster& caster, const std::vector<std::int32_t>& geom_label, Scan& out) const;

  /// As scan(), for the samples fired in [path.front().t, path.back().t) of a piecewise path of
  /// poses (times non-decreasing): each sample uses the pose interpolated within its segment and
  /// is cast at ray time (t − front.t) / (back.t − front.t) in [0, 1], so a caster with motion
  /// time steps at the path's (equally spaced) times sees each moving body where it was then.
  void scan_path(const std::vector<Pose>& path, const RayCaster& caster,
                 const std::vector<std::int32_t>& geom_label, Scan& out) const;

  /// The configuration in use.
  const LidarConfig& config() const { return config_; }
  /// The scan pattern in use.
  const ScanPattern& pattern() const { return pattern_; }
  /// The noise seed.
  std::uint64_t seed() const { return seed_; }

 private:
  struct Segment;
  struct Batch;
  struct Parallel;
  void scan_impl(double t0, double t1, const Pose* path, int path_size, const RayCaster& caster,
                 const std::vector<std::int32_t>& geom_label, Scan& out) const;
  void scan_samples(Batch& batch, std::int64_t k0, int n, int first) const;

  LidarConfig config_;
  ScanPattern pattern_;
  std::uint64_t seed_;
  std::shared_ptr<Parallel> parallel_;  // TBB arena of config.threads workers (threads > 1)
};

/// Three independent standard normal draws for sample k under `seed` (range, azimuth, elevation).
void lidar_noise(std::uint64_t seed, std::int64_t k, double out[3]);

}  // namespace dynobs::sim
