// The simulation loop: the World stepped by MuJoCo, the LiDAR cast by Embree once per frame (each
// ray at its own time: sensor pose interpolated between the physics steps around it, moving
// actors interpolated by Embree motion blur between the same steps), frames with their ground
// truth.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "dynobs/perception/types.hpp"
#include "dynobs/sim/lidar.hpp"
#include "dynobs/sim/lidar_config.hpp"
#include "dynobs/sim/raycaster.hpp"
#include "dynobs/sim/world.hpp"

namespace dynobs::sim {

/// One finished LiDAR frame and the ground truth at its end.
struct SimFrame {
  Scan scan;                 ///< points in the sensor frame, times since scan.stamp
  double end_time = 0.0;     ///< the frame covers [scan.stamp, end_time)
  std::vector<GtObject> gt;  ///< every actor at end_time, visible_points counted from the scan
};

class Simulation {
 public:
  /// Validates `config` (std::invalid_argument, see validate()) and builds the world at t = 0.
  /// `threads` > 0 overrides the sensor's thread count (results are identical for any count).
  explicit Simulation(const SimConfig& config, int threads = 0);
  /// One physics step; the step that completes a frame casts its rays and returns true.
  bool step();
  /// The frame completed by the last step() that returned true.
  SimFrame take_frame();
  /// The same, moved into `out`, whose old buffers the next frame reuses: a caller that keeps one
  /// SimFrame allocates no per-frame point buffers.
  void take_frame(SimFrame& out);
  /// Steps until the next frame is complete (into `out`, as take_frame(SimFrame&)); false once
  /// the configured duration is reached.
  bool next_frame(SimFrame& out);
  bool done() const;
  double time() const { return world_->time(); }

  const World& world() const { return *world_; }
  const LidarConfig& lidar_config() const { return lidar_cfg_; }
  /// The sensor pose at every physics step so far (including t = 0), but those forgotten by
  /// release_poses().
  const std::vector<Pose>& sensor_poses() const { return poses_; }
  /// Forgets the poses the next frame does not need (all but the last after a completed frame),
  /// so that a long run that does not write them keeps bounded memory; sensor_poses() then
  /// starts later, and released_poses() of them are gone.
  void release_poses();
  /// Poses forgotten by release_poses() so far.
  std::size_t released_poses() const { return released_; }
  /// Frames completed so far.
  int frames() const { return frame_index_; }

 private:
  SimConfig config_;
  std::unique_ptr<World> world_;
  LidarConfig lidar_cfg_;
  std::unique_ptr<Lidar> lidar_;
  std::unique_ptr<RayCaster> caster_;
  std::vector<Pose> poses_;
  std::vector<Pose> path_;  // the sensor poses of the frame being cast
  Scan current_;
  SimFrame ready_;
  int frame_index_ = 0;
  int steps_per_frame_ = 1;
  int motion_stride_ = 1;  // physics steps between the ray caster's motion time steps
  long step_count_ = 0;
  std::size_t released_ = 0;
};

}  // namespace dynobs::sim
