// Rendering a run as it goes (dynobs render, dynobs run --video): the overlay of the latest frame
// over MuJoCo's picture of the world, one video frame every 1/fps of simulated time, and
// optionally one PNG still. Part of dynobs_app_view.
#pragma once

#include <string>

#include "dynobs/app/overlay.hpp"
#include "dynobs/app/run.hpp"

namespace dynobs::app {

/// What to render and where.
struct VideoOptions {
  std::string path;               ///< MP4 to write ("": none, e.g. only a still)
  std::string camera = "chase";   ///< see render::parse_camera
  std::string size = "1280x720";  ///< WIDTHxHEIGHT
  int fps = 30;                   ///< video frames per simulated second
  OverlayOptions overlay;         ///< what is drawn over the world
  std::string still;              ///< PNG of one frame ("": none)
  double still_at = 5.0;          ///< sim time of the still (s)
};

/// Runs `scenario` as run_scenario() does and renders it while it runs. The camera, size and
/// fps are checked before the run starts; a still time after the end of the run is an error.
RunResult run_with_video(const io::Scenario& scenario, RunOptions run, const VideoOptions& video);

}  // namespace dynobs::app
