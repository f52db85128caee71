// dynobs table2 / dynobs table3: the paper's experiments over seeds and methods.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/experiment.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::cli {
namespace {

Action setup(const std::string& name, CLI::App& app) {
  const bool t3 = name == "table3";
  const std::string default_scenarios = t3 ? "table3_wall_walker" : "table2_pedestrians";
  describe(
      app,
      "usage: dynobs " + name +
          " [--seeds A..B] [--methods a,b,c] [--scenarios s1,s2] [--jobs J] "
          "[--duration D]\n"
          "       [--set key=value]... [--out DIR] [--quiet]",
      t3 ? "Runs the paper's Table 3 experiment (a walker going back and forth along a wall "
           "at 1.5 m/s) for\n"
           "the paper's method, both baselines and dynobs over seeds A..B, and prints position and "
           "velocity errors\n"
           "beside the published ones; also plots estimated vs true speed (the paper's "
           "Figure 6).\n"
         : "Runs the paper's Table 2 experiment (three random walkers among occluding boxes, "
           "the drone\n"
           "flying through at 1 m/s) for the paper's method, both baselines and dynobs over seeds "
           "A..B, "
           "and prints\n"
           "miss / false-positive / mismatch rates and MOTA beside the published ones.\n");
  struct Flags {
    app::ExperimentOptions experiment;
    std::string seeds = "1..5", methods, scenarios, out = "results";
    bool quiet = false;
  };
  auto f = std::make_shared<Flags>();
  f->scenarios = default_scenarios;
  app::ExperimentOptions& o = f->experiment;
  o.name = name;
  app.add_option("--seeds", f->seeds,
                 "seeds A to B, or the one seed S, as in dynobs sweep (default 1..5)")
      ->type_name("A..B");
  app.add_option("--methods", f->methods, "default paper,baseline-nn,baseline-centroid-kf,dynobs")
      ->type_name("LIST");
  app.add_option("--scenarios", f->scenarios,
                 "default " + default_scenarios + " (names in scenarios/ or paths)")
      ->type_name("LIST");
  app.add_option("--jobs", o.jobs, "runs in parallel (default: one per core)")
      ->type_name("J")
      ->check(unnamed(CLI::Range(0, 4096)));
  app.add_option("--duration", o.duration, "override every scenario's duration (s)")
      ->type_name("D");
  repeatable(app.add_option("--set", o.sets, "scenario override for every run; repeatable")
                 ->type_name("key=value"));
  app.add_option("--out", f->out, "where " + name + ".md/.json/.csv go (default results)")
      ->type_name("DIR");
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f, name, t3] {
    app::ExperimentOptions& o = f->experiment;
    const auto [first, last] = seed_range(f->seeds);
    if (last - first >= 1000) throw UsageError("--seeds " + f->seeds + ": at most 1000 seeds");
    o.first_seed = first;
    o.seeds = last - first + 1;
    if (!f->methods.empty()) o.methods = text::split_list(f->methods);
    o.scenarios = text::split_list(f->scenarios);
    o.progress = !f->quiet;
    if (o.methods.empty() || o.scenarios.empty())
      throw UsageError("empty --methods or --scenarios");
    const auto res = app::run_experiment(o);
    std::cout << app::write_experiment(res, f->out);
    if (t3 && !app::plot_speed_figure(f->out, res))
      std::cerr << "dynobs table3: warning: the speed plot was not made (needs /usr/bin/python3 "
                   "with matplotlib)\n";
    const bool mota_png = !t3 && app::plot_mota_figure(f->out);
    if (!t3 && !mota_png)
      std::cerr << "dynobs table2: warning: the MOTA plot was not made (needs /usr/bin/python3 "
                   "with matplotlib)\n";
    std::cout << "\nwritten: " << f->out << "/" << name << ".md, .json, .csv"
              << (t3         ? ", table3_speed.png"
                  : mota_png ? ", table2_mota.png"
                             : "")
              << "\n";
    return 0;
  };
}

const Command kTable2("table2",
                      "the paper's Table 2 (detection, MOTA) over seeds, against baselines",
                      [](CLI::App& app) { return setup("table2", app); });
const Command kTable3("table3",
                      "the paper's Table 3 (position/velocity error) over seeds, against baselines",
                      [](CLI::App& app) { return setup("table3", app); });

}  // namespace
}  // namespace dynobs::cli
