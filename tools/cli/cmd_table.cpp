// dynobs table2 / dynobs table3: the paper's experiments over seeds and methods.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/experiment.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::cli {
namespace {

int run_table(const std::string& name, const std::vector<std::string>& argv) {
  const std::string default_scenarios =
      name == "table3" ? "table3_wall_walker" : "table2_pedestrians";
  Args args(
      "usage: dynobs " + name +
      " [--seeds N] [--first-seed S] [--methods a,b,c] [--scenarios s1,s2] [--jobs J] [--duration "
      "D]\n"
      "       [--set key=value]... [--out DIR] [--quiet]\n\n" +
      (name == "table3"
           ? "Runs the paper's Table 3 experiment (a walker going back and forth along a wall at "
             "1.5 m/s) for\n"
             "the paper's method and both baselines over N seeds, and prints position and velocity "
             "errors\n"
             "beside the published ones; also plots estimated vs true speed (the paper's Figure "
             "6).\n\n"
           : "Runs the paper's Table 2 experiment (three random walkers among occluding boxes, the "
             "drone\n"
             "flying through at 1 m/s) for the paper's method and both baselines over N seeds, and "
             "prints\n"
             "miss / false-positive / mismatch rates and MOTA beside the published ones.\n\n") +
      "options:\n"
      "  --seeds N          seeds per method (default 5)\n"
      "  --first-seed S     first seed (default 1)\n"
      "  --methods LIST     default paper,baseline-nn,baseline-centroid-kf\n"
      "  --scenarios LIST   default " +
      default_scenarios +
      " (names in scenarios/ or paths)\n"
      "  --jobs J           runs in parallel (default: one per core)\n"
      "  --duration D       override every scenario's duration (s)\n"
      "  --set key=value    scenario override for every run; repeatable\n"
      "  --out DIR          where " +
      name +
      ".md/.json/.csv go (default results)\n"
      "  --quiet            no progress line\n");
  args.option("seeds")
      .option("first-seed")
      .option("methods")
      .option("scenarios")
      .option("jobs")
      .option("duration")
      .option("set")
      .option("out")
      .flag("quiet");
  if (!args.parse(argv)) return 0;
  app::ExperimentOptions o;
  o.name = name;
  o.seeds = static_cast<int>(args.get_int("seeds", 5));
  if (o.seeds < 1 || o.seeds > 1000) throw UsageError("--seeds must be between 1 and 1000");
  o.first_seed = static_cast<int>(args.get_int("first-seed", 1));
  if (args.has("methods")) o.methods = text::split_list(args.get("methods"));
  o.scenarios = text::split_list(args.get("scenarios", default_scenarios));
  o.jobs = static_cast<int>(args.get_int("jobs", 0));
  o.duration = args.get_double("duration", 0.0);
  o.sets = args.all("set");
  o.progress = !args.has("quiet");
  if (o.methods.empty() || o.scenarios.empty()) throw UsageError("empty --methods or --scenarios");
  const auto res = app::run_experiment(o);
  const std::string out = args.get("out", "results");
  std::cout << app::write_experiment(res, out);
  if (name == "table3" && !app::plot_speed_figure(out, res))
    std::cerr << "dynobs table3: warning: the speed plot was not made (needs /usr/bin/python3 with "
                 "matplotlib)\n";
  std::cout << "\nwritten: " << out << "/" << name << ".md, .json, .csv"
            << (name == "table3" ? ", table3_speed.png" : "") << "\n";
  return 0;
}

const Command kTable2("table2",
                      "the paper's Table 2 (detection, MOTA) over seeds, against baselines",
                      [](const std::vector<std::string>& a) { return run_table("table2", a); });
const Command kTable3("table3",
                      "the paper's Table 3 (position/velocity error) over seeds, against baselines",
                      [](const std::vector<std::string>& a) { return run_table("table3", a); });

}  // namespace
}  // namespace dynobs::cli
