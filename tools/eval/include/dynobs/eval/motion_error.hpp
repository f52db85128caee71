// Motion-estimation errors over matched pairs (the paper's Table 3 and Figure 6): centre error
// |p_est - p_gt| (m) and velocity error |v_est - v_gt| (m/s, Euclidean norm of the difference).
#pragma once

#include <map>
#include <vector>

#include "dynobs/eval/mot_pair.hpp"

namespace dynobs::eval {

/// Mean, RMSE and maximum of a set of errors (NaN when count is 0).
struct ErrorStats {
  long count = 0;
  double mean = 0, rmse = 0, max = 0;
};

/// Position and velocity error statistics of one object or of all.
struct MotionErrorSummary {
  ErrorStats position;  ///< m
  ErrorStats velocity;  ///< m/s; only pairs where both velocities are finite
};

/// One matched pair, for plotting true vs estimated speed over time (Figure 6).
struct SpeedSample {
  int frame = 0;
  double time = 0;
  int gt_id = 0, track_id = 0;
  double true_speed = 0, est_speed = 0;  ///< |v| (m/s), NaN if unknown
  double position_error = 0, velocity_error = 0;
};

/// Errors overall, per GT object, and the per-pair series in frame order.
struct MotionErrors {
  MotionErrorSummary overall;
  std::map<int, MotionErrorSummary> per_object;  ///< keyed by GT id
  std::vector<SpeedSample> series;
};

/// The errors of pairs given one at a time, in frame order: the same sums in the same order as
/// motion_errors() of the whole list, so the same bits; memory bounded by the number of objects
/// unless the series is kept.
class MotionErrorAccumulator {
 public:
  explicit MotionErrorAccumulator(bool keep_series = true) : keep_series_(keep_series) {}
  void add(const MotPair& pair);
  /// The statistics so far (and the series, if kept).
  MotionErrors result() const;

 private:
  struct Sums {
    long count = 0;
    double sum = 0, sq = 0, max = 0;
  };
  struct ObjectSums {
    Sums pos, vel;
  };
  static ErrorStats stats(const Sums& s);
  bool keep_series_;
  ObjectSums all_;
  std::map<int, ObjectSums> per_;
  std::vector<SpeedSample> series_;
};

/// Computes the errors over `pairs` (e.g. MotAccumulator::pairs()).
MotionErrors motion_errors(const std::vector<MotPair>& pairs);

/// Statistics of a list of non-negative errors.
ErrorStats error_stats(const std::vector<double>& errors);

}  // namespace dynobs::eval
