// The live viewer under a private Xvfb server (skipped where Xvfb is not installed).
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "dynobs/render/viewer.hpp"
#include "test_scene.hpp"

namespace dynobs::render {
namespace {

namespace fs = std::filesystem;

// Starts `Xvfb :N` on the first free display number and stops it (by its pid) on destruction.
class PrivateXvfb {
 public:
  PrivateXvfb() {
    if (!fs::exists("/usr/bin/Xvfb")) return;
    for (int n = 91; n < 160 && pid_ <= 0; ++n) {
      const std::string sock = "/tmp/.X11-unix/X" + std::to_string(n);
      const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
      if (fs::exists(sock) || fs::exists(lock)) continue;
      const std::string display = ":" + std::to_string(n);
      const pid_t pid = fork();
      if (pid < 0) break;
      if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execl("/usr/bin/Xvfb", "Xvfb", display.c_str(), "-screen", "0", "640x480x24", "-nolisten",
              "tcp", static_cast<char*>(nullptr));
        _exit(127);
      }
      // Wait (up to 10 s) for the server's socket; give up on this number if it exits.
      bool reaped = false;
      for (int i = 0; i < 200; ++i) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) {  // ours exited: display taken
          reaped = true;
          break;
        }
        if (fs::exists(sock)) {
          pid_ = pid;
          display_ = display;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (pid_ <= 0 && !reaped) {  // never signal a pid we already reaped
        kill(pid, SIGTERM);
        waitpid(pid, nullptr, 0);
      }
    }
  }
  ~PrivateXvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool running() const { return pid_ > 0; }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

TEST(RenderViewer, WithoutADisplayTheErrorSaysWhatToDo) {
  testing::TestWorld world;
  const char* old = std::getenv("DISPLAY");
  const std::string saved = old != nullptr ? old : "";
  unsetenv("DISPLAY");
  try {
    Viewer viewer(world.m, parse_camera("top"));
    FAIL() << "a viewer opened without a display";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(Viewer::display_available());
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}

TEST(RenderViewer, OpensRendersAndFollowsTheControlsUnderXvfb) {
  PrivateXvfb xvfb;
  if (!xvfb.running()) GTEST_SKIP() << "Xvfb is not installed (/usr/bin/Xvfb) or did not start";
  setenv("DISPLAY", xvfb.display().c_str(), 1);
  ASSERT_TRUE(Viewer::display_available());
  testing::TestWorld world;
  {
    ViewerConfig cfg;
    cfg.width = 320;
    cfg.height = 240;
    cfg.capture_window = true;
    Viewer viewer(world.m, parse_camera("fixed:3,0,0.8,6,0,-15"), cfg);
    Overlay ov;
    ov.add_point(Eigen::Vector3f(2.75f, 1.0f, 0.9f), colors::kDynamic);
    ov.hud = {"viewer test"};
    for (int i = 0; i < 3; ++i) {
      mj_step(world.m, world.d);
      EXPECT_TRUE(viewer.frame(world.d, ov));
    }
    EXPECT_EQ(viewer.frames_shown(), 3);
    // The window shows exactly the rendered frame (same orientation), and it is not blank.
    int fw = 0, fh = 0;
    const std::vector<std::uint8_t> rendered = viewer.last_frame(&fw, &fh);
    const std::vector<std::uint8_t> shown = viewer.window_capture();
    EXPECT_EQ(fw, 320);
    EXPECT_EQ(fh, 240);
    ASSERT_EQ(shown.size(), rendered.size());
    EXPECT_TRUE(shown == rendered) << "window content differs from the rendered frame";
    int lit = 0;
    for (std::uint8_t v : shown) lit += v > 40;
    EXPECT_GT(lit, static_cast<int>(shown.size() / 10));

    EXPECT_FALSE(viewer.paused());
    viewer.press_key(GLFW_KEY_SPACE);
    EXPECT_TRUE(viewer.paused());
    EXPECT_FALSE(viewer.step_requested());
    viewer.press_key(GLFW_KEY_N);
    EXPECT_TRUE(viewer.take_step());
    EXPECT_FALSE(viewer.take_step());
    viewer.press_key(GLFW_KEY_RIGHT);
    EXPECT_TRUE(viewer.step_requested());
    EXPECT_DOUBLE_EQ(viewer.speed(), 1.0);
    viewer.press_key(GLFW_KEY_EQUAL);
    EXPECT_DOUBLE_EQ(viewer.speed(), 2.0);
    viewer.press_key(GLFW_KEY_MINUS);
    viewer.press_key(GLFW_KEY_KP_SUBTRACT);
    EXPECT_DOUBLE_EQ(viewer.speed(), 0.5);
    for (int i = 0; i < 10; ++i) viewer.press_key(GLFW_KEY_MINUS);
    EXPECT_DOUBLE_EQ(viewer.speed(), 1.0 / 16.0);
    EXPECT_TRUE(viewer.layers().points);
    viewer.press_key(GLFW_KEY_P);
    viewer.press_key(GLFW_KEY_B);
    viewer.press_key(GLFW_KEY_G);
    EXPECT_FALSE(viewer.layers().points);
    EXPECT_FALSE(viewer.layers().boxes);
    EXPECT_FALSE(viewer.layers().ground_truth);
    EXPECT_TRUE(viewer.frame(world.d, ov));  // renders with the layers off

    // Orbit: 0.3 deg per pixel; zoom: x0.9 per notch from the distance in use.
    viewer.drag(100.0, -50.0);
    EXPECT_NEAR(viewer.camera().azimuth, 0.0 - 30.0, 1e-9);
    EXPECT_NEAR(viewer.camera().elevation, -15.0 + 15.0, 1e-9);
    viewer.drag(0.0, 1000.0);
    EXPECT_NEAR(viewer.camera().elevation, -90.0, 1e-9);  // clamped
    viewer.scroll(2.0);
    EXPECT_NEAR(viewer.camera().distance, 6.0 * 0.81, 1e-9);
    EXPECT_TRUE(viewer.frame(world.d, ov));
    viewer.press_key(GLFW_KEY_SPACE);
    EXPECT_FALSE(viewer.paused());
    viewer.press_key(GLFW_KEY_ESCAPE);
    EXPECT_FALSE(viewer.frame(world.d, ov));
    EXPECT_EQ(viewer.frames_shown(), 5);
  }
  unsetenv("DISPLAY");
}

}  // namespace
}  // namespace dynobs::render
