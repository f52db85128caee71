#include "dynobs/app/score.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "dynobs/app/outputs.hpp"
#include "dynobs/io/csv.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/util/text.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

/// True if the header line of the CSV at `path` names a column `name`.
bool has_column(const std::string& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    const std::string header(text::trim(line));
    if (header.empty() || header[0] == '#') continue;
    return io::CsvTable::parse(header + "\n", path).has(name);
  }
  return false;
}

/// The meta.yaml beside `file`, or an empty map if there is none (or it cannot be read).
io::Meta meta_beside(const std::string& file) {
  const fs::path meta = fs::path(file).parent_path() / "meta.yaml";
  std::error_code ec;
  if (!fs::is_regular_file(meta, ec)) return {};
  try {
    return io::read_meta(meta.string());
  } catch (const std::exception&) {
    return {};
  }
}

std::string frame_range(const std::set<int>& frames) {
  return frames.empty() ? std::string("none")
                        : std::to_string(*frames.begin()) + ".." + std::to_string(*frames.rbegin());
}

}  // namespace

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

eval::EvalReport score_files(const ScoreOptions& o,
                             const std::function<void(const std::string&)>& warn) {
  OutputPlan()
      .input("--gt", o.gt_csv)
      .input("--tracks", o.tracks_csv)
      .file("--json", o.json)
      .file("--series", o.series)
      .file("--misses", o.misses)
      .check();
  eval::MotOptions mot;
  mot.max_dist = o.max_dist;
  mot.min_visible_points = o.min_visible_points;
  mot.count_uncertain = o.count_uncertain;
  mot.ignore_near_occluded = o.ignore_near_occluded;
  const auto gt = io::read_gt(o.gt_csv);
  const auto tracks = io::read_tracks(o.tracks_csv);
  const auto note = [&](const std::string& what) {
    if (o.strict) throw std::runtime_error(what + " (an error with --strict)");
    if (warn) warn(what);
  };
  std::set<int> gt_frames, track_frames;
  for (const auto& r : gt) gt_frames.insert(r.frame);
  for (const auto& r : tracks) track_frames.insert(r.frame);
  std::size_t common = 0, stray_rows = 0;
  for (int f : track_frames) common += gt_frames.count(f);
  for (const auto& r : tracks) stray_rows += gt_frames.count(r.frame) ? 0 : 1;
  if (!gt.empty() && !tracks.empty() && common == 0)
    throw std::runtime_error(o.tracks_csv + ": shares no frame with " + o.gt_csv + " (tracks at " +
                             "frames " + frame_range(track_frames) + ", ground truth at " +
                             frame_range(gt_frames) +
                             "): not the same recording; the score would be meaningless");
  if (stray_rows > 0 && !gt.empty())
    note(o.tracks_csv + ": " + std::to_string(stray_rows) + " track rows at frames that " +
         o.gt_csv + " does not have (ground truth at frames " + frame_range(gt_frames) +
         "); they count as false positives");
  if (!tracks.empty() && !has_column(o.tracks_csv, "label"))
    note(o.tracks_csv +
         ": no 'label' column: every track counts as a dynamic hypothesis, static ones too");
  const io::Meta gt_meta = meta_beside(o.gt_csv), tracks_meta = meta_beside(o.tracks_csv);
  for (const char* key : {"scenario", "seed"}) {
    const auto a = gt_meta.find(key), b = tracks_meta.find(key);
    if (a != gt_meta.end() && b != tracks_meta.end() && a->second != b->second)
      note(o.gt_csv + " and " + o.tracks_csv + " come from different runs: their meta.yaml " + key +
           " is '" + a->second + "' and '" + b->second + "'");
  }
  const eval::EvalReport report = eval::evaluate(gt, tracks, mot);
  if (!o.json.empty()) eval::write_metrics_json(o.json, report);
  if (!o.series.empty()) eval::write_speed_series_csv(o.series, report.motion.series);
  if (!o.misses.empty()) eval::write_misses_csv(o.misses, report.misses);
  return report;
}

std::string report_text(const eval::EvalReport& report) {
  return eval::format_report(report);
}

}  // namespace dynobs::app
