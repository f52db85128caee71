// dynobs sim SCENARIO --out DIR: simulate a scenario and write a recording directory.
#include <memory>

#include "command.hpp"
#include "dynobs/app/record.hpp"
#include "dynobs/app/scenario_args.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs sim SCENARIO --out DIR [--force] [--seed N] [--duration S] [--set "
           "key=value]... "
           "[--threads N] [--quiet]",
           "Simulates SCENARIO (a YAML file, or a name from scenarios/) and writes a recording "
           "directory:\n"
           "  frames/NNNNNN.pcd  binary PCD per 0.1 s frame (x y z t line label, sensor frame)\n"
           "  frames.csv         frame,stamp,points\n"
           "  poses.txt          TUM sensor poses at every physics step\n"
           "  gt.csv             ground truth per frame and actor\n"
           "  meta.yaml          scenario, sensor preset, seed, versions\n");
  struct Flags {
    ScenarioFlags scenario;
    app::RecordOptions record;
    bool quiet = false;
  };
  auto f = std::make_shared<Flags>();
  add_scenario_flags(app, f->scenario);
  app.add_option("--out", f->record.out_dir, "recording directory (created; new or empty)")
      ->type_name("DIR")
      ->required();
  app.add_flag("--force", f->record.force, "replace the contents of a non-empty --out DIR");
  app.add_option(
         "--threads", f->record.threads,
         "ray-casting threads (default: the sensor's threads, 0 = every hardware thread; the "
         "output is identical for any N)")
      ->type_name("N")
      ->check(unnamed(CLI::Range(0, 256)));
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f] {
    const auto& s = f->scenario;
    const auto scenario = app::load_scenario_with(s.scenario, s.seed, s.duration, s.sets);
    f->record.progress = !f->quiet;
    app::record_scenario(scenario, f->record);
    return 0;
  };
}

const Command kSim("sim", "simulate a scenario and write a recording directory", setup);

}  // namespace
}  // namespace dynobs::cli
