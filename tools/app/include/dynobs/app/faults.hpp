// The fault-injection study (dynobs faults): each (scenario, seed) is simulated once, then the
// perception of every method runs on it again for every fault kind and rate (FaultInjector
// between the sensor and the perception) and is scored against the true ground truth. A dropped
// frame has no output and is not scored; every delivered frame is, blinded ones too. The no-fault
// run of a method is its `dynobs run`: the same MOTA to the last bit.
#pragma once

#include <string>
#include <vector>

#include "dynobs/app/experiment.hpp"
#include "dynobs/app/fault_injection.hpp"
#include "dynobs/app/outputs.hpp"
#include "dynobs/eval/json.hpp"
#include "dynobs/eval/report.hpp"

namespace dynobs::app {

/// What to study.
struct FaultStudyOptions {
  std::vector<std::string> scenarios = {"table2_pedestrians"};
  std::vector<std::string> methods = {"paper", "dynobs"};
  std::vector<FaultKind> kinds = all_fault_kinds();
  std::vector<double> rates;  ///< the same rates for every kind ("": each kind's defaults)
  int first_seed = 1, seeds = 3;
  std::string duration;           ///< overrides the scenarios' durations (s)
  std::vector<std::string> sets;  ///< scenario overrides (key=value)
  std::string out;                ///< the study's directory: faults.csv, faults.json, faults.png
  bool force = false;             ///< replace a non-empty `out` whole
  int jobs = 0;                   ///< perception runs in parallel (0: one per core)
  bool progress = true;
  bool plot = true;  ///< draw faults.png (needs /usr/bin/python3 with matplotlib)
};

/// One perception run under one fault.
struct FaultRun {
  std::string scenario, method;
  int seed = 0;
  FaultSpec fault;
  int frames = 0;            ///< frames simulated
  int frames_delivered = 0;  ///< frames the perception saw (and that were scored)
  long points_delivered = 0;
  eval::EvalReport report;
};

struct FaultStudyResult {
  FaultStudyOptions options;
  std::vector<FaultRun> runs;  ///< scenario, seed, method, kind, rate order; rate 0 in every kind
  bool plotted = false;        ///< faults.png was drawn
};

/// The rates studied for `kind` under `options`.
std::vector<double> study_rates(const FaultStudyOptions& options, FaultKind kind);

/// The paths the study reads and writes: every scenario's files, then `out` (a directory).
OutputPlan fault_study_outputs(const FaultStudyOptions& options,
                               const std::vector<io::Scenario>& scenarios);

/// Runs the study; with `out`, writes faults.csv, faults.json (and faults.png) into it, staged.
FaultStudyResult run_fault_study(const FaultStudyOptions& options);

/// One row per run: scenario, method, seed, fault, rate, unit, frames, the CLEAR MOT counts
/// and rates.
std::string fault_study_csv(const FaultStudyResult& result);
/// The options, every (scenario, method, fault, rate) cell's MOTA mean ± std over the seeds,
/// and every run.
eval::Json fault_study_json(const FaultStudyResult& result);
/// A readable table: MOTA (%) per fault and rate, one column per (scenario, method).
std::string fault_study_table(const FaultStudyResult& result);

}  // namespace dynobs::app
