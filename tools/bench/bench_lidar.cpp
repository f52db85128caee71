// Ray-casting speed of the Embree LiDAR model in a scene like Table 2's: ground, four 20 m walls,
// eight static boxes and pillars, and pedestrian-sized moving instances (capsule + box + sphere).
// Reference figures measured on this machine class: rtcIntersect16 ≈ 16 M rays/s on one thread,
// ≈ 21 M on two; moving 10 instances and recommitting ≈ 0.04 ms; mj_ray ≈ 4 M rays/s at 25 geoms.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynobs/sim/lidar.hpp"
#include "dynobs/sim/raycaster.hpp"

namespace {

using dynobs::sim::RayCaster;

std::string table2_like_scene(int pedestrians) {
  std::ostringstream x;
  x << "<mujoco><worldbody><geom type='plane' size='0 0 1'/>"
       "<geom type='box' size='10 0.1 1.5' pos='0 10 1.5'/>"
       "<geom type='box' size='10 0.1 1.5' pos='0 -10 1.5'/>"
       "<geom type='box' size='0.1 10 1.5' pos='10 0 1.5'/>"
       "<geom type='box' size='0.1 10 1.5' pos='-10 0 1.5'/>";
  const double xy[8][2] = {{3, 3}, {-3, 4}, {5, -2}, {-4, -5}, {7, 6}, {1, -7}, {-7, 1}, {6, -6}};
  for (int i = 0; i < 8; ++i) {
    if (i % 2 == 0)
      x << "<geom type='box' size='0.5 0.5 1' pos='" << xy[i][0] << " " << xy[i][1] << " 1'/>";
    else
      x << "<geom type='cylinder' size='0.3 1.5' pos='" << xy[i][0] << " " << xy[i][1] << " 1.5'/>";
  }
  for (int p = 0; p < pedestrians; ++p) {
    x << "<body name='ped" << p << "' mocap='true' pos='" << -6 + 1.3 * p << " " << 2 - 0.4 * p
      << " 0.9'><geom type='capsule' size='0.2 0.55'/><geom type='box' size='0.15 0.1 0.25' "
         "pos='0 -0.25 0.1'/><geom type='sphere' size='0.12' pos='0 0 0.85'/></body>";
  }
  x << "</worldbody></mujoco>";
  return x.str();
}

struct Scene {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::unique_ptr<RayCaster> rc;
  explicit Scene(int pedestrians) {
    const std::string xml = table2_like_scene(pedestrians);
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
    char err[512] = "";
    m = mj_loadXML("scene.xml", vfs.get(), err, sizeof err);
    mj_deleteVFS(vfs.get());
    if (!m) throw std::runtime_error(err);
    d = mj_makeData(m);
    mj_kinematics(m, d);
    rc = std::make_unique<RayCaster>(m);
  }
  ~Scene() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

/// One AVIA frame of rays (24,000) from a sensor at 1.5 m in a corner, looking across the room.
void frame_rays(std::vector<Eigen::Vector3f>& o, std::vector<Eigen::Vector3f>& dir) {
  const auto cfg = dynobs::sim::lidar_preset("avia");
  const auto pattern = dynobs::sim::ScanPattern::rosette(cfg);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  for (int k = 0; k < cfg.points_per_frame; ++k) {
    const auto s = pattern.sample(k);
    o.emplace_back(-8.0f, -8.0f, 1.5f);
    dir.push_back((q * dynobs::sim::direction_from_az_el(s.az, s.el)).cast<float>());
  }
}

void BM_CastAviaFrame(benchmark::State& state) {
  Scene scene(3);
  std::vector<Eigen::Vector3f> o, dir;
  frame_rays(o, dir);
  const int n = static_cast<int>(o.size()), threads = static_cast<int>(state.range(0));
  std::vector<float> dist(o.size());
  std::vector<int> geom(o.size());
  for (auto _ : state) {
    scene.rc->cast(o.data(), dir.data(), n, 0.0f, 12.0f, dist.data(), geom.data(), threads);
    benchmark::DoNotOptimize(dist.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["threads"] = threads;
}
BENCHMARK(BM_CastAviaFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CastRandomRays(benchmark::State& state) {
  Scene scene(3);
  const int n = 1 << 16, threads = static_cast<int>(state.range(0));
  std::mt19937 rng(3);
  std::normal_distribution<float> g;
  std::vector<Eigen::Vector3f> o(n, Eigen::Vector3f(0, 0, 1.5f)), dir(n);
  for (auto& v : dir) v = Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
  std::vector<float> dist(n);
  std::vector<int> geom(n);
  for (auto _ : state) {
    scene.rc->cast(o.data(), dir.data(), n, 0.0f, 100.0f, dist.data(), geom.data(), threads);
    benchmark::DoNotOptimize(dist.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_CastRandomRays)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_UpdateCommit(benchmark::State& state) {
  Scene scene(static_cast<int>(state.range(0)));
  double phase = 0.0;
  for (auto _ : state) {
    phase += 0.001;
    for (int i = 0; i < scene.m->nmocap; ++i) scene.d->mocap_pos[3 * i] += 0.001 * std::sin(phase);
    mj_kinematics(scene.m, scene.d);
    scene.rc->update(scene.d);
  }
  state.counters["instances"] = scene.rc->num_instances();
}
BENCHMARK(BM_UpdateCommit)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_LidarScanFrame(benchmark::State& state) {
  Scene scene(3);
  auto cfg = dynobs::sim::lidar_preset("avia");
  cfg.threads = static_cast<int>(state.range(0));
  const dynobs::sim::Lidar lidar(cfg, 1);
  dynobs::Pose a, b;
  a.p = Eigen::Vector3d(-8, -8, 1.5);
  a.q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  b = a;
  b.p += Eigen::Vector3d(0.1, 0.1, 0);
  std::vector<std::int32_t> labels(static_cast<std::size_t>(scene.m->ngeom), 0);
  double t = 0.0;
  std::size_t points = 0;
  for (auto _ : state) {
    dynobs::Scan s;
    s.stamp = t;
    lidar.scan(t, t + 0.1, a, b, *scene.rc, labels, s);
    points = s.points.size();
    t += 0.1;
  }
  state.SetItemsProcessed(state.iterations() * cfg.points_per_frame);
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_LidarScanFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MjRayReference(benchmark::State& state) {
  Scene scene(3);
  std::vector<Eigen::Vector3f> o, dir;
  frame_rays(o, dir);
  const int n = 2000;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) {
      const mjtNum p[3] = {o[i].x(), o[i].y(), o[i].z()};
      const mjtNum v[3] = {dir[i].x(), dir[i].y(), dir[i].z()};
      int g = -1;
      benchmark::DoNotOptimize(mj_ray(scene.m, scene.d, p, v, nullptr, 1, -1, &g));
    }
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_MjRayReference)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
