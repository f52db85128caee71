// Live GLFW window showing the same picture as the off-screen renderer, with playback controls.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dynobs/render/camera.hpp"
#include "dynobs/render/overlay.hpp"
#include "dynobs/render/scene_renderer.hpp"

struct mjModel_;
struct mjData_;

namespace dynobs::render {

/// Viewer settings.
struct ViewerConfig {
  std::string title = "dynobs";
  int width = 1280;  ///< initial window size (px)
  int height = 720;
  RenderConfig render;  ///< look of the frames (layers are toggled by keys)
  double min_speed = 1.0 / 16.0;
  double max_speed = 16.0;
  double orbit_deg_per_px = 0.3;  ///< mouse drag sensitivity
  double zoom_per_notch = 0.9;    ///< distance factor per scroll notch
  bool capture_window = false;    ///< keep a read-back of each shown frame (tests, screenshots)
};

/// A window that shows each simulation state with its overlay. Frames are rendered by
/// SceneRenderer (OSMesa, so MuJoCo always runs on one GL platform in the process) and shown with
/// glDrawPixels in the GLFW window. Controls: space pause, N / Right single step, + / - speed,
/// left drag orbit, scroll zoom, P points, B boxes, G ground truth, I LiDAR inset, H HUD,
/// Esc quit. Works under Xvfb.
class Viewer {
 public:
  /// Opens the window. Throws std::runtime_error when there is no display (run under xvfb-run).
  Viewer(const mjModel_* model, CameraSpec camera, ViewerConfig config = {});
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Draws `data` + `overlay`, swaps, handles input. Returns false once the window was closed.
  bool frame(const mjData_* data, const Overlay& overlay);
  /// True while playback is paused (space).
  bool paused() const;
  /// True if a single step was requested (N / Right) and not yet taken.
  bool step_requested() const;
  /// Returns step_requested() and clears it: call once per simulation step while paused.
  bool take_step();
  /// Playback speed factor (1 = real time; + doubles, - halves).
  double speed() const;
  /// Layers currently shown.
  const OverlayLayers& layers() const;
  /// The camera (mouse orbit and zoom modify it).
  const CameraSpec& camera() const;
  /// Frames shown so far.
  int frames_shown() const;
  /// The last frame as rendered (RGB, top row first) and its size.
  const std::vector<std::uint8_t>& last_frame(int* width, int* height) const;
  /// What the last frame drew into the window (RGB, top row first), read back before the swap;
  /// empty unless ViewerConfig::capture_window is set.
  const std::vector<std::uint8_t>& window_capture() const;
  /// Applies a key press as if typed in the window (GLFW key code, e.g. GLFW_KEY_SPACE).
  void press_key(int glfw_key);
  /// Orbits as if the mouse were dragged by (dx, dy) pixels with the left button held.
  void drag(double dx_px, double dy_px);
  /// Zooms as if the wheel turned `notches` (positive: closer).
  void scroll(double notches);
  /// True if an X display can be opened (DISPLAY set and reachable).
  static bool display_available();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::render
