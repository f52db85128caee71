// Rendering a run as it goes (dynobs render, dynobs run --video): the overlay of the latest frame
// over MuJoCo's picture of the world, one video frame every 1/fps of simulated time, and
// optionally one PNG still. Part of dynobs_app_view.
#pragma once

#include "dynobs/app/draw_options.hpp"
#include "dynobs/app/run.hpp"

namespace dynobs::app {

/// Runs `scenario` as run_scenario() does and renders it while it runs. The camera, size and
/// fps are checked before the run starts; a still time after the end of the run is an error.
RunResult run_with_video(const io::Scenario& scenario, RunOptions run, const VideoOptions& video);

}  // namespace dynobs::app
