// dynobs view SCENARIO: the run live in a GLFW window (pause, step, speed, orbit, zoom, layers).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/draw.hpp"
#include "dynobs/app/scenario_args.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs view SCENARIO [--camera C] [--size WxH] [--method M] [--speed X] "
           "[--max-frames N] [--seed N] ...",
           "Shows the run live in a window, with the same overlay as dynobs render.\n"
           "controls: space pause, N or Right single step (while paused), + / - speed up / down,\n"
           "          left drag orbit, scroll zoom, P points, B boxes, G ground truth, I LiDAR "
           "inset, H HUD, Esc quit\n");
  struct Flags {
    ScenarioFlags scenario;
    app::ViewOptions view;
    app::RunOptions run;
  };
  auto f = std::make_shared<Flags>();
  add_scenario_flags(app, f->scenario);
  app.add_option("--camera", f->view.camera, "as for dynobs render (default chase)")
      ->type_name("C");
  app.add_option("--size", f->view.size, "window size (default 1280x720)")->type_name("WxH");
  app.add_option("--method", f->run.method, "perception method (default paper)")->type_name("M");
  app.add_option("--speed", f->view.speed, "initial playback speed (1 = real time)")
      ->type_name("X")
      ->check(positive());
  app.add_option("--max-frames", f->view.max_frames,
                 "close after showing N frames (for scripted use)")
      ->type_name("N");
  return [f] {
    const auto& s = f->scenario;
    const auto scenario = app::load_scenario_with(s.scenario, s.seed, s.duration, s.sets);
    f->run.progress = false;
    std::cout << "view: showed " << app::draw_module().view_run(scenario, f->run, f->view)
              << " frames\n";
    return 0;
  };
}

const Command kView("view", "show a run live in a window (GLFW)", setup);

}  // namespace
}  // namespace dynobs::cli
