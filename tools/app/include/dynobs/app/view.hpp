// A run shown live in a GLFW window (dynobs view): pause, single step, speed, orbit, zoom and the
// overlay layers, paced to real time times the playback speed. Part of dynobs_app_view.
#pragma once

#include <string>

#include "dynobs/app/run.hpp"

namespace dynobs::app {

/// The window and the playback.
struct ViewOptions {
  std::string camera = "chase";   ///< see render::parse_camera
  std::string size = "1280x720";  ///< window size WIDTHxHEIGHT
  double speed = 1.0;             ///< initial playback speed (1 = real time), > 0
  long max_frames = 0;            ///< close after showing this many frames (0: when done)
};

/// Runs `scenario` in a window until the run ends, the window is closed or max_frames are shown;
/// returns the number of frames shown.
long view_run(const io::Scenario& scenario, RunOptions run, const ViewOptions& view);

}  // namespace dynobs::app
