// The one association step of the pipeline: pairing tracks (rows) with observed boxes (columns).
// §3.3 pairs box centres with predicted track centres "using the nearest neighbor algorithm"; the
// dynobs method pairs them by a global assignment instead.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dynobs {

/// How rows and columns are paired.
enum class AssociationPolicy {
  Greedy,     ///< closest pair first, each row and column once (the paper's nearest neighbour)
  Hungarian,  ///< the most pairs within the gate, then the least total cost (perception/hungarian)
};

/// Pairs rows with columns under `policy`: cost(r, c) is any cost that grows with distance
/// (non-finite: never paired) and a pair needs cost <= gate. Greedy visits the candidate pairs in
/// the order (tier[c], cost, r, c) (tier may be empty: all 0), so a lower tier is served first.
/// Returns, per column, its row or -1.
std::vector<int> associate(const Eigen::MatrixXd& cost, double gate, AssociationPolicy policy,
                           const std::vector<int>& tier = {});

/// Per column, the row of least cost within the gate (rows may repeat; the last row wins a tie),
/// or -1: a look-up, not an assignment.
std::vector<int> nearest_within(const Eigen::MatrixXd& cost, double gate);

}  // namespace dynobs
