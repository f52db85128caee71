#include "dynobs/app/kitti_import.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "dynobs/app/progress.hpp"
#include "dynobs/io/kitti.hpp"
#include "dynobs/io/recording.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

// GT id of a moving point (>= 1): its instance, or 100000 + class when it has none.
int object_id(std::uint32_t label) {
  const std::uint32_t inst = label >> 16;
  return inst > 0 ? static_cast<int>(inst) : 100000 + static_cast<int>(label & 0xffffu);
}

}  // namespace

KittiImportResult import_kitti(const KittiImportOptions& o) {
  const fs::path seq(o.sequence);
  const fs::path velodyne = seq / "velodyne", labels = seq / "labels";
  if (!fs::is_directory(velodyne))
    throw std::runtime_error(o.sequence + ": no velodyne/ directory (velodyne/NNNNNN.bin)");
  std::vector<int> scans;
  for (const auto& e : fs::directory_iterator(velodyne)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() != ".bin" || stem.empty() || stem.size() > 6 ||
        stem.find_first_not_of("0123456789") != std::string::npos)
      continue;
    scans.push_back(std::stoi(stem));
  }
  std::sort(scans.begin(), scans.end());
  if (scans.empty()) throw std::runtime_error(velodyne.string() + ": no NNNNNN.bin scans");
  const std::string poses_file = o.poses.empty() ? (seq / "poses.txt").string() : o.poses;
  const std::string calib_file = o.calib.empty() ? (seq / "calib.txt").string() : o.calib;
  for (const std::string& f : {poses_file, calib_file})
    if (!fs::exists(f)) throw std::runtime_error(f + ": missing");
  const std::vector<Eigen::Isometry3d> cam = io::read_kitti_poses(poses_file);
  const Eigen::Isometry3d tr = io::read_kitti_calib_tr(calib_file);
  if (static_cast<std::size_t>(scans.back()) >= cam.size())
    throw std::runtime_error(poses_file + ": " + std::to_string(cam.size()) + " poses, but scan " +
                             std::to_string(scans.back()) + " exists");
  KittiImportResult res;
  std::vector<double> times;
  if (fs::exists(seq / "times.txt")) {
    times = io::read_kitti_times((seq / "times.txt").string());
    if (static_cast<std::size_t>(scans.back()) >= times.size())
      throw std::runtime_error((seq / "times.txt").string() + ": " + std::to_string(times.size()) +
                               " times, but scan " + std::to_string(scans.back()) + " exists");
  } else {
    res.notes.push_back("no times.txt: scans are taken 0.1 s apart");
  }
  auto time_of = [&](int scan) { return times.empty() ? 0.1 * scan : times[scan]; };
  res.labelled = fs::is_directory(labels);

  io::RecordingWriter writer(o.out_dir);
  std::vector<Pose> poses;
  std::vector<io::GtRow> gt;
  Progress progress("import " + o.sequence, static_cast<double>(scans.size()), o.progress);
  const Eigen::Isometry3d tr_inv = tr.inverse();
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const int scan = scans[k];
    char name[32];
    std::snprintf(name, sizeof name, "%06d", scan);
    io::PcdCloud cloud = io::read_kitti_scan((velodyne / (std::string(name) + ".bin")).string());
    const Eigen::Isometry3d world_lidar = tr_inv * cam[static_cast<std::size_t>(scan)] * tr;
    Pose pose;
    pose.t = time_of(scan);
    pose.p = world_lidar.translation();
    pose.q = Eigen::Quaterniond(world_lidar.rotation()).normalized();
    if (!poses.empty() && pose.t <= poses.back().t)
      throw std::runtime_error("scan " + std::to_string(scan) + " at " + std::to_string(pose.t) +
                               " s is not after the previous scan");
    poses.push_back(pose);
    if (res.labelled) {
      const std::string lf = (labels / (std::string(name) + ".label")).string();
      const std::vector<std::uint32_t> l = io::read_kitti_labels(lf);
      if (l.size() != cloud.points.size())
        throw std::runtime_error(lf + ": " + std::to_string(l.size()) + " labels for " +
                                 std::to_string(cloud.points.size()) + " points");
      io::PcdField label{"label", 'I', 4, std::vector<double>(l.size(), 0.0)};
      struct Box {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d hi = -lo;
        int points = 0;
        std::uint32_t cls = 0;
      };
      std::map<int, Box> boxes;
      for (std::size_t i = 0; i < l.size(); ++i) {
        if (io::kitti_is_ground(l[i])) label.values[i] = -1;
        if (!io::kitti_is_moving(l[i])) continue;
        const int id = object_id(l[i]);
        label.values[i] = id;
        Box& b = boxes[id];
        const Eigen::Vector3d w = world_lidar * cloud.points[i].cast<double>();
        b.lo = b.lo.cwiseMin(w);
        b.hi = b.hi.cwiseMax(w);
        ++b.points;
        b.cls = l[i];
      }
      cloud.fields.push_back(std::move(label));
      for (const auto& [id, b] : boxes) {
        io::GtRow row;
        row.frame = static_cast<int>(k);
        row.time = pose.t;
        row.object.id = id;
        row.object.cls = io::kitti_class_name(b.cls);
        row.object.moving = true;
        row.object.visible_points = b.points;
        row.object.center = 0.5 * (b.lo + b.hi);
        row.object.size = b.hi - b.lo;
        row.object.velocity = Eigen::Vector3d::Constant(std::nan(""));
        gt.push_back(row);
      }
    }
    writer.write_cloud_frame(static_cast<int>(k), pose.t, cloud);
    progress.update(static_cast<double>(k + 1), "scan " + std::to_string(scan));
  }
  writer.write_poses(poses);
  if (res.labelled) writer.write_gt(gt);
  io::Meta meta;
  meta["source"] = "KITTI sequence " + seq.filename().string();
  meta["world_frame"] = "world";
  meta["world_axes"] = "the velodyne's at the first scan (pose = Tr^-1 * P_i * Tr)";
  meta["sensor_frame"] = "velodyne";
  meta["poses_frame"] = "velodyne";
  meta["frame_period"] = "0.1";
  if (res.labelled)
    meta["point_labels"] = "-1 ground classes, 0 other, k>=1 moving object k (gt.csv id)";
  writer.write_meta(meta);
  writer.finish();
  res.frames = scans.size();
  res.gt_rows = gt.size();
  progress.finish(std::to_string(res.frames) + " scans -> " + o.out_dir);
  return res;
}

}  // namespace dynobs::app
