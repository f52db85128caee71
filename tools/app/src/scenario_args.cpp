#include "dynobs/app/scenario_args.hpp"

#include <filesystem>

#include "dynobs/sim/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

std::string find_scenario(const std::string& arg) {
  std::error_code ec;
  if (fs::exists(arg, ec)) return arg;
  for (const std::string& cand : {std::string(DYNOBS_SOURCE_DIR) + "/scenarios/" + arg,
                                  std::string(DYNOBS_SOURCE_DIR) + "/scenarios/" + arg + ".yaml"})
    if (fs::exists(cand, ec)) return cand;
  throw sim::ConfigError(arg + ": no such scenario file (nor scenarios/" + arg + ".yaml)");
}

sim::Scenario load_scenario_with(const std::string& path, const std::string& seed,
                                 const std::string& duration,
                                 const std::vector<std::string>& sets) {
  sim::Scenario s = sim::load_scenario(find_scenario(path));
  if (!seed.empty()) sim::set_scenario_value(s, "seed", seed);
  if (!duration.empty()) sim::set_scenario_value(s, "duration", duration);
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw sim::ConfigError("--set " + kv + ": expected key=value");
    sim::set_scenario_value(s, kv.substr(0, eq), kv.substr(eq + 1));
  }
  return s;
}

}  // namespace dynobs::app
