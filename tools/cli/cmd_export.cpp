// dynobs export bag DIR --out F.bag: a recording and its results as a ROS 1 bag for RViz.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/bag_exchange.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app, "usage: dynobs export bag DIR --out F.bag [--tracks tracks.csv] [--labels DIR]",
           "Writes a recording directory and its results as a ROS 1 bag:\n"
           "  /dynobs/points     sensor_msgs/PointCloud2, each frame in the sensor frame (all "
           "its fields)\n"
           "  /dynobs/labelled   sensor_msgs/PointCloud2, per-point labels in the world frame "
           "(field label)\n"
           "  /dynobs/tracks     visualization_msgs/MarkerArray, the tracks (green dynamic, "
           "yellow uncertain)\n"
           "  /dynobs/gt         visualization_msgs/MarkerArray, the ground truth (blue)\n"
           "  /tf, /dynobs/odom  the sensor: tf2_msgs/TFMessage and nav_msgs/Odometry\n"
           "  /dynobs/meta       std_msgs/String: meta.yaml with the frame names\n"
           "Frames: world_frame and sensor_frame of meta.yaml (default map and lidar).\n");
  struct Flags {
    app::BagExportOptions bag;
    bool quiet = false;
  };
  auto f = std::make_shared<Flags>();
  app.require_subcommand(1);
  CLI::App* bag = app.add_subcommand("bag", "a ROS 1 bag for RViz / Foxglove");
  describe(*bag, "usage: dynobs export bag DIR --out F.bag [--tracks tracks.csv] [--labels DIR]",
           "See dynobs export --help for the topics.\n");
  bag->add_option("DIR", f->bag.recording, "a recording directory")->required()->type_name("");
  bag->add_option("--out", f->bag.out_bag, "the bag to write")->required()->type_name("F.bag");
  bag->add_option("--tracks", f->bag.tracks_csv, "tracks (default DIR/tracks.csv if present)")
      ->type_name("F");
  bag->add_option("--labels", f->bag.labels_dir, "per-point labels (default DIR/labels if present)")
      ->type_name("DIR");
  bag->add_flag("--quiet", f->quiet, "no progress line");
  return [f] {
    f->bag.progress = !f->quiet;
    const auto r = app::export_bag(f->bag);
    std::cout << r.frames << " frames, " << r.poses << " poses, " << r.track_frames
              << " frames of tracks, " << r.label_frames << " of labels (frames " << r.world_frame
              << ", " << r.sensor_frame << ") -> " << f->bag.out_bag << "\n";
    return 0;
  };
}

const Command kExport("export", "a recording and its results as a ROS 1 bag (RViz)", setup);

}  // namespace
}  // namespace dynobs::cli
