// dynobs render SCENARIO --out video.mp4: an off-screen video of a run with the perception overlay.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/app/video.hpp"

namespace dynobs::cli {
namespace {

int run_render(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs render SCENARIO --out video.mp4 [--size 1280x720] [--fps 30] [--camera "
      "chase|top|fixed:...]\n"
      "                     [--method M] [--gt] [--no-ground] [--still F.png --still-at T] [--seed "
      "N] ...\n\n"
      "Runs SCENARIO and renders it off-screen (OSMesa, no display needed): MuJoCo draws the "
      "world, the actors\n"
      "and the drone; over it the perception's output: static points red, dynamic green, uncertain "
      "yellow,\n"
      "dynamic OBBs as white wireframes with track ids and velocity arrows, a LiDAR-view inset and "
      "a HUD with\n"
      "sim time, per-stage latency and running MOTA. Encoded in-process (H.264 via libx264, else "
      "MPEG-4).\n\n"
      "options:\n"
      "  --out F.mp4        video file (written to a temporary name, renamed when complete)\n"
      "  --size WxH         frame size (default 1280x720; even numbers)\n"
      "  --fps N            video frames per simulated second (default 30)\n"
      "  --camera C         chase[:BODY[,DIST,ELEV]] | top[:BODY[,DIST]] | "
      "fixed:X,Y,Z,DIST,AZIM,ELEV (default chase)\n"
      "  --method M         perception method (default paper)\n"
      "  --gt               also draw the ground-truth boxes of moving actors (blue)\n"
      "  --no-ground        do not draw ground points\n"
      "  --still F.png      also write one frame as PNG, at --still-at T seconds (default 5)\n"
      "  --seed N, --duration S, --set key=value, --param key=value   as for dynobs run\n"
      "  --quiet            no progress line\n");
  args.option("out")
      .option("size")
      .option("fps")
      .option("camera")
      .option("method")
      .flag("gt")
      .flag("no-ground")
      .option("still")
      .option("still-at")
      .option("seed")
      .option("duration")
      .option("set")
      .option("param")
      .flag("quiet");
  if (!args.parse(argv)) return 0;
  const auto scenario = app::load_scenario_with(args.positional(0, "SCENARIO"), args.get("seed"),
                                                args.get("duration"), args.all("set"));
  if (!args.has("out") && !args.has("still"))
    throw UsageError("--out video.mp4 (or --still F.png) is required");
  app::VideoOptions video;
  video.path = args.get("out");
  video.camera = args.get("camera", "chase");
  video.size = args.get("size", "1280x720");
  video.fps = static_cast<int>(args.get_int("fps", 30));
  video.overlay.ground_truth = args.has("gt");
  video.overlay.ground_points = !args.has("no-ground");
  video.still = args.get("still");
  video.still_at = args.get_double("still-at", 5.0);
  app::RunOptions ro;
  ro.method = args.get("method");
  ro.params = args.key_values("param");
  ro.progress = !args.has("quiet");
  const auto r = app::run_with_video(scenario, ro, video);
  std::cout << "rendered " << r.scenario << " (" << r.frames << " LiDAR frames)";
  if (args.has("out")) std::cout << " -> " << args.get("out");
  if (args.has("still")) std::cout << ", still -> " << args.get("still");
  std::cout << "\n";
  return 0;
}

const Command kRender("render", "render a run off-screen to MP4 with the perception overlay",
                      run_render);

}  // namespace
}  // namespace dynobs::cli
