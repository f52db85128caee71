#include "dynobs/render/scene_renderer.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "dynobs/render/offscreen_context.hpp"
#include "gl_api.hpp"
#include "overlay_painter.hpp"

namespace dynobs::render {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Eigen::Vector3d vec3(const float v[3]) {
  return {v[0], v[1], v[2]};
}

}  // namespace

struct SceneRenderer::Impl {
  const mjModel* model = nullptr;
  RenderConfig config;
  OffscreenContext ctx;
  detail::GlApi gl;
  PFNGLBINDBUFFERPROC bind_buffer = nullptr;
  mjvScene scene;
  mjrContext con;
  mjvOption option;
  mjvCamera camera;
  detail::GlCamera main_camera;
  Eigen::Vector4i inset{0, 0, 0, 0};

  Impl(const mjModel* m, int w, int h, RenderConfig cfg) : model(m), config(cfg), ctx(w, h) {
    gl = detail::load_gl_api(&OffscreenContext::get_proc_address);
    bind_buffer =
        reinterpret_cast<PFNGLBINDBUFFERPROC>(OffscreenContext::get_proc_address("glBindBuffer"));
    mjv_defaultScene(&scene);
    mjr_defaultContext(&con);
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mjv_makeScene(m, &scene, config.max_geoms);
    mjr_makeContext(m, &con, mjFONTSCALE_150);
    if (!con.windowAvailable) {
      mjr_freeContext(&con);
      mjv_freeScene(&scene);
      throw std::runtime_error("SceneRenderer: OSMesa context has no default framebuffer");
    }
    mjr_setBuffer(mjFB_WINDOW, &con);
  }

  ~Impl() {
    try {
      ctx.make_current();  // MuJoCo frees its GL objects in the current context
      mjr_freeContext(&con);
    } catch (const std::exception&) {
      // The context is gone with OffscreenContext anyway; never throw from a destructor.
    }
    mjv_freeScene(&scene);
  }

  void draw_inset(const Overlay& overlay, const detail::PaintStyle& style) {
    const int W = ctx.width(), H = ctx.height();
    const double th = std::tan(0.5 * config.lidar_vfov_deg * kDegToRad);
    const double tw = std::tan(0.5 * config.lidar_hfov_deg * kDegToRad);
    const int h = static_cast<int>(std::lround(config.inset_fraction * H));
    const int w = static_cast<int>(std::lround(h * tw / th));
    const int margin = std::max(4, H / 60);
    if (h < 16 || w < 16 || w + 2 * margin > W || h + 2 * margin > H) return;
    const int x = W - w - margin, y_gl = margin;
    inset = {x, H - y_gl - h, w, h};

    const Pose& pose = *overlay.sensor;
    const Eigen::Matrix3d R = pose.q.normalized().toRotationMatrix();
    detail::GlCamera cam;
    const double near = 0.1;
    cam.projection = detail::frustum_matrix(-near * tw, near * tw, -near * th, near * th, near,
                                            config.lidar_range * 1.5);
    cam.view = detail::look_at_matrix(pose.p, R.col(0), R.col(2));

    gl.glEnable(GL_SCISSOR_TEST);
    gl.glScissor(x, y_gl, w, h);
    gl.glViewport(x, y_gl, w, h);
    gl.glClearColor(0.07f, 0.07f, 0.09f, 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glDisable(GL_SCISSOR_TEST);
    detail::PaintStyle inset_style = style;
    inset_style.depth_test = true;
    detail::draw_overlay_geometry(gl, bind_buffer, cam, overlay, inset_style);

    // Border and title, in the inset's own [0,1] coordinates.
    gl.glPushAttrib(GL_ALL_ATTRIB_BITS);
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDisable(GL_LIGHTING);
    gl.glDisable(GL_TEXTURE_2D);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadIdentity();
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glLineWidth(2.0f);
    gl.glColor3ub(220, 220, 220);
    gl.glBegin(GL_LINE_LOOP);
    gl.glVertex2f(-0.997f, -0.997f);
    gl.glVertex2f(0.997f, -0.997f);
    gl.glVertex2f(0.997f, 0.997f);
    gl.glVertex2f(-0.997f, 0.997f);
    gl.glEnd();
    gl.glPopAttrib();
    const float title_y = 1.0f - static_cast<float>(con.charHeight + 6) / static_cast<float>(h);
    mjr_text(mjFONT_NORMAL, "LiDAR view", &con, 0.03f, title_y, 0.9f, 0.9f, 0.9f);
    gl.glViewport(0, 0, W, H);
  }

  void draw_labels(const Overlay& overlay) {
    const int W = ctx.width(), H = ctx.height();
    for (const OverlayLabel& label : overlay.labels) {
      Eigen::Vector2d px;
      if (!detail::project_point(main_camera, W, H, label.position.cast<double>(), &px)) continue;
      if (px.x() < 0 || px.y() < 0 || px.x() >= W || px.y() >= H) continue;
      mjr_text(mjFONT_NORMAL, label.text.c_str(), &con, static_cast<float>(px.x() / W),
               static_cast<float>(px.y() / H), label.color.r / 255.0f, label.color.g / 255.0f,
               label.color.b / 255.0f);
    }
  }
};

SceneRenderer::SceneRenderer(const mjModel* model, int width, int height, RenderConfig config) {
  if (model == nullptr) throw std::invalid_argument("SceneRenderer: model is null");
  impl_ = std::make_unique<Impl>(model, width, height, config);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::render(const mjData* data, const CameraSpec& camera, const Overlay& overlay,
                           std::vector<std::uint8_t>& rgb_out) {
  Impl& s = *impl_;
  s.ctx.make_current();
  const RenderConfig& cfg = s.config;
  const int W = s.ctx.width(), H = s.ctx.height();

  apply_camera(camera, s.model, data, &s.camera);
  // mjv_updateScene takes a non-const mjData but only reads it without a perturbation.
  mjv_updateScene(s.model, const_cast<mjData*>(data), &s.option, nullptr, &s.camera, mjCAT_ALL,
                  &s.scene);
  s.scene.flags[mjRND_SHADOW] = cfg.shadows ? 1 : 0;
  s.scene.flags[mjRND_REFLECTION] = cfg.reflections ? 1 : 0;
  s.scene.flags[mjRND_SKYBOX] = 0;
  const mjrRect viewport{0, 0, W, H};
  mjr_setBuffer(mjFB_WINDOW, &s.con);
  mjr_render(viewport, &s.scene, &s.con);

  // The overlay uses MuJoCo's own (averaged) GL camera, projected exactly as mjr_render does.
  const mjvGLCamera gc = mjv_averageCamera(&s.scene.camera[0], &s.scene.camera[1]);
  const double halfwidth = 0.5 * static_cast<double>(W) / H * (gc.frustum_top - gc.frustum_bottom);
  s.main_camera.projection =
      detail::frustum_matrix(gc.frustum_center - halfwidth, gc.frustum_center + halfwidth,
                             gc.frustum_bottom, gc.frustum_top, gc.frustum_near, gc.frustum_far);
  s.main_camera.view = detail::look_at_matrix(vec3(gc.pos), vec3(gc.forward), vec3(gc.up));

  detail::PaintStyle style;
  style.point_size = cfg.point_size;
  style.line_width = cfg.line_width;
  style.depth_test = cfg.depth_test;
  style.points = cfg.layers.points;
  style.boxes = cfg.layers.boxes;
  style.ground_truth = cfg.layers.ground_truth;
  detail::GlCamera biased = s.main_camera;
  biased.view = detail::pulled_toward_eye(s.main_camera.view, cfg.depth_pull);
  s.gl.glViewport(0, 0, W, H);
  detail::draw_overlay_geometry(s.gl, s.bind_buffer, biased, overlay, style);
  if (cfg.layers.boxes) s.draw_labels(overlay);

  s.inset = {0, 0, 0, 0};
  if (cfg.layers.inset && overlay.sensor) s.draw_inset(overlay, style);
  if (cfg.layers.hud && !overlay.hud.empty()) {
    std::string text;
    for (const std::string& line : overlay.hud) {
      if (!text.empty()) text += '\n';
      text += line;
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &s.con);
  }
  s.gl.glFinish();

  // OSMesa stores rows top-down (OSMESA_Y_UP = 0): drop alpha, no flip needed.
  const size_t n = static_cast<size_t>(W) * H;
  rgb_out.resize(n * 3);
  const std::uint8_t* src = s.ctx.pixels();
  std::uint8_t* dst = rgb_out.data();
  for (size_t i = 0; i < n; ++i) {
    dst[3 * i + 0] = src[4 * i + 0];
    dst[3 * i + 1] = src[4 * i + 1];
    dst[3 * i + 2] = src[4 * i + 2];
  }
}

bool SceneRenderer::project(const Eigen::Vector3d& world, Eigen::Vector2d* pixel) const {
  Eigen::Vector2d win;
  if (!detail::project_point(impl_->main_camera, width(), height(), world, &win)) return false;
  *pixel = {win.x(), height() - win.y()};
  return true;
}

Eigen::Vector4i SceneRenderer::inset_rect() const {
  return impl_->inset;
}
int SceneRenderer::width() const {
  return impl_->ctx.width();
}
int SceneRenderer::height() const {
  return impl_->ctx.height();
}
RenderConfig& SceneRenderer::config() {
  return impl_->config;
}
const char* SceneRenderer::gl_renderer() const {
  return impl_->ctx.renderer();
}

}  // namespace dynobs::render
