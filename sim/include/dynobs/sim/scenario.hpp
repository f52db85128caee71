// A scenario file (YAML): the scene, the actors and their motion, the drone's flight, the sensor,
// the perception parameters, the scoring options and the regression thresholds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/sim/route.hpp"

namespace dynobs::sim {

/// One moving (or standing) obstacle.
struct ActorSpec {
  int id = 1;                       ///< ground-truth id (>= 1), also the point label of its hits
  std::string kind = "pedestrian";  ///< pedestrian | cuboid
  double height = 1.75;             ///< pedestrian height (m)
  Eigen::Vector3d size{1.0, 1.0, 1.0};  ///< cuboid full size (m)
  double elevation = 0.0;               ///< cuboid: height of its bottom face above the ground (m)
  bool face_motion = true;              ///< turn to face the direction of travel
  Eigen::Vector3d rgb{0.8, 0.6, 0.4};
  MotionSpec motion;
};

/// The quadrotor, its flight and its LiDAR mount.
struct DroneSpec {
  double mass = 1.4;                  ///< kg (330 mm class)
  double arm = 0.165;                 ///< m, centre to rotor (330 mm motor-to-motor diagonal)
  double speed = 1.0;                 ///< commanded cruise speed along the path (m/s)
  double altitude = 1.5;              ///< m, used for waypoints given as [x, y]
  std::vector<Eigen::Vector3d> path;  ///< waypoints (world, m)
  bool loop = false;                  ///< fly the path in a loop instead of hovering at its end
  double start_delay = 0.0;           ///< s of hovering before the flight starts
  Eigen::Vector3d mount_xyz{0.08, 0.0, 0.03};    ///< LiDAR position in the body frame (m)
  Eigen::Vector3d mount_rpy_deg{0.0, 0.0, 0.0};  ///< LiDAR roll, pitch, yaw in the body frame
};

/// Scoring options (see dynobs score).
struct ScoringSpec {
  double max_dist = 1.0;       ///< m, a track matches an object within this centre distance
  int min_visible_points = 5;  ///< an object counts when at least this many points hit it
};

/// A whole scenario.
struct Scenario {
  std::string file;  ///< the YAML file it was read from ("" if built in code)
  std::string name;
  std::string scene;        ///< MJCF scene file (absolute path)
  double duration = 20.0;   ///< simulated seconds
  double timestep = 0.005;  ///< physics step (s); the LiDAR frame period must be a multiple
  std::uint64_t seed = 1;
  double moving_threshold = 0.2;  ///< m/s: an actor slower than this is not a moving obstacle
  std::string sensor_preset = "paper";
  std::vector<std::pair<std::string, std::string>> sensor_overrides;  ///< LidarConfig field = value
  DroneSpec drone;
  std::vector<ActorSpec> actors;
  std::vector<std::pair<std::string, std::string>> perception;  ///< perception parameter = value
  ScoringSpec scoring;
  std::map<std::string, double> regression;  ///< e.g. mota_min, position_error_max
};

/// Reads and validates a scenario file. Errors are ConfigError("FILE:LINE: key: what is wrong").
Scenario load_scenario(const std::string& path);

/// Sets one value by dotted key, as `--set` does: duration, seed, timestep, sensor.preset,
/// sensor.<field>, drone.speed, drone.altitude, perception.<param>, scoring.max_dist, ...
void set_scenario_value(Scenario& s, const std::string& key, const std::string& value);

}  // namespace dynobs::sim
