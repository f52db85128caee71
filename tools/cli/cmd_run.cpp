// dynobs run SCENARIO: simulate, perceive and score in one process.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/app/video.hpp"

namespace dynobs::cli {
namespace {

int run_run(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs run SCENARIO [--method paper|baseline-nn|baseline-centroid-kf] [--out DIR] "
      "[--video F.mp4]\n"
      "                  [--seed N] [--duration S] [--set key=value]... [--param key=value]... "
      "[--json F]\n\n"
      "Runs sim -> perceive -> score in one process (no disk round trip) and prints the "
      "metrics.\n\n"
      "options:\n"
      "  --method M         perception method (default: the scenario's, else paper)\n"
      "  --out DIR          keep everything: recording, tracks.csv, labels/, metrics.json, "
      "run.json\n"
      "  --video F.mp4      render the run to an MP4 while it runs (see dynobs render)\n"
      "  --camera C         video camera: chase | top | fixed (default chase)\n"
      "  --size WxH         video size (default 1280x720)\n"
      "  --seed N, --duration S, --set key=value   scenario overrides (see dynobs sim)\n"
      "  --param key=value  perception parameter override (e.g. dbscan.eps=0.35); repeatable\n"
      "  --count-uncertain  score uncertain tracks as hypotheses too\n"
      "  --json F           write the run's metrics as JSON\n"
      "  --threads N        ray-casting threads\n"
      "  --quiet            no progress line\n");
  args.option("method")
      .option("out")
      .option("video")
      .option("camera")
      .option("size")
      .option("seed")
      .option("duration")
      .option("set")
      .option("param")
      .option("json")
      .option("threads")
      .flag("count-uncertain")
      .flag("quiet");
  if (!args.parse(argv)) return 0;
  const auto scenario = app::load_scenario_with(args.positional(0, "SCENARIO"), args.get("seed"),
                                                args.get("duration"), args.all("set"));
  app::RunOptions ro;
  ro.method = args.get("method");
  ro.params = args.key_values("param");
  ro.out_dir = args.get("out");
  ro.threads = static_cast<int>(args.get_int("threads", 0));
  ro.progress = !args.has("quiet");
  ro.count_uncertain = args.has("count-uncertain");
  app::VideoOptions video;
  video.path = args.get("video");
  video.camera = args.get("camera", "chase");
  video.size = args.get("size", "1280x720");
  const auto r = args.has("video") ? app::run_with_video(scenario, ro, video)
                                   : app::run_scenario(scenario, ro);
  std::cout << app::run_summary(r);
  if (args.has("json")) app::write_run_json(args.get("json"), r);
  return 0;
}

const Command kRun("run", "simulate, perceive and score a scenario in one process", run_run);

}  // namespace
}  // namespace dynobs::cli
