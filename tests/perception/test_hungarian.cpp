// Hungarian assignment against brute force on small random matrices (fixed seed).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <set>

#include "dynobs/perception/hungarian.hpp"

using dynobs::match_within;
using dynobs::solve_assignment;

namespace {

// Least total cost over all ways to pair min(n, m) rows and columns one-to-one.
double brute_force_min(const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(c.rows()), m = static_cast<int>(c.cols());
  double best = std::numeric_limits<double>::infinity();
  std::vector<char> used(m, 0);
  std::function<void(int, int, double)> rec = [&](int i, int assigned, double sum) {
    if (i == n) {
      if (assigned == std::min(n, m)) best = std::min(best, sum);
      return;
    }
    if (n - i > std::min(n, m) - assigned) rec(i + 1, assigned, sum);  // row i unassigned
    for (int j = 0; j < m; ++j)
      if (!used[j]) {
        used[j] = 1;
        rec(i + 1, assigned + 1, sum + c(i, j));
        used[j] = 0;
      }
  };
  rec(0, 0, 0.0);
  return best;
}

// Over all partial matchings using allowed pairs only: the most pairs, then the least sum.
std::pair<int, double> brute_force_within(const Eigen::MatrixXd& d, double max_dist) {
  const int n = static_cast<int>(d.rows()), m = static_cast<int>(d.cols());
  std::pair<int, double> best{0, 0.0};
  std::vector<char> used(m, 0);
  std::function<void(int, int, double)> rec = [&](int i, int count, double sum) {
    if (i == n) {
      if (count > best.first || (count == best.first && sum < best.second - 1e-12))
        best = {count, sum};
      return;
    }
    rec(i + 1, count, sum);
    for (int j = 0; j < m; ++j)
      if (!used[j] && d(i, j) <= max_dist) {
        used[j] = 1;
        rec(i + 1, count + 1, sum + d(i, j));
        used[j] = 0;
      }
  };
  rec(0, 0, 0.0);
  return best;
}

}  // namespace

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> dim(1, 6);
  std::uniform_real_distribution<double> val(0.0, 10.0);
  std::uniform_int_distribution<int> small(0, 3);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = dim(rng), m = dim(rng);
    Eigen::MatrixXd c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        c(i, j) = trial % 3 == 0 ? small(rng) : val(rng);  // every third: many ties
    const std::vector<int> a = solve_assignment(c);
    ASSERT_EQ(static_cast<int>(a.size()), n);
    std::set<int> cols;
    double sum = 0;
    int assigned = 0;
    for (int i = 0; i < n; ++i) {
      if (a[i] < 0) continue;
      ASSERT_LT(a[i], m);
      EXPECT_TRUE(cols.insert(a[i]).second) << "column used twice";
      sum += c(i, a[i]);
      ++assigned;
    }
    EXPECT_EQ(assigned, std::min(n, m));
    EXPECT_NEAR(sum, brute_force_min(c), 1e-9) << "trial " << trial << "\n" << c;
  }
}

TEST(Hungarian, ThresholdedMatchingMaximisesPairsThenMinimisesDistance) {
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> dim(0, 5);
  std::uniform_real_distribution<double> val(0.0, 2.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = dim(rng), m = dim(rng);
    Eigen::MatrixXd d(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) d(i, j) = val(rng);
    const auto pairs = match_within(d, 1.0);
    std::set<int> rows, cols;
    double sum = 0;
    for (const auto& [i, j] : pairs) {
      EXPECT_LE(d(i, j), 1.0);
      EXPECT_TRUE(rows.insert(i).second);
      EXPECT_TRUE(cols.insert(j).second);
      sum += d(i, j);
    }
    const auto best = brute_force_within(d, 1.0);
    EXPECT_EQ(static_cast<int>(pairs.size()), best.first) << "trial " << trial << "\n" << d;
    EXPECT_NEAR(sum, best.second, 1e-9) << "trial " << trial << "\n" << d;
  }
}

TEST(Hungarian, HandCase) {
  // Greedy would take (0,0)=1 then (1,1)=10; the optimum crosses: 2 + 3.
  Eigen::MatrixXd c(2, 2);
  c << 1, 2, 3, 10;
  EXPECT_EQ(solve_assignment(c), (std::vector<int>{1, 0}));
  // More pairs beat a smaller sum: (0,0)=0.1 alone vs (0,1)+(1,0) = 0.9 + 0.9.
  Eigen::MatrixXd d(2, 2);
  d << 0.1, 0.9, 0.9, 5.0;
  const auto p = match_within(d, 1.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], std::make_pair(0, 1));
  EXPECT_EQ(p[1], std::make_pair(1, 0));
  EXPECT_THROW(solve_assignment(Eigen::MatrixXd::Constant(1, 1, NAN)), std::invalid_argument);
}
