#include "dynobs/app/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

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

namespace {

/// One method's perception and scoring of a run's frames.
class MethodRun {
 public:
  MethodRun(const io::Scenario& scenario, const RunOptions& options, const std::string& method)
      : pipeline_(config(scenario, options, method)), mot_(mot_options(scenario, options)) {
    result_.scenario = scenario.name();
    result_.seed = scenario.sim.seed;
    result_.method = to_string(pipeline_.config().method);
  }

  /// Perceives and scores one frame; the output stays available as out() until the next one.
  void perceive(const sim::SimFrame& frame, const Trajectory& trajectory) {
    const auto t_per = Clock::now();
    out_ = pipeline_.process(frame.scan, trajectory);
    result_.wall_perception += seconds_since(t_per);
    timings_.push_back(out_.timings);

    mot_.add_frame(frame.scan.index, out_.time, frame.gt, out_.tracks);
    if (!out_.gt_label.empty())
      points_.add_frame(out_.gt_label, out_.point_label, eval::moving_ids(frame.gt));
    for (const auto& t : out_.tracks)
      if (t.label == ObjectLabel::Dynamic) ++result_.dynamic_track_frames;
    result_.points += static_cast<long>(frame.scan.points.size());
    ++result_.frames;
  }

  /// The result once every frame is in.
  RunResult finish(double sim_time, double wall_sim) {
    result_.sim_time = sim_time;
    result_.wall_sim = wall_sim;
    result_.report = eval::make_report(mot_);
    result_.report.points = points_.metrics();
    result_.timings = summarize_timings(timings_);
    return std::move(result_);
  }

  /// Reserves the timings of a whole run: no doubling in a long one.
  void reserve(std::size_t frames) { timings_.reserve(frames); }

  const FrameResult& out() const { return out_; }
  const eval::MotAccumulator& mot() const { return mot_; }
  const std::string& method() const { return result_.method; }

 private:
  static PipelineConfig config(const io::Scenario& scenario, RunOptions options,
                               const std::string& method) {
    options.method = method;
    return pipeline_config(scenario, options);
  }
  static eval::MotOptions mot_options(const io::Scenario& scenario, const RunOptions& options) {
    eval::MotOptions o;
    o.max_dist = scenario.scoring.max_dist;
    o.min_visible_points = scenario.scoring.min_visible_points;
    o.count_uncertain = options.count_uncertain;
    o.keep_history = options.keep_history || !options.out_dir.empty();
    return o;
  }

  Pipeline pipeline_;
  eval::MotAccumulator mot_;
  eval::PointMetricsAccumulator points_;
  std::vector<StageTimings> timings_;
  RunResult result_;
  FrameResult out_;
};

/// Frames a run of the scenario makes (for reserving per-frame buffers).
std::size_t expected_frames(const io::Scenario& scenario, const sim::Simulation& simulation) {
  return static_cast<std::size_t>(
      std::max(0.0, scenario.sim.duration / simulation.lidar_config().frame_period) + 1);
}

/// The simulation stepped to its end; `on_frame` gets every completed frame with the sensor
/// poses so far, `on_step` every physics step. With `release`, poses already fed to the
/// trajectory are forgotten by the simulation (nothing writes them at the end: flat memory in long
/// runs). Returns the wall seconds spent simulating.
template <typename OnFrame, typename OnStep>
double simulate(sim::Simulation& simulation, bool release, OnFrame on_frame, OnStep on_step) {
  Trajectory trajectory;
  std::size_t poses_fed = 0;
  sim::SimFrame frame;
  bool have_frame = false;
  double wall_sim = 0;
  while (!simulation.done()) {
    const auto t_sim = Clock::now();
    const bool ready = simulation.step();
    wall_sim += seconds_since(t_sim);
    if (ready) {
      simulation.take_frame(frame);  // reuses the last frame's buffers
      have_frame = true;
      const auto& poses = simulation.sensor_poses();
      for (; poses_fed < poses.size(); ++poses_fed) trajectory.push(poses[poses_fed]);
      trajectory.trim_before(frame.scan.stamp - 2.0);
      if (release) {
        simulation.release_poses();
        poses_fed = simulation.sensor_poses().size();
      }
      on_frame(frame, trajectory);
    }
    on_step(have_frame ? &frame : nullptr, ready);
  }
  return wall_sim;
}

void update_progress(Progress& progress, const sim::SimFrame& frame, const MethodRun& run) {
  const auto m = run.mot().metrics();
  char detail[128];
  std::snprintf(detail, sizeof detail, "t=%.1fs  MOTA %.1f%%  %.1f ms/frame", frame.end_time,
                100.0 * (std::isfinite(m.mota) ? m.mota : 0.0), run.out().timings.total);
  progress.update(frame.end_time, detail);
}

void finish_progress(Progress& progress, const RunResult& result) {
  char summary[160];
  std::snprintf(summary, sizeof summary, "MOTA %.1f%%, %d frames, %.1fx real time",
                100.0 * result.report.mot.mota, result.frames,
                result.sim_time / std::max(1e-9, progress.elapsed()));
  progress.finish(summary);
}

}  // namespace

RunResult run_scenario(const io::Scenario& scenario, const RunOptions& options) {
  run_outputs(scenario, options).prepare(options.force);
  MethodRun run(scenario, options, options.method);
  sim::Simulation simulation = open_simulation(scenario, options.threads);
  run.reserve(expected_frames(scenario, simulation));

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
      scenario.name() + " [" + run.method() + ", seed " + std::to_string(scenario.sim.seed) + "]",
      scenario.sim.duration, options.progress);
  const double wall_sim = simulate(
      simulation, !writer,
      [&](const sim::SimFrame& frame, const Trajectory& trajectory) {
        run.perceive(frame, trajectory);
        if (writer) {
          writer->write_frame(frame.scan);
          for (auto& r : gt_rows(frame)) all_gt.push_back(std::move(r));
          for (auto& r : track_rows(frame.scan.index, run.out().time, run.out().tracks))
            all_tracks.push_back(std::move(r));
          write_point_labels(dir + "/labels", run.out());
        }
        update_progress(progress, frame, run);
      },
      [&](const sim::SimFrame* frame, bool ready) {
        if (options.on_step)
          options.on_step(
              StepEvent{simulation, frame, frame ? &run.out() : nullptr, run.mot(), ready});
      });
  RunResult result = run.finish(simulation.time(), wall_sim);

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
    eval::write_misses_csv(dir + "/misses.csv", result.report.misses);
    eval::write_json(dir + "/run.json", run_json(result));
    // Wall-clock figures vary from run to run: kept apart so everything else is bit-identical.
    eval::write_json(dir + "/timings.json", timings_json(result));
    stage.commit();
  }
  if (!options.json.empty()) write_run_json(options.json, result);
  finish_progress(progress, result);
  return result;
}

std::vector<RunResult> run_scenario_methods(const io::Scenario& scenario, const RunOptions& options,
                                            const std::vector<std::string>& methods) {
  if (!options.out_dir.empty() || !options.json.empty() || options.on_step)
    throw std::invalid_argument(
        "run_scenario_methods: out_dir, json and on_step are for one method (run_scenario)");
  if (methods.empty()) return {};
  run_outputs(scenario, options).prepare(options.force);
  std::vector<std::unique_ptr<MethodRun>> runs;
  for (const auto& m : methods) runs.push_back(std::make_unique<MethodRun>(scenario, options, m));
  sim::Simulation simulation = open_simulation(scenario, options.threads);
  for (auto& run : runs) run->reserve(expected_frames(scenario, simulation));

  Progress progress(scenario.name() + " [" + std::to_string(methods.size()) + " methods, seed " +
                        std::to_string(scenario.sim.seed) + "]",
                    scenario.sim.duration, options.progress);
  const double wall_sim = simulate(
      simulation, true,
      [&](const sim::SimFrame& frame, const Trajectory& trajectory) {
        for (auto& run : runs) run->perceive(frame, trajectory);
        update_progress(progress, frame, *runs.front());
      },
      [](const sim::SimFrame*, bool) {});
  std::vector<RunResult> results;
  for (auto& run : runs) results.push_back(run->finish(simulation.time(), wall_sim));
  finish_progress(progress, results.front());
  return results;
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
     << r.timings.p95.total << " ms, p99 " << r.timings.p99.total << " ms, max "
     << r.timings.max.total << " ms\n";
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
  t["p99_total_ms"] = eval::rounded(r.timings.p99.total, 3);
  t["max_total_ms"] = eval::rounded(r.timings.max.total, 3);
  t["median_accumulate_ms"] = eval::rounded(r.timings.median.accumulate, 3);
  t["median_voxel_ms"] = eval::rounded(r.timings.median.voxel, 3);
  t["median_ground_ms"] = eval::rounded(r.timings.median.ground, 3);
  t["median_cluster_ms"] = eval::rounded(r.timings.median.cluster, 3);
  t["median_motion_ms"] = eval::rounded(r.timings.median.motion, 3);
  t["median_obb_ms"] = eval::rounded(r.timings.median.obb, 3);
  t["median_track_ms"] = eval::rounded(r.timings.median.track, 3);
  t["p99_motion_ms"] = eval::rounded(r.timings.p99.motion, 3);
  return t;
}

}  // namespace dynobs::app
