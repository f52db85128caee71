// A scenario file (YAML), read once into typed values and validated whole: the simulation (scene,
// actors and their motion, the drone's flight, the sensor), the perception parameters, the
// scoring options and the regression thresholds. Errors name the file, the line and the key; an
// unknown key, a wrong type or an impossible value is an error, never a silent default.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/io/config_error.hpp"
#include "dynobs/perception/config.hpp"
#include "dynobs/sim/sim_config.hpp"
#include "dynobs/util/param_table.hpp"

namespace dynobs::io {

/// Scoring options (see dynobs score).
struct ScoringSpec {
  double max_dist = 1.0;       ///< m, a track matches an object within this centre distance
  int min_visible_points = 5;  ///< an object counts when at least this many points hit it
};

/// Limits one method's run must stay within.
struct RegressionThresholds {
  std::optional<double> mota_min, miss_rate_max, fp_rate_max;
  std::optional<double> position_error_max, velocity_error_max;  ///< m, m/s
  std::optional<long> dynamic_reports_max;  ///< (track, frame) pairs reported dynamic
  std::optional<long> min_matches;          ///< matched pairs (CLEAR MOT num_matches)
  /// True if no limit is set.
  bool empty() const;
};

/// The ctest regression of a scenario: a run at this seed and duration must stay within these.
/// The block's own limits are the paper's method's; a `dynobs:` map inside it holds the dynobs
/// method's.
struct RegressionSpec : RegressionThresholds {
  std::optional<double> duration;     ///< s (else the scenario's)
  std::optional<std::uint64_t> seed;  ///< (else the scenario's)
  std::optional<RegressionThresholds> dynobs;
  /// True if the scenario has no regression: block.
  bool empty() const;
};

/// A whole scenario.
struct Scenario {
  std::string file;           ///< the YAML file it was read from ("" if built in code)
  sim::SimConfig sim;         ///< what the simulator takes (sensor and pattern included)
  std::string pattern_csv;    ///< sensor.pattern_csv: a Livox CSV replacing the rosette ("": none)
  PipelineConfig perception;  ///< defaults, the sensor's FOV and range gate, the perception: keys
  ScoringSpec scoring;
  RegressionSpec regression;
  /// Sensor keys given explicitly (they survive a change of sensor.preset).
  std::set<std::string> sensor_keys;
  /// Perception keys given explicitly (the others of motion.fov_*, motion.*_range follow the
  /// sensor).
  std::set<std::string> perception_keys;

  /// The scenario's name (sim.name).
  const std::string& name() const { return sim.name; }
};

/// Reads and validates a scenario file. Errors are ConfigError("FILE:LINE: key: what is wrong").
Scenario load_scenario(const std::string& path);

/// Sets one value by dotted key, as `--set` does, then validates the whole scenario again:
/// duration, seed, timestep, moving_threshold, drone.<speed|altitude|mass|arm|start_delay>,
/// sensor.preset, sensor.<field>, sensor.pattern_csv, perception.<param>,
/// scoring.<max_dist|min_visible_points>. Errors are ConfigError("--set KEY=VALUE: ...").
void set_scenario_value(Scenario& scenario, const std::string& key, const std::string& value);

/// Sets one sensor key: "preset" (the preset's values, keeping the fields given explicitly),
/// "pattern_csv", or a LiDAR field (see sim::lidar_params); throws std::invalid_argument.
void set_sensor_value(Scenario& scenario, const std::string& key, const std::string& value);

/// The keys set_sensor_value() accepts besides "preset": the LiDAR fields, then pattern_csv.
std::vector<std::string> sensor_keys();

/// Checks the scenario as a whole (the sensor, its frame period against the time step, the
/// perception parameters), makes the perception's FOV check follow the sensor unless set, and
/// loads the scan pattern file; throws ConfigError naming the scenario.
void validate(Scenario& scenario);

/// The scalar scenario keys (duration, seed, ..., scoring.max_dist), bound to `scenario`.
params::ParamTable scenario_params(Scenario& scenario);

}  // namespace dynobs::io
