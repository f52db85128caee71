// A KITTI / SemanticKITTI sequence as a recording directory (dynobs import kitti). The LiDAR's
// pose in the world is Tr^-1 * P_i * Tr (P_i: camera 0 in the world, Tr: velodyne -> camera 0):
// the world frame ("world") has the velodyne's axes at the first scan.
// KITTI scans carry no per-point time: perceive warns and takes every point at the scan's time.
// With labels/, moving classes 252-259 become per-point ground truth (label = object id: the
// instance, or 100000 + class without one; ground classes -1, the rest 0) and gt.csv rows (the
// world axis-aligned box of each moving object's points, velocity unknown).
#pragma once

#include <string>
#include <vector>

namespace dynobs::app {

/// What to import.
struct KittiImportOptions {
  std::string sequence, out_dir;
  std::string poses;  ///< "": SEQUENCE/poses.txt
  std::string calib;  ///< "": SEQUENCE/calib.txt
  bool progress = true;
};

/// What was imported.
struct KittiImportResult {
  std::size_t frames = 0, gt_rows = 0;
  bool labelled = false;
  std::vector<std::string> notes;
};

/// Writes the recording directory; throws naming the file that is missing or bad.
KittiImportResult import_kitti(const KittiImportOptions& options);

}  // namespace dynobs::app
