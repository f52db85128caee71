// §3.2, Is_consistent(c): a cluster whose dynamic/static decision flips within a short window is
// "uncertain". Clusters are associated across frames by their predicted centroid.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <utility>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs {

/// Remembers each cluster's recent raw decisions. Association: a previous cluster's centroid is
/// advanced by its velocity hint (the matched track's velocity, else zero) to the current time and
/// matched greedily (closest pairs first) to current centroids within consistency_gate.
class ConsistencyFilter {
 public:
  /// Empty memory.
  explicit ConsistencyFilter(MotionConfig config = {});
  /// For each current cluster (centroid, raw decision 1 = dynamic, 0 = static, -1 = undecided, e.g.
  /// no valid point; velocity hint) returns true if consistent: a dynamic decision is inconsistent
  /// when the window also holds a static decision. Undecided frames are not recorded.
  std::vector<bool> update(double t, const std::vector<Eigen::Vector3d>& centroids,
                           const std::vector<int>& raw_dynamic,
                           const std::vector<Eigen::Vector3d>& velocity_hint);
  /// Forgets every cluster.
  void reset() { entries_.clear(); }

 private:
  struct Entry {
    double time = 0.0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    std::deque<std::pair<double, bool>> history;  // (time, dynamic)
  };
  MotionConfig config_;
  std::vector<Entry> entries_;
};

}  // namespace dynobs
