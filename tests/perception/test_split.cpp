// split_by_boxes (split.hpp): which clusters are split between tracked objects' boxes, and which
// points go where. The expected parts are known by construction: each point is laid inside one
// object's box.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "dynobs/perception/split.hpp"

namespace dynobs {
namespace {

/// A grid of points filling the axis-aligned box centred at c of size s, 0.1 m apart; appends
/// them to `points` and returns their indices.
std::vector<int> fill(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& s) {
  std::vector<int> idx;
  const Eigen::Vector3d lo = c - 0.5 * s;
  for (double x = lo.x(); x <= lo.x() + s.x() + 1e-9; x += 0.1)
    for (double y = lo.y(); y <= lo.y() + s.y() + 1e-9; y += 0.1)
      for (double z = lo.z(); z <= lo.z() + s.z() + 1e-9; z += 0.1) {
        idx.push_back(static_cast<int>(points.size()));
        points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      }
  return idx;
}

SplitBox box(const Eigen::Vector3d& c, const Eigen::Vector3d& s, bool moving,
             const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  SplitBox b;
  b.box.center = c;
  b.box.size = s;
  b.box.axes.setIdentity();
  b.moving = moving;
  b.velocity = v;
  return b;
}

/// A walker (0.4 x 0.3 x 1.7 m) 0.1 m beside a cuboid (1.0 x 0.8 x 1.0 m), one cluster, and the
/// two tracks' boxes; returns the parts and checks that each holds one object's points only.
struct Fused {
  std::vector<Eigen::Vector3f> points;
  std::vector<int> walker, cuboid;
  Eigen::Vector3d walker_c{0.0, 0.65, 0.85}, walker_s{0.4, 0.3, 1.7};
  Eigen::Vector3d cuboid_c{0.0, 0.0, 0.5}, cuboid_s{1.0, 0.8, 1.0};
  Fused() {
    walker = fill(points, walker_c, walker_s);
    cuboid = fill(points, cuboid_c, cuboid_s);
  }
  /// The two tracks' boxes, both reported moving, the cuboid's at velocity vc, the walker's at vw.
  std::vector<SplitBox> movers(const Eigen::Vector3d& vc, const Eigen::Vector3d& vw) const {
    return {box(cuboid_c, cuboid_s, true, vc), box(walker_c, walker_s, true, vw)};
  }
  std::vector<std::vector<int>> split(const std::vector<SplitBox>& boxes,
                                      const SplitConfig& config) const {
    std::vector<int> all = walker;
    all.insert(all.end(), cuboid.begin(), cuboid.end());
    std::vector<std::vector<int>> clusters = {all};
    split_by_boxes(points, boxes, config, clusters);
    for (auto& c : clusters) std::sort(c.begin(), c.end());
    return clusters;
  }
};

TEST(SplitByBoxes, TwoMoversGoingDifferentWaysAreSplitApart) {
  const Fused f;
  SplitConfig config;
  config.movers_speed = 1.2;
  // The cuboid goes +x at 1 m/s, the walker -x at 0.8 m/s: 1.8 m/s apart.
  const std::vector<SplitBox> boxes =
      f.movers(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(-0.8, 0.0, 0.0));
  const auto parts = f.split(boxes, config);
  ASSERT_EQ(parts.size(), 2u);
  std::vector<int> walker = f.walker, cuboid = f.cuboid;
  std::sort(walker.begin(), walker.end());
  std::sort(cuboid.begin(), cuboid.end());
  // Every point goes to its own object (the 0.1 m gap is narrower than split.margin, 0.15 m: the
  // scaled distance decides).
  EXPECT_TRUE((parts[0] == cuboid && parts[1] == walker) ||
              (parts[0] == walker && parts[1] == cuboid));
}

TEST(SplitByBoxes, TwoMoversGoingTheSameWayStayOneCluster) {
  const Fused f;
  SplitConfig config;
  config.movers_speed = 1.2;
  // Two tracks 0.5 m/s apart: often one object seen twice (a cuboid's two faces), kept whole.
  const std::vector<SplitBox> same =
      f.movers(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.6, 0.3, 0.0));
  EXPECT_EQ(f.split(same, config).size(), 1u);
  // Going different ways, they are kept whole too with split.movers_speed 0 (the rule off) ...
  const std::vector<SplitBox> apart =
      f.movers(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(-0.8, 0.0, 0.0));
  config.movers_speed = 0.0;
  EXPECT_EQ(f.split(apart, config).size(), 1u);
  config.movers_speed = 1.2;
  ASSERT_EQ(f.split(apart, config).size(), 2u);
  // ... nor when one of them does not move (split.movers_min_speed): a track reported dynamic on
  // a static box it took with a mover ...
  const std::vector<SplitBox> one_still =
      f.movers(Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d(-1.4, 0.0, 0.0));
  config.movers_speed = 1.2;
  EXPECT_EQ(f.split(one_still, config).size(), 1u);
  config.movers_min_speed = 0.05;
  EXPECT_EQ(f.split(one_still, config).size(), 2u);
  config.movers_min_speed = SplitConfig{}.movers_min_speed;
  // ... and a vertical speed difference does not count (a track's v_z is clamped, not motion).
  config.movers_speed = 1.2;
  config.movers_min_speed = 0.0;
  const std::vector<SplitBox> vertical =
      f.movers(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(0.0, 0.0, -1.0));
  EXPECT_EQ(f.split(vertical, config).size(), 1u);
}

TEST(SplitByBoxes, AMoverFusedWithAStaticObjectIsSplitWithoutTheSpeedRule) {
  const Fused f;
  SplitConfig config;  // movers_speed as shipped
  const std::vector<SplitBox> boxes = {box(f.cuboid_c, f.cuboid_s, false),
                                       box(f.walker_c, f.walker_s, true)};
  EXPECT_EQ(f.split(boxes, config).size(), 2u);
  // Each box must hold split.min_points of the cluster: a walker box holding 7 does not split.
  Fused few;
  few.points.clear();
  few.walker = fill(few.points, few.walker_c, Eigen::Vector3d(0.0, 0.0, 0.6));  // 7 points
  few.cuboid = fill(few.points, few.cuboid_c, few.cuboid_s);
  ASSERT_EQ(few.walker.size(), 7u);
  EXPECT_EQ(few.split(boxes, config).size(), 1u);
}

}  // namespace
}  // namespace dynobs
