// Raw-GL drawing of an Overlay (points as vertex arrays, boxes and arrows as GL_LINES) with given
// projection and view matrices. Internal to dynobs_render.
#pragma once

#include <Eigen/Core>

#include "dynobs/render/overlay.hpp"
#include "gl_api.hpp"

namespace dynobs::render::detail {

/// OpenGL-convention camera: column-major projection and world->eye matrices.
struct GlCamera {
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
};

/// glFrustum's matrix.
Eigen::Matrix4d frustum_matrix(double left, double right, double bottom, double top, double near,
                               double far);

/// gluLookAt's matrix from an eye position, a forward direction and an up direction.
Eigen::Matrix4d look_at_matrix(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
                               const Eigen::Vector3d& up);

/// World->eye matrix that moves every vertex along its own viewing ray toward the eye by
/// `fraction` of its distance: pixels are unchanged, depth is as if the vertex were closer.
Eigen::Matrix4d pulled_toward_eye(const Eigen::Matrix4d& view, double fraction);

/// Window coordinates (x right, y up, in [0,w]x[0,h]) of a world point; false if behind.
bool project_point(const GlCamera& cam, int width, int height, const Eigen::Vector3d& world,
                   Eigen::Vector2d* window);

/// What draw_overlay_geometry draws.
struct PaintStyle {
  float point_size = 3.0f;
  float line_width = 2.0f;
  bool depth_test = true;
  bool points = true;
  bool boxes = true;  ///< boxes and arrows
  bool ground_truth = true;
};

/// Draws points, boxes, ground-truth boxes and arrows with the camera's matrices (restores GL
/// attribute state afterwards). `bind_buffer` may be null (no VBO to unbind).
void draw_overlay_geometry(const GlApi& gl, void (*bind_buffer)(GLenum, GLuint),
                           const GlCamera& cam, const Overlay& overlay, const PaintStyle& style);

}  // namespace dynobs::render::detail
