// dynobs render SCENARIO --out video.mp4: an off-screen video of a run with the perception overlay.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/draw.hpp"
#include "dynobs/app/scenario_args.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs render SCENARIO --out video.mp4 [--size 1280x720] [--fps 30] [--camera "
           "chase|top|fixed:...]\n"
           "                     [--method M] [--gt] [--no-ground] [--still F.png --still-at T] "
           "[--seed N] ...",
           "Runs SCENARIO and renders it off-screen (OSMesa, no display needed): MuJoCo draws the "
           "world, the actors\n"
           "and the drone; over it the perception's output: static points red, dynamic green, "
           "uncertain yellow,\n"
           "dynamic OBBs as white wireframes with track ids and velocity arrows, a LiDAR-view "
           "inset and a HUD with\n"
           "sim time, per-stage latency and running MOTA. Encoded in-process (H.264 via libx264, "
           "else MPEG-4).\n");
  struct Flags {
    ScenarioFlags scenario;
    app::VideoOptions video;
    app::RunOptions run;
    std::vector<std::string> params;
    bool no_ground = false, quiet = false;
  };
  auto f = std::make_shared<Flags>();
  add_scenario_flags(app, f->scenario);
  app::VideoOptions& v = f->video;
  app.add_option("--out", v.path, "video file (written to a temporary name, renamed when complete)")
      ->type_name("F.mp4");
  app.add_option("--size", v.size, "frame size (default 1280x720; even numbers)")->type_name("WxH");
  app.add_option("--fps", v.fps, "video frames per simulated second (default 30)")->type_name("N");
  app.add_option("--camera", v.camera,
                 "chase[:BODY[,DIST,ELEV]] | top[:BODY[,DIST]] | fixed:X,Y,Z,DIST,AZIM,ELEV "
                 "(default chase)")
      ->type_name("C");
  app.add_option("--method", f->run.method, "perception method (default paper)")->type_name("M");
  app.add_flag("--gt", v.overlay.ground_truth,
               "also draw the ground-truth boxes of moving actors (blue)");
  app.add_flag("--no-ground", f->no_ground, "do not draw ground points");
  app.add_option("--still", v.still, "also write one frame as PNG, at --still-at T seconds")
      ->type_name("F.png");
  app.add_option("--still-at", v.still_at, "time of the --still frame (s, default 5)")
      ->type_name("T");
  repeatable(app.add_option("--param", f->params, "perception parameter override; repeatable")
                 ->type_name("key=value"));
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f] {
    const auto& s = f->scenario;
    const auto scenario = app::load_scenario_with(s.scenario, s.seed, s.duration, s.sets);
    if (f->video.path.empty() && f->video.still.empty())
      throw UsageError("--out video.mp4 (or --still F.png) is required");
    f->video.overlay.ground_points = !f->no_ground;
    f->run.params = key_values(f->params, "param");
    f->run.progress = !f->quiet;
    const auto r = app::draw_module().run_with_video(scenario, f->run, f->video);
    std::cout << "rendered " << r.scenario << " (" << r.frames << " LiDAR frames)";
    if (!f->video.path.empty()) std::cout << " -> " << f->video.path;
    if (!f->video.still.empty()) std::cout << ", still -> " << f->video.still;
    std::cout << "\n";
    return 0;
  };
}

const Command kRender("render", "render a run off-screen to MP4 with the perception overlay",
                      setup);

}  // namespace
}  // namespace dynobs::cli
