// A run shown live in a GLFW window (dynobs view): pause, single step, speed, orbit, zoom and the
// overlay layers, paced to real time times the playback speed. Part of dynobs_app_view.
#pragma once

#include "dynobs/app/draw_options.hpp"
#include "dynobs/app/run.hpp"

namespace dynobs::app {

/// Runs `scenario` in a window until the run ends, the window is closed or max_frames are shown;
/// returns the number of frames shown.
long view_run(const io::Scenario& scenario, RunOptions run, const ViewOptions& view);

}  // namespace dynobs::app
