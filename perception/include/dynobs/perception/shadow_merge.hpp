// Shadow merge (the dynobs method, not in the paper): a nearer object's shadow cuts a farther one
// in two, and DBSCAN then keeps the two visible parts apart (a cuboid behind a pillar: its front
// face on one side of the shadow, its side face on the other). Two clusters whose gap the sensor
// did not see, because every ray towards it ended on something nearer, may be one object; two
// whose gap it saw empty are not.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/dbscan.hpp"
#include "dynobs/perception/free_space.hpp"
#include "dynobs/perception/split.hpp"

namespace dynobs {

/// Merges clusters of `result` (over `points`) when one of them holds at least half its points
/// inside a moving track's box of `boxes` (grown by config.box_margin) and neither inside a static
/// one's, their nearest points are at most config.max_gap apart, their merged horizontal (x, y)
/// extents stay <= config.max_extent, and their gap lies in a third object's shadow in `now` (the
/// depth image of the frame's own returns): of the points sampled every config.step along the
/// segment between the two nearest points, at least config.min_shadowed of them have a return in
/// their direction clearly in front of the nearest point of either cluster (Occluded at that
/// range), and none is Free at its own range. Deterministic (pairs in id order, union-find);
/// renumbers clusters by their smallest original id. Returns the merges done. config.max_gap <= 0
/// disables it.
int merge_shadowed(const std::vector<Eigen::Vector3f>& points, const DepthImage& now,
                   const std::vector<SplitBox>& boxes, const ShadowMergeConfig& config,
                   DbscanResult& result);

}  // namespace dynobs
