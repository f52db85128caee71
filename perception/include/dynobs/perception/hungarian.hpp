// Minimum-cost assignment (Hungarian / Kuhn-Munkres method with potentials, O(n^2 m)).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace dynobs {

/// Assigns each row to a distinct column (each column to a distinct row if rows > cols) so that
/// the total cost is minimal. Returns, per row, its column or -1. Costs must be finite.
std::vector<int> solve_assignment(const Eigen::MatrixXd& cost);

/// Pairs (row, col) with dist <= max_dist: the largest possible number of pairs, and among those
/// the smallest total distance (forbidden pairs get a cost larger than any sum of allowed ones).
/// Non-finite distances are forbidden. Pairs are sorted by row.
std::vector<std::pair<int, int>> match_within(const Eigen::MatrixXd& dist, double max_dist);

}  // namespace dynobs
