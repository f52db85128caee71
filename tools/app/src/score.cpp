#include "dynobs/app/score.hpp"

#include "dynobs/app/outputs.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/tracks_csv.hpp"

namespace dynobs::app {

eval::EvalReport score_files(const ScoreOptions& o) {
  OutputPlan()
      .input("--gt", o.gt_csv)
      .input("--tracks", o.tracks_csv)
      .file("--json", o.json)
      .file("--series", o.series)
      .check();
  eval::MotOptions mot;
  mot.max_dist = o.max_dist;
  mot.min_visible_points = o.min_visible_points;
  mot.count_uncertain = o.count_uncertain;
  mot.ignore_near_occluded = o.ignore_near_occluded;
  const auto gt = io::read_gt(o.gt_csv);
  const auto tracks = io::read_tracks(o.tracks_csv);
  const eval::EvalReport report = eval::evaluate(gt, tracks, mot);
  if (!o.json.empty()) eval::write_metrics_json(o.json, report);
  if (!o.series.empty()) eval::write_speed_series_csv(o.series, report.motion.series);
  return report;
}

std::string report_text(const eval::EvalReport& report) {
  return eval::format_report(report);
}

}  // namespace dynobs::app
