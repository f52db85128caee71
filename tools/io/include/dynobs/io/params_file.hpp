// Perception parameter files (--params P.yaml): a YAML mapping, nested or with dotted keys, e.g.
//   dbscan: {eps: 0.3}
//   motion.l_nn: 0.4
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs::io {

/// Every value of the file as ("a.b.c", "text"), in file order; ConfigError names file and line.
std::vector<std::pair<std::string, std::string>> read_params_file(const std::string& path);

/// The parameters as a nested YAML mapping (dotted keys become nested maps, values plain
/// scalars), in the given order: the text read_params_file reads back to the same pairs.
std::string format_params_yaml(const std::vector<std::pair<std::string, std::string>>& params);

/// Applies a parameter file to `config`; a bad key or value is a ConfigError naming file and key.
void apply_params_file(PipelineConfig& config, const std::string& path);

}  // namespace dynobs::io
