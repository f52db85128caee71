// dynobs sweep SCENARIO --seeds A..B --set key=v1,v2 ...: a parameter sweep, jobs in parallel,
// one JSON result per job, merged into one CSV; an interrupted sweep resumes where it stopped.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/jobs.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace fs = std::filesystem;

namespace dynobs::cli {
namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

std::pair<int, int> parse_seeds(const std::string& s) {
  const auto dots = s.find("..");
  const auto a = text::to_int<int>(s.substr(0, dots));
  const auto b = dots == std::string::npos ? a : text::to_int<int>(s.substr(dots + 2));
  if (!a || !b || *a < 0)
    throw UsageError("--seeds " + s + ": expected A..B (e.g. 1..5) or a single seed");
  if (*b < *a) throw UsageError("--seeds " + s + ": expected A..B with A <= B");
  return {*a, *b};
}

/// A file-name-safe job name: "seed=3,dbscan.eps=0.3" -> "seed-3__dbscan.eps-0.3".
std::string job_name(const std::vector<std::pair<std::string, std::string>>& settings) {
  std::string n;
  for (const auto& [k, v] : settings) {
    if (!n.empty()) n += "__";
    n += k + "-" + v;
  }
  for (char& c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return n;
}

/// The CSV cells of the "metrics" `keys` of a job file: reals with the 6 decimals they are
/// reported with, counts as integers, undefined metrics as null, absent ones empty.
std::string csv_row_from_json(const std::string& path, const std::vector<std::string>& keys) {
  eval::Json job;
  try {
    job = eval::Json::parse(util::read_file(path));
  } catch (const eval::Json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const eval::Json metrics = job.value("metrics", eval::Json::object());
  std::string row;
  for (const auto& k : keys) {
    row += ",";
    if (!metrics.contains(k)) continue;
    const eval::Json& v = metrics[k];
    if (v.is_null()) {
      row += "null";
    } else if (v.is_number_float()) {
      row += io::format_fixed(v.get<double>(), 6);
    } else if (v.is_number()) {
      row += std::to_string(v.get<long long>());
    } else if (v.is_string()) {
      row += v.get<std::string>();
    }
  }
  return row;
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
  const std::string scenario_path = args.positional(0, "SCENARIO");
  if (!args.has("out")) throw UsageError("--out DIR is required");
  const std::string out = args.get("out");
  const io::Scenario base = app::load_scenario_with(scenario_path, "", args.get("duration"), {});

  std::vector<Axis> axes;
  const auto seeds = args.has("seeds") ? parse_seeds(args.get("seeds"))
                                       : std::make_pair(static_cast<int>(base.sim.seed),
                                                        static_cast<int>(base.sim.seed));
  Axis seed_axis{"seed", {}};
  for (int s = seeds.first; s <= seeds.second; ++s) seed_axis.values.push_back(std::to_string(s));
  axes.push_back(seed_axis);
  axes.push_back(Axis{"method", text::split_list(args.get("methods", "paper"))});
  for (const auto& kv : args.all("set")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set " + kv + ": expected key=v1,v2,...");
    axes.push_back(Axis{kv.substr(0, eq), text::split_list(kv.substr(eq + 1))});
    if (axes.back().values.empty()) throw UsageError("--set " + kv + ": no values");
  }
  // Every combination, validated before any job starts (a typo fails now, not after an hour).
  std::vector<std::vector<std::pair<std::string, std::string>>> jobs(1);
  for (const auto& axis : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& j : jobs)
      for (const auto& v : axis.values) {
        auto k = j;
        k.emplace_back(axis.key, v);
        next.push_back(k);
      }
    jobs = std::move(next);
  }
  std::vector<io::Scenario> scenarios;
  std::vector<std::string> methods;
  for (const auto& j : jobs) {
    io::Scenario s = base;
    std::string method;
    for (const auto& [k, v] : j) {
      if (k == "method") {
        method = v;
      } else {
        io::set_scenario_value(s, k, v);
      }
    }
    app::RunOptions probe;
    probe.method = method;
    app::pipeline_config(s, probe);  // validates the method and parameters
    scenarios.push_back(std::move(s));
    methods.push_back(method);
  }

  fs::create_directories(out + "/jobs");
  std::vector<int> pending;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (!fs::exists(out + "/jobs/" + job_name(jobs[i]) + ".json"))
      pending.push_back(static_cast<int>(i));
  std::cerr << "sweep: " << jobs.size() << " jobs, " << jobs.size() - pending.size()
            << " already complete\n";
  app::Progress progress("sweep", static_cast<double>(pending.size()), !args.has("quiet"));
  std::mutex mutex;
  int done = 0;
  app::run_parallel(
      static_cast<int>(pending.size()), static_cast<int>(args.get_int("jobs", 0)), [&](int t) {
        const std::size_t i = static_cast<std::size_t>(pending[static_cast<std::size_t>(t)]);
        app::RunOptions ro;
        ro.method = methods[i];
        ro.threads = 1;
        ro.progress = false;
        const app::RunResult r = app::run_scenario(scenarios[i], ro);
        eval::Json j = app::run_json(r);
        eval::Json settings = eval::Json::object();
        for (const auto& [k, v] : jobs[i]) settings[k] = v;
        j["settings"] = settings;
        eval::write_json(out + "/jobs/" + job_name(jobs[i]) + ".json", j);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        progress.update(done, std::to_string(done) + "/" + std::to_string(pending.size()) + " " +
                                  job_name(jobs[i]));
      });
  progress.finish();

  const std::vector<std::string> metric_keys = {
      "mota",          "motp",         "miss_rate",           "fp_rate",
      "mismatch_rate", "num_gt",       "num_matches",         "num_misses",
      "num_fp",        "num_switches", "position_error_mean", "velocity_error_mean"};
  std::ostringstream csv;
  csv << "job";
  for (const auto& a : axes) csv << "," << a.key;
  for (const auto& k : metric_keys) csv << "," << k;
  csv << "\n";
  for (const auto& j : jobs) {
    csv << job_name(j);
    for (const auto& kv : j) csv << "," << kv.second;
    csv << csv_row_from_json(out + "/jobs/" + job_name(j) + ".json", metric_keys) << "\n";
  }
  util::write_file_atomic(out + "/sweep.csv", csv.str());
  std::cout << "sweep: " << jobs.size() << " results merged into " << out << "/sweep.csv\n";
  return 0;
}

const Command kSweep("sweep", "parameter sweep over seeds and values, jobs in parallel, resumable",
                     run_sweep);

}  // namespace
}  // namespace dynobs::cli
