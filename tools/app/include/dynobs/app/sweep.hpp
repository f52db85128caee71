// Parameter sweeps (dynobs sweep): every combination of seeds, methods and scenario values, run
// in parallel, one JSON result per job, merged into one CSV; an interrupted sweep resumes.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dynobs::app {

/// One swept scenario key (perception.<param>, sensor.<field>, drone.speed, ...) and its values.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// What to sweep.
struct SweepOptions {
  std::string scenario;                       ///< a scenario file or name
  std::string out_dir;                        ///< DIR/jobs/<job>.json and DIR/sweep.csv
  std::optional<std::pair<int, int>> seeds;   ///< first..last (default: the scenario's seed)
  std::vector<std::string> methods{"paper"};  ///< perception methods
  std::vector<SweepAxis> sets;                ///< swept scenario values
  std::string duration;                       ///< overrides the scenario's ("": keep)
  int jobs = 0;                               ///< parallel jobs (0: one per core)
  bool progress = true;                       ///< progress line on stderr
};

/// What the sweep did.
struct SweepResult {
  std::size_t jobs = 0;     ///< every combination
  std::size_t skipped = 0;  ///< already complete from an earlier run
  std::string csv;          ///< the merged results file
};

/// The most jobs one sweep may hold (every combination of seeds, methods and values), checked
/// before the combinations are built.
constexpr std::size_t kMaxSweepJobs = 10000;

/// A file-name-safe job name: seed=3, dbscan.eps=0.3 -> "seed-3__dbscan.eps-0.3".
std::string sweep_job_name(const std::vector<std::pair<std::string, std::string>>& settings);

/// Validates every combination first (a typo fails before any job runs), runs the jobs whose
/// result file is missing or unreadable (a damaged file is run again, with a note), then merges
/// all results into DIR/sweep.csv. More than kMaxSweepJobs jobs, a key swept twice, or `seed` /
/// `method` in `sets` (they are --seeds and --methods) is std::invalid_argument.
SweepResult run_sweep(const SweepOptions& options);

}  // namespace dynobs::app
