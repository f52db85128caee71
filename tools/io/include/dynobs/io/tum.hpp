// Sensor trajectories in the TUM RGB-D format: `timestamp tx ty tz qx qy qz qw` per line,
// whitespace separated, '#' starts a comment line.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dynobs/perception/types.hpp"

namespace dynobs::io {

/// The most poses a TUM file may hold (10 h at 2 ms steps is 18 million).
constexpr std::size_t kMaxTumPoses = 20000000;

/// Reads poses.txt (at most kMaxTumPoses, a file of at most 2 GiB); quaternions are normalised;
/// throws naming file:line and the field on bad input (wrong field count, non-numbers, zero
/// quaternion, decreasing timestamps).
std::vector<Pose> read_tum(const std::string& path);

/// Parses TUM text; `source` names the file in messages.
std::vector<Pose> parse_tum(const std::string& text, const std::string& source);

/// Writes poses atomically, one pose per line, every number so that it reads back exactly: the
/// time with the fewest decimals that do (format_exact), the pose with 17 significant digits.
void write_tum(const std::string& path, const std::vector<Pose>& poses);

/// The exact bytes write_tum() writes.
std::string format_tum(const std::vector<Pose>& poses);

}  // namespace dynobs::io
