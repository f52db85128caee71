// Scan patterns in the CSV layout of Livox's Gazebo plugin (livox_laser_simulation,
// scan_mode/*.csv): header `Time/s,Azimuth/deg,Zenith/deg`, one sample per row. The plugin builds
// each ray as Euler(roll 0, pitch = Zenith − 90°, yaw = Azimuth) applied to +x, i.e. direction
// (cos p cos y, cos p sin y, −sin p): so our az = Azimuth and el = 90° − Zenith. An optional 4th
// column `line` gives the laser line (default: row index mod lines). The plugin itself only reads
// 3-column rows, so feed it a file without the `line` column.
#pragma once

#include <cstdint>
#include <string>

#include "dynobs/sim/scan_pattern.hpp"

namespace dynobs::io {

/// The most samples a scan-pattern CSV may hold, read or written (about 450 MB of text; 416
/// frames of the avia preset).
constexpr std::int64_t kMaxScanPatternRows = 10000000;

/// Reads a pattern fired by `lines` lasers; errors name the file, line and column.
sim::ScanPattern read_scan_pattern_csv(const std::string& path, int lines = 6);

/// Writes samples 0 .. samples − 1 of `pattern` with a `line` column, atomically (a temporary
/// file next to `path`, then renamed): time 9 decimals, angles 6. More than kMaxScanPatternRows
/// samples is std::invalid_argument, before anything is written.
void write_scan_pattern_csv(const std::string& path, const sim::ScanPattern& pattern,
                            std::int64_t samples);

}  // namespace dynobs::io
