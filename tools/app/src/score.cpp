#include "dynobs/app/score.hpp"

#include <filesystem>
#include <stdexcept>

#include "dynobs/io/gt.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::app {

std::string scoring_from_meta(ScoreOptions& o, const std::string& path, bool keep_max_dist,
                              bool keep_k) {
  if (path.empty() || !std::filesystem::exists(path)) return "";
  const io::Meta meta = io::read_meta(path);
  std::string taken;
  if (const auto it = meta.find("scoring_max_dist"); it != meta.end() && !keep_max_dist) {
    const auto v = text::to_double(it->second);
    if (!v || *v <= 0) text::fail(path + ": scoring_max_dist", "a distance > 0 (m)", it->second);
    o.max_dist = *v;
    taken += "T = " + it->second + " m";
  }
  if (const auto it = meta.find("scoring_min_visible_points"); it != meta.end() && !keep_k) {
    const auto v = text::to_int<int>(it->second);
    if (!v || *v < 0)
      text::fail(path + ": scoring_min_visible_points", "a point count >= 0", it->second);
    o.min_visible_points = *v;
    taken += std::string(taken.empty() ? "" : ", ") + "K = " + it->second;
  }
  return taken.empty() ? "" : taken + " from " + path;
}

eval::EvalReport score_files(const ScoreOptions& o) {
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
