#include "dynobs/app/scenario_args.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace dynobs::app {

std::string find_scenario(const std::string& arg) {
  std::error_code ec;
  if (fs::exists(arg, ec)) return arg;
  for (const std::string& cand : {std::string(DYNOBS_SOURCE_DIR) + "/scenarios/" + arg,
                                  std::string(DYNOBS_SOURCE_DIR) + "/scenarios/" + arg + ".yaml"})
    if (fs::exists(cand, ec)) return cand;
  throw io::ConfigError(arg + ": no such scenario file (nor scenarios/" + arg + ".yaml)");
}

io::Scenario load_scenario_with(const std::string& path, const std::string& seed,
                                const std::string& duration, const std::vector<std::string>& sets) {
  io::Scenario s = io::load_scenario(find_scenario(path));
  if (!seed.empty()) io::set_scenario_value(s, "seed", seed);
  if (!duration.empty()) io::set_scenario_value(s, "duration", duration);
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw io::ConfigError("--set " + kv + ": expected key=value");
    io::set_scenario_value(s, kv.substr(0, eq), kv.substr(eq + 1));
  }
  return s;
}

}  // namespace dynobs::app
