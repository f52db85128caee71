// Cluster splitting by tracked objects (the dynobs method, not in the paper): DBSCAN joins a walker
// to a box it passes within ε of, and the fused cluster then has neither object's box nor motion.
// Where the objects were tracked apart a moment ago, their last observed boxes, moved to now, say
// which points belong to which.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// A tracked object's box for splitting.
struct SplitBox {
  Obb box;              ///< last observed box moved to now
  bool moving = false;  ///< the track has shown motion (its object may have grown ahead of it)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< the track's filtered velocity
};

/// Splits each cluster (point indices into `points`) that holds at least min_points inside a
/// moving box and as many inside a static one (grown by margin): a moving object fused with a
/// static one. Each point goes to the box that contains it (the nearest in the boxes' own scale
/// when several do); points in no box, or in a box holding fewer than min_points, go to the nearest
/// moving box holding more (the part of a moving object ahead of its last box). Only moving and
/// static objects are split apart: two moving tracks sharing a cluster are often one object seen
/// twice, and splitting would keep both alive. Returns the number of clusters split; new clusters
/// are appended, so untouched clusters keep their order.
int split_by_boxes(const std::vector<Eigen::Vector3f>& points, const std::vector<SplitBox>& boxes,
                   const SplitConfig& config, std::vector<std::vector<int>>& clusters);

}  // namespace dynobs
