// What the drawing commands (dynobs render, dynobs run --video, dynobs view) are asked to draw:
// plain option structs, so that the commands can fill them without the rendering stack
// (see draw.hpp).
#pragma once

#include <string>

namespace dynobs::app {

/// What the overlay shows.
struct OverlayOptions {
  bool ground_truth = false;  ///< draw the ground-truth boxes of the moving actors
  bool ground_points = true;  ///< draw ground points (grey)
};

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

/// The window and the playback.
struct ViewOptions {
  std::string camera = "chase";   ///< see render::parse_camera
  std::string size = "1280x720";  ///< window size WIDTHxHEIGHT
  double speed = 1.0;             ///< initial playback speed (1 = real time), > 0
  long max_frames = 0;            ///< close after showing this many frames (0: when done)
};

}  // namespace dynobs::app
