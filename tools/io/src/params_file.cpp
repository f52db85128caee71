#include "dynobs/io/params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "dynobs/util/text.hpp"
#include "yaml_reader.hpp"

namespace dynobs::io {

std::vector<std::pair<std::string, std::string>> read_params_file(const std::string& path) {
  const YamlMap m(load_yaml_file(path), path, "");
  return flatten(m);
}

std::string format_params_yaml(const std::vector<std::pair<std::string, std::string>>& params) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [key, value] : params) {
    const std::vector<std::string> parts = text::split(key, '.');
    std::vector<YAML::Node> path{root};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) path.push_back(path.back()[parts[i]]);
    path.back()[parts.back()] = value;
  }
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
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
