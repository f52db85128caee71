// The LiDAR model's scan pattern as a Livox-layout CSV (dynobs scan-pattern).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dynobs::app {

/// Which pattern and how much of it.
struct ScanPatternOptions {
  std::string preset = "avia";                                ///< sensor preset
  std::vector<std::pair<std::string, std::string>> settings;  ///< sensor key = value overrides
  int frames = 1;                                             ///< frames to write
  std::string out;                                            ///< CSV file
};

/// What was written.
struct ScanPatternResult {
  std::int64_t samples = 0;
  double frame_period = 0;
  std::string preset;
};

/// The keys a setting may use: the LiDAR fields, then pattern_csv.
std::vector<std::string> sensor_keys();

/// Writes the pattern; std::invalid_argument for a bad preset or setting (naming it).
ScanPatternResult write_scan_pattern(const ScanPatternOptions& options);

}  // namespace dynobs::app
