// One scenario run in one process: simulate -> perceive -> score, with no disk round trip; with an
// output directory it also keeps the recording, the tracks, the per-point labels and the metrics.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/app/frame_outputs.hpp"
#include "dynobs/app/outputs.hpp"
#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/eval/json.hpp"
#include "dynobs/eval/point_metrics.hpp"
#include "dynobs/eval/report.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/perception/pipeline.hpp"
#include "dynobs/sim/simulation.hpp"

namespace dynobs::app {

/// The state of a run after one physics step (for videos and live views).
struct StepEvent {
  const sim::Simulation& sim;
  const sim::SimFrame* frame;  ///< the latest completed LiDAR frame (nullptr before the first)
  const FrameResult* result;   ///< its perception output (nullptr before the first)
  const eval::MotAccumulator& mot;
  bool new_frame;  ///< this step completed `frame`
};

/// How to run.
struct RunOptions {
  /// "" = the scenario's; else paper | baseline-nn | baseline-centroid-kf | dynobs
  std::string method;
  std::vector<std::pair<std::string, std::string>>
      params;            ///< perception overrides (after the scenario's)
  std::string out_dir;   ///< keep everything here (recording, tracks.csv, labels/, metrics.json)
  bool force = false;    ///< replace a non-empty out_dir whole (else refused)
  std::string json;      ///< write run_json() here at the end ("": none)
  OutputPlan also;       ///< paths the caller writes too (e.g. a video), checked with the run's
  int threads = 0;       ///< ray-casting threads (0: the sensor config's)
  bool progress = true;  ///< progress line on stderr
  bool count_uncertain = false;  ///< score uncertain tracks as hypotheses too
  /// Keep the speed series of every matched pair (RunResult::report.motion.series, speed.csv).
  /// False keeps a run without out_dir at flat memory however long it is: every metric is the
  /// same, only the series is empty. (Without out_dir the sensor poses are never kept.)
  bool keep_history = true;
  std::function<void(const StepEvent&)> on_step;  ///< called after every physics step
};

/// What a run produced.
struct RunResult {
  std::string scenario, method;
  std::uint64_t seed = 0;
  eval::EvalReport report;
  TimingSummary timings;
  int frames = 0;
  long points = 0;
  double sim_time = 0;         ///< simulated seconds
  double wall_sim = 0;         ///< wall seconds in the simulator (physics + ray casting)
  double wall_perception = 0;  ///< wall seconds in the perception pipeline
  long dynamic_track_frames =
      0;  ///< (track, frame) pairs reported dynamic: the FP count of static_only
};

/// The perception configuration of a run: the scenario's, then the options' overrides.
PipelineConfig pipeline_config(const io::Scenario& scenario, const RunOptions& options);

/// The paths a run reads and writes: the scenario's files, out_dir, json and `also`.
OutputPlan run_outputs(const io::Scenario& scenario, const RunOptions& options);

/// Runs `scenario` end to end; run_outputs() is prepared (checked) before anything starts.
RunResult run_scenario(const io::Scenario& scenario, const RunOptions& options);

/// Simulates `scenario` once and perceives and scores the same frames with every method of
/// `methods` (names as RunOptions::method, "" the scenario's): one result per method, in order,
/// each the same as run_scenario() with that method gives. For tables and sweeps over methods;
/// options.out_dir, json and on_step are for one method and must be empty
/// (std::invalid_argument).
std::vector<RunResult> run_scenario_methods(const io::Scenario& scenario, const RunOptions& options,
                                            const std::vector<std::string>& methods);

/// The run as JSON: scenario, method, seed, every metric of the report (deterministic).
eval::Json run_json(const RunResult& result);

/// Writes run_json(result) to `path` atomically.
void write_run_json(const std::string& path, const RunResult& result);

/// What `dynobs run` prints: the run, the metrics table, dynamic reports, latency.
std::string run_summary(const RunResult& result);

/// Wall-clock figures of the run (median / p95 per stage, simulator and perception seconds).
eval::Json timings_json(const RunResult& result);

}  // namespace dynobs::app
