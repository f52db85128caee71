#include "dynobs/app/sweep_plan.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unordered_set>

#include "dynobs/app/run.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/io/csv.hpp"
#include "dynobs/util/file.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

/// FNV-1a, 64 bits, continued from `h`.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

/// The --set axes with repeated keys merged, each value checked for a second occurrence and for
/// text a CSV cell cannot hold unquoted.
std::vector<SweepAxis> merged_axes(const SweepSpec& spec) {
  std::vector<SweepAxis> axes;
  for (const auto& a : spec.sets) {
    if (a.key == "seed")
      throw std::invalid_argument("--set seed=...: seeds are swept with --seeds (e.g. 1..5, 1,3)");
    if (a.key == "method")
      throw std::invalid_argument("--set method=...: methods are swept with --methods");
    if (a.key == "scenario" || a.key == "scenario_digest")
      throw std::invalid_argument("--set " + a.key + "=...: not a scenario value");
    if (a.key == "duration" && !spec.duration.empty())
      throw std::invalid_argument("--set duration=... and --duration: give one of them");
    if (a.values.empty()) throw std::invalid_argument("--set " + a.key + "=: no values");
    SweepAxis* axis = nullptr;
    for (auto& b : axes)
      if (b.key == a.key) axis = &b;
    if (!axis) axis = &axes.emplace_back(SweepAxis{a.key, {}});
    axis->values.insert(axis->values.end(), a.values.begin(), a.values.end());
  }
  for (const auto& axis : axes) {
    std::unordered_set<std::string> seen;
    for (const auto& v : axis.values) {
      io::check_csv_text(v, "--set " + axis.key + " value");
      if (!seen.insert(v).second)
        throw std::invalid_argument("--set " + axis.key + ": value '" + v + "' given twice");
    }
  }
  return axes;
}

/// The number of jobs, refused above kMaxSweepJobs before any job is made.
std::size_t job_count(std::size_t seeds, const SweepSpec& spec,
                      const std::vector<SweepAxis>& axes) {
  std::size_t n = 1;
  bool over = false;
  std::string shape =
      std::to_string(seeds) + " seeds x " + std::to_string(spec.methods.size()) + " methods";
  auto times = [&](std::size_t k) {
    if (k != 0 && n > kMaxSweepJobs / k) over = true;
    if (!over) n *= k;
  };
  times(seeds);
  times(spec.methods.size());
  for (const auto& a : axes) {
    times(a.values.size());
    shape += " x " + std::to_string(a.values.size()) + " values of " + a.key;
  }
  if (over || n > kMaxSweepJobs)
    throw std::invalid_argument("a sweep of " + shape + " is more than " +
                                std::to_string(kMaxSweepJobs) +
                                " jobs, the limit of one sweep: split it into several sweeps");
  return n;
}

std::string short_name(const std::string& name) {
  constexpr std::size_t kMax = 200, kKeep = 160;
  if (name.size() <= kMax) return name;
  return name.substr(0, kKeep) + "__" + hex64(fnv1a(name));
}

}  // namespace

std::string sweep_job_name(const Settings& swept) {
  std::string n;
  for (const auto& [k, v] : swept) {
    if (!n.empty()) n += "__";
    n += k + "-" + v;
  }
  for (char& c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return short_name(n);
}

const std::string* find_setting(const Settings& settings, const std::string& key) {
  for (const auto& [k, v] : settings)
    if (k == key) return &v;
  return nullptr;
}

std::string scenario_digest(const io::Scenario& s) {
  std::uint64_t h = fnv1a(util::read_file(s.file));
  h = fnv1a(std::string(1, '\0'), h);
  return hex64(fnv1a(util::read_file(s.sim.scene), h));
}

JobScenario job_scenario(const std::string& scenario_file, const SweepJob& job) {
  JobScenario out{io::load_scenario(scenario_file), ""};
  const std::string* digest = find_setting(job.settings, "scenario_digest");
  if (digest && *digest != scenario_digest(out.scenario))
    throw std::runtime_error(scenario_file +
                             ": the scenario (or its scene) changed since the sweep was planned; "
                             "run dynobs sweep again to plan it anew");
  for (const auto& [k, v] : job.settings) {
    if (k == "scenario" || k == "scenario_digest") continue;
    if (k == "method") {
      out.method = v;
    } else {
      io::set_scenario_value(out.scenario, k, v);
    }
  }
  RunOptions probe;
  probe.method = out.method;
  pipeline_config(out.scenario, probe);  // the method and the perception parameters
  return out;
}

SweepPlan plan_sweep(const SweepSpec& spec) {
  const std::vector<SweepAxis> sets = merged_axes(spec);
  if (spec.methods.empty()) throw std::invalid_argument("--methods: no method");
  std::unordered_set<std::string> methods(spec.methods.begin(), spec.methods.end());
  if (methods.size() != spec.methods.size())
    throw std::invalid_argument("--methods: a method is given twice");
  std::unordered_set<std::uint64_t> seeds(spec.seeds.begin(), spec.seeds.end());
  if (seeds.size() != spec.seeds.size())
    throw std::invalid_argument("--seeds: a seed is given twice");
  const std::size_t n = job_count(std::max<std::size_t>(1, spec.seeds.size()), spec, sets);

  SweepPlan plan;
  plan.scenario_file = fs::absolute(find_scenario(spec.scenario)).lexically_normal().string();
  const io::Scenario base = load_scenario_with(plan.scenario_file, "", spec.duration, {});
  // Each value once on the scenario: a typo fails now, not after an hour of jobs.
  for (const auto& m : spec.methods) {
    RunOptions probe;
    probe.method = m;
    try {
      pipeline_config(base, probe);
    } catch (const std::exception& e) {
      throw std::invalid_argument("--methods " + m + ": " + e.what());
    }
  }
  for (const auto& axis : sets)
    for (const auto& v : axis.values) {
      io::Scenario s = base;
      io::set_scenario_value(s, axis.key, v);
    }

  Settings common = {{"scenario", base.name()}, {"scenario_digest", scenario_digest(base)}};
  if (!spec.duration.empty()) common.emplace_back("duration", spec.duration);
  std::vector<std::string> seed_values;
  if (spec.seeds.empty()) seed_values.push_back(std::to_string(base.sim.seed));
  for (auto s : spec.seeds) seed_values.push_back(std::to_string(s));
  std::vector<SweepAxis> axes = {{"seed", seed_values}, {"method", spec.methods}};
  axes.insert(axes.end(), sets.begin(), sets.end());
  for (const auto& a : axes) plan.axes.push_back(a.key);

  plan.jobs.reserve(n);
  std::vector<std::size_t> digit(axes.size(), 0);
  std::unordered_set<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    Settings swept;
    for (std::size_t a = 0; a < axes.size(); ++a)
      swept.emplace_back(axes[a].key, axes[a].values[digit[a]]);
    SweepJob job{sweep_job_name(swept), common};
    job.settings.insert(job.settings.end(), swept.begin(), swept.end());
    if (!names.insert(job.name).second)
      throw std::invalid_argument("two jobs of the sweep get the file name " + job.name +
                                  " (values that differ only in characters a file name "
                                  "cannot hold): rename a value");
    plan.jobs.push_back(std::move(job));
    for (std::size_t a = axes.size(); a-- > 0;) {  // the last axis turns fastest
      if (++digit[a] < axes[a].values.size()) break;
      digit[a] = 0;
    }
  }
  // Values that are valid one by one may still clash together: check two whole combinations.
  job_scenario(plan.scenario_file, plan.jobs.front());
  if (plan.jobs.size() > 1) job_scenario(plan.scenario_file, plan.jobs.back());
  return plan;
}

}  // namespace dynobs::app
