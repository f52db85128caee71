// Cluster splitting by upper parts (the dynobs method, not in the paper): DBSCAN joins two walkers
// who pass within ε of each other, and the fused cluster gets one box between them, so both are
// missed. Where neither was tracked apart a moment before (split.hpp cannot help), their heads and
// shoulders still stand apart: the top layer of the cluster falls into separate pieces in the
// ground plane, while the top of a single walker, a box or a cart is one piece.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs {

/// Splits each cluster (point indices into `points`) at least head_min_height tall, at most
/// head_max_extent wide, whose points within head_layer of its top form two or more pieces of at
/// least head_min_points each (connected in x, y within head_eps). The two largest pieces must each
/// span at least half the layer in height (upright, as a head and shoulders are), the smaller must
/// hold head_min_ratio of the larger's points, and they must have
/// centres at least head_min_separation apart and at most one point of the cluster in the gap
/// between them (within head_eps / 2 of the bisector) in the head_layer below the layer. Every
/// point of the cluster goes to the side of the bisector it lies on; the split is kept only if both
/// parts hold at least min_points. Returns the number of clusters split; new clusters are appended,
/// so untouched clusters keep their order.
int split_by_heads(const std::vector<Eigen::Vector3f>& points, const SplitConfig& config,
                   std::vector<std::vector<int>>& clusters);

}  // namespace dynobs
