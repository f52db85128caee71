#include "dynobs/io/params_file.hpp"

#include <stdexcept>

#include "yaml_reader.hpp"

namespace dynobs::io {

std::vector<std::pair<std::string, std::string>> read_params_file(const std::string& path) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const FlatValue& v : flatten(YamlMap(load_yaml_file(path), path, "")))
    out.emplace_back(v.key, v.value);
  return out;
}

void apply_params_file(PipelineConfig& config, const std::string& path) {
  for (const FlatValue& v : flatten(YamlMap(load_yaml_file(path), path, ""))) {
    try {
      set_param(config, v.key, v.value);
    } catch (const std::exception& e) {
      throw ConfigError(v.where + ": " + e.what());
    }
  }
}

}  // namespace dynobs::io
