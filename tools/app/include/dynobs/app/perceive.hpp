// The perception pipeline on a recording directory (dynobs perceive): any recording in the layout
// of dynobs sim, including one converted from a real sensor.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dynobs/app/frame_outputs.hpp"
#include "dynobs/app/sensor_poses.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/perception/config.hpp"

namespace dynobs::app {

/// The perception configuration of a command line: defaults, then a --params file (if not ""),
/// then each key=value, then the method (if not ""); errors name the file or key.
PipelineConfig perception_config(const std::string& params_file,
                                 const std::vector<std::pair<std::string, std::string>>& params,
                                 const std::string& method);

/// Every perception parameter of `config` with its value, in a stable order.
std::vector<std::pair<std::string, std::string>> perception_params(const PipelineConfig& config);

/// Every perception parameter as YAML that --params reads back.
std::string perception_params_yaml(const PipelineConfig& config);

/// A --time-field value (NAME, NAME:UNIT or none); std::invalid_argument naming it otherwise.
io::TimeFieldSpec parse_time_field(const std::string& text);

/// What to perceive and what to write.
struct PerceiveOptions {
  std::string recording;    ///< the recording directory
  std::string tracks_csv;   ///< tracks.csv to write
  std::string labels_dir;   ///< per-point labels per frame, DIR/NNNNNN.pcd ("": none)
  std::string stages_dir;   ///< each stage's cloud per frame ("": none)
  std::string params_file;  ///< the --params file the config came from (an input, never written)
  bool force = false;       ///< replace non-empty labels/stages dirs whole (else refused)
  PipelineConfig config;
  io::ReadOptions read;  ///< time field, zero points, Livox noise tags
  PoseOptions poses;     ///< extrinsic, extrapolation at the ends
  bool progress = true;  ///< progress line on stderr
  bool notes = true;     ///< notes and warnings on stderr
};

/// What the pipeline did.
struct PerceiveResult {
  std::size_t frames = 0, track_rows = 0;
  std::size_t skipped = 0;            ///< frames the poses could not cover (not perceived)
  std::size_t extrapolated = 0;       ///< frames posed partly by extrapolation
  std::vector<std::string> warnings;  ///< what was assumed or skipped, one line each
  TimingSummary timings;
};

/// Runs the pipeline over every frame of the recording and writes the tracks (and labels, stages).
/// The outputs are checked against the inputs first (OutputPlan). Dropped frames are bridged;
/// frames the poses cannot cover, even extrapolated, are skipped; both are warned about
/// (PerceiveResult::warnings, and stderr when `notes`). Errors name the file.
PerceiveResult perceive_recording(const PerceiveOptions& options);

/// Writes DIR/NNNNNN_{filtered,ground,clusters,dynamic}.pcd: the cloud after each stage. The
/// _dynamic file holds each point's label and, as field `tests`, its raw point tests
/// (PointEvidence bits), which the dynobs method's labels (from object decisions) no longer show.
void write_stage_clouds(const std::string& dir, const FrameResult& result);

}  // namespace dynobs::app
