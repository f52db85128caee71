// Sparse points of a tracked mover (the dynobs method, not in the paper): a walker coming out from
// behind an occluder, or seen for a frame through a gap, returns a handful of points that DBSCAN
// leaves as noise (no point has minPts neighbours within ε). Where a moving track's box, moved to
// now, holds them and no cluster, they are that object's measurement.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/split.hpp"

namespace dynobs {

/// For each moving box (SplitBox::moving) that holds none of the existing clusters' points (grown
/// by config.gather_margin), the noise points inside it (indices into `points`, DBSCAN's
/// unclustered non-ground points) become a new cluster when there are at least
/// config.gather_min_points of them. A point joins the first box that holds it. New clusters are
/// appended, so the existing ones keep their order, and `from` receives, per added cluster, the
/// index of its box; returns how many were added.
int gather_by_boxes(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& noise,
                    const std::vector<SplitBox>& boxes, const SplitConfig& config,
                    std::vector<std::vector<int>>& clusters, std::vector<int>& from);

}  // namespace dynobs
