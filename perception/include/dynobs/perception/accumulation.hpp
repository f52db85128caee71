// §2.1, Eq. 1: accumulation of timestamped scans into a world-frame cloud over the last Δt.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/trajectory.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// Keeps the world-frame points of the last Δt seconds, each transformed with the sensor pose
/// interpolated at its own time: pcd_w = Σ R_l(t_i) pcd_l(t_i) + P_l(t_i) over t_i in (t - Δt, t].
class Accumulator {
 public:
  /// Creates an empty accumulator.
  explicit Accumulator(AccumulationConfig config = {});
  /// Transforms the finite points of `scan` (poses must cover them) and drops points older than
  /// `now` - Δt. Returns the number of points that were not finite and were dropped.
  std::size_t add(const Scan& scan, const Trajectory& poses, double now);
  /// Writes the points with time in (now - Δt, now] and their ground-truth labels (empty when the
  /// scans carried none).
  void cloud(double now, std::vector<Eigen::Vector3f>& points,
             std::vector<std::int32_t>& labels) const;
  /// Forgets every point.
  void reset() { chunks_.clear(); }

 private:
  struct Chunk {
    double t_min = 0.0, t_max = 0.0;
    std::vector<Eigen::Vector3f> points;  // world
    std::vector<double> time;             // absolute
    std::vector<std::int32_t> label;      // empty if the scan had none
  };
  AccumulationConfig config_;
  std::deque<Chunk> chunks_;
};

}  // namespace dynobs
