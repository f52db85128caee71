// The error of a bad configuration: a scenario file, a parameter file or a --set override.
#pragma once

#include <stdexcept>

namespace dynobs::io {

/// A bad configuration; the message names where: "FILE:LINE: KEY: ..." or "--set KEY=VALUE: ...".
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace dynobs::io
