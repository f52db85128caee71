#include "dynobs/app/sweep.hpp"

#include <cctype>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>

#include "dynobs/app/jobs.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

using Settings = std::vector<std::pair<std::string, std::string>>;

/// The metrics merged into sweep.csv, in column order.
const std::vector<std::string>& metric_keys() {
  static const std::vector<std::string> keys = {
      "mota",          "motp",         "miss_rate",           "fp_rate",
      "mismatch_rate", "num_gt",       "num_matches",         "num_misses",
      "num_fp",        "num_switches", "position_error_mean", "velocity_error_mean"};
  return keys;
}

/// The CSV cells of the "metrics" `keys` of a job file: reals with the 6 decimals they are
/// reported with, counts as integers, undefined metrics as null, absent ones empty.
std::string csv_cells(const std::string& path, const std::vector<std::string>& keys) {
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

/// True if the job file at `path` is a JSON object with metrics (a finished job's result).
bool complete_job(const std::string& path) {
  try {
    const eval::Json job = eval::Json::parse(util::read_file(path));
    return job.is_object() && job.contains("metrics") && job["metrics"].is_object();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string sweep_job_name(const Settings& settings) {
  std::string n;
  for (const auto& [k, v] : settings) {
    if (!n.empty()) n += "__";
    n += k + "-" + v;
  }
  for (char& c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return n;
}

SweepResult run_sweep(const SweepOptions& o) {
  const io::Scenario base = load_scenario_with(o.scenario, "", o.duration, {});
  std::vector<SweepAxis> axes;
  const auto seeds = o.seeds.value_or(
      std::make_pair(static_cast<int>(base.sim.seed), static_cast<int>(base.sim.seed)));
  SweepAxis seed_axis{"seed", {}};
  if (seeds.second >= seeds.first &&
      static_cast<long long>(seeds.second) - seeds.first >= static_cast<long long>(kMaxSweepJobs))
    throw std::invalid_argument("--seeds: more than " + std::to_string(kMaxSweepJobs) +
                                " seeds (the limit of one sweep)");
  for (int s = seeds.first; s <= seeds.second; ++s) seed_axis.values.push_back(std::to_string(s));
  axes.push_back(seed_axis);
  axes.push_back(SweepAxis{"method", o.methods});
  for (const auto& a : o.sets) axes.push_back(a);
  // Bounded before the combinations are built (2 M jobs took minutes and 3 GB to validate), and
  // each key once: a second seed axis made duplicate jobs and a duplicate CSV column.
  std::size_t count = 1;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const SweepAxis& axis = axes[a];
    for (std::size_t b = 0; b < a; ++b)
      if (axes[b].key == axis.key)
        throw std::invalid_argument(
            "--set " + axis.key + ": " +
            (b < 2 ? std::string("swept by --") + (b == 0 ? "seeds" : "methods") + "; use that"
                   : std::string("swept twice; give its values in one --set")));
    if (axis.values.empty()) throw std::invalid_argument(axis.key + ": no values to sweep");
    if (axis.values.size() > kMaxSweepJobs / count)
      throw std::invalid_argument("sweep: more than " + std::to_string(kMaxSweepJobs) +
                                  " jobs (the limit of one sweep); split it");
    count *= axis.values.size();
  }
  // Every combination, validated before any job starts (a typo fails now, not after an hour).
  std::vector<Settings> jobs(1);
  for (const auto& axis : axes) {
    std::vector<Settings> next;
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
    RunOptions probe;
    probe.method = method;
    pipeline_config(s, probe);  // validates the method and parameters
    scenarios.push_back(std::move(s));
    methods.push_back(method);
  }

  const std::string& out = o.out_dir;
  // A sweep directory is kept (a sweep resumes in it), but never holds or overwrites an input.
  scenario_inputs(base)
      .destination("--out", out)
      .destination("--out", out + "/jobs")
      .file("--out", out + "/sweep.csv")
      .prepare(false);
  auto job_file = [&](const Settings& j) { return out + "/jobs/" + sweep_job_name(j) + ".json"; };
  std::vector<int> pending;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string f = job_file(jobs[i]);
    if (!fs::exists(f)) {
      pending.push_back(static_cast<int>(i));
    } else if (!complete_job(f)) {
      std::cerr << "sweep: " << f << ": unreadable or without metrics; running the job again\n";
      pending.push_back(static_cast<int>(i));
    }
  }
  std::cerr << "sweep: " << jobs.size() << " jobs, " << jobs.size() - pending.size()
            << " already complete\n";
  Progress progress("sweep", static_cast<double>(pending.size()), o.progress);
  std::mutex mutex;
  int done = 0;
  run_parallel(static_cast<int>(pending.size()), o.jobs, [&](int t) {
    const std::size_t i = static_cast<std::size_t>(pending[static_cast<std::size_t>(t)]);
    RunOptions ro;
    ro.method = methods[i];
    ro.threads = 1;
    ro.progress = false;
    const RunResult r = run_scenario(scenarios[i], ro);
    eval::Json j = run_json(r);
    eval::Json settings = eval::Json::object();
    for (const auto& [k, v] : jobs[i]) settings[k] = v;
    j["settings"] = settings;
    eval::write_json(job_file(jobs[i]), j);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    progress.update(done, std::to_string(done) + "/" + std::to_string(pending.size()) + " " +
                              sweep_job_name(jobs[i]));
  });
  progress.finish();

  std::ostringstream csv;
  csv << "job";
  for (const auto& a : axes) csv << "," << a.key;
  for (const auto& k : metric_keys()) csv << "," << k;
  csv << "\n";
  for (const auto& j : jobs) {
    csv << sweep_job_name(j);
    for (const auto& kv : j) csv << "," << kv.second;
    csv << csv_cells(job_file(j), metric_keys()) << "\n";
  }
  SweepResult result;
  result.jobs = jobs.size();
  result.skipped = jobs.size() - pending.size();
  result.csv = out + "/sweep.csv";
  util::write_file_atomic(result.csv, csv.str());
  return result;
}

}  // namespace dynobs::app
