// Sparse points of a tracked mover (the dynobs method, not in the paper): a walker coming out from
// behind an occluder, or seen for a frame through a gap, returns a handful of points that DBSCAN
// leaves as noise (no point has minPts neighbours within ε). Where a moving track's box, moved to
// now, holds them and no cluster, they are that object's measurement.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// For each box (a moving track's, moved to now) that holds none of the points of `clusters`
/// (grown by config.gather_margin), the noise points inside it (indices into `points`, DBSCAN's
/// unclustered non-ground points) become a cluster of `gathered` when there are at least
/// config.gather_min_points of them; `from` receives, per gathered cluster, the index of its box.
/// A point joins the first box that holds it. Returns how many clusters were gathered.
int gather_by_boxes(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& noise,
                    const std::vector<Obb>& boxes, const std::vector<std::vector<int>>& clusters,
                    const SplitConfig& config, std::vector<std::vector<int>>& gathered,
                    std::vector<int>& from);

}  // namespace dynobs
