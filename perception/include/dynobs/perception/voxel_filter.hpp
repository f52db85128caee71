// §2.2: voxel-centre filter: per voxel, the point closest to the voxel CENTRE is kept.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs {

/// Indices of the kept points, one per occupied voxel (the point nearest the voxel's centre, ties
/// to the earlier point), ordered by the first appearance of their voxel. Hash based, O(n).
std::vector<std::size_t> voxel_center_filter(const std::vector<Eigen::Vector3f>& points,
                                             const VoxelFilterConfig& config);

}  // namespace dynobs
