// The perception pipeline on a recording directory (dynobs perceive): any recording in the layout
// of dynobs sim, including one converted from a real sensor.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dynobs/app/frame_outputs.hpp"
#include "dynobs/perception/config.hpp"

namespace dynobs::app {

/// The perception configuration of a command line: defaults, then a --params file (if not ""),
/// then each key=value, then the method (if not ""); errors name the file or key.
PipelineConfig perception_config(const std::string& params_file,
                                 const std::vector<std::pair<std::string, std::string>>& params,
                                 const std::string& method);

/// Every perception parameter of `config` with its value, in a stable order.
std::vector<std::pair<std::string, std::string>> perception_params(const PipelineConfig& config);

/// What to perceive and what to write.
struct PerceiveOptions {
  std::string recording;    ///< the recording directory
  std::string tracks_csv;   ///< tracks.csv to write
  std::string labels_dir;   ///< per-point labels per frame, DIR/NNNNNN.pcd ("": none)
  std::string stages_dir;   ///< each stage's cloud per frame ("": none)
  std::string params_file;  ///< the --params file the config came from (an input, never written)
  bool force = false;       ///< replace non-empty labels/stages dirs whole (else refused)
  PipelineConfig config;
  bool progress = true;  ///< progress line (and notes) on stderr
};

/// What the pipeline did.
struct PerceiveResult {
  std::size_t frames = 0, track_rows = 0;
  TimingSummary timings;
};

/// Runs the pipeline over every frame of the recording and writes the tracks (and labels, stages).
/// The outputs are checked against the inputs first (OutputPlan). Dropped frames are bridged
/// (and noted on stderr); errors name the frame file.
PerceiveResult perceive_recording(const PerceiveOptions& options);

/// Writes DIR/NNNNNN_{filtered,ground,clusters,dynamic}.pcd: the cloud after each stage.
void write_stage_clouds(const std::string& dir, const FrameResult& result);

}  // namespace dynobs::app
