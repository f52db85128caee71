// dynobs view SCENARIO: the run live in a GLFW window (pause, step, speed, orbit, zoom, layers).
#include <chrono>
#include <iostream>
#include <thread>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/render/camera.hpp"
#include "dynobs/render/viewer.hpp"
#include "video_hook.hpp"

namespace dynobs::cli {
namespace {

struct WindowClosed {};

int run_view(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs view SCENARIO [--camera C] [--size WxH] [--method M] [--speed X] "
      "[--max-frames N] [--seed N] ...\n\n"
      "Shows the run live in a window, with the same overlay as dynobs render.\n"
      "controls: space pause, N or Right single step (while paused), + / - speed up / down,\n"
      "          left drag orbit, scroll zoom, P points, B boxes, G ground truth, I LiDAR inset, H "
      "HUD, Esc quit\n\n"
      "options:\n"
      "  --camera C       as for dynobs render (default chase)\n"
      "  --size WxH       window size (default 1280x720)\n"
      "  --method M       perception method (default paper)\n"
      "  --speed X        initial playback speed (1 = real time)\n"
      "  --max-frames N   close after showing N frames (for scripted use)\n"
      "  --seed N, --duration S, --set key=value   scenario overrides\n");
  args.option("camera")
      .option("size")
      .option("method")
      .option("speed")
      .option("max-frames")
      .option("seed")
      .option("duration")
      .option("set");
  if (!args.parse(argv)) return 0;
  const auto scenario = app::load_scenario_with(args.positional(0, "SCENARIO"), args.get("seed"),
                                                args.get("duration"), args.all("set"));
  const auto camera = render::parse_camera(args.get("camera", "chase"));
  const auto size = render::parse_size(args.get("size", "1280x720"));
  const long max_frames = args.get_int("max-frames", 0);
  const double initial_speed = args.get_double("speed", 1.0);
  if (!(initial_speed > 0)) throw UsageError("--speed must be > 0");
  std::unique_ptr<render::Viewer> viewer;
  OverlayOptions oo;
  oo.ground_truth = true;
  const auto wall0 = std::chrono::steady_clock::now();
  double sim_at_sync = 0, wall_at_sync = 0, last_speed = 0, last_draw = -1;
  app::RunOptions ro;
  ro.method = args.get("method");
  ro.progress = false;
  ro.on_step = [&](const app::StepEvent& e) {
    if (!viewer) {
      render::ViewerConfig vc;
      vc.width = size.width;
      vc.height = size.height;
      vc.title = "dynobs view " + scenario.name();
      viewer = std::make_unique<render::Viewer>(e.sim.world().model(), camera, vc);
      for (double s = 1.0; s < initial_speed * 0.99; s *= 2) viewer->press_key('=');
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
    if (max_frames > 0 && viewer->frames_shown() >= max_frames) throw WindowClosed{};
    // Pace the simulation to real time times the playback speed.
    const double ahead = (e.sim.time() - sim_at_sync) / last_speed - (wall() - wall_at_sync);
    if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(ahead, 0.5)));
  };
  try {
    app::run_scenario(scenario, ro);
  } catch (const WindowClosed&) {
  }
  std::cout << "view: showed " << (viewer ? viewer->frames_shown() : 0) << " frames\n";
  return 0;
}

const Command kView("view", "show a run live in a window (GLFW)", run_view);

}  // namespace
}  // namespace dynobs::cli
