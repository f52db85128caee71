// dynobs sweep SCENARIO --seeds A..B --set key=v1,v2 ...: a parameter sweep, jobs in parallel,
// one JSON result per job, merged into one CSV; an interrupted sweep resumes where it stopped.
#include <iostream>

#include "args.hpp"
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

int run_sweep(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs sweep SCENARIO --out DIR [--seeds A..B] [--set key=v1,v2]... [--methods "
      "m1,m2] [--jobs N]\n\n"
      "Runs SCENARIO for every combination of the --set values and seeds (and methods), N jobs at "
      "a time on\n"
      "local cores. Each job writes DIR/jobs/<name>.json atomically; jobs whose file exists are "
      "skipped, so\n"
      "an interrupted sweep resumes. All results are merged into DIR/sweep.csv.\n\n"
      "options:\n"
      "  --out DIR          sweep directory\n"
      "  --seeds A..B       seeds (default: the scenario's)\n"
      "  --set key=v1,v2    a swept scenario value (perception.<param>, sensor.<field>, "
      "drone.speed, ...)\n"
      "  --methods LIST     perception methods (default paper)\n"
      "  --duration S       override the duration\n"
      "  --jobs N           parallel jobs (default: one per core)\n"
      "  --quiet            no progress line\n");
  args.option("out")
      .option("seeds")
      .option("set")
      .option("methods")
      .option("duration")
      .option("jobs")
      .flag("quiet");
  if (!args.parse(argv)) return 0;
  app::SweepOptions o;
  o.scenario = args.positional(0, "SCENARIO");
  if (!args.has("out")) throw UsageError("--out DIR is required");
  o.out_dir = args.get("out");
  if (args.has("seeds")) o.seeds = parse_seeds(args.get("seeds"));
  o.methods = text::split_list(args.get("methods", "paper"));
  for (const auto& kv : args.all("set")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set " + kv + ": expected key=v1,v2,...");
    o.sets.push_back(app::SweepAxis{kv.substr(0, eq), text::split_list(kv.substr(eq + 1))});
    if (o.sets.back().values.empty()) throw UsageError("--set " + kv + ": no values");
  }
  o.duration = args.get("duration");
  o.jobs = static_cast<int>(args.get_int("jobs", 0));
  o.progress = !args.has("quiet");
  const auto r = app::run_sweep(o);
  std::cout << "sweep: " << r.jobs << " results merged into " << r.csv << "\n";
  return 0;
}

const Command kSweep("sweep", "parameter sweep over seeds and values, jobs in parallel, resumable",
                     run_sweep);

}  // namespace
}  // namespace dynobs::cli
