// DBSCAN against a brute-force reference: identical core sets, identical labels (Algorithm 1's
// index order), borders within ε of a core of their own cluster, identical noise.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "dynobs/perception/dbscan.hpp"

namespace dynobs {
namespace {

/// Textbook O(n^2) DBSCAN (same neighbourhood convention: |q - p| <= ε, p included).
DbscanResult brute_dbscan(const std::vector<Eigen::Vector3f>& pts, double eps, int min_pts) {
  const std::size_t n = pts.size();
  const float e2 = static_cast<float>(eps * eps);
  std::vector<std::vector<int>> nb(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if ((pts[i] - pts[j]).squaredNorm() <= e2) nb[i].push_back(static_cast<int>(j));
    }
  }
  DbscanResult r;
  r.cluster_id.assign(n, -2);
  r.core.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) r.core[i] = static_cast<int>(nb[i].size()) >= min_pts;
  int id = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!r.core[i] || r.cluster_id[i] >= 0) continue;
    std::vector<int> stack = {static_cast<int>(i)};
    r.cluster_id[i] = id;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      for (int q : nb[p]) {
        if (r.cluster_id[q] >= 0) continue;
        r.cluster_id[q] = id;
        if (r.core[q]) stack.push_back(q);
      }
    }
    ++id;
  }
  for (auto& c : r.cluster_id) {
    if (c < 0) c = -1;
  }
  r.num_clusters = id;
  return r;
}

void expect_equivalent(const std::vector<Eigen::Vector3f>& pts, double eps, int min_pts) {
  DbscanConfig cfg;
  cfg.eps = eps;
  cfg.min_pts = min_pts;
  const DbscanResult a = dbscan(pts, cfg);
  const DbscanResult b = brute_dbscan(pts, eps, min_pts);
  ASSERT_EQ(a.num_clusters, b.num_clusters);
  ASSERT_EQ(a.core, b.core);
  // Algorithm 1's labels exactly, not only up to relabelling: clusters numbered by their smallest
  // core index, a border point in the first (lowest-numbered) cluster that reaches it. The grid
  // search visits candidates in its own order, four at a time; that must not show.
  EXPECT_EQ(a.cluster_id, b.cluster_id);
  std::map<int, int> a2b, b2a;
  const float e2 = static_cast<float>(eps * eps);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(a.cluster_id[i] < 0, b.cluster_id[i] < 0) << "noise differs at " << i;
    if (!a.core[i]) continue;
    // Core partition: a bijection between labels.
    auto [it1, new1] = a2b.emplace(a.cluster_id[i], b.cluster_id[i]);
    auto [it2, new2] = b2a.emplace(b.cluster_id[i], a.cluster_id[i]);
    EXPECT_EQ(it1->second, b.cluster_id[i]);
    EXPECT_EQ(it2->second, a.cluster_id[i]);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (a.core[i] || a.cluster_id[i] < 0) continue;
    bool near_own_core = false;
    for (std::size_t j = 0; j < pts.size() && !near_own_core; ++j) {
      near_own_core =
          a.core[j] && a.cluster_id[j] == a.cluster_id[i] && (pts[i] - pts[j]).squaredNorm() <= e2;
    }
    EXPECT_TRUE(near_own_core) << "border " << i << " not within eps of a core of its cluster";
  }
}

std::vector<Eigen::Vector3f> blobs(std::uint32_t seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 6.0f);
  std::normal_distribution<float> g(0.0f, 0.25f);
  std::vector<Eigen::Vector3f> centres;
  for (int k = 0; k < 6; ++k) centres.emplace_back(u(rng), u(rng), u(rng) * 0.3f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < n; ++i) {
    if (i % 5 == 0) {
      pts.emplace_back(u(rng), u(rng), u(rng) * 0.3f);  // background noise
    } else {
      const auto& c = centres[i % 6];
      pts.emplace_back(c.x() + g(rng), c.y() + g(rng), c.z() + g(rng));
    }
  }
  return pts;
}

TEST(PerceptionDbscan, MatchesBruteForceOnRandomClouds) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    expect_equivalent(blobs(seed, 1500), 0.2 + 0.05 * seed, 3 + static_cast<int>(seed % 4));
  }
}

TEST(PerceptionDbscan, PointsExactlyEpsApartAreNeighbours) {
  // Three points on a line 0.5 apart, minPts 2: one cluster (inclusive ε; p counts itself).
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {0.5f, 0, 0}, {1.0f, 0, 0}, {5, 5, 5}};
  DbscanConfig cfg;
  cfg.eps = 0.5;
  cfg.min_pts = 2;
  const DbscanResult r = dbscan(pts, cfg);
  EXPECT_EQ(r.num_clusters, 1);
  EXPECT_EQ(r.cluster_id[0], 0);
  EXPECT_EQ(r.cluster_id[2], 0);
  EXPECT_EQ(r.cluster_id[3], -1);
  cfg.min_pts = 1;  // every point is its own core
  EXPECT_EQ(dbscan(pts, cfg).num_clusters, 2);
}

TEST(PerceptionDbscan, NeighbourTestRoundsAsSquaredNormDoes) {
  // Offsets whose squared length, summed as Eigen's squaredNorm() does (dx² + (dy² + dz²)), is at
  // most ε² while the other order ((dx² + dy²) + dz²) rounds above it, or the reverse. The grid
  // search must decide them as the brute-force reference does, to the last bit.
  const float eps = 0.3f;
  const float e2 = eps * eps;
  int found = 0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.05f, 0.2f);
  for (int trial = 0; trial < 20000 && found < 8; ++trial) {
    const float dx = u(rng), dy = u(rng);
    const float rest = e2 - dx * dx - dy * dy;
    if (!(rest > 0.0f)) continue;
    float dz = std::sqrt(rest);
    for (int step = -4; step <= 4; ++step) {
      const float z = dz + static_cast<float>(step) * 1e-8f;
      // Two points that differ by about (dx, dy, z), minPts 2: one cluster exactly when
      // squaredNorm() puts them within ε.
      const std::vector<Eigen::Vector3f> pts = {{1.0f, 1.0f, 1.0f},
                                                {1.0f + dx, 1.0f + dy, 1.0f + z}};
      const Eigen::Vector3f d = pts[1] - pts[0];
      const float other_order = (d.x() * d.x() + d.y() * d.y()) + d.z() * d.z();
      if ((d.squaredNorm() <= e2) == (other_order <= e2)) continue;
      DbscanConfig cfg;
      cfg.eps = eps;
      cfg.min_pts = 2;
      EXPECT_EQ(dbscan(pts, cfg).num_clusters, d.squaredNorm() <= e2 ? 1 : 0)
          << dx << " " << dy << " " << z;
      EXPECT_EQ(brute_dbscan(pts, eps, 2).num_clusters, dbscan(pts, cfg).num_clusters);
      ++found;
    }
  }
  EXPECT_GE(found, 4);  // the search must have found boundary cases, or it tested nothing
}

TEST(PerceptionDbscan, DegenerateInputs) {
  DbscanConfig cfg;
  EXPECT_EQ(dbscan({}, cfg).num_clusters, 0);
  const std::vector<Eigen::Vector3f> two = {{0, 0, 0}, {0.01f, 0, 0}};
  const DbscanResult r = dbscan(two, cfg);  // minPts 5: all noise
  EXPECT_EQ(r.num_clusters, 0);
  EXPECT_EQ(r.cluster_id, std::vector<int>({-1, -1}));
  std::vector<Eigen::Vector3f> with_nan(6, Eigen::Vector3f(1, 1, 1));
  with_nan[2] = Eigen::Vector3f(NAN, 0, 0);
  with_nan[3] = Eigen::Vector3f(INFINITY, 0, 0);
  cfg.min_pts = 3;
  const DbscanResult q = dbscan(with_nan, cfg);
  EXPECT_EQ(q.num_clusters, 1);
  EXPECT_EQ(q.cluster_id[2], -1);
  EXPECT_EQ(q.cluster_id[3], -1);
  EXPECT_EQ(q.cluster_id[5], 0);
}

TEST(PerceptionDbscan, MergeFragmentsJoinsStackedPartsButNotWalls) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> id;
  // cluster 0: legs (z 0.1..0.6), cluster 1: torso (z 1.0..1.5) above it, cluster 2: a 4 m wall
  // segment whose bottom is next to the legs, cluster 3: a box 3 m away.
  for (int i = 0; i < 6; ++i) {
    pts.emplace_back(0.1f * (i % 2), 0.0f, 0.1f + 0.1f * i);
    id.push_back(0);
    pts.emplace_back(0.1f * (i % 2), 0.1f, 1.0f + 0.1f * i);
    id.push_back(1);
    pts.emplace_back(0.5f + 0.7f * i, 0.3f, 0.2f);
    id.push_back(2);
    pts.emplace_back(3.0f, 3.0f + 0.1f * i, 0.5f);
    id.push_back(3);
  }
  DbscanResult r;
  r.cluster_id = id;
  r.core.assign(pts.size(), 1);
  r.num_clusters = 4;
  DbscanConfig cfg;
  cfg.merge_z_gap = 0.5;
  cfg.merge_xy_margin = 0.1;
  cfg.merge_max_xy = 1.0;
  EXPECT_EQ(merge_fragments(pts, cfg, r), 1);
  EXPECT_EQ(r.num_clusters, 3);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int expected = id[i] <= 1 ? 0 : id[i] - 1;  // fragments 0 and 1 merged
    EXPECT_EQ(r.cluster_id[i], expected);
  }
  DbscanResult off = r;
  cfg.merge_z_gap = -1.0;
  EXPECT_EQ(merge_fragments(pts, cfg, off), 0);
}

}  // namespace
}  // namespace dynobs
