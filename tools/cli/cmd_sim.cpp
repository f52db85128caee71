// dynobs sim SCENARIO --out DIR: simulate a scenario and write a recording directory.
#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/record.hpp"
#include "dynobs/app/scenario_args.hpp"

namespace dynobs::cli {
namespace {

int run_sim(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs sim SCENARIO --out DIR [--seed N] [--duration S] [--set key=value]... "
      "[--threads N] [--quiet]\n\n"
      "Simulates SCENARIO (a YAML file, or a name from scenarios/) and writes a recording "
      "directory:\n"
      "  frames/NNNNNN.pcd  binary PCD per 0.1 s frame (x y z t line label, sensor frame)\n"
      "  frames.csv         frame,stamp,points\n"
      "  poses.txt          TUM sensor poses at every physics step\n"
      "  gt.csv             ground truth per frame and actor\n"
      "  meta.yaml          scenario, sensor preset, seed, versions\n\n"
      "options:\n"
      "  --out DIR          recording directory (created)\n"
      "  --seed N           override the scenario's seed\n"
      "  --duration S       override the simulated duration (s)\n"
      "  --set key=value    override a scenario value (sensor.<field>, drone.speed, ...); "
      "repeatable\n"
      "  --threads N        ray-casting threads (output is identical for any N)\n"
      "  --quiet            no progress line\n");
  args.option("out")
      .option("seed")
      .option("duration")
      .option("set")
      .option("threads")
      .flag("quiet");
  if (!args.parse(argv)) return 0;
  const std::string scenario_path = args.positional(0, "SCENARIO");
  if (!args.has("out")) throw UsageError("--out DIR is required");
  const auto scenario = app::load_scenario_with(scenario_path, args.get("seed"),
                                                args.get("duration"), args.all("set"));
  app::RecordOptions o;
  o.out_dir = args.get("out");
  o.threads = static_cast<int>(args.get_int("threads", 0));
  o.progress = !args.has("quiet");
  app::record_scenario(scenario, o);
  return 0;
}

const Command kSim("sim", "simulate a scenario and write a recording directory", run_sim);

}  // namespace
}  // namespace dynobs::cli
