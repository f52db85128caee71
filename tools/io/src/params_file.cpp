#include "dynobs/io/params_file.hpp"

#include <stdexcept>

#include "yaml_reader.hpp"

namespace dynobs::io {

std::vector<std::pair<std::string, std::string>> read_params_file(const std::string& path) {
  const YamlMap m(load_yaml_file(path), path, "");
  return flatten(m);
}

void apply_params_file(PipelineConfig& config, const std::string& path) {
  for (const auto& [k, v] : read_params_file(path)) {
    try {
      set_param(config, k, v);
    } catch (const std::exception& e) {
      throw ConfigError(path + ": " + k + ": " + e.what());
    }
  }
}

}  // namespace dynobs::io
