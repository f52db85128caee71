#include "dynobs/app/view.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "dynobs/app/overlay.hpp"
#include "dynobs/render/camera.hpp"
#include "dynobs/render/viewer.hpp"

namespace dynobs::app {

namespace {
struct WindowClosed {};
}  // namespace

long view_run(const io::Scenario& scenario, RunOptions run, const ViewOptions& view) {
  const auto camera = render::parse_camera(view.camera);
  const auto size = render::parse_size(view.size);
  if (!(view.speed > 0)) throw std::invalid_argument("--speed must be > 0");
  std::unique_ptr<render::Viewer> viewer;
  OverlayOptions oo;
  oo.ground_truth = true;
  const auto wall0 = std::chrono::steady_clock::now();
  double sim_at_sync = 0, wall_at_sync = 0, last_speed = 0, last_draw = -1;
  run.on_step = [&](const StepEvent& e) {
    if (!viewer) {
      render::ViewerConfig vc;
      vc.width = size.width;
      vc.height = size.height;
      vc.title = "dynobs view " + scenario.name();
      viewer = std::make_unique<render::Viewer>(e.sim.world().model(), camera, vc);
      for (double s = 1.0; s < view.speed * 0.99; s *= 2) viewer->press_key('=');
    }
    auto wall = [&]() {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    // While paused, keep drawing until a single step is requested or playback resumes.
    while (viewer->paused() && !viewer->take_step()) {
      if (!viewer->frame(e.sim.world().data(), make_overlay(e, oo))) throw WindowClosed{};
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      sim_at_sync = e.sim.time();
      wall_at_sync = wall();
    }
    if (viewer->speed() != last_speed) {
      last_speed = viewer->speed();
      sim_at_sync = e.sim.time();
      wall_at_sync = wall();
    }
    if (e.sim.time() - last_draw < 1.0 / 30.0 && !e.new_frame) return;
    last_draw = e.sim.time();
    if (!viewer->frame(e.sim.world().data(), make_overlay(e, oo))) throw WindowClosed{};
    if (view.max_frames > 0 && viewer->frames_shown() >= view.max_frames) throw WindowClosed{};
    // Pace the simulation to real time times the playback speed.
    const double ahead = (e.sim.time() - sim_at_sync) / last_speed - (wall() - wall_at_sync);
    if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(ahead, 0.5)));
  };
  try {
    run_scenario(scenario, run);
  } catch (const WindowClosed&) {
  }
  return viewer ? viewer->frames_shown() : 0;
}

}  // namespace dynobs::app
