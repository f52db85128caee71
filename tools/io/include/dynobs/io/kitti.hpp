// KITTI odometry / SemanticKITTI files.
//   velodyne/NNNNNN.bin   float32 x y z remission per point (m, velodyne frame)
//   labels/NNNNNN.label   uint32 per point: low 16 bits semantic class, high 16 bits instance
//   poses.txt             per scan 12 numbers, the 3x4 row-major pose of camera 0 in the world
//   calib.txt             "Tr: " + 12 numbers, velodyne -> camera 0
//   times.txt             per scan its time (s)
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/io/pcd.hpp"

namespace dynobs::io {

/// A velodyne scan: points and a `remission` field (F4); throws naming the file if its size is
/// not a multiple of 16 bytes.
PcdCloud read_kitti_scan(const std::string& path);

/// SemanticKITTI labels, one per point; throws naming the file if its size is not a multiple of 4.
std::vector<std::uint32_t> read_kitti_labels(const std::string& path);

/// The poses of poses.txt (one 3x4 matrix per line); throws naming file:line.
std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path);

/// The `Tr` (velodyne -> camera 0) of calib.txt; throws naming the file if it has none.
Eigen::Isometry3d read_kitti_calib_tr(const std::string& path);

/// The times of times.txt, one per line; throws naming file:line.
std::vector<double> read_kitti_times(const std::string& path);

/// True for SemanticKITTI's moving classes (252-259: moving car ... moving other vehicle).
bool kitti_is_moving(std::uint32_t label);
/// True for its ground classes (road, parking, sidewalk, other ground, lane marking, terrain).
bool kitti_is_ground(std::uint32_t label);
/// The name of a SemanticKITTI moving class ("moving-car" ...), "" for others.
std::string kitti_class_name(std::uint32_t label);

}  // namespace dynobs::io
