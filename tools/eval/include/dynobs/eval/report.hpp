// One evaluation of a tracker run: CLEAR MOT, motion errors, latency (and optionally point
// metrics), rendered as a text table, a JSON metrics file and a speed-series CSV.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/eval/json.hpp"
#include "dynobs/eval/latency.hpp"
#include "dynobs/eval/motion_error.hpp"
#include "dynobs/eval/point_metrics.hpp"

namespace dynobs::eval {

/// Everything `dynobs score` reports.
struct EvalReport {
  MotOptions options;
  MotMetrics mot;
  MotionErrors motion;
  LatencyResult latency;
  std::optional<PointMetrics> points;  ///< set by callers that have per-point labels
  std::vector<MotMiss> misses;         ///< MotAccumulator::misses()
};

/// The report of an accumulator that has seen every frame.
EvalReport make_report(const MotAccumulator& acc);

/// Scores whole files' rows (see accumulate_mot).
EvalReport evaluate(const std::vector<io::GtRow>& gt, const std::vector<io::TrackRow>& tracks,
                    const MotOptions& options);

/// The metrics as JSON: top-level mota, motp, miss_rate, fp_rate, mismatch_rate, num_* counts,
/// position_error_* / velocity_error_* (mean, rmse, max), latency_*; then options, per_object
/// and point_metrics (if present).
Json to_json(const EvalReport& report);

/// Writes to_json(report) atomically (2-space indent, trailing newline).
void write_metrics_json(const std::string& path, const EvalReport& report);

/// A readable table: rates and MOTA in %, MOTP and errors in m, m/s, latency in s.
std::string format_report(const EvalReport& report);

/// Writes the speed series (frame,time,gt_id,track_id,true_speed,est_speed,position_error,
/// velocity_error) atomically, for plotting the paper's Figure 6.
void write_speed_series_csv(const std::string& path, const std::vector<SpeedSample>& series);

/// Writes the misses (frame,time,gt_id,visible_points,x,y,z,gap,nearest; see MotMiss) atomically,
/// for finding where and when objects were missed.
void write_misses_csv(const std::string& path, const std::vector<MotMiss>& misses);

}  // namespace dynobs::eval
