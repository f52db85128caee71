// §3.1, Algorithm 1: DBSCAN clustering with a hashed-grid range query (cell edge ε).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs {

/// Per-point DBSCAN output.
struct DbscanResult {
  std::vector<int> cluster_id;     ///< 0..num_clusters-1, or -1 for noise
  std::vector<std::uint8_t> core;  ///< 1 for core points: |N_ε(p)| >= minPts, p counted in N
  int num_clusters = 0;
};

/// DBSCAN as in Algorithm 1: points are visited in index order; N_ε(p) = {q : |q - p| <= ε}
/// including p; a border point joins the first cluster that reaches it. Non-finite points are
/// noise.
DbscanResult dbscan(const std::vector<Eigen::Vector3f>& points, const DbscanConfig& config);

/// Fragment merge after DBSCAN (DbscanConfig::merge_*): merges vertically stacked clusters whose
/// horizontal boxes overlap (grown by merge_xy_margin), whose height intervals are within
/// merge_z_gap and whose merged x/y extents stay <= merge_max_xy. Deterministic (clusters in id
/// order, union-find); renumbers clusters by their smallest original id. Returns the merges done.
int merge_fragments(const std::vector<Eigen::Vector3f>& points, const DbscanConfig& config,
                    DbscanResult& result);

/// The root of cluster c in the union-find forest `parent` (parent[c] == c at a root), halving
/// the path on the way.
int merge_root(std::vector<int>& parent, int c);

/// Renumbers result's clusters after merges: `parent` is a union-find forest over the cluster ids
/// (parent[c] == c at a root); every group takes the rank of its smallest id.
void relabel_merged(std::vector<int>& parent, DbscanResult& result);

}  // namespace dynobs
