// Point-motion classification (Algorithm 2): local-plane distance, validity checks, baselines.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynobs/perception/motion.hpp"

namespace dynobs {
namespace {

Pose origin_pose(double t) {
  Pose p;
  p.t = t;
  return p;
}

/// Uniform random samples of the rectangle x = x0, |y - yc| <= hy, |z| <= hz.
std::vector<Eigen::Vector3f> wall_x(double x0, double yc, double hy, double hz, int n,
                                    std::uint32_t seed, double noise = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < n; ++i) out.emplace_back(x0 + noise * g(rng), yc + hy * u(rng), hz * u(rng));
  return out;
}

std::vector<int> all_indices(std::size_t n) {
  std::vector<int> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<int>(i);
  return idx;
}

TEST(PerceptionMotion, PlaneDistanceMatchesAnalyticTiltedPlane) {
  // Grid on the plane z = 0.5 x; query offset along the unit normal by 0.07 m.
  std::vector<Eigen::Vector3f> pts;
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) pts.emplace_back(0.05f * i, 0.05f * j, 0.025f * i);
  }
  MotionConfig cfg;
  const ReferenceCloud ref(0.0, origin_pose(0.0), pts, cfg);
  const Eigen::Vector3d n = Eigen::Vector3d(-0.5, 0.0, 1.0).normalized();
  const Eigen::Vector3f q = (Eigen::Vector3d(0.12, 0.03, 0.06) + 0.07 * n).cast<float>();
  EXPECT_NEAR(plane_distance(ref, q, cfg), 0.07, 1e-4);
  // Collinear neighbours: falls back to the nearest-point distance.
  std::vector<Eigen::Vector3f> line;
  for (int i = -50; i <= 50; ++i) line.emplace_back(0.01f * i, 0.0f, 0.0f);
  const ReferenceCloud lref(0.0, origin_pose(0.0), line, cfg);
  EXPECT_NEAR(plane_distance(lref, Eigen::Vector3f(0.0f, 0.1f, 0.0f), cfg), 0.1, 1e-5);
  // No neighbour within the search radius: +inf (the point moved into empty space).
  EXPECT_TRUE(std::isinf(plane_distance(lref, Eigen::Vector3f(0.0f, 2.0f, 0.0f), cfg)));
  EXPECT_TRUE(std::isinf(nearest_distance(lref, Eigen::Vector3f(0.0f, 2.0f, 0.0f), cfg)));
  EXPECT_NEAR(nearest_distance(lref, Eigen::Vector3f(0.003f, 0.1f, 0.0f), cfg),
              std::hypot(0.003, 0.1), 1e-5);
}

TEST(PerceptionMotion, LineDistanceKeepsASparselySampledPoleStillAndSeesItMove) {
  // A vertical pole sampled every 15 cm (a 0.1 s rosette at 10 m); a new return half-way between
  // two old ones is 7.5 cm from the nearest, above the 6 cm threshold l_NN δ.
  std::vector<Eigen::Vector3f> pole;
  for (int i = 0; i <= 20; ++i) pole.emplace_back(10.0f, 0.0f, 0.15f * static_cast<float>(i));
  MotionConfig cfg;
  const ReferenceCloud ref(0.0, origin_pose(0.0), pole, cfg);
  const Eigen::Vector3f still(10.0f, 0.0f, 1.575f);
  const Eigen::Vector3f moved(10.0f, 0.15f, 1.575f);          // the pole 0.15 m to the side
  EXPECT_NEAR(plane_distance(ref, still, cfg), 0.075, 1e-4);  // the paper's fallback: moved
  cfg.line_distance = true;
  EXPECT_NEAR(plane_distance(ref, still, cfg), 0.0, 1e-4);
  EXPECT_NEAR(plane_distance(ref, moved, cfg), 0.15, 1e-4);
  // Searched again within 0.6 m the pole is still a line: the same answers.
  cfg.collinear_search_radius = 0.6;
  EXPECT_NEAR(plane_distance(ref, still, cfg, 0.06f), 0.0, 1e-4);
  EXPECT_NEAR(plane_distance(ref, moved, cfg, 0.06f), 0.15, 1e-4);
}

TEST(PerceptionMotion, AFaceSampledByOneStrokeNearThePointIsFoundFromTheNextStroke) {
  // A face x = 9 m sampled, as a rosette samples it at range, by two horizontal strokes 0.55 m
  // apart with a return every 0.15 m. A new return on the face 0.2 m above the lower stroke has
  // only that stroke within the 0.3 m search radius: the line distance calls it moved.
  std::vector<Eigen::Vector3f> face;
  for (int i = 0; i <= 8; ++i) {
    face.emplace_back(9.0f, 0.15f * static_cast<float>(i), 1.0f);
    face.emplace_back(9.0f, 0.15f * static_cast<float>(i), 1.55f);
  }
  MotionConfig cfg;
  cfg.line_distance = true;
  const ReferenceCloud ref(0.0, origin_pose(0.0), face, cfg);
  const Eigen::Vector3f on_face(9.0f, 0.55f, 1.2f);
  const Eigen::Vector3f off_face(9.15f, 0.55f, 1.2f);  // the face 0.15 m farther
  const float threshold = 0.06f;
  EXPECT_NEAR(plane_distance(ref, on_face, cfg, threshold), 0.2, 1e-3);
  // Searched again within 0.6 m, the upper stroke fixes the plane: still. A return 0.15 m behind
  // the face is still seen to move (its 8 nearest within 0.6 m are the lower stroke's: the line).
  cfg.collinear_search_radius = 0.6;
  EXPECT_NEAR(plane_distance(ref, on_face, cfg, threshold), 0.0, 1e-3);
  EXPECT_GT(plane_distance(ref, off_face, cfg, threshold), 0.14f);
  // Off by default in MotionConfig (the paper's method); the dynobs method sets it.
  EXPECT_EQ(MotionConfig().collinear_search_radius, 0.0);
}

TEST(PerceptionMotion, StaticWallResampledIsStaticButNearestPointBaselineFlagsIt) {
  // The same wall (x = 5 m, 3 x 2 m) seen twice with different random sample patterns, ~0.1 m
  // apart on average, 1 cm range noise: point-to-point distances exceed l_NN δ = 0.1 m often,
  // point-to-local-plane distances almost never.
  MotionConfig cfg;
  const auto before = wall_x(5.0, 0.0, 1.5, 1.0, 400, 1, 0.01);
  const auto now = wall_x(5.0, 0.0, 1.5, 1.0, 400, 2, 0.01);
  const ReferenceCloud ref(0.0, origin_pose(0.0), before, cfg);
  std::vector<PointMotion> state(now.size());
  const auto idx = all_indices(now.size());
  const ClusterMotion paper =
      classify_cluster(ref, 0.2, now, idx, nullptr, cfg, Method::Paper, state);
  const ClusterMotion nn =
      classify_cluster(ref, 0.2, now, idx, nullptr, cfg, Method::BaselineNearestPoint, state);
  EXPECT_FALSE(paper.dynamic) << paper.dyn << " / " << paper.total;
  EXPECT_TRUE(nn.dynamic) << nn.dyn << " / " << nn.total;
  EXPECT_GT(paper.total, 300);  // most points pass the validity checks
  EXPECT_LE(paper.dyn, 8);
  EXPECT_GE(nn.dyn, 4 * std::max(paper.dyn, 5));
}

TEST(PerceptionMotion, TranslatedBoxIsDynamic) {
  // Front face (x = 4.75) and side face (y = -0.2) of a person-sized box moved 0.3 m in 0.2 s.
  MotionConfig cfg;
  auto faces = [](const Eigen::Vector3f& shift, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Eigen::Vector3f> out;
    for (int i = 0; i < 150; ++i) out.emplace_back(4.75f, 0.2f * u(rng), 0.85f * u(rng));
    for (int i = 0; i < 100; ++i) out.emplace_back(5.0f + 0.25f * u(rng), -0.2f, 0.85f * u(rng));
    for (auto& p : out) p += shift;
    return out;
  };
  const auto before = faces(Eigen::Vector3f::Zero(), 3);
  std::vector<PointMotion> state(250);
  const auto idx = all_indices(250);
  // Towards the sensor (along the front face's normal): nearly every point moves.
  {
    const ReferenceCloud ref(0.0, origin_pose(0.0), before, cfg);
    const auto now = faces(Eigen::Vector3f(-0.3f, 0.0f, 0.0f), 4);
    const ClusterMotion m =
        classify_cluster(ref, 0.2, now, idx, nullptr, cfg, Method::Paper, state);
    EXPECT_TRUE(m.dynamic);
    EXPECT_GE(m.dyn, 140) << m.dyn << " / " << m.total;  // the front face (150 points)
    EXPECT_GT(2 * m.dyn, m.total);
  }
  // Sideways (along y): the side face and the uncovered part of the front face move.
  {
    const ReferenceCloud ref(0.0, origin_pose(0.0), before, cfg);
    const auto now = faces(Eigen::Vector3f(0.0f, -0.3f, 0.0f), 5);
    const ClusterMotion m =
        classify_cluster(ref, 0.2, now, idx, nullptr, cfg, Method::Paper, state);
    EXPECT_TRUE(m.dynamic) << m.dyn << " / " << m.total;
  }
  // Not moved, resampled: static.
  {
    const ReferenceCloud ref(0.0, origin_pose(0.0), before, cfg);
    const auto now = faces(Eigen::Vector3f::Zero(), 6);
    const ClusterMotion m =
        classify_cluster(ref, 0.2, now, idx, nullptr, cfg, Method::Paper, state);
    EXPECT_FALSE(m.dynamic) << m.dyn << " / " << m.total;
  }
}

TEST(PerceptionMotion, FovIsAnEllipseWithRangeLimits) {
  MotionConfig cfg;
  cfg.fov_margin_deg = 0.0;
  auto dir = [](double az_deg, double el_deg, double r) {
    const double az = az_deg * M_PI / 180, el = el_deg * M_PI / 180;
    return Eigen::Vector3f(static_cast<float>(r * std::cos(el) * std::cos(az)),
                           static_cast<float>(r * std::cos(el) * std::sin(az)),
                           static_cast<float>(r * std::sin(el)));
  };
  EXPECT_TRUE(in_fov(dir(0, 0, 5), cfg));
  EXPECT_TRUE(in_fov(dir(35.0, 0, 5), cfg));
  EXPECT_FALSE(in_fov(dir(35.5, 0, 5), cfg));
  EXPECT_TRUE(in_fov(dir(-35.0, 0, 5), cfg));
  EXPECT_TRUE(in_fov(dir(0, 38.4, 5), cfg));
  EXPECT_FALSE(in_fov(dir(0, -38.8, 5), cfg));
  EXPECT_FALSE(in_fov(dir(25, 28, 5), cfg));  // inside the rectangle, outside the ellipse
  EXPECT_TRUE(in_fov(dir(20, 20, 5), cfg));
  EXPECT_FALSE(in_fov(dir(0, 0, 0.1), cfg));
  EXPECT_FALSE(in_fov(dir(0, 0, 12.5), cfg));
  EXPECT_FALSE(in_fov(Eigen::Vector3f(-5, 0, 0), cfg));  // behind
  cfg.fov_margin_deg = 2.0;
  EXPECT_FALSE(in_fov(dir(34.0, 0, 5), cfg));
}

TEST(PerceptionMotion, FovCheckInvalidatesPointsUnseenAtReferenceTime) {
  // Reference sensor looked along +x; the wall at y = 6 (azimuth ~50-70 deg) was outside its FOV,
  // so a wall there now is "unseen", not "moved": invalid, not dynamic.
  MotionConfig cfg;
  const auto ahead = wall_x(6.0, 0.0, 2.0, 1.0, 300, 7);
  std::vector<Eigen::Vector3f> side;
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 200; ++i) side.emplace_back(3.0f + 1.0f * u(rng), 6.0f, u(rng));
  const ReferenceCloud ref(0.0, origin_pose(0.0), ahead, cfg);
  std::vector<PointMotion> state(side.size());
  const ClusterMotion m = classify_cluster(ref, 0.2, side, all_indices(side.size()), nullptr, cfg,
                                           Method::Paper, state);
  EXPECT_EQ(m.total, 0);
  EXPECT_FALSE(m.dynamic);
  for (auto s : state) EXPECT_EQ(s, PointMotion::Invalid);
  // The nearest-point baseline has no validity check and calls it dynamic.
  const ClusterMotion b = classify_cluster(ref, 0.2, side, all_indices(side.size()), nullptr, cfg,
                                           Method::BaselineNearestPoint, state);
  EXPECT_TRUE(b.dynamic);
}

TEST(PerceptionMotion, OcclusionCheckWithTrackedObjectException) {
  MotionConfig cfg;
  // Reference: an occluder square at x = 3 (|y|,|z| <= 0.5) in front of a background wall at x = 8.
  std::vector<Eigen::Vector3f> pts;
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) pts.emplace_back(3.0f, 0.05f * i, 0.05f * j);
  }
  for (int i = -60; i <= 60; ++i) {
    for (int j = -30; j <= 30; ++j) pts.emplace_back(8.0f, 0.1f * i, 0.1f * j);
  }
  const ReferenceCloud ref(0.0, origin_pose(0.0), pts, cfg);
  const Eigen::Vector3f hidden(6.0f, 0.1f, 0.1f);  // behind the occluder's projection
  const Eigen::Vector3f open(6.0f, 2.0f, 0.1f);    // direction of the background only
  const Eigen::Vector3f front(2.0f, 0.0f, 0.0f);   // in front of the occluder
  EXPECT_TRUE(is_occluded(ref, hidden, nullptr, cfg));
  EXPECT_FALSE(is_occluded(ref, open, nullptr, cfg));
  EXPECT_FALSE(is_occluded(ref, front, nullptr, cfg));
  EXPECT_FALSE(is_occluded(ref, Eigen::Vector3f(3.1f, 0.0f, 0.0f), nullptr, cfg));  // within margin
  // The occluder is the tracked object itself: not an occlusion.
  Obb own;
  own.center = Eigen::Vector3d(3.0, 0.0, 0.0);
  own.size = Eigen::Vector3d(0.4, 1.0, 1.0);
  EXPECT_FALSE(is_occluded(ref, hidden, &own, cfg));
  Obb other = own;
  other.center = Eigen::Vector3d(3.0, 5.0, 0.0);
  EXPECT_TRUE(is_occluded(ref, hidden, &other, cfg));
}

TEST(PerceptionMotion, HistorySelectsCloudClosestToDelta) {
  MotionConfig cfg;  // δ = 0.2, accepted ages [0.1, 0.4]
  MotionHistory h(cfg);
  EXPECT_EQ(h.reference(1.0), nullptr);
  for (int k = 0; k <= 10; ++k) h.add(0.1 * k, origin_pose(0.1 * k), {{1, 0, 0}});
  auto r = h.reference(1.0);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->time(), 0.8, 1e-9);
  EXPECT_LE(h.size(), 8u);  // bounded
  // Dropped frames: the nearest acceptable age is used (0.35 s).
  MotionHistory g(cfg);
  g.add(0.0, origin_pose(0.0), {{1, 0, 0}});
  g.add(0.5, origin_pose(0.5), {{1, 0, 0}});
  ASSERT_NE(g.reference(0.35), nullptr);
  EXPECT_NEAR(g.reference(0.35)->time(), 0.0, 1e-9);
  EXPECT_EQ(g.reference(0.45), nullptr);  // 0.45 s old is too old, 0.5 is in the future
}

TEST(PerceptionMotion, ClusterDecisionThresholds) {
  MotionConfig cfg;  // l_dyn_abs 20, l_rel_abs 0.3, min_dyn 5, min_valid 10
  EXPECT_FALSE(is_dynamic_cluster(0, 0, cfg));
  EXPECT_FALSE(is_dynamic_cluster(4, 10, cfg));  // relative met, but below min_dyn
  EXPECT_FALSE(is_dynamic_cluster(9, 9, cfg));   // below min_valid
  EXPECT_TRUE(is_dynamic_cluster(5, 10, cfg));
  EXPECT_FALSE(is_dynamic_cluster(19, 100, cfg));
  EXPECT_TRUE(is_dynamic_cluster(20, 1000, cfg));  // absolute
  EXPECT_TRUE(is_dynamic_cluster(30, 100, cfg));   // relative
}

}  // namespace
}  // namespace dynobs
