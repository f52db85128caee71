// dynobs view SCENARIO: the run live in a GLFW window (pause, step, speed, orbit, zoom, layers).
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/app/view.hpp"

namespace dynobs::cli {
namespace {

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
  app::ViewOptions view;
  view.camera = args.get("camera", "chase");
  view.size = args.get("size", "1280x720");
  view.max_frames = args.get_int("max-frames", 0);
  view.speed = args.get_double("speed", 1.0);
  if (!(view.speed > 0)) throw UsageError("--speed must be > 0");
  app::RunOptions ro;
  ro.method = args.get("method");
  ro.progress = false;
  std::cout << "view: showed " << app::view_run(scenario, ro, view) << " frames\n";
  return 0;
}

const Command kView("view", "show a run live in a window (GLFW)", run_view);

}  // namespace
}  // namespace dynobs::cli
