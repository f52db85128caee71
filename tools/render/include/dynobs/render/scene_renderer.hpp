// Off-screen frames of a MuJoCo world with the perception overlay drawn on top.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "dynobs/render/camera.hpp"
#include "dynobs/render/overlay.hpp"

struct mjModel_;
struct mjData_;

namespace dynobs::render {

/// Settings of SceneRenderer (defaults are the fast look used for videos).
struct RenderConfig {
  float point_size = 3.0f;       ///< overlay point diameter (px)
  float line_width = 2.0f;       ///< box / arrow line width (px)
  double depth_pull = 0.01;      ///< overlay depth as if this fraction closer: surface points win
  bool depth_test = true;        ///< overlay hidden behind world geometry
  double inset_fraction = 0.36;  ///< LiDAR inset height / frame height
  double lidar_hfov_deg = 70.4;  ///< AVIA horizontal FOV (spec sheet)
  double lidar_vfov_deg = 77.2;  ///< AVIA vertical FOV (spec sheet)
  double lidar_range = 12.0;     ///< inset far plane (m), the paper's 0.2-12 m range
  bool shadows = false;          ///< MuJoCo shadows (slow in software GL)
  bool reflections = false;      ///< MuJoCo reflections (slow in software GL)
  int max_geoms = 4000;          ///< mjvScene capacity
  OverlayLayers layers;          ///< which overlay layers are drawn
};

/// Renders mjData states of one model with OSMesa: MuJoCo draws the world, then the overlay is
/// drawn with raw GL using the same camera. Owns its OffscreenContext; one instance per thread.
class SceneRenderer {
 public:
  /// Creates the GL context and MuJoCo's render resources. Throws std::runtime_error.
  SceneRenderer(const mjModel_* model, int width, int height, RenderConfig config = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Renders one frame into `rgb_out` (width*height*3 bytes, top row first).
  void render(const mjData_* data, const CameraSpec& camera, const Overlay& overlay,
              std::vector<std::uint8_t>& rgb_out);

  /// Pixel (column, row from the top) where a world point appears in the last frame's main view;
  /// false when it is behind the camera. Uses the same matrices as the overlay.
  bool project(const Eigen::Vector3d& world, Eigen::Vector2d* pixel) const;

  /// Inset rectangle of the last frame in pixels (x, y from the top-left, width, height);
  /// all zero when no inset was drawn.
  Eigen::Vector4i inset_rect() const;

  /// Frame width (px).
  int width() const;
  /// Frame height (px).
  int height() const;
  /// Mutable settings (take effect on the next render).
  RenderConfig& config();
  /// GL_RENDERER string of the context.
  const char* gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::render
