// Ray–geom intersections of the Embree mirror against hand-worked analytic answers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "dynobs/sim/raycaster.hpp"
#include "test_raycast_scene.hpp"

namespace {

using dynobs::sim::RayCaster;
using lidar_test::load_mjcf;
using V = Eigen::Vector3f;

struct Hit {
  float dist;
  int geom;
};

Hit cast1(const RayCaster& rc, V o, V d, float tnear = 0.0f, float tfar = 100.0f) {
  d.normalize();
  Hit h{0.0f, 0};
  rc.cast(&o, &d, 1, tnear, tfar, &h.dist, &h.geom);
  return h;
}

std::string scene(const std::string& body) {
  return "<mujoco><asset><mesh name='cube' vertex='-1 -1 -1  1 -1 -1  -1 1 -1  1 1 -1  -1 -1 1  "
         "1 -1 1  -1 1 1  1 1 1' face='0 2 1  1 2 3  4 5 6  5 7 6  0 1 4  1 5 4  2 6 3  3 6 7  "
         "0 4 2  2 4 6  1 3 5  3 7 5'/></asset><worldbody>" +
         body + "</worldbody></mujoco>";
}

constexpr float kTol = 1e-4f;

TEST(RaycastGeom, SphereFrontOffAxisInsideAndMiss) {
  auto m = load_mjcf(scene("<geom name='s' type='sphere' size='1'/>"));
  RayCaster rc(m.get());
  EXPECT_NEAR(cast1(rc, {-5, 0, 0}, {1, 0, 0}).dist, 4.0f, kTol);
  EXPECT_NEAR(cast1(rc, {-5, 0.5f, 0}, {1, 0, 0}).dist, 5.0f - std::sqrt(0.75f), kTol);
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {0, 1, 1}).dist, 1.0f, kTol);         // inside: exit point
  EXPECT_NEAR(cast1(rc, {-5, 0, 0}, {1, 0, 0}, 4.5f).dist, 6.0f, kTol);  // tnear past entry
  EXPECT_EQ(cast1(rc, {-5, 1.01f, 0}, {1, 0, 0}).geom, -1);
  EXPECT_EQ(cast1(rc, {-5, 0, 0}, {-1, 0, 0}).dist, -1.0f);          // pointing away
  EXPECT_EQ(cast1(rc, {-5, 0, 0}, {1, 0, 0}, 0.0f, 3.9f).geom, -1);  // beyond tfar
  EXPECT_EQ(cast1(rc, {-5, 0, 0}, {1, 0, 0}).geom, lidar_test::geom_id(m.get(), "s"));
}

TEST(RaycastGeom, BoxRotatedFacesAndInside) {
  // Unit-half-size cube turned 45° about z: its corners lie on the axes at ±√2.
  auto m = load_mjcf(scene("<geom name='b' type='box' size='1 1 1' euler='0 0 45'/>"));
  RayCaster rc(m.get());
  const float s2 = std::sqrt(2.0f);
  for (float y : {0.1f, -0.3f, 0.7f})  // enters through a slanted face: x = |y| - √2
    EXPECT_NEAR(cast1(rc, {-5, y, 0.2f}, {1, 0, 0}).dist, 5.0f - (s2 - std::abs(y)), kTol) << y;
  EXPECT_NEAR(cast1(rc, {0.3f, 0.2f, 5}, {0, 0, -1}).dist, 4.0f, kTol);   // top face z = 1
  EXPECT_NEAR(cast1(rc, {0, 0.1f, 0}, {1, 0, 0}).dist, s2 - 0.1f, kTol);  // inside: exit face
  EXPECT_EQ(cast1(rc, {-5, 1.5f, 0}, {1, 0, 0}).geom, -1);
  EXPECT_EQ(cast1(rc, {-5, 0, 1.01f}, {1, 0, 0}).geom, -1);
}

TEST(RaycastGeom, CapsuleSideCapsAndRaysParallelToAxis) {
  // radius r = 0.5, half-length h = 1 along z.
  auto m = load_mjcf(scene("<geom name='c' type='capsule' size='0.5 1'/>"));
  RayCaster rc(m.get());
  EXPECT_NEAR(cast1(rc, {-5, 0, 0.3f}, {1, 0, 0}).dist, 4.5f, kTol);  // round side
  EXPECT_NEAR(cast1(rc, {0, 0, 5}, {0, 0, -1}).dist, 3.5f, kTol);     // along the axis
  EXPECT_NEAR(cast1(rc, {0, 0, -5}, {0, 0, 1}).dist, 3.5f, kTol);     // along the axis, below
  // parallel to the axis, off-axis by 0.3: top hemisphere at z = h + sqrt(r² - 0.09)
  EXPECT_NEAR(cast1(rc, {0.3f, 0, 5}, {0, 0, -1}).dist, 4.0f - std::sqrt(0.25f - 0.09f), kTol);
  // parallel to the axis at exactly the radius grazes the round side: still a hit at the cap
  EXPECT_NEAR(cast1(rc, {0.499f, 0, 5}, {0, 0, -1}).dist, 4.0f - std::sqrt(0.25f - 0.249001f),
              2e-3f);
  EXPECT_EQ(cast1(rc, {0.51f, 0, 5}, {0, 0, -1}).geom, -1);          // parallel, outside
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {0, 0, 1}).dist, 1.5f, kTol);     // inside, out through a cap
  EXPECT_NEAR(cast1(rc, {0, 0, 0.9f}, {1, 0, 0}).dist, 0.5f, kTol);  // inside, out the side
}

TEST(RaycastGeom, TiltedCapsuleRayParallelToItsAxis) {
  // fromto along (1, 1, 0)/√2 through the origin, radius 0.2, half-length 1.
  auto m = load_mjcf(
      scene("<geom type='capsule' fromto='-0.70710678 -0.70710678 0  0.70710678 0.70710678 0' "
            "size='0.2'/>"));
  RayCaster rc(m.get());
  const V axis = V(1, 1, 0).normalized();
  EXPECT_NEAR(cast1(rc, -5.0f * axis, axis).dist, 5.0f - 1.2f, kTol);
  const V off = V(0, 0, 0.1f);  // 0.1 off the axis: cap at 1 + sqrt(0.04 - 0.01)
  EXPECT_NEAR(cast1(rc, -5.0f * axis + off, axis).dist, 4.0f - std::sqrt(0.03f), kTol);
}

TEST(RaycastGeom, CylinderSideFlatCapsAndRaysParallelToAxis) {
  auto m = load_mjcf(scene("<geom name='y' type='cylinder' size='0.5 1'/>"));
  RayCaster rc(m.get());
  EXPECT_NEAR(cast1(rc, {-5, 0, 0.3f}, {1, 0, 0}).dist, 4.5f, kTol);
  EXPECT_NEAR(cast1(rc, {0, 0, 5}, {0, 0, -1}).dist, 4.0f, kTol);        // axis: flat cap z = 1
  EXPECT_NEAR(cast1(rc, {0.3f, 0.2f, -5}, {0, 0, 1}).dist, 4.0f, kTol);  // parallel, bottom cap
  EXPECT_EQ(cast1(rc, {0.51f, 0, 5}, {0, 0, -1}).geom, -1);
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {0, 0, 1}).dist, 1.0f, kTol);  // inside: out through a cap
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {1, 0, 0}).dist, 0.5f, kTol);  // inside: out the side
  // slanted ray from (-2, 0, 3) through (0.2, 0, 1): passes x = -0.5 at z = 1.64 (above the
  // side), so it meets the flat cap z = 1 first, at t = |(2.2, 0, -2)|
  EXPECT_NEAR(cast1(rc, {-2, 0, 3}, {2.2f, 0, -2}).dist, std::sqrt(2.2f * 2.2f + 4.0f), kTol);
}

TEST(RaycastGeom, EllipsoidAlongEachAxisAndInside) {
  auto m = load_mjcf(scene("<geom type='ellipsoid' size='1 2 3'/>"));
  RayCaster rc(m.get());
  EXPECT_NEAR(cast1(rc, {-5, 0, 0}, {1, 0, 0}).dist, 4.0f, kTol);
  EXPECT_NEAR(cast1(rc, {0, 9, 0}, {0, -1, 0}).dist, 7.0f, kTol);
  EXPECT_NEAR(cast1(rc, {0, 0, 10}, {0, 0, -1}).dist, 7.0f, kTol);
  EXPECT_NEAR(cast1(rc, {-5, 1, 0}, {1, 0, 0}).dist, 5.0f - std::sqrt(0.75f), kTol);
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {0, 0, 1}).dist, 3.0f, kTol);
  EXPECT_EQ(cast1(rc, {-5, 2.01f, 0}, {1, 0, 0}).geom, -1);
}

TEST(RaycastGeom, PlaneOneSidedFiniteAndInfinite) {
  auto m = load_mjcf(scene(
      "<geom name='g' type='plane' size='5 5 0.1'/><geom name='inf' type='plane' size='0 0 1' "
      "pos='0 0 -1'/>"));
  RayCaster rc(m.get());
  const int g = lidar_test::geom_id(m.get(), "g"), inf = lidar_test::geom_id(m.get(), "inf");
  Hit h = cast1(rc, {0, 0, 2}, {1, 0, -1});
  EXPECT_NEAR(h.dist, 2.0f * std::sqrt(2.0f), kTol);
  EXPECT_EQ(h.geom, g);
  h = cast1(rc, {8, 0, 1}, {0, 0, -1});  // outside the 5 x 5 half-size: the infinite plane
  EXPECT_NEAR(h.dist, 2.0f, kTol);
  EXPECT_EQ(h.geom, inf);
  EXPECT_NEAR(cast1(rc, {300, -400, 1}, {0, 0, -1}).dist, 2.0f, kTol);
  EXPECT_EQ(cast1(rc, {0, 0, -0.5f}, {0, 0, 1}).geom, -1);  // from below: one-sided as mj_ray
  EXPECT_EQ(cast1(rc, {0, 0, 1}, {1, 0, 0}).geom, -1);      // parallel
}

TEST(RaycastGeom, MeshCubeTriangles) {
  auto m = load_mjcf(scene("<geom name='m' type='mesh' mesh='cube' pos='3 0 0'/>"));
  RayCaster rc(m.get());
  EXPECT_NEAR(cast1(rc, {-5, 0.3f, 0.2f}, {1, 0, 0}).dist, 7.0f, kTol);
  EXPECT_NEAR(cast1(rc, {3.5f, -0.5f, 9}, {0, 0, -1}).dist, 8.0f, kTol);
  EXPECT_NEAR(cast1(rc, {3, 0, 0}, {0, 1, 0}).dist, 1.0f, kTol);  // inside: exit face
  EXPECT_EQ(cast1(rc, {-5, 1.2f, 0}, {1, 0, 0}).geom, -1);
}

TEST(RaycastGeom, NearestOfSeveralAndPacketTails) {
  // Spheres at x = 2, 4, 6 on the x axis: the first one wins; n not a multiple of 16.
  auto m = load_mjcf(scene(
      "<geom name='a' type='sphere' size='0.5' pos='2 0 0'/><geom name='b' type='box' "
      "size='0.5 0.5 0.5' pos='4 0 0'/><geom name='c' type='sphere' size='0.5' pos='6 0 0'/>"));
  RayCaster rc(m.get());
  const int n = 37;
  std::vector<V> o(n), d(n);
  std::vector<float> dist(n);
  std::vector<int> geom(n);
  for (int i = 0; i < n; ++i) {
    o[i] = V(0, 0, 0.01f * i);  // all inside the first sphere's shadow (z < 0.37)
    d[i] = V(1, 0, 0);
  }
  rc.cast(o.data(), d.data(), n, 0.0f, 100.0f, dist.data(), geom.data());
  for (int i = 0; i < n; ++i) {
    const float z = 0.01f * i;
    EXPECT_NEAR(dist[i], 2.0f - std::sqrt(0.25f - z * z), kTol) << i;
    EXPECT_EQ(geom[i], lidar_test::geom_id(m.get(), "a")) << i;
  }
  // tnear beyond the first sphere: the box face at x = 3.5
  Hit h = cast1(rc, {0, 0, 0}, {1, 0, 0}, 2.6f);
  EXPECT_NEAR(h.dist, 3.5f, kTol);
  EXPECT_EQ(h.geom, lidar_test::geom_id(m.get(), "b"));
  rc.cast(o.data(), d.data(), 0, 0.0f, 1.0f, dist.data(), geom.data());  // n = 0: no-op
}

TEST(RaycastGeom, InvisibleGeomsSkippedLikeMjRay) {
  auto m = load_mjcf(
      "<mujoco><asset><material name='clear' rgba='1 1 1 0'/></asset><worldbody>"
      "<geom name='a0' type='sphere' size='0.5' pos='2 0 0' rgba='1 1 1 0'/>"
      "<geom name='m0' type='sphere' size='0.5' pos='3 0 0' material='clear'/>"
      "<geom name='g5' type='sphere' size='0.5' pos='4 0 0' group='5'/></worldbody></mujoco>");
  RayCaster rc(m.get());
  const Hit h = cast1(rc, {0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(h.dist, 3.5f, kTol);  // groups are not filtered (geomgroup = NULL)
  EXPECT_EQ(h.geom, lidar_test::geom_id(m.get(), "g5"));
  EXPECT_EQ(rc.skipped_geoms().size(), 2u);
}

TEST(RaycastInstance, MocapAndFreeBodiesFollowUpdate) {
  auto m = load_mjcf(
      "<mujoco><worldbody><body name='moc' mocap='true' pos='5 0 0'>"
      "<geom name='mb' type='box' size='0.5 0.5 0.5'/>"
      "<body name='kid' pos='0 0 2'><geom name='ks' type='sphere' size='0.5'/></body></body>"
      "<body name='free' pos='0 5 0'><freejoint/><geom name='fc' type='cylinder' size='0.5 1'/>"
      "</body></worldbody></mujoco>");
  RayCaster rc(m.get());
  EXPECT_EQ(rc.num_instances(), 2);
  auto d = lidar_test::make_data(m.get());
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {1, 0, 0}).dist, 4.5f, kTol);
  // move the mocap body to x = 8 and turn it 90° about y: the child sphere swings to x = 10
  d->mocap_pos[0] = 8.0;
  d->mocap_quat[0] = std::cos(M_PI / 4);
  d->mocap_quat[2] = std::sin(M_PI / 4);
  // free body: to (0, 7, 0), axis turned to x
  d->qpos[0] = 0, d->qpos[1] = 7, d->qpos[2] = 0;
  d->qpos[3] = std::cos(M_PI / 4), d->qpos[4] = 0, d->qpos[5] = std::sin(M_PI / 4), d->qpos[6] = 0;
  mj_kinematics(m.get(), d.get());
  EXPECT_NEAR(cast1(rc, {0, 0, 0}, {1, 0, 0}).dist, 4.5f, kTol);  // not yet updated
  rc.update(d.get());
  Hit h = cast1(rc, {0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(h.dist, 7.5f, kTol);
  EXPECT_EQ(h.geom, lidar_test::geom_id(m.get(), "mb"));
  h = cast1(rc, {10, 0, 5}, {0, 0, -1});  // the child sphere now sits at (10, 0, 0)
  EXPECT_NEAR(h.dist, 4.5f, kTol);
  EXPECT_EQ(h.geom, lidar_test::geom_id(m.get(), "ks"));
  h = cast1(rc, {-5, 7, 0}, {1, 0, 0});  // cylinder axis along x now: flat cap at x = -1
  EXPECT_NEAR(h.dist, 4.0f, kTol);
  EXPECT_EQ(h.geom, lidar_test::geom_id(m.get(), "fc"));
  EXPECT_EQ(cast1(rc, {0, 5, 5}, {0, 0, -1}).geom, -1);  // old place is empty
}

TEST(RaycastInstance, ExcludedBodyTreeIsNotHit) {
  auto m = load_mjcf(
      "<mujoco><worldbody><geom name='wall' type='box' size='0.1 5 5' pos='5 0 0'/>"
      "<body name='drone' pos='0 0 0'><freejoint/><geom name='hull' type='box' size='.2 .2 .05'/>"
      "<body name='arm' pos='1 0 0'><geom name='prop' type='cylinder' size='0.1 0.01'/></body>"
      "</body></worldbody></mujoco>");
  RayCaster rc(m.get());
  EXPECT_EQ(cast1(rc, {0, 0, 0}, {1, 0, 0}).geom, lidar_test::geom_id(m.get(), "hull"));
  EXPECT_EQ(cast1(rc, {1, 0, 1}, {0, 0, -1}).geom, lidar_test::geom_id(m.get(), "prop"));
  rc.exclude_body(lidar_test::body_id(m.get(), "drone"));
  Hit h = cast1(rc, {0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(h.dist, 4.9f, kTol);
  EXPECT_EQ(h.geom, lidar_test::geom_id(m.get(), "wall"));
  EXPECT_EQ(cast1(rc, {1, 0, 1}, {0, 0, -1}).geom, -1);  // the subtree is excluded too
  EXPECT_THROW(rc.exclude_body(99), std::out_of_range);
}

TEST(RaycastInstance, ExcludeSingleBodyKeepsChildren) {
  auto m = load_mjcf(
      "<mujoco><worldbody><body name='drone'><freejoint/><geom type='box' size='.2 .2 .05'/>"
      "<body name='arm' pos='1 0 0'><geom name='prop' type='cylinder' size='0.1 0.01'/></body>"
      "</body></worldbody></mujoco>");
  RayCaster rc(m.get());
  rc.exclude_body(lidar_test::body_id(m.get(), "drone"), false);
  EXPECT_EQ(cast1(rc, {0, 0, 1}, {0, 0, -1}).geom, -1);
  EXPECT_EQ(cast1(rc, {1, 0, 1}, {0, 0, -1}).geom, lidar_test::geom_id(m.get(), "prop"));
}

}  // namespace
