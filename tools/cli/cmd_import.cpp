// dynobs import bag|kitti SOURCE --out DIR: a recording directory from a ROS 1 bag or a KITTI /
// SemanticKITTI sequence.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/bag_exchange.hpp"
#include "dynobs/app/kitti_import.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs import bag BAG --out DIR [options]\n"
           "       dynobs import kitti SEQUENCE --out DIR [options]",
           "Makes a recording directory (frames/, frames.csv, poses.txt, meta.yaml; gt.csv from "
           "SemanticKITTI\nlabels) that dynobs perceive reads, from a ROS 1 bag or a KITTI "
           "sequence.\n");
  struct Flags {
    app::BagImportOptions bag;
    app::KittiImportOptions kitti;
    bool quiet = false;
  };
  auto f = std::make_shared<Flags>();
  app.require_subcommand(1);
  CLI::App* bag = app.add_subcommand(
      "bag", "a ROS 1 bag: PointCloud2 or livox_ros_driver/CustomMsg, Odometry or /tf");
  describe(*bag,
           "usage: dynobs import bag BAG --out DIR [--cloud-topic T] [--pose-topic T] "
           "[--tf-parent F] [--tf-child F]",
           "Reads a cloud topic (sensor_msgs/PointCloud2, or livox_ros_driver/CustomMsg by the "
           "definition stored\nin the bag; every point field is kept) and a pose topic "
           "(nav_msgs/Odometry, or /tf) into a\nrecording directory. meta.yaml names the topics "
           "and frames.\n");
  bag->add_option("BAG", f->bag.bag, "the .bag file")->required()->type_name("");
  bag->add_option("--out", f->bag.out_dir, "recording directory (created)")
      ->required()
      ->type_name("DIR");
  bag->add_option("--cloud-topic", f->bag.cloud_topic,
                  "default /dynobs/points, else the only cloud topic")
      ->type_name("T");
  bag->add_option("--pose-topic", f->bag.pose_topic,
                  "default the only nav_msgs/Odometry topic, else /tf")
      ->type_name("T");
  bag->add_option("--tf-parent", f->bag.tf_parent, "/tf poses: the world frame (default: any)")
      ->type_name("F");
  bag->add_option("--tf-child", f->bag.tf_child,
                  "/tf poses: the moving frame (default: the clouds' frame)")
      ->type_name("F");
  bag->add_flag("--quiet", f->quiet, "no progress line");

  CLI::App* kitti = app.add_subcommand("kitti", "a KITTI / SemanticKITTI sequence directory");
  describe(*kitti, "usage: dynobs import kitti SEQUENCE --out DIR [--poses F] [--calib F]",
           "Reads SEQUENCE/velodyne/NNNNNN.bin (x y z remission), SEQUENCE/poses.txt (camera "
           "poses, 3x4 per scan)\nand SEQUENCE/calib.txt (Tr: velodyne to camera), optionally "
           "SEQUENCE/times.txt and SemanticKITTI's\nSEQUENCE/labels/NNNNNN.label: moving classes "
           "252-259 become per-point ground truth (label = instance)\nand gt.csv boxes.\n");
  kitti->add_option("SEQUENCE", f->kitti.sequence, "the sequence directory")
      ->required()
      ->type_name("");
  kitti->add_option("--out", f->kitti.out_dir, "recording directory (created)")
      ->required()
      ->type_name("DIR");
  kitti->add_option("--poses", f->kitti.poses, "default SEQUENCE/poses.txt")->type_name("F");
  kitti->add_option("--calib", f->kitti.calib, "default SEQUENCE/calib.txt")->type_name("F");
  kitti->add_flag("--quiet", f->quiet, "no progress line");

  return [f, bag] {
    if (bag->parsed()) {
      f->bag.progress = !f->quiet;
      const auto r = app::import_bag(f->bag);
      for (const auto& n : r.notes) std::cerr << "dynobs import: note: " << n << "\n";
      std::cout << r.frames << " frames from " << r.cloud_topic << ", " << r.poses << " poses from "
                << r.pose_topic << " (" << r.world_frame << " -> " << r.poses_frame << ") -> "
                << f->bag.out_dir << "\n";
      return 0;
    }
    f->kitti.progress = !f->quiet;
    const auto r = app::import_kitti(f->kitti);
    for (const auto& n : r.notes) std::cerr << "dynobs import: note: " << n << "\n";
    std::cout << r.frames << " scans, " << r.gt_rows << " ground-truth rows -> " << f->kitti.out_dir
              << "\n";
    return 0;
  };
}

const Command kImport("import", "a recording directory from a ROS 1 bag or a KITTI sequence",
                      setup);

}  // namespace
}  // namespace dynobs::cli
