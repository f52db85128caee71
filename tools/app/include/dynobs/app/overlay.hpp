// What a video or the live view draws over MuJoCo's picture of a run: the perception's points and
// tracks, the ground truth, the LiDAR-view inset and the HUD. Part of dynobs_app_view.
#pragma once

#include "dynobs/app/draw_options.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/render/overlay.hpp"

namespace dynobs::app {

/// The overlay of one run state: labelled points, tracks (render::add_tracks), HUD, inset.
render::Overlay make_overlay(const StepEvent& event, const OverlayOptions& options);

}  // namespace dynobs::app
