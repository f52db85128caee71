// dynobs run SCENARIO: simulate, perceive and score in one process.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/draw.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/scenario_args.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs run SCENARIO [--method paper|baseline-nn|baseline-centroid-kf|dynobs] "
           "[--out DIR [--force]] [--video F.mp4]\n"
           "                  [--seed N] [--duration S] [--set key=value]... [--param "
           "key=value]... [--json F]",
           "Runs sim -> perceive -> score in one process (no disk round trip) and prints the "
           "metrics.\n");
  struct Flags {
    ScenarioFlags scenario;
    app::RunOptions run;
    app::VideoOptions video;
    std::vector<std::string> params;
    bool quiet = false;
  };
  auto f = std::make_shared<Flags>();
  add_scenario_flags(app, f->scenario);
  app.add_option("--method", f->run.method,
                 "perception method (default: the scenario's, else paper)")
      ->type_name("M");
  app.add_option("--out", f->run.out_dir,
                 "keep everything: recording, tracks.csv, labels/, metrics.json, run.json")
      ->type_name("DIR");
  app.add_option("--video", f->video.path,
                 "render the run to an MP4 while it runs (see dynobs render)")
      ->type_name("F.mp4");
  app.add_option("--camera", f->video.camera, "video camera: chase | top | fixed (default chase)")
      ->type_name("C");
  app.add_option("--size", f->video.size, "video size (default 1280x720)")->type_name("WxH");
  repeatable(app.add_option("--param", f->params,
                            "perception parameter override (e.g. dbscan.eps=0.35); repeatable")
                 ->type_name("key=value"));
  app.add_flag("--count-uncertain", f->run.count_uncertain,
               "score uncertain tracks as hypotheses too");
  app.add_option("--json", f->run.json, "write the run's metrics as JSON")->type_name("F");
  app.add_flag("--force", f->run.force, "replace the contents of a non-empty --out DIR");
  app.add_option("--threads", f->run.threads,
                 "ray-casting threads (default: the sensor's threads, 0 = every hardware thread)")
      ->type_name("N")
      ->check(unnamed(CLI::Range(0, 256)));
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f] {
    const auto& s = f->scenario;
    const auto scenario = app::load_scenario_with(s.scenario, s.seed, s.duration, s.sets);
    f->run.params = key_values(f->params, "param");
    f->run.progress = !f->quiet;
    f->run.keep_history = !f->run.out_dir.empty();  // flat memory in long runs
    const auto r = f->video.path.empty()
                       ? app::run_scenario(scenario, f->run)
                       : app::draw_module().run_with_video(scenario, f->run, f->video);
    std::cout << app::run_summary(r);
    return 0;
  };
}

const Command kRun("run", "simulate, perceive and score a scenario in one process", setup);

}  // namespace
}  // namespace dynobs::cli
