#include "overlay_painter.hpp"

#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <vector>

namespace dynobs::render::detail {

static_assert(sizeof(Rgb) == 3, "Rgb must be tightly packed for glColorPointer");
static_assert(sizeof(Eigen::Vector3f) == 12, "Vector3f must be tightly packed for glVertexPointer");

Eigen::Matrix4d frustum_matrix(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2.0 * n / (r - l);
  m(0, 2) = (r + l) / (r - l);
  m(1, 1) = 2.0 * n / (t - b);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2.0 * f * n / (f - n);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d look_at_matrix(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
                               const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = forward.normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d pulled_toward_eye(const Eigen::Matrix4d& view, double fraction) {
  // Scaling eye coordinates by k keeps x/w and y/w (the pixel) and gives the depth of distance
  // k * d: the vertex slides along the ray through the eye.
  Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
  scale.topLeftCorner<3, 3>() *= 1.0 - fraction;
  return scale * view;
}

bool project_point(const GlCamera& cam, int width, int height, const Eigen::Vector3d& world,
                   Eigen::Vector2d* window) {
  const Eigen::Vector4d clip = cam.projection * cam.view * world.homogeneous();
  if (clip.w() <= 1e-9) return false;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  *window = {(nx + 1.0) * 0.5 * width, (ny + 1.0) * 0.5 * height};
  return true;
}

namespace {

void box_edges(const Obb& box, std::vector<Eigen::Vector3f>* v) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    c[i] = box.center + box.axes * s.cwiseProduct(box.size);
  }
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if ((i & bit) == 0) {
        v->push_back(c[i].cast<float>());
        v->push_back(c[i | bit].cast<float>());
      }
    }
  }
}

// Shaft plus two head strokes in the plane facing the camera (`view_dir`: camera forward).
void arrow_lines(const OverlayArrow& a, const Eigen::Vector3f& view_dir,
                 std::vector<Eigen::Vector3f>* v) {
  const Eigen::Vector3f d = a.to - a.from;
  const float len = d.norm();
  if (len < 1e-6f) return;
  const Eigen::Vector3f dir = d / len;
  Eigen::Vector3f side = dir.cross(view_dir);
  if (side.norm() < 1e-3f) side = dir.cross(Eigen::Vector3f::UnitZ());
  if (side.norm() < 1e-3f) side = dir.cross(Eigen::Vector3f::UnitX());
  side.normalize();
  const float head = std::min(0.25f * len, 0.3f);
  v->push_back(a.from);
  v->push_back(a.to);
  for (float sign : {1.0f, -1.0f}) {
    v->push_back(a.to);
    v->push_back(a.to - head * dir + sign * 0.5f * head * side);
  }
}

void draw_lines(const GlApi& gl, const std::vector<Eigen::Vector3f>& v,
                const std::vector<Rgb>& colors) {
  if (v.empty()) return;
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_COLOR_ARRAY);
  gl.glVertexPointer(3, GL_FLOAT, sizeof(Eigen::Vector3f), v.data());
  gl.glColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Rgb), colors.data());
  gl.glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(v.size()));
  gl.glDisableClientState(GL_COLOR_ARRAY);
  gl.glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

void draw_overlay_geometry(const GlApi& gl, void (*bind_buffer)(GLenum, GLuint),
                           const GlCamera& cam, const Overlay& overlay, const PaintStyle& style) {
  gl.glPushAttrib(GL_ALL_ATTRIB_BITS);
  if (bind_buffer != nullptr) bind_buffer(GL_ARRAY_BUFFER, 0);
  for (GLenum cap : {GL_LIGHTING, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_CULL_FACE, GL_BLEND,
                     GL_FOG, GL_NORMALIZE, GL_COLOR_MATERIAL, GL_POINT_SMOOTH, GL_LINE_SMOOTH,
                     GL_STENCIL_TEST, GL_ALPHA_TEST, GL_SCISSOR_TEST}) {
    gl.glDisable(cap);
  }
  if (style.depth_test) {
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LEQUAL);
  } else {
    gl.glDisable(GL_DEPTH_TEST);
  }
  gl.glDepthMask(GL_TRUE);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glPushMatrix();
  gl.glLoadMatrixd(cam.projection.data());
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glPushMatrix();
  gl.glLoadMatrixd(cam.view.data());

  if (style.points && !overlay.points.empty()) {
    gl.glPointSize(style.point_size);
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glVertexPointer(3, GL_FLOAT, sizeof(Eigen::Vector3f), overlay.points.data());
    const bool per_point = overlay.point_colors.size() == overlay.points.size();
    if (per_point) {
      gl.glEnableClientState(GL_COLOR_ARRAY);
      gl.glColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Rgb), overlay.point_colors.data());
    } else {
      gl.glColor3ub(255, 255, 255);
    }
    gl.glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(overlay.points.size()));
    if (per_point) gl.glDisableClientState(GL_COLOR_ARRAY);
    gl.glDisableClientState(GL_VERTEX_ARRAY);
  }

  std::vector<Eigen::Vector3f> lines;
  std::vector<Rgb> line_colors;
  auto add_color = [&](Rgb c) { line_colors.resize(lines.size(), c); };
  if (style.boxes) {
    for (const OverlayBox& b : overlay.boxes) {
      box_edges(b.box, &lines);
      add_color(b.color);
    }
    // Camera forward in the world: the eye looks along -z of the view matrix.
    const Eigen::Vector3f view_dir = -cam.view.block<1, 3>(2, 0).transpose().cast<float>();
    for (const OverlayArrow& a : overlay.arrows) {
      arrow_lines(a, view_dir.normalized(), &lines);
      add_color(a.color);
    }
  }
  if (style.ground_truth) {
    for (const Obb& b : overlay.gt_boxes) {
      box_edges(b, &lines);
      add_color(colors::kGroundTruth);
    }
  }
  gl.glLineWidth(style.line_width);
  draw_lines(gl, lines, line_colors);

  gl.glMatrixMode(GL_MODELVIEW);
  gl.glPopMatrix();
  gl.glMatrixMode(GL_PROJECTION);
  gl.glPopMatrix();
  gl.glPopAttrib();
}

}  // namespace dynobs::render::detail
