// The result files of a sweep's jobs (DIR/jobs/NAME.json): written atomically by whoever runs the
// job, each holding the job's full settings beside its metrics. A result counts only if it
// parses, is for exactly the job's settings and has its metrics; sweep.csv merges them, one row
// per job in plan order, whatever order they were made in.
#pragma once

#include <string>
#include <vector>

#include "dynobs/app/run.hpp"
#include "dynobs/app/sweep_manifest.hpp"

namespace dynobs::app {

/// What a job's result file holds, for that job.
enum class ResultState {
  Missing,        ///< no file
  Unreadable,     ///< not JSON, not a result, or without metrics (e.g. cut short)
  OtherSettings,  ///< a result of other settings (another --duration, scenario file, ...)
  Complete        ///< this job's result
};

/// One job's result as the merge needs it.
struct JobResult {
  ResultState state = ResultState::Missing;
  std::string problem;             ///< why it is not complete ("" if complete)
  std::vector<std::string> cells;  ///< the sweep.csv cells of sweep_metric_keys()
  std::vector<double> values;      ///< the same metrics as numbers (NaN: undefined or absent)
};

/// The metrics merged into sweep.csv, in column order.
const std::vector<std::string>& sweep_metric_keys();

/// Reads the result file at `path` for `job`.
JobResult read_job_result(const std::string& path, const SweepJob& job);

/// Writes the run's result for `job` to `path` atomically: the job, its settings, run_json().
void write_job_result(const std::string& path, const SweepJob& job, const RunResult& run);

/// Every job's result, in plan order, read on `workers` threads (0: one per core).
std::vector<JobResult> read_results(const SweepDir& dir, const SweepPlan& plan, int workers = 0);

/// sweep.csv: a header (job, the axes, the metrics) and one row per job, in plan order; metrics
/// with 6 decimals, counts as integers, undefined metrics as null.
std::string sweep_csv(const SweepPlan& plan, const std::vector<JobResult>& results);

}  // namespace dynobs::app
