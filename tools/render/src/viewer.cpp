#include "dynobs/render/viewer.hpp"

#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "gl_api.hpp"

namespace dynobs::render {
namespace {

void* glfw_proc(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

// glfwInit/glfwTerminate are process-wide: count the viewers using GLFW.
int g_glfw_users = 0;

bool acquire_glfw() {
  if (g_glfw_users == 0 && glfwInit() != GLFW_TRUE) return false;
  ++g_glfw_users;
  return true;
}

void release_glfw() {
  if (--g_glfw_users == 0) glfwTerminate();
}

}  // namespace

struct Viewer::Impl {
  const mjModel* model = nullptr;
  ViewerConfig config;
  CameraSpec camera;
  GLFWwindow* window = nullptr;
  detail::GlApi gl;
  std::unique_ptr<SceneRenderer> renderer;
  std::vector<std::uint8_t> rgb, capture, bottom_up;
  bool paused = false, step = false, dragging = false;
  double speed = 1.0, last_x = 0.0, last_y = 0.0;
  double resolved_distance = 5.0;
  int frames = 0;
  std::string shown_title;

  void key(int k) {
    switch (k) {
      case GLFW_KEY_SPACE:
        paused = !paused;
        break;
      case GLFW_KEY_N:
      case GLFW_KEY_RIGHT:
        step = true;
        break;
      case GLFW_KEY_EQUAL:  // '+' shares its key with '=' on US layouts
      case GLFW_KEY_KP_ADD:
        speed = std::min(config.max_speed, speed * 2.0);
        break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT:
        speed = std::max(config.min_speed, speed / 2.0);
        break;
      case GLFW_KEY_P:
        config.render.layers.points = !config.render.layers.points;
        break;
      case GLFW_KEY_B:
        config.render.layers.boxes = !config.render.layers.boxes;
        break;
      case GLFW_KEY_G:
        config.render.layers.ground_truth = !config.render.layers.ground_truth;
        break;
      case GLFW_KEY_I:
        config.render.layers.inset = !config.render.layers.inset;
        break;
      case GLFW_KEY_H:
        config.render.layers.hud = !config.render.layers.hud;
        break;
      case GLFW_KEY_ESCAPE:
        if (window != nullptr) glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
      default:
        break;
    }
  }

  void orbit(double dx, double dy) {
    camera.azimuth -= dx * config.orbit_deg_per_px;
    camera.elevation = std::clamp(camera.elevation - dy * config.orbit_deg_per_px, -90.0, 90.0);
  }

  void zoom(double notches) {
    if (camera.distance <= 0.0) camera.distance = resolved_distance;
    camera.distance =
        std::clamp(camera.distance * std::pow(config.zoom_per_notch, notches), 0.2, 1e4);
  }

  static Impl* self(GLFWwindow* w) { return static_cast<Impl*>(glfwGetWindowUserPointer(w)); }

  void install_callbacks() {
    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, [](GLFWwindow* w, int k, int, int action, int) {
      if (action == GLFW_PRESS || action == GLFW_REPEAT) self(w)->key(k);
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
      if (button != GLFW_MOUSE_BUTTON_LEFT) return;
      Impl* s = self(w);
      s->dragging = action == GLFW_PRESS;
      glfwGetCursorPos(w, &s->last_x, &s->last_y);
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
      Impl* s = self(w);
      if (s->dragging) s->orbit(x - s->last_x, y - s->last_y);
      s->last_x = x;
      s->last_y = y;
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double yoff) { self(w)->zoom(yoff); });
  }

  // Copies the window's back buffer (what was just drawn) into `capture`, top row first.
  void read_back(int w, int h) {
    const size_t row = static_cast<size_t>(w) * 3;
    bottom_up.resize(row * h);
    gl.glReadBuffer(GL_BACK);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    capture.resize(bottom_up.size());
    for (int y = 0; y < h; ++y) {
      std::copy_n(bottom_up.data() + static_cast<size_t>(h - 1 - y) * row, row,
                  capture.data() + static_cast<size_t>(y) * row);
    }
  }

  void update_title() {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s  |  %s  |  speed %gx", config.title.c_str(),
                  paused ? "paused" : "playing", speed);
    if (shown_title != buf) {
      glfwSetWindowTitle(window, buf);
      shown_title = buf;
    }
  }
};

Viewer::Viewer(const mjModel* model, CameraSpec camera, ViewerConfig config)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  if (model == nullptr) throw std::invalid_argument("Viewer: model is null");
  s.model = model;
  s.config = config;
  s.camera = camera;
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error("Viewer: no X display (DISPLAY is not set); run under xvfb-run -a");
  }
  if (!acquire_glfw()) {
    throw std::runtime_error(std::string("Viewer: cannot initialise GLFW on display ") + display);
  }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  s.window = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
  if (s.window == nullptr) {
    release_glfw();
    throw std::runtime_error(std::string("Viewer: cannot create a ") +
                             std::to_string(config.width) + "x" + std::to_string(config.height) +
                             " OpenGL window on display " + display);
  }
  try {
    glfwMakeContextCurrent(s.window);
    glfwSwapInterval(0);
    s.gl = detail::load_gl_api(&glfw_proc);
    glfwMakeContextCurrent(nullptr);
    s.install_callbacks();
  } catch (...) {
    glfwDestroyWindow(s.window);
    release_glfw();
    throw;
  }
}

Viewer::~Viewer() {
  if (!impl_ || impl_->window == nullptr) return;
  impl_->renderer.reset();
  glfwDestroyWindow(impl_->window);
  release_glfw();
}

bool Viewer::frame(const mjData* data, const Overlay& overlay) {
  Impl& s = *impl_;
  glfwPollEvents();
  if (glfwWindowShouldClose(s.window)) return false;
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(s.window, &fw, &fh);
  if (fw < 16 || fh < 16) return true;  // minimised
  if (!s.renderer || s.renderer->width() != fw || s.renderer->height() != fh) {
    s.renderer = std::make_unique<SceneRenderer>(s.model, fw, fh, s.config.render);
  }
  s.renderer->config() = s.config.render;
  mjvCamera resolved;
  apply_camera(s.camera, s.model, data, &resolved);
  s.resolved_distance = resolved.distance;
  s.renderer->render(data, s.camera, overlay, s.rgb);  // makes the OSMesa context current

  glfwMakeContextCurrent(s.window);
  const detail::GlApi& gl = s.gl;
  gl.glViewport(0, 0, fw, fh);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glDisable(GL_DEPTH_TEST);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Rows are top-down: start at the top-left corner and draw downwards.
  gl.glRasterPos2i(-1, 1);
  gl.glPixelZoom(1.0f, -1.0f);
  gl.glDrawPixels(fw, fh, GL_RGB, GL_UNSIGNED_BYTE, s.rgb.data());
  if (s.config.capture_window) s.read_back(fw, fh);
  glfwSwapBuffers(s.window);
  glfwMakeContextCurrent(nullptr);
  s.update_title();
  ++s.frames;
  return !glfwWindowShouldClose(s.window);
}

bool Viewer::paused() const {
  return impl_->paused;
}
bool Viewer::step_requested() const {
  return impl_->step;
}
bool Viewer::take_step() {
  const bool was = impl_->step;
  impl_->step = false;
  return was;
}
double Viewer::speed() const {
  return impl_->speed;
}
const OverlayLayers& Viewer::layers() const {
  return impl_->config.render.layers;
}
const CameraSpec& Viewer::camera() const {
  return impl_->camera;
}
int Viewer::frames_shown() const {
  return impl_->frames;
}
void Viewer::press_key(int glfw_key) {
  impl_->key(glfw_key);
}
void Viewer::drag(double dx_px, double dy_px) {
  impl_->orbit(dx_px, dy_px);
}
void Viewer::scroll(double notches) {
  impl_->zoom(notches);
}

const std::vector<std::uint8_t>& Viewer::last_frame(int* width, int* height) const {
  *width = impl_->renderer ? impl_->renderer->width() : 0;
  *height = impl_->renderer ? impl_->renderer->height() : 0;
  return impl_->rgb;
}

const std::vector<std::uint8_t>& Viewer::window_capture() const {
  return impl_->capture;
}

bool Viewer::display_available() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') return false;
  if (!acquire_glfw()) return false;
  release_glfw();
  return true;
}

}  // namespace dynobs::render
