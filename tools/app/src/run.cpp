#include "dynobs/app/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "dynobs/app/convert.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/io/pcd.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

PipelineConfig pipeline_config(const io::Scenario& scenario, const RunOptions& options) {
  PipelineConfig cfg = scenario.perception;
  for (const auto& [k, v] : options.params) set_param(cfg, k, v);
  if (!options.method.empty()) set_param(cfg, "method", options.method);
  return cfg;
}

OutputPlan run_outputs(const io::Scenario& scenario, const RunOptions& options) {
  OutputPlan plan = scenario_inputs(scenario);
  plan.directory("--out", options.out_dir).file("--json", options.json).merge(options.also);
  return plan;
}

RunResult run_scenario(const io::Scenario& scenario, const RunOptions& options) {
  run_outputs(scenario, options).prepare(options.force);
  RunResult result;
  result.scenario = scenario.name();
  result.seed = scenario.sim.seed;
  const PipelineConfig cfg = pipeline_config(scenario, options);
  result.method = to_string(cfg.method);

  sim::Simulation simulation(scenario.sim, options.threads);
  Pipeline pipeline(cfg);
  Trajectory trajectory;
  std::size_t poses_fed = 0;

  eval::MotOptions mot_options;
  mot_options.max_dist = scenario.scoring.max_dist;
  mot_options.min_visible_points = scenario.scoring.min_visible_points;
  mot_options.count_uncertain = options.count_uncertain;
  mot_options.keep_history = options.keep_history || !options.out_dir.empty();
  eval::MotAccumulator mot(mot_options);
  eval::PointMetricsAccumulator points;

  std::unique_ptr<io::RecordingWriter> writer;
  std::vector<io::GtRow> all_gt;
  std::vector<io::TrackRow> all_tracks;
  // Written under a temporary name and renamed when complete: never mixed with an old result.
  StagedDirectory stage(options.out_dir);
  const std::string& dir = stage.path();
  if (!dir.empty()) {
    writer = std::make_unique<io::RecordingWriter>(dir);
    std::filesystem::create_directories(dir + "/labels");
  }

  Progress progress(
      scenario.name() + " [" + result.method + ", seed " + std::to_string(scenario.sim.seed) + "]",
      scenario.sim.duration, options.progress);
  std::vector<StageTimings> timings;  // reserved whole: no doubling in a long run
  timings.reserve(static_cast<std::size_t>(
      std::max(0.0, scenario.sim.duration / simulation.lidar_config().frame_period) + 1));
  sim::SimFrame frame;
  FrameResult out;
  bool have_frame = false;
  while (!simulation.done()) {
    const auto t_sim = Clock::now();
    const bool ready = simulation.step();
    result.wall_sim += seconds_since(t_sim);
    if (ready) {
      frame = simulation.take_frame();
      have_frame = true;
      const auto& poses = simulation.sensor_poses();
      for (; poses_fed < poses.size(); ++poses_fed) trajectory.push(poses[poses_fed]);
      trajectory.trim_before(frame.scan.stamp - 2.0);
      if (!writer) {  // nothing writes them at the end: keep only what the next frame needs
        simulation.release_poses();
        poses_fed = simulation.sensor_poses().size();
      }

      const auto t_per = Clock::now();
      out = pipeline.process(frame.scan, trajectory);
      result.wall_perception += seconds_since(t_per);
      timings.push_back(out.timings);

      mot.add_frame(frame.scan.index, out.time, frame.gt, out.tracks);
      if (!out.gt_label.empty())
        points.add_frame(out.gt_label, out.point_label, eval::moving_ids(frame.gt));
      for (const auto& t : out.tracks)
        if (t.label == ObjectLabel::Dynamic) ++result.dynamic_track_frames;
      result.points += static_cast<long>(frame.scan.points.size());
      ++result.frames;
      if (writer) {
        writer->write_frame(frame.scan);
        for (auto& r : gt_rows(frame)) all_gt.push_back(std::move(r));
        for (auto& r : track_rows(frame.scan.index, out.time, out.tracks))
          all_tracks.push_back(std::move(r));
        write_point_labels(dir + "/labels", out);
      }
      const auto m = mot.metrics();
      char detail[128];
      std::snprintf(detail, sizeof detail, "t=%.1fs  MOTA %.1f%%  %.1f ms/frame", frame.end_time,
                    100.0 * (std::isfinite(m.mota) ? m.mota : 0.0), out.timings.total);
      progress.update(frame.end_time, detail);
    }
    if (options.on_step)
      options.on_step(StepEvent{simulation, have_frame ? &frame : nullptr,
                                have_frame ? &out : nullptr, mot, ready});
  }
  result.sim_time = simulation.time();
  result.report = eval::make_report(mot);
  result.report.points = points.metrics();
  result.timings = summarize_timings(timings);

  if (writer) {
    writer->write_poses(simulation.sensor_poses());
    writer->write_gt(all_gt);
    io::Meta meta = recording_meta(scenario, simulation.lidar_config(), options.out_dir);
    meta["method"] = result.method;
    writer->write_meta(meta);
    writer->finish();
    io::write_tracks(dir + "/tracks.csv", all_tracks);
    eval::write_metrics_json(dir + "/metrics.json", result.report);
    eval::write_speed_series_csv(dir + "/speed.csv", result.report.motion.series);
    eval::write_json(dir + "/run.json", run_json(result));
    // Wall-clock figures vary from run to run: kept apart so everything else is bit-identical.
    eval::write_json(dir + "/timings.json", timings_json(result));
    stage.commit();
  }
  if (!options.json.empty()) write_run_json(options.json, result);
  char summary[160];
  std::snprintf(summary, sizeof summary, "MOTA %.1f%%, %d frames, %.1fx real time",
                100.0 * result.report.mot.mota, result.frames,
                result.sim_time / std::max(1e-9, progress.elapsed()));
  progress.finish(summary);
  return result;
}

eval::Json run_json(const RunResult& r) {
  eval::Json j = eval::Json::object();
  j["scenario"] = r.scenario;
  j["method"] = r.method;
  j["seed"] = static_cast<long long>(r.seed);
  j["frames"] = r.frames;
  j["points"] = r.points;
  j["sim_time"] = eval::rounded(r.sim_time, 3);
  j["dynamic_track_frames"] = r.dynamic_track_frames;
  j["metrics"] = eval::to_json(r.report);
  return j;
}

void write_run_json(const std::string& path, const RunResult& result) {
  eval::write_json(path, run_json(result));
}

std::string run_summary(const RunResult& r) {
  std::ostringstream os;
  os << "scenario " << r.scenario << ", method " << r.method << ", seed " << r.seed << ", "
     << r.frames << " frames\n"
     << eval::format_report(r.report)
     << "dynamic (track, frame) reports: " << r.dynamic_track_frames << "\n"
     << "perception latency per frame: median " << r.timings.median.total << " ms, p95 "
     << r.timings.p95.total << " ms\n";
  return os.str();
}

eval::Json timings_json(const RunResult& r) {
  eval::Json t = eval::Json::object();
  t["scenario"] = r.scenario;
  t["method"] = r.method;
  t["seed"] = static_cast<long long>(r.seed);
  t["wall_sim_s"] = eval::rounded(r.wall_sim, 3);
  t["wall_perception_s"] = eval::rounded(r.wall_perception, 3);
  t["median_total_ms"] = eval::rounded(r.timings.median.total, 3);
  t["p95_total_ms"] = eval::rounded(r.timings.p95.total, 3);
  t["median_accumulate_ms"] = eval::rounded(r.timings.median.accumulate, 3);
  t["median_voxel_ms"] = eval::rounded(r.timings.median.voxel, 3);
  t["median_ground_ms"] = eval::rounded(r.timings.median.ground, 3);
  t["median_cluster_ms"] = eval::rounded(r.timings.median.cluster, 3);
  t["median_motion_ms"] = eval::rounded(r.timings.median.motion, 3);
  t["median_obb_ms"] = eval::rounded(r.timings.median.obb, 3);
  t["median_track_ms"] = eval::rounded(r.timings.median.track, 3);
  return t;
}

}  // namespace dynobs::app
