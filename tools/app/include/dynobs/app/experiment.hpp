// The paper's experiments: every (scenario, method, seed) run, summarised as mean ± std over seeds
// beside the paper's published numbers (Table 2: detection and MOTA; Table 3: motion errors).
#pragma once

#include <string>
#include <vector>

#include "dynobs/app/run.hpp"

namespace dynobs::app {

/// Which runs make up a table.
struct ExperimentOptions {
  std::string name = "table2";  ///< table2 | table3 (selects the published reference rows)
  std::vector<std::string> scenarios;
  std::vector<std::string> methods = {"paper", "baseline-nn", "baseline-centroid-kf", "dynobs"};
  int seeds = 5;
  int first_seed = 1;
  int jobs = 0;          ///< parallel runs (0: one per core)
  std::string duration;  ///< overrides the scenarios' durations (s, as --set duration=)
  std::string out;       ///< where the tables go ("": nowhere yet), checked before the runs start
  std::vector<std::string> sets;  ///< extra scenario overrides (key=value)
  bool progress = true;
};

/// Mean and sample standard deviation.
struct MeanStd {
  double mean = 0, std = 0;
  int n = 0;
};
MeanStd mean_std(const std::vector<double>& values);

/// All runs of one (scenario, method) pair, one per seed.
struct ExperimentCell {
  std::string scenario, method;
  std::vector<RunResult> runs;
};

struct ExperimentResult {
  ExperimentOptions options;
  std::vector<ExperimentCell> cells;  ///< scenario-major, then method in options order
};

/// How one method's MOTA compares with another's on the same seeds of one scenario. The seeds are
/// shared, so the spread that matters is that of the per-seed difference, not of either method's
/// MOTA: a hard seed is hard for both.
struct PairedMargin {
  std::string scenario, method;  ///< `method` is compared against the reference method
  MeanStd difference;            ///< reference MOTA − method MOTA over the seeds both ran
  int wins = 0;                  ///< seeds on which the reference's MOTA is higher
};

/// For every scenario with a `reference` cell, one margin per other method, over the seeds both
/// cells ran (matched by seed; runs with a non-finite MOTA, the static scenes', are skipped).
std::vector<PairedMargin> paired_margins(const ExperimentResult& result,
                                         const std::string& reference);

/// The paths a table reads and writes: every scenario's files, then `out` (a destination: its
/// NAME.md, .json, .csv and, for table3, the speed figure are replaced, nothing else touched).
OutputPlan experiment_outputs(const ExperimentOptions& options,
                              const std::vector<io::Scenario>& scenarios);

/// Runs every (scenario, method, seed) job, `jobs` at a time, with one progress line; the
/// outputs are checked (and `out` created) before the first run.
ExperimentResult run_experiment(const ExperimentOptions& options);

/// The readable table (Markdown) with the paper's published rows.
std::string experiment_markdown(const ExperimentResult& result);
/// One CSV row per run (scenario, method, seed, every metric).
std::string experiment_csv(const ExperimentResult& result);
/// Every run and every cell's mean ± std as JSON.
eval::Json experiment_json(const ExperimentResult& result);
/// Writes DIR/NAME.md, .json, .csv atomically (creates DIR); returns the Markdown.
std::string write_experiment(const ExperimentResult& result, const std::string& dir);

/// The paper's Figure 6 (estimated vs true speed) from the first run of each cell: writes
/// DIR/table3_speed_<scenario>_<method>.csv and plots them into DIR/table3_speed.png with
/// /usr/bin/python3 and matplotlib; false if the plot could not be made.
bool plot_speed_figure(const std::string& dir, const ExperimentResult& result);
/// Draws DIR/table2_mota.png from DIR/table2.json (write_experiment first): MOTA per scenario and
/// method with the seed spread, and the false reports of the static scenes. False when the plot
/// script or its Python (matplotlib) is missing.
bool plot_mota_figure(const std::string& dir);

}  // namespace dynobs::app
