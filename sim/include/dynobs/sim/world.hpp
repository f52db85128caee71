// The simulated world: a MuJoCo model assembled from the configuration's scene file, its actors
// (mocap bodies moved kinematically along their routes) and the quadrotor (a free body flown by its
// controller). The model is the static description; the data is the changing state.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dynobs/perception/types.hpp"
#include "dynobs/sim/actor.hpp"
#include "dynobs/sim/quadrotor.hpp"
#include "dynobs/sim/sim_config.hpp"

namespace dynobs::sim {

/// Builds the complete MJCF text of a configuration's world (scene + actors + drone).
std::string world_mjcf(const SimConfig& config, const std::vector<Actor>& actors);

/// Loads MJCF text through MuJoCo's virtual file system (MuJoCo 2.2.2 has no load-from-string).
/// `name` is used in error messages. Throws std::runtime_error with MuJoCo's message.
mjModel* load_mjcf_string(const std::string& xml, const std::string& name);

/// Ground footprints of the world body's fixed box, cylinder, capsule, sphere and ellipsoid geoms
/// that stand between 0.1 and 1.8 m (what a walker has to go round).
std::vector<Footprint> static_footprints(const mjModel* model);

class World {
 public:
  /// Loads the scene with the actors and the drone, at t = 0; throws naming the scene file.
  explicit World(const SimConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances one physics step: control at t, integrate to t + dt, place actors at t + dt.
  void step();
  /// Simulated time (s).
  double time() const { return data_->time; }
  /// The physics step (s).
  double timestep() const { return model_->opt.timestep; }

  /// The MuJoCo model (static description).
  const mjModel* model() const { return model_; }
  /// The MuJoCo data (changing state).
  const mjData* data() const { return data_; }
  /// The configuration the world was built from.
  const SimConfig& config() const { return config_; }
  /// The actors, in configuration order.
  const std::vector<Actor>& actors() const { return actors_; }

  /// Pose of the LiDAR in the world at the current time.
  Pose sensor_pose() const;
  /// The drone's state (world position/velocity, body rotation, body angular velocity).
  QuadState drone_state() const;
  /// The flight reference at the current time.
  FlightReference reference() const { return path_.at(time()); }
  /// Ground-truth label of every geom: actor id (>= 1), kGtStatic or kGtGround; the drone:
  /// kGtStatic.
  const std::vector<std::int32_t>& geom_labels() const { return geom_labels_; }
  /// Body id of the drone (its subtree must not be hit by its own LiDAR).
  int drone_body() const { return drone_body_; }
  /// Ground truth of every actor at the current time (visible_points left 0).
  std::vector<GtObject> ground_truth() const;

 private:
  void place_actors(double t);
  SimConfig config_;
  std::vector<Actor> actors_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  FlightPath path_;
  QuadrotorParams params_;
  std::unique_ptr<QuadController> controller_;
  std::vector<std::vector<int>> actor_mocap_;  // per actor, per part: mocap id
  std::vector<std::int32_t> geom_labels_;
  int drone_body_ = -1, lidar_site_ = -1, drone_qpos_ = 0, drone_qvel_ = 0;
  int motor_[4] = {0, 0, 0, 0};
};

}  // namespace dynobs::sim
