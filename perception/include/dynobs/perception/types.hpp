// Plain data types shared by the perception stages and by everything that feeds or reads them.
// The perception library takes timestamped points and sensor poses only: no simulator types here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace dynobs {

/// One LiDAR frame: points in the sensor frame, each with its own time since `stamp`.
struct Scan {
  int index = 0;                        ///< frame number in the recording
  double stamp = 0.0;                   ///< frame start time (s)
  std::vector<Eigen::Vector3f> points;  ///< sensor frame (m)
  std::vector<float> time;              ///< per point, seconds since `stamp`
  std::vector<std::uint8_t> line;       ///< per point, laser line (0..5 on an AVIA)
  std::vector<std::int32_t> label;      ///< per point ground truth, may be empty (see GtLabel)
};

/// Slack (s) for time windows of whole frames ("0.3 s back"): a frame's time is its last
/// return's time, so frame times jitter by up to a few milliseconds around the frame period.
constexpr double kFrameTimeSlack = 0.02;

/// Ground-truth point labels carried by simulated scans: an actor id (>= 1), or one of these.
enum GtLabel : std::int32_t { kGtGround = -1, kGtStatic = 0 };

/// Pose of the sensor in the world at time t: x_world = q * x_sensor + p.
struct Pose {
  double t = 0.0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// Per-point label of the perception output.
enum class PointLabel : std::uint8_t {
  Ground = 0,
  Static = 1,
  Dynamic = 2,
  Uncertain = 3,
  Noise = 4
};

/// Label of a cluster or track.
enum class ObjectLabel : std::uint8_t { Static = 0, Dynamic = 1, Uncertain = 2 };

/// Oriented bounding box: centre, axes as the columns of a rotation matrix, full edge lengths.
struct Obb {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/// A tracked obstacle as reported per frame.
struct Track {
  int id = 0;
  ObjectLabel label = ObjectLabel::Dynamic;
  Obb box;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< m/s, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s, world
  double age = 0.0;                                            ///< s since the track started
  bool lost = false;                                           ///< not matched this frame
};

/// Ground truth of one obstacle at one instant (world frame), as a simulator or a labelled
/// recording gives it; one row of gt.csv.
struct GtObject {
  int id = 0;              ///< actor id (>= 1), also the per-point GT label of its hits
  std::string cls;         ///< e.g. "pedestrian", "cuboid"
  bool moving = false;     ///< faster than the scenario's moving threshold
  int visible_points = 0;  ///< LiDAR returns on it in this frame
  Eigen::Vector3d center = Eigen::Vector3d::Zero();       ///< true oriented box centre (m)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();     ///< m/s (NaN where unknown)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< box orientation
  Eigen::Vector3d size = Eigen::Vector3d::Zero();         ///< full edge lengths (m)
};

/// Text names used in files ("dynamic", "uncertain", "static"; "ground", ..., "noise").
const char* to_string(ObjectLabel label);
const char* to_string(PointLabel label);

}  // namespace dynobs
