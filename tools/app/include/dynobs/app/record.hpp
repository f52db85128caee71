// Simulating a scenario into a recording directory (dynobs sim): PCD frames, TUM poses, gt.csv,
// frames.csv, meta.yaml.
#pragma once

#include <string>

#include "dynobs/io/scenario.hpp"

namespace dynobs::app {

/// Where and how to record.
struct RecordOptions {
  std::string out_dir;   ///< the recording directory (created; new or empty unless `force`)
  bool force = false;    ///< replace a non-empty out_dir whole (else refused)
  int threads = 0;       ///< ray-casting threads (0: the sensor's; the output is the same)
  bool progress = true;  ///< progress line on stderr
};

/// What was recorded.
struct RecordResult {
  int frames = 0;
  long points = 0;
};

/// Simulates `scenario` and writes its recording directory (every file atomically); the
/// directory is checked against the scenario's files first (OutputPlan).
RecordResult record_scenario(const io::Scenario& scenario, const RecordOptions& options);

}  // namespace dynobs::app
