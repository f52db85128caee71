// Recorded poses to the sensor trajectory the pipeline needs: the LiDAR's pose in the world at
// every point's time.
//   extrinsic:      poses of the IMU (body), as LiDAR odometry such as FAST-LIO publishes them,
//                   become LiDAR poses with T_world_lidar = T_world_imu * T_imu_lidar
//   interpolation:  within the samples (lerp + slerp, perception's Trajectory)
//   extrapolation:  at most `max_extrapolation` s before the first and after the last sample, at
//                   the constant linear and angular velocity of the two end samples
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynobs/perception/trajectory.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs::app {

/// How recorded poses become sensor poses.
struct PoseOptions {
  std::optional<Pose> extrinsic;   ///< T_imu_lidar: the LiDAR's pose in the frame of the poses
  double max_extrapolation = 0.1;  ///< s beyond the first and last sample (0: none)
};

/// Parses "tx,ty,tz,qx,qy,qz,qw" (TUM order, metres; the quaternion is normalised); throws
/// std::invalid_argument naming the text.
Pose parse_extrinsic(const std::string& text);

/// The sensor trajectory of `poses` (time-ordered): extrinsic applied, one extrapolated sample
/// added at each end. Throws std::runtime_error naming `source` for out-of-order times.
Trajectory sensor_trajectory(const std::vector<Pose>& poses, const PoseOptions& options,
                             const std::string& source);

}  // namespace dynobs::app
