// Conversions between the simulator's, the perception's and the file formats' types.
#pragma once

#include <vector>

#include "dynobs/io/gt.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/sim/simulation.hpp"

namespace dynobs::app {

/// The ground-truth rows of one simulated frame (frame = scan index, time = frame end).
std::vector<io::GtRow> gt_rows(const sim::SimFrame& frame);

/// The track rows of one perceived frame.
std::vector<io::TrackRow> track_rows(int frame, double time, const std::vector<Track>& tracks);

/// meta.yaml of a recording of `scenario` written to `dir` (deterministic: no dates, no host
/// names; the scenario and scene files as paths relative to `dir`, so that the recording can move
/// together with its sources).
io::Meta recording_meta(const io::Scenario& scenario, const sim::LidarConfig& lidar,
                        const std::string& dir);

}  // namespace dynobs::app
