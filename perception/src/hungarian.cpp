#include "dynobs/perception/hungarian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dynobs {

namespace {

// Rows <= cols. Shortest augmenting paths with row/column potentials u, v (1-based, column 0 is
// the virtual start); p[j] is the row assigned to column j.
std::vector<int> solve_wide(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  return row_to_col;
}

}  // namespace

std::vector<int> solve_assignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw std::invalid_argument("solve_assignment: costs must be finite");
  const int n = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  if (n == 0 || m == 0) return std::vector<int>(n, -1);
  if (n <= m) return solve_wide(cost);
  const std::vector<int> col_to_row = solve_wide(cost.transpose());
  std::vector<int> row_to_col(n, -1);
  for (int j = 0; j < m; ++j)
    if (col_to_row[j] >= 0) row_to_col[col_to_row[j]] = j;
  return row_to_col;
}

std::vector<std::pair<int, int>> match_within(const Eigen::MatrixXd& dist, double max_dist) {
  const Eigen::Index n = dist.rows(), m = dist.cols();
  std::vector<std::pair<int, int>> out;
  if (n == 0 || m == 0) return out;
  auto allowed = [&](Eigen::Index i, Eigen::Index j) {
    return std::isfinite(dist(i, j)) && dist(i, j) <= max_dist;
  };
  double max_allowed = 0.0, min_allowed = 0.0;
  bool any = false;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      if (allowed(i, j)) {
        max_allowed = any ? std::max(max_allowed, dist(i, j)) : dist(i, j);
        min_allowed = any ? std::min(min_allowed, dist(i, j)) : dist(i, j);
        any = true;
      }
  if (!any) return out;
  // Shift so allowed costs are >= 0, then a forbidden pair costs more than min(n,m) allowed ones:
  // every optimum has the most allowed pairs, and among those the least total distance.
  const double range = max_allowed - min_allowed;
  const double forbidden = (range + 1.0) * static_cast<double>(std::min(n, m) + 1);
  Eigen::MatrixXd cost(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      cost(i, j) = allowed(i, j) ? dist(i, j) - min_allowed : forbidden;
  const std::vector<int> a = solve_assignment(cost);
  for (int i = 0; i < static_cast<int>(n); ++i)
    if (a[i] >= 0 && allowed(i, a[i])) out.emplace_back(i, a[i]);
  return out;
}

}  // namespace dynobs
