// What a sweep runs: every combination of seeds, methods and swept scenario values, each a job
// with a file name and its full settings (the scenario file's identity and every value applied
// to it), checked and bounded before anything runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/io/scenario.hpp"

namespace dynobs::app {

/// The most jobs one sweep may hold (README "Running wide": split a larger campaign).
constexpr std::size_t kMaxSweepJobs = 100'000;

/// One swept scenario key (perception.<param>, sensor.<field>, drone.speed, ...) and its values.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// What to sweep, as the command line gives it.
struct SweepSpec {
  std::string scenario;                       ///< a scenario file or name
  std::vector<std::uint64_t> seeds;           ///< empty: the scenario's seed
  std::vector<std::string> methods{"paper"};  ///< perception methods
  std::vector<SweepAxis>
      sets;              ///< swept values; a key given twice is one axis (--set k=a --set k=b)
  std::string duration;  ///< overrides the scenario's ("": keep)
};

/// Ordered key/value pairs.
using Settings = std::vector<std::pair<std::string, std::string>>;

/// One run of a sweep.
struct SweepJob {
  std::string name;   ///< file-name-safe, from the swept values: "seed-3__method-paper__k-0.3"
  Settings settings;  ///< scenario, scenario_digest, [duration], seed, method, then the set keys
};

/// Every job of a sweep, seed-major (then method, then the set axes in the order given).
struct SweepPlan {
  std::string scenario_file;      ///< the scenario file, absolute
  std::vector<std::string> axes;  ///< the swept keys: seed, method, then the set keys
  std::vector<SweepJob> jobs;
};

/// Builds and checks the plan: refuses --set seed/method (they have --seeds/--methods), --set
/// duration beside --duration, a value given twice, more than kMaxSweepJobs jobs (before any is
/// made), and any value the scenario refuses (each value is tried once on the scenario, then the
/// first and last combinations whole). Throws io::ConfigError or std::invalid_argument.
SweepPlan plan_sweep(const SweepSpec& spec);

/// A file-name-safe job name: {seed=3, dbscan.eps=0.3} -> "seed-3__dbscan.eps-0.3" (names over
/// 200 characters are shortened and keep a hash of the whole).
std::string sweep_job_name(const Settings& swept);

/// The value of `key` in `settings`, or nullptr.
const std::string* find_setting(const Settings& settings, const std::string& key);

/// A scenario to run and its method.
struct JobScenario {
  io::Scenario scenario;
  std::string method;
};

/// The scenario file with the job's settings applied; throws if the file changed since the plan
/// (its digest differs) or a value is refused.
JobScenario job_scenario(const std::string& scenario_file, const SweepJob& job);

/// The identity of a scenario's content: a 64-bit FNV-1a hash (hex) of the scenario file and of
/// the scene file it names.
std::string scenario_digest(const io::Scenario& scenario);

}  // namespace dynobs::app
