// Voxel-centre filter (hand-worked and brute force) and RANSAC ground segmentation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "dynobs/perception/ground.hpp"
#include "dynobs/perception/voxel_filter.hpp"

namespace dynobs {
namespace {

TEST(PerceptionVoxel, KeepsPointClosestToVoxelCentreNotCentroid) {
  VoxelFilterConfig cfg;
  cfg.voxel_size = 1.0;
  // Voxel [0,1)^3, centre (0.5,0.5,0.5). The centroid of the three is (0.4, 0.4, 0.4): the point
  // nearest the centroid is a (0.1,..), nearest the centre is b.
  const std::vector<Eigen::Vector3f> pts = {{0.1f, 0.1f, 0.1f},
                                            {0.55f, 0.6f, 0.5f},
                                            {0.55f, 0.5f, 0.6f},
                                            {1.5f, 0.5f, 0.5f},    // another voxel
                                            {-0.5f, 0.5f, 0.5f}};  // negative coordinates
  const auto kept = voxel_center_filter(pts, cfg);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0], 1u);  // tie between 1 and 2 (equal distance): the earlier point
  EXPECT_EQ(kept[1], 3u);
  EXPECT_EQ(kept[2], 4u);
}

TEST(PerceptionVoxel, MatchesBruteForceOnRandomCloud) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<Eigen::Vector3f> pts(5000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  pts.push_back(Eigen::Vector3f(NAN, 0, 0));  // dropped
  VoxelFilterConfig cfg;
  cfg.voxel_size = 0.5;
  const auto kept = voxel_center_filter(pts, cfg);
  std::map<std::tuple<int, int, int>, std::pair<float, std::size_t>> best;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) continue;
    const auto key = std::make_tuple(static_cast<int>(std::floor(pts[i].x() / 0.5f)),
                                     static_cast<int>(std::floor(pts[i].y() / 0.5f)),
                                     static_cast<int>(std::floor(pts[i].z() / 0.5f)));
    const Eigen::Vector3f c((std::get<0>(key) + 0.5f) * 0.5f, (std::get<1>(key) + 0.5f) * 0.5f,
                            (std::get<2>(key) + 0.5f) * 0.5f);
    const float d = (pts[i] - c).squaredNorm();
    auto it = best.find(key);
    if (it == best.end() || d < it->second.first) best[key] = {d, i};
  }
  ASSERT_EQ(kept.size(), best.size());
  std::set<std::size_t> expected;
  for (const auto& [k, v] : best) expected.insert(v.second);
  EXPECT_EQ(std::set<std::size_t>(kept.begin(), kept.end()), expected);
}

/// Points on the plane n·x + d = 0 plus uniform outliers above it.
std::vector<Eigen::Vector3f> tilted_plane_with_outliers(const Eigen::Vector3d& n, double d,
                                                        int inliers, int outliers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0), h(0.5, 3.0), e(-0.01, 0.01);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < inliers; ++i) {
    const double x = u(rng), y = u(rng);
    const double z = -(n.x() * x + n.y() * y + d) / n.z() + e(rng);
    pts.emplace_back(x, y, z);
  }
  for (int i = 0; i < outliers; ++i) {
    const double x = u(rng), y = u(rng);
    const double z = -(n.x() * x + n.y() * y + d) / n.z() + h(rng);
    pts.emplace_back(x, y, z);
  }
  return pts;
}

TEST(PerceptionGround, FindsTiltedPlaneAmongOutliers) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.12, -0.08, 1.0).normalized();  // ~8 deg tilt
  const double d = 0.4;
  auto pts = tilted_plane_with_outliers(n, d, 1500, 1500);
  GroundSegmenter seg;
  std::vector<std::uint8_t> is_ground;
  const GroundPlane g = seg.segment(pts, is_ground);
  ASSERT_TRUE(g.found);
  EXPECT_GT(g.normal.dot(n), std::cos(1.0 * M_PI / 180.0));
  EXPECT_NEAR(g.d, d, 0.02);
  int correct = 0;
  for (int i = 0; i < 3000; ++i) correct += (is_ground[i] == 1) == (i < 1500);
  EXPECT_GE(correct, 2990);
  // Same answer on the next frame using the tracked plane.
  const GroundPlane g2 = seg.segment(pts, is_ground);
  ASSERT_TRUE(g2.found);
  EXPECT_GT(g2.normal.dot(n), std::cos(1.0 * M_PI / 180.0));
}

TEST(PerceptionGround, FindsGroundFromAltitudeAndRejectsSteepPlanes) {
  // Ground 25 m below the origin, plus a steep ramp (40 deg) that must not be taken as ground.
  auto pts = tilted_plane_with_outliers(Eigen::Vector3d::UnitZ(), 25.0, 800, 300);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GroundConfig cfg;
  GroundSegmenter seg(cfg);
  std::vector<std::uint8_t> is_ground;
  const GroundPlane g = seg.segment(pts, is_ground);
  ASSERT_TRUE(g.found);
  EXPECT_NEAR(g.d, 25.0, 0.02);
  // Only a 40-degree ramp: nothing found, nothing removed.
  std::vector<Eigen::Vector3f> ramp;
  for (int i = 0; i < 2000; ++i) {
    const double x = 4 * u(rng), y = 4 * u(rng);
    ramp.emplace_back(x, y, std::tan(40.0 * M_PI / 180.0) * x);
  }
  GroundSegmenter fresh;
  const GroundPlane r = fresh.segment(ramp, is_ground);
  EXPECT_FALSE(r.found);
  for (auto f : is_ground) EXPECT_EQ(f, 0);
}

TEST(PerceptionGround, NeededIterationsIsTheStandardRansacBound) {
  // ceil(log(1 - p) / log(1 - w^3)), worked by hand: w = 0.5, p = 0.99 -> log(0.01) / log(0.875)
  // = 34.49 -> 35; w = 0.9, p = 0.99 -> log(0.01) / log(0.271) = 3.53 -> 4.
  EXPECT_EQ(needed_iterations(50, 100, 0.99), 35);
  EXPECT_EQ(needed_iterations(90, 100, 0.99), 4);
  EXPECT_EQ(needed_iterations(100, 100, 0.99), 1);  // all inliers: one sample suffices
  EXPECT_EQ(needed_iterations(0, 100, 0.99), std::numeric_limits<int>::max());
  EXPECT_EQ(needed_iterations(50, 100, 0.0), std::numeric_limits<int>::max());  // off
  EXPECT_EQ(needed_iterations(50, 0, 0.99), std::numeric_limits<int>::max());
  // Tiny inlier fractions do not overflow into a negative count.
  EXPECT_EQ(needed_iterations(1, 1000000, 0.99), std::numeric_limits<int>::max());
  EXPECT_GT(needed_iterations(50, 100, 0.999), needed_iterations(50, 100, 0.99));
}

TEST(PerceptionGround, AdaptiveStoppingFindsTheSamePlane) {
  // With a plane holding 70 % of the band, 0.99 confidence needs about a dozen hypotheses instead
  // of the 60 run without it; the plane found must be the true one either way.
  const Eigen::Vector3d n = Eigen::Vector3d(0.05, 0.1, 1.0).normalized();
  auto pts = tilted_plane_with_outliers(n, 1.2, 2100, 900);
  std::vector<int> all(pts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  GroundConfig fixed;
  GroundConfig adaptive;
  adaptive.confidence = 0.99;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    fixed.seed = adaptive.seed = seed;
    const GroundPlane a = fit_ground_plane(pts, all, fixed);
    const GroundPlane b = fit_ground_plane(pts, all, adaptive);
    ASSERT_TRUE(a.found);
    ASSERT_TRUE(b.found) << "seed " << seed;
    EXPECT_GT(b.normal.dot(n), std::cos(1.0 * M_PI / 180.0)) << "seed " << seed;
    EXPECT_NEAR(b.d, 1.2, 0.02) << "seed " << seed;
    EXPECT_NEAR(b.inliers, a.inliers, 20) << "seed " << seed;
    EXPECT_EQ(a.hypotheses, 60);
    EXPECT_LE(b.hypotheses, 25) << "seed " << seed;  // 11 for w = 0.7 exactly
  }
}

TEST(PerceptionGround, NoGroundInViewRemovesNothing) {
  // Two vertical walls and sparse clutter, no horizontal surface.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(5.0, 6 * u(rng) - 3, 3 * u(rng) + 2);
  for (int i = 0; i < 3000; ++i) pts.emplace_back(8 * u(rng) - 3, 3.0, 3 * u(rng) + 2);
  for (int i = 0; i < 20; ++i) pts.emplace_back(6 * u(rng), 6 * u(rng) - 3, 3 * u(rng) + 2);
  GroundSegmenter seg;
  std::vector<std::uint8_t> is_ground;
  const GroundPlane g = seg.segment(pts, is_ground);
  EXPECT_FALSE(g.found);
  int removed = 0;
  for (auto f : is_ground) removed += f;
  EXPECT_EQ(removed, 0);
  EXPECT_FALSE(seg.segment({}, is_ground).found);
  EXPECT_TRUE(is_ground.empty());
}

}  // namespace
}  // namespace dynobs
