// §3.3: oriented bounding boxes from the principal axes of a cluster.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// OBB of points[idx]: axes = eigenvectors of the covariance (1/N) Σ (p - C)(p - C)^T sorted from
/// the longest to the shortest principal axis, made right-handed; size = max - min of the
/// projections on each axis (at least min_size). The centre is the middle of those extents, NOT the
/// centroid C (a one-sided sample would shift the centroid towards the seen face). Degenerate
/// inputs (1-3 or collinear points) give finite boxes; an empty index list gives a zero box of edge
/// min_size.
Obb fit_obb(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
            const ObbConfig& config = {});

/// dynobs method: an upright box for ground-bound obstacles. Its yaw is the major axis of the 2-D
/// PCA of the points' (x, y); axes are (major horizontal, minor horizontal, up); the horizontal
/// extents are taken in that frame (centre mid-extent) and the vertical one from `floor` (when it
/// is below the lowest point by at most to_ground_max: a walker whose legs were cut off by a box
/// or by the ground removal still stands on the ground; NaN = no floor) to the highest point.
Obb fit_upright_box(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
                    double floor, const ObbConfig& config = {});

/// True if p lies inside `box` grown by `margin` on every side.
bool contains(const Obb& box, const Eigen::Vector3d& p, double margin = 0.0);

/// Whether the segment from p to p + d meets `box` grown by margin on every side (slab test).
bool segment_meets(const Obb& box, const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                   double margin);

/// Centroid C = (1/N) Σ p_i of points[idx] (zero when idx is empty).
Eigen::Vector3d centroid(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx);

}  // namespace dynobs
