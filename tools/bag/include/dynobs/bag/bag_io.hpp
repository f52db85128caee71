// ROS 1 bags through Debian's rosbag_storage: the clouds, poses and boxes of a recording in the
// message types RViz and Foxglove show. No ROS master, no roscpp node: files only.
//   read:   sensor_msgs/PointCloud2 (through pcl_conversions), livox_ros_driver/CustomMsg (by the
//           definition stored in the bag), nav_msgs/Odometry, tf2_msgs/TFMessage
//   write:  sensor_msgs/PointCloud2, visualization_msgs/MarkerArray, nav_msgs/Odometry,
//           tf2_msgs/TFMessage, std_msgs/String
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynobs/io/pcd.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs::bag {

/// A topic of a bag and the type of its messages.
struct TopicInfo {
  std::string topic, type;
  std::size_t messages = 0;
};

/// The topics of the bag at `path`; throws std::runtime_error naming it if it cannot be opened.
std::vector<TopicInfo> bag_topics(const std::string& path);

/// One point cloud message: its header stamp (s), frame and points with every field.
struct BagCloud {
  double stamp = 0.0;
  std::string frame_id;
  io::PcdCloud cloud;
};

/// Calls `fn` for each message on `topic` (PointCloud2 or livox_ros_driver/CustomMsg), in bag
/// order. A CustomMsg becomes x y z offset_time reflectivity tag line, stamped at its `timebase`.
/// Throws naming the bag, topic and message number for messages that cannot be read.
void read_clouds(const std::string& path, const std::string& topic,
                 const std::function<void(BagCloud&&)>& fn);

/// A pose from the bag: `child` in `parent` at `pose.t`.
struct BagPose {
  Pose pose;
  std::string parent, child;
};

/// Every pose on `topic`: nav_msgs/Odometry (header.frame_id -> child_frame_id) or
/// tf2_msgs/TFMessage (each transform; keep those whose child is `tf_child` and, unless empty,
/// whose parent is `tf_parent`). In time order.
std::vector<BagPose> read_poses(const std::string& path, const std::string& topic,
                                const std::string& tf_parent = "",
                                const std::string& tf_child = "");

/// A box to draw (a track or a ground-truth object).
struct BagBox {
  int id = 0;
  std::string ns;  ///< marker namespace ("tracks", "gt")
  Obb box;
  float r = 1, g = 1, b = 1, a = 0.5f;
  std::string text;  ///< label drawn above the box ("" none)
};

/// Writes a bag atomically: messages go to a temporary file that replaces `path` on close().
class BagWriter {
 public:
  /// Opens the temporary file; throws naming `path`.
  explicit BagWriter(const std::string& path);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;
  /// A sensor_msgs/PointCloud2 of `cloud` (every field, unorganised) in `frame_id`.
  void cloud(const std::string& topic, double stamp, const std::string& frame_id,
             const io::PcdCloud& cloud);
  /// A nav_msgs/Odometry: `child` at `pose` in `parent` (twist left zero).
  void odometry(const std::string& topic, const Pose& pose, const std::string& parent,
                const std::string& child);
  /// A tf2_msgs/TFMessage on /tf with the one transform parent -> child.
  void tf(const Pose& pose, const std::string& parent, const std::string& child);
  /// A visualization_msgs/MarkerArray: DELETEALL, then a CUBE (and a TEXT_VIEW_FACING if it has
  /// text) per box, in `frame_id`.
  void boxes(const std::string& topic, double stamp, const std::string& frame_id,
             const std::vector<BagBox>& boxes);
  /// A std_msgs/String (e.g. the recording's meta.yaml).
  void text(const std::string& topic, double stamp, const std::string& text);
  /// Closes the bag and moves it onto `path`.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::bag
