// Recordings to and from ROS 1 bags (dynobs import bag, dynobs export bag).
//   import: a cloud topic (sensor_msgs/PointCloud2 or livox_ros_driver/CustomMsg, every field
//           kept, stamped by its header or Livox timebase) and a pose topic (nav_msgs/Odometry or
//           /tf) become frames/, frames.csv, poses.txt and meta.yaml (frame names, topics)
//   export: /dynobs/points (the frames, sensor frame), /dynobs/labelled (per-point labels, world),
//           /dynobs/tracks and /dynobs/gt (MarkerArray), /tf and /dynobs/odom (the sensor), and
//           /dynobs/meta (meta.yaml as std_msgs/String)
#pragma once

#include <string>
#include <vector>

namespace dynobs::app {

/// What to import from a bag.
struct BagImportOptions {
  std::string bag, out_dir;
  std::string cloud_topic;  ///< "": /dynobs/points, else the only cloud topic
  std::string pose_topic;   ///< "": the only nav_msgs/Odometry topic, else /tf
  std::string tf_parent;    ///< /tf poses: the parent frame ("": any)
  std::string tf_child;     ///< /tf poses: the child frame ("": the clouds' frame)
  bool progress = true;
};

/// What an import did.
struct BagImportResult {
  std::size_t frames = 0, poses = 0;
  std::string cloud_topic, pose_topic, world_frame, sensor_frame, poses_frame;
  std::vector<std::string> notes;  ///< what was assumed, one line each
};

/// Writes a recording directory from a bag; throws naming the bag and topic.
BagImportResult import_bag(const BagImportOptions& options);

/// What to export to a bag.
struct BagExportOptions {
  std::string recording, out_bag;
  std::string tracks_csv;  ///< "": RECORDING/tracks.csv if it exists
  std::string labels_dir;  ///< "": RECORDING/labels if it exists
  bool progress = true;
};

/// What an export wrote.
struct BagExportResult {
  std::size_t frames = 0, poses = 0, track_frames = 0, label_frames = 0;
  std::string world_frame, sensor_frame;
};

/// Writes the bag (atomically); throws naming the input file that cannot be read.
BagExportResult export_bag(const BagExportOptions& options);

}  // namespace dynobs::app
