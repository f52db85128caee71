// The Embree sensor against MuJoCo's own mj_ray on thousands of random rays, in a scene with every
// geom type, static and on moving (mocap and free-joint) bodies that are moved after construction.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "dynobs/sim/raycaster.hpp"
#include "test_raycast_scene.hpp"

namespace {

using dynobs::sim::RayCaster;
using V = Eigen::Vector3f;

const char* kScene = R"(
<mujoco>
  <asset>
    <mesh name="tet" vertex="0 0 0  1 0 0  0 1 0  0 0 1" face="0 2 1  0 1 3  0 3 2  1 2 3"/>
  </asset>
  <worldbody>
    <geom name="ground" type="plane" size="0 0 1"/>
    <geom name="pad" type="plane" size="1 1 0.1" pos="0 0 2.5" euler="20 0 0"/>
    <geom name="wall" type="box" size="0.1 3 1.5" pos="6 0 1.5" euler="0 0 10"/>
    <geom name="ball" type="sphere" size="0.4" pos="2 2 1"/>
    <geom name="pill" type="capsule" size="0.3 0.6" pos="-2 2 1" euler="30 40 0"/>
    <geom name="can" type="cylinder" size="0.35 0.5" pos="-2 -2 1" euler="0 90 20"/>
    <geom name="egg" type="ellipsoid" size="0.3 0.5 0.8" pos="2 -2 1" euler="10 20 30"/>
    <geom name="rock" type="mesh" mesh="tet" pos="0 -4 0.5"/>
    <body name="walker" mocap="true" pos="0 3 1">
      <geom name="torso" type="capsule" size="0.25 0.6"/>
      <geom name="bag" type="box" size="0.2 0.15 0.3" pos="0 -0.3 0.2"/>
      <body name="head" pos="0 0 1"><geom name="headg" type="sphere" size="0.15"/></body>
    </body>
    <body name="crate" mocap="true" pos="3 0 1">
      <geom name="crateg" type="box" size="0.4 0.3 0.5"/>
      <geom name="drum" type="cylinder" size="0.3 0.4" pos="0 0.7 0"/>
    </body>
    <body name="flyer" pos="-3 0 2">
      <freejoint/>
      <geom name="hull" type="ellipsoid" size="0.4 0.3 0.2"/>
      <body name="arm" pos="0.5 0 0"><geom name="armg" type="mesh" mesh="tet"/></body>
    </body>
  </worldbody>
</mujoco>)";

TEST(RaycastMjRay, AgreesWithMjRayOnRandomRaysAfterMovingBodies) {
  auto m = lidar_test::load_mjcf(kScene);
  RayCaster rc(m.get());
  auto d = lidar_test::make_data(m.get());
  // move both mocap bodies (position and orientation) and the free body
  const int walker = m->body_mocapid[lidar_test::body_id(m.get(), "walker")];
  const int crate = m->body_mocapid[lidar_test::body_id(m.get(), "crate")];
  d->mocap_pos[3 * walker + 0] = 0.7;
  d->mocap_pos[3 * walker + 1] = 2.4;
  d->mocap_quat[4 * walker + 0] = std::cos(0.4);
  d->mocap_quat[4 * walker + 3] = std::sin(0.4);
  d->mocap_pos[3 * crate + 0] = 3.5;
  d->mocap_pos[3 * crate + 2] = 1.2;
  d->mocap_quat[4 * crate + 0] = std::cos(0.3);
  d->mocap_quat[4 * crate + 1] = std::sin(0.3) * 0.6;
  d->mocap_quat[4 * crate + 2] = std::sin(0.3) * 0.8;
  d->qpos[0] = -3.2, d->qpos[1] = 0.5, d->qpos[2] = 2.2;
  d->qpos[3] = std::cos(0.5), d->qpos[4] = 0, d->qpos[5] = std::sin(0.5), d->qpos[6] = 0;
  mj_kinematics(m.get(), d.get());
  rc.update(d.get());

  // Rays from random origins aimed at random points near random geoms (so every geom is hit),
  // plus fully random directions; some origins start inside geoms.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 6000;
  std::vector<V> o(n), dir(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d org(4.0 * u(rng), 4.0 * u(rng), 1.5 + 1.4 * u(rng));
    Eigen::Vector3d target;
    if (i % 10 == 9) {
      target = org + Eigen::Vector3d(u(rng), u(rng), u(rng));
    } else {
      const int g = 1 + static_cast<int>((u(rng) + 1.0) * 0.5 * (m->ngeom - 1)) % (m->ngeom - 1);
      target = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) +
               0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      if (i % 50 == 7) org = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);  // inside
    }
    o[i] = org.cast<float>();
    dir[i] = (target - org).normalized().cast<float>();
  }
  std::vector<float> dist(n);
  std::vector<int> geom(n);
  // tfar = 100 m: beyond RayCasterConfig::plane_extent (1 km) the infinite ground would differ.
  const float tfar = 100.0f;
  rc.cast(o.data(), dir.data(), n, 0.0f, tfar, dist.data(), geom.data());

  std::map<int, int> hits_per_geom;
  int misses = 0;
  for (int i = 0; i < n; ++i) {
    const mjtNum pnt[3] = {o[i].x(), o[i].y(), o[i].z()};
    const mjtNum vec[3] = {dir[i].x(), dir[i].y(), dir[i].z()};
    int ref_geom = -1;
    mjtNum ref = mj_ray(m.get(), d.get(), pnt, vec, nullptr, 1, -1, &ref_geom);
    if (ref > tfar) ref = -1, ref_geom = -1;
    ASSERT_EQ(geom[i], ref_geom) << "ray " << i << " mj_ray dist " << ref << " ours " << dist[i];
    if (ref_geom < 0) {
      EXPECT_EQ(dist[i], -1.0f);
      ++misses;
    } else {
      ASSERT_NEAR(dist[i], ref, 1e-3) << "ray " << i << " geom " << ref_geom;
      ++hits_per_geom[ref_geom];
    }
  }
  for (int g = 0; g < m->ngeom; ++g) EXPECT_GE(hits_per_geom[g], 20) << "geom " << g;
  EXPECT_GT(misses, 20);  // some rays leave the scene (upwards)
}

TEST(RaycastMjRay, ThreadsGiveIdenticalResults) {
  auto m = lidar_test::load_mjcf(kScene);
  RayCaster rc(m.get());
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  const int n = 5000;
  std::vector<V> o(n, V(0, 0, 1.5f)), dir(n);
  for (auto& v : dir) v = V(g(rng), g(rng), g(rng)).normalized();
  std::vector<float> d1(n), d2(n);
  std::vector<int> g1(n), g2(n);
  rc.cast(o.data(), dir.data(), n, 0.0f, 50.0f, d1.data(), g1.data(), 1);
  rc.cast(o.data(), dir.data(), n, 0.0f, 50.0f, d2.data(), g2.data(), 2);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(g1, g2);
  int hits = 0;
  for (int x : g1) hits += x >= 0;
  EXPECT_GT(hits, n / 3);
}

}  // namespace
