// Scoring any tracker's tracks.csv against a gt.csv (dynobs score): CLEAR MOT, motion errors,
// detection latency.
#pragma once

#include <functional>
#include <string>

#include "dynobs/eval/report.hpp"

namespace dynobs::app {

/// What to score, how, and where the results go.
struct ScoreOptions {
  std::string gt_csv, tracks_csv;
  double max_dist = 1.0;             ///< T (m): the scenarios' default
  int min_visible_points = 5;        ///< K: the scenarios' default, as dynobs run scores
  bool count_uncertain = false;      ///< tracks labelled uncertain are hypotheses too
  bool ignore_near_occluded = true;  ///< unmatched tracks near occluded actors are excused
  std::string json;                  ///< metrics JSON to write ("": none)
  std::string series;                ///< per-match speed series CSV to write ("": none)
  std::string misses;                ///< per-miss CSV to write ("": none)
  bool strict = false;               ///< the warnings below are errors
};

/// Takes T and K from a run's or recording's meta.yaml (scoring_max_dist,
/// scoring_min_visible_points: what dynobs run scored with) for those not given on the command
/// line (`keep_max_dist`, `keep_k`). Returns what was taken, "" if nothing (no such file or keys).
std::string scoring_from_meta(ScoreOptions& options, const std::string& meta_yaml,
                              bool keep_max_dist, bool keep_k);

/// Reads both files, scores them and writes the requested outputs (checked first: OutputPlan).
/// Nonsense is refused: GT and tracks that share no frame (both non-empty) is an error. Warnings
/// (errors with `strict`), sent to `warn`: a tracks.csv without a `label` column (every track then
/// counts as a dynamic hypothesis, static ones too), track rows at frames gt.csv does not have,
/// and meta.yaml files beside the two that name another scenario or seed.
eval::EvalReport score_files(const ScoreOptions& options,
                             const std::function<void(const std::string&)>& warn = {});

/// The readable table of a report.
std::string report_text(const eval::EvalReport& report);

}  // namespace dynobs::app
