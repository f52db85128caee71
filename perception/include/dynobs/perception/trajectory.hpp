// Time-indexed sensor poses with interpolation: R_l(t), P_l(t) of the paper's Eq. 1.
#pragma once

#include <cstddef>
#include <vector>

#include "dynobs/perception/types.hpp"

namespace dynobs {

/// A sequence of sensor poses with strictly increasing times; lerp on position, slerp on rotation.
class Trajectory {
 public:
  /// Times up to this far (s) outside [begin(), end()] are taken as the end pose: a point time
  /// (a float32 offset from its frame's stamp) may round a few ns past the last pose, and a run
  /// must not be lost for that. 1 µs is 50 µm at 50 m/s.
  static constexpr double kTimeTolerance = 1e-6;

  /// Appends a pose; throws std::invalid_argument (naming both times) unless pose.t > end().
  void push(const Pose& pose);
  /// Interpolated pose at t (the end pose within kTimeTolerance outside); throws
  /// std::out_of_range if t is further outside [begin(), end()].
  Pose at(double t) const;
  /// True if the trajectory is non-empty and [t0, t1] lies inside [begin(), end()] widened by
  /// kTimeTolerance.
  bool covers(double t0, double t1) const;
  /// Time of the first sample (0 when empty).
  double begin() const { return poses_.empty() ? 0.0 : poses_.front().t; }
  /// Time of the last sample (0 when empty).
  double end() const { return poses_.empty() ? 0.0 : poses_.back().t; }
  /// Number of samples.
  std::size_t size() const { return poses_.size(); }
  /// True when there are no samples.
  bool empty() const { return poses_.empty(); }
  /// Drops old samples but keeps the last one with time <= t, so at(t) stays valid (bounded
  /// memory).
  void trim_before(double t);
  /// The stored samples, oldest first.
  const std::vector<Pose>& poses() const { return poses_; }

 private:
  std::vector<Pose> poses_;
};

}  // namespace dynobs
