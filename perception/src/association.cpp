#include "dynobs/perception/association.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "dynobs/perception/hungarian.hpp"

namespace dynobs {

std::vector<int> associate(const Eigen::MatrixXd& cost, double gate, AssociationPolicy policy,
                           const std::vector<int>& tier) {
  const Eigen::Index rows = cost.rows(), cols = cost.cols();
  std::vector<int> row_of(static_cast<std::size_t>(cols), -1);
  if (policy == AssociationPolicy::Hungarian) {
    for (const auto& [r, c] : match_within(cost, gate)) row_of[static_cast<std::size_t>(c)] = r;
    return row_of;
  }
  std::vector<std::tuple<int, double, Eigen::Index, Eigen::Index>> pairs;
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c) {
      const double d = cost(r, c);
      if (!(std::isfinite(d) && d <= gate)) continue;
      const int t = tier.empty() ? 0 : tier[static_cast<std::size_t>(c)];
      pairs.emplace_back(t, d, r, c);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used(static_cast<std::size_t>(rows), false);
  for (const auto& [t, d, r, c] : pairs) {
    if (used[static_cast<std::size_t>(r)] || row_of[static_cast<std::size_t>(c)] >= 0) continue;
    used[static_cast<std::size_t>(r)] = true;
    row_of[static_cast<std::size_t>(c)] = static_cast<int>(r);
  }
  return row_of;
}

std::vector<int> nearest_within(const Eigen::MatrixXd& cost, double gate) {
  std::vector<int> row_of(static_cast<std::size_t>(cost.cols()), -1);
  for (Eigen::Index c = 0; c < cost.cols(); ++c) {
    double best = gate;
    for (Eigen::Index r = 0; r < cost.rows(); ++r) {
      if (cost(r, c) <= best) {
        best = cost(r, c);
        row_of[static_cast<std::size_t>(c)] = static_cast<int>(r);
      }
    }
  }
  return row_of;
}

}  // namespace dynobs
