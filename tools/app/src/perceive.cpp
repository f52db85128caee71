#include "dynobs/app/perceive.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "dynobs/app/outputs.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/io/params_file.hpp"
#include "dynobs/io/pcd.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/perception/pipeline.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

std::string stage_file(const std::string& dir, int frame, const char* what) {
  char name[64];
  std::snprintf(name, sizeof name, "/%06d_%s.pcd", frame, what);
  return dir + name;
}

/// A note on stderr for the sensor poses that the pipeline interpolates across without knowing:
/// gaps longer than kPoseGap and jumps faster than kPoseSpeed (first of each, and how many).
void note_pose_gaps(const std::string& dir, const std::vector<Pose>& poses) {
  constexpr double kPoseGap = 0.5;      // s between two samples
  constexpr double kPoseSpeed = 100.0;  // m/s between two samples
  std::size_t gaps = 0, jumps = 0;
  double gap_at = 0.0, jump_at = 0.0, gap = 0.0, jump = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double dt = poses[i].t - poses[i - 1].t;
    const double v = (poses[i].p - poses[i - 1].p).norm() / dt;
    if (dt > kPoseGap && gaps++ == 0) {
      gap_at = poses[i - 1].t;
      gap = dt;
    }
    if (v > kPoseSpeed && jumps++ == 0) {
      jump_at = poses[i - 1].t;
      jump = (poses[i].p - poses[i - 1].p).norm();
    }
  }
  char buf[256];
  if (gaps > 0) {
    std::snprintf(buf, sizeof buf, "%zu gap(s) longer than %.1f s (first: %.3f s at t=%.3f s)",
                  gaps, kPoseGap, gap, gap_at);
    std::cerr << "dynobs perceive: note: " << dir << "/poses.txt: " << buf
              << "; poses are interpolated straight across\n";
  }
  if (jumps > 0) {
    std::snprintf(buf, sizeof buf, "%zu jump(s) faster than %.0f m/s (first: %.3f m at t=%.3f s)",
                  jumps, kPoseSpeed, jump, jump_at);
    std::cerr << "dynobs perceive: note: " << dir << "/poses.txt: " << buf
              << "; poses are interpolated straight across\n";
  }
}

}  // namespace

PipelineConfig perception_config(const std::string& params_file,
                                 const std::vector<std::pair<std::string, std::string>>& params,
                                 const std::string& method) {
  PipelineConfig cfg;
  if (!params_file.empty()) io::apply_params_file(cfg, params_file);
  for (const auto& [k, v] : params) set_param(cfg, k, v);
  if (!method.empty()) set_param(cfg, "method", method);
  return cfg;
}

std::vector<std::pair<std::string, std::string>> perception_params(const PipelineConfig& config) {
  return list_params(config);
}

std::string perception_params_yaml(const PipelineConfig& config) {
  return io::format_params_yaml(list_params(config));
}

io::TimeFieldSpec parse_time_field(const std::string& text) {
  return io::parse_time_field(text);
}

void write_stage_clouds(const std::string& dir, const FrameResult& r) {
  std::vector<std::int32_t> ground, cluster, label, tests;
  for (std::size_t i = 0; i < r.cloud.size(); ++i) {
    ground.push_back(r.point_label[i] == PointLabel::Ground ? 1 : 0);
    cluster.push_back(r.cluster_id[i]);
    label.push_back(static_cast<std::int32_t>(r.point_label[i]));
    // The raw point tests (PointEvidence bits), before any cluster or object decision.
    tests.push_back(i < r.point_evidence.size() ? r.point_evidence[i] : 0);
  }
  io::write_pcd_labels(stage_file(dir, r.index, "filtered"), r.cloud, {});
  io::write_pcd_labels(stage_file(dir, r.index, "ground"), r.cloud, {{"ground", ground}});
  io::write_pcd_labels(stage_file(dir, r.index, "clusters"), r.cloud, {{"cluster", cluster}});
  io::write_pcd_labels(stage_file(dir, r.index, "dynamic"), r.cloud,
                       {{"label", label}, {"tests", tests}});
}

PerceiveResult perceive_recording(const PerceiveOptions& o) {
  const std::string& dir = o.recording;
  if (o.tracks_csv.empty()) throw std::invalid_argument("perceive: no tracks.csv to write");
  OutputPlan()
      .input("DIR", dir)
      .input("--params", o.params_file)
      .file("--out", o.tracks_csv)
      .directory("--labels", o.labels_dir)
      .directory("--dump-stages", o.stages_dir)
      .check();
  const io::RecordingReader rec(dir, o.read);
  if (rec.size() == 0) throw std::runtime_error(dir + ": the recording has no frames");
  PerceiveResult result;
  auto note = [&](const std::string& level, const std::string& text) {
    if (level == "warning") result.warnings.push_back(text);
    if (o.notes) std::cerr << "dynobs perceive: " << level << ": " << text << "\n";
  };
  note(rec.time_decoding().field.empty() ? "warning" : "note", rec.time_decoding().summary);
  if (rec.poses().empty()) throw std::runtime_error(dir + "/poses.txt: no poses");
  const Trajectory trajectory = sensor_trajectory(rec.poses(), o.poses, dir + "/poses.txt");
  const double sample_begin = rec.poses().front().t, sample_end = rec.poses().back().t;
  OutputPlan()
      .directory("--labels", o.labels_dir)
      .directory("--dump-stages", o.stages_dir)
      .prepare(o.force);
  // Written under temporary names and renamed when complete: never mixed with old files.
  StagedDirectory labels(o.labels_dir), stages(o.stages_dir);
  if (o.notes) note_pose_gaps(dir, rec.poses());
  const auto dropped = rec.dropped_frames();
  if (!dropped.empty())
    note("note", std::to_string(dropped.size()) + " dropped frame(s) in " + dir + " (first: " +
                     std::to_string(dropped.front()) + "); the pipeline bridges the gaps");

  Pipeline pipeline(o.config);
  std::vector<io::TrackRow> rows;
  std::vector<StageTimings> timings;
  std::vector<int> skipped, extrapolated;
  Progress progress("perceive " + dir, static_cast<double>(rec.size()), o.progress);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const Scan scan = rec.frame(i);
    // The span the pipeline needs poses for (Pipeline::process: every point's time).
    double lo = scan.stamp, hi = scan.stamp;
    if (!scan.time.empty()) {
      const auto [a, b] = std::minmax_element(scan.time.begin(), scan.time.end());
      lo = scan.stamp + *a;
      hi = scan.stamp + *b;
    }
    if (!trajectory.covers(lo, hi)) {
      skipped.push_back(scan.index);
      continue;
    }
    if (lo < sample_begin || hi > sample_end) extrapolated.push_back(scan.index);
    FrameResult r;
    try {
      r = pipeline.process(scan, trajectory);
    } catch (const std::exception& e) {
      throw std::runtime_error(io::frame_path(dir, scan.index) + ": " + e.what());
    }
    timings.push_back(r.timings);
    for (const auto& t : r.tracks) rows.push_back(io::TrackRow{scan.index, r.time, t});
    if (!labels.path().empty()) write_point_labels(labels.path(), r);
    if (!stages.path().empty()) write_stage_clouds(stages.path(), r);
    progress.update(static_cast<double>(i + 1), "frame " + std::to_string(scan.index));
  }
  if (skipped.size() == rec.size())
    throw std::runtime_error(dir + ": no frame lies within the poses of poses.txt ([" +
                             std::to_string(sample_begin) + ", " + std::to_string(sample_end) +
                             "] s, extrapolated by at most " +
                             std::to_string(o.poses.max_extrapolation) +
                             " s): check that frames.csv and poses.txt use the same clock");
  io::write_tracks(o.tracks_csv, rows);
  labels.commit();
  stages.commit();
  auto frames_text = [](const std::vector<int>& v) {
    std::string s = std::to_string(v.front());
    if (v.size() > 1) s += (v.size() > 2 ? ", ..., " : ", ") + std::to_string(v.back());
    return s;
  };
  char gap[64];
  std::snprintf(gap, sizeof gap, "%g", o.poses.max_extrapolation);
  if (!extrapolated.empty())
    note("warning", std::to_string(extrapolated.size()) + " frame(s) (" +
                        frames_text(extrapolated) +
                        ") reach beyond the pose samples and were posed by constant-velocity "
                        "extrapolation (at most " +
                        gap + " s)");
  if (!skipped.empty())
    note("warning", std::to_string(skipped.size()) + " frame(s) (" + frames_text(skipped) +
                        ") lie outside the poses even " + gap +
                        " s extrapolated, and were skipped (poses.txt covers [" +
                        std::to_string(sample_begin) + ", " + std::to_string(sample_end) + "] s)");
  if (rec.dropped_zero_points() > 0)
    note("note",
         std::to_string(rec.dropped_zero_points()) + " zero points (no-return slots) dropped");
  if (rec.dropped_noise_points() > 0)
    note("note", std::to_string(rec.dropped_noise_points()) +
                     " points dropped that their Livox tag flags as noise");
  result.skipped = skipped.size();
  result.extrapolated = extrapolated.size();
  result.frames = rec.size() - skipped.size();
  result.track_rows = rows.size();
  result.timings = summarize_timings(timings);
  char summary[160];
  std::snprintf(summary, sizeof summary, "%zu frames, %zu track rows, median %.2f ms/frame -> %s",
                result.frames, result.track_rows, result.timings.median.total,
                o.tracks_csv.c_str());
  progress.finish(summary);
  return result;
}

}  // namespace dynobs::app
