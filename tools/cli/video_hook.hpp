// Rendering a run as it goes: the perception overlay of the latest frame over MuJoCo's picture of
// the world, one video frame every 1/fps of simulated time.
#pragma once

#include <memory>
#include <string>

#include "dynobs/app/run.hpp"
#include "dynobs/render/overlay.hpp"

namespace dynobs::cli {

/// What the overlay shows.
struct OverlayOptions {
  bool ground_truth = false;  ///< draw the ground-truth boxes of the moving actors
  bool ground_points = true;  ///< draw ground points (grey)
};

/// The overlay of one run state: labelled points, dynamic OBBs, ids, velocity arrows, HUD, inset.
render::Overlay make_overlay(const app::StepEvent& e, const OverlayOptions& options);

/// Renders a run into an MP4 (and optionally one PNG still at a given time).
class VideoHook {
 public:
  virtual ~VideoHook() = default;
  /// Called after every physics step; renders when a video frame is due.
  virtual void step(const app::StepEvent& e) = 0;
  /// Finishes the file.
  virtual void close() = 0;
};

/// Opens the renderer and the encoder. `still` (optional) is a PNG written at sim time `still_at`.
std::unique_ptr<VideoHook> make_video_hook(const io::Scenario& scenario, const std::string& path,
                                           const std::string& camera, const std::string& size,
                                           int fps = 30, const OverlayOptions& options = {},
                                           const std::string& still = "", double still_at = 0.0);

}  // namespace dynobs::cli
