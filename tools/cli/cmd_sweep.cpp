// dynobs sweep SCENARIO --seeds A..B --set key=v1,v2 ...: a parameter sweep, jobs in parallel,
// one JSON result per job, merged into one CSV; an interrupted sweep resumes where it stopped.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/sweep.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::cli {
namespace {

std::pair<int, int> parse_seeds(const std::string& s) {
  const auto dots = s.find("..");
  const auto a = text::to_int<int>(s.substr(0, dots));
  const auto b = dots == std::string::npos ? a : text::to_int<int>(s.substr(dots + 2));
  if (!a || !b || *a < 0)
    throw UsageError("--seeds " + s + ": expected A..B (e.g. 1..5) or a single seed");
  if (*b < *a) throw UsageError("--seeds " + s + ": expected A..B with A <= B");
  return {*a, *b};
}

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs sweep SCENARIO --out DIR [--seeds A..B] [--set key=v1,v2]... [--methods "
           "m1,m2] [--jobs N]",
           "Runs SCENARIO for every combination of the --set values and seeds (and methods), N "
           "jobs at a time on\n"
           "local cores. Each job writes DIR/jobs/<name>.json atomically; jobs whose file exists "
           "are skipped, so\n"
           "an interrupted sweep resumes. All results are merged into DIR/sweep.csv.\n");
  struct Flags {
    app::SweepOptions sweep;
    std::string seeds, methods = "paper";
    std::vector<std::string> sets;
    bool quiet = false;
  };
  auto f = std::make_shared<Flags>();
  app.add_option("SCENARIO", f->sweep.scenario, "a scenario YAML file, or a name from scenarios/")
      ->required()
      ->type_name("");
  app.add_option("--out", f->sweep.out_dir, "sweep directory")->type_name("DIR")->required();
  app.add_option("--seeds", f->seeds, "seeds (default: the scenario's)")->type_name("A..B");
  repeatable(app.add_option("--set", f->sets,
                            "a swept scenario value (perception.<param>, sensor.<field>, "
                            "drone.speed, ...)")
                 ->type_name("key=v1,v2"));
  app.add_option("--methods", f->methods, "perception methods (default paper)")->type_name("LIST");
  app.add_option("--duration", f->sweep.duration, "override the duration")->type_name("S");
  app.add_option("--jobs", f->sweep.jobs, "parallel jobs (default: one per core)")
      ->type_name("N")
      ->check(unnamed(CLI::Range(0, 4096)));
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f] {
    app::SweepOptions& o = f->sweep;
    if (!f->seeds.empty()) o.seeds = parse_seeds(f->seeds);
    o.methods = text::split_list(f->methods);
    for (const auto& kv : f->sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("--set " + kv + ": expected key=v1,v2,...");
      o.sets.push_back(app::SweepAxis{kv.substr(0, eq), text::split_list(kv.substr(eq + 1))});
      if (o.sets.back().values.empty()) throw UsageError("--set " + kv + ": no values");
    }
    o.progress = !f->quiet;
    const auto r = app::run_sweep(o);
    std::cout << "sweep: " << r.jobs << " results merged into " << r.csv << "\n";
    return 0;
  };
}

const Command kSweep("sweep", "parameter sweep over seeds and values, jobs in parallel, resumable",
                     setup);

}  // namespace
}  // namespace dynobs::cli
