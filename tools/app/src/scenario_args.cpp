#include "dynobs/app/scenario_args.hpp"

#include <filesystem>

#include "dynobs/app/data_files.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

std::string find_scenario(const std::string& arg) {
  std::error_code ec;
  if (fs::exists(arg, ec)) return arg;
  std::string searched;
  for (const auto& dir : scenario_dirs()) {
    for (const fs::path& cand : {fs::path(dir) / arg, fs::path(dir) / (arg + ".yaml")})
      if (fs::is_regular_file(cand, ec)) return fs::canonical(cand).string();
    searched += (searched.empty() ? "" : ", ") + dir;
  }
  throw io::ConfigError(arg + ": no such scenario file, nor " + arg + "[.yaml] in " +
                        (searched.empty() ? std::string("any scenario directory") : searched));
}

sim::Simulation open_simulation(const io::Scenario& scenario, int threads) {
  try {
    return sim::Simulation(scenario.sim, threads);  // guaranteed elision: no copy or move
  } catch (const std::invalid_argument& e) {
    if (scenario.file.empty()) throw;
    throw io::ConfigError(scenario.file + ": " + e.what());
  }
}

OutputPlan scenario_inputs(const io::Scenario& scenario) {
  OutputPlan plan;
  plan.input("SCENARIO", scenario.file)
      .input("scene", scenario.sim.scene)
      .input("sensor.pattern_csv", scenario.pattern_csv);
  return plan;
}

io::Scenario load_scenario_with(const std::string& path, const std::string& seed,
                                const std::string& duration, const std::vector<std::string>& sets) {
  io::Scenario s = io::load_scenario(find_scenario(path));
  // --seed N and --duration S are --set seed=N and --set duration=S, named as the user wrote them.
  const auto flag = [&s](const std::string& key, const std::string& value) {
    if (value.empty()) return;
    try {
      io::set_scenario_value(s, key, value);
    } catch (const io::ConfigError& e) {
      std::string msg = e.what();
      const std::string as_set = "--set " + key + "=" + value;
      if (msg.rfind(as_set, 0) == 0) msg.replace(0, as_set.size(), "--" + key + " " + value);
      throw io::ConfigError(msg);
    }
  };
  flag("seed", seed);
  flag("duration", duration);
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw io::ConfigError("--set " + kv + ": expected key=value");
    io::set_scenario_value(s, kv.substr(0, eq), kv.substr(eq + 1));
  }
  return s;
}

}  // namespace dynobs::app
