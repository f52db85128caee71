// Per-stage and total latency of the perception pipeline per 0.1 s frame at 12k-96k points, for the
// paper's method and the dynobs method, on a
// synthetic room (ground, walls, static boxes, 3 walking people-sized boxes) scanned with a
// rosette-like pattern from a moving sensor. Single thread. History is warmed before timing.
//   build-perception/tools/bench/bench_perception --benchmark_format=json
//       --benchmark_out=/tmp/bench_perception.json
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "../../tests/perception/synthetic_scene.hpp"
#include "dynobs/perception/pipeline.hpp"

namespace {

using namespace dynobs;

constexpr int kWarmFrames = 8;
constexpr int kTimedFrames = 30;

struct Recording {
  std::vector<Scan> scans;
  Trajectory poses;
};

const Recording& recording(int points_per_frame) {
  static std::vector<std::pair<int, Recording>> cache;
  for (const auto& [n, r] : cache) {
    if (n == points_per_frame) return r;
  }
  synth::Scene scene = synth::room();
  synth::Box table;
  table.center = Eigen::Vector3d(2.0, 3.5, 0.4);
  table.size = Eigen::Vector3d(1.2, 0.8, 0.8);
  scene.boxes.push_back(table);
  synth::Box shelf;
  shelf.center = Eigen::Vector3d(7.5, -4.0, 1.0);
  shelf.size = Eigen::Vector3d(0.5, 2.0, 2.0);
  scene.boxes.push_back(shelf);
  scene.boxes.push_back(synth::person({3.0, -2.0}, {0.0, 1.5}, 1));
  scene.boxes.push_back(synth::person({6.0, 2.5}, {-1.0, -0.8}, 2));
  scene.boxes.push_back(synth::person({5.0, 0.5}, {0.6, 0.0}, 3));
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(-3.0, 0.0, 1.5);
  path.v = Eigen::Vector3d(1.0, 0.0, 0.0);
  path.yaw_rate = 0.1;
  path.pitch = 0.15;
  synth::ScanConfig sc;
  sc.points_per_frame = points_per_frame;
  sc.range_noise = 0.01;
  Recording rec;
  const int frames = kWarmFrames + kTimedFrames;
  rec.poses = synth::trajectory(path, 0.0, frames * sc.frame_period + 0.05);
  for (int k = 0; k < frames; ++k) rec.scans.push_back(synth::cast_frame(scene, path, sc, k));
  cache.emplace_back(points_per_frame, std::move(rec));
  return cache.back().second;
}

void BM_Pipeline(benchmark::State& state) {
  const Recording& rec = recording(static_cast<int>(state.range(0)));
  PipelineConfig cfg;
  cfg.method = state.range(1) == 0 ? Method::Paper : Method::Dynobs;
  Pipeline pipeline(cfg);
  for (int k = 0; k < kWarmFrames; ++k) pipeline.process(rec.scans[k], rec.poses);
  StageTimings sum;
  std::vector<double> totals;
  double cloud = 0.0, clusters = 0.0, raw = 0.0;
  int k = kWarmFrames;
  for (auto _ : state) {
    const FrameResult r = pipeline.process(rec.scans[k], rec.poses);
    raw += static_cast<double>(rec.scans[k].points.size());
    ++k;
    benchmark::DoNotOptimize(r.tracks.data());
    sum.accumulate += r.timings.accumulate;
    sum.voxel += r.timings.voxel;
    sum.ground += r.timings.ground;
    sum.cluster += r.timings.cluster;
    sum.motion += r.timings.motion;
    sum.obb += r.timings.obb;
    sum.track += r.timings.track;
    sum.total += r.timings.total;
    totals.push_back(r.timings.total);
    cloud += static_cast<double>(r.cloud.size());
    clusters += static_cast<double>(r.clusters.size());
  }
  const double n = static_cast<double>(totals.size());
  std::nth_element(totals.begin(), totals.begin() + totals.size() / 2, totals.end());
  state.counters["accumulate_ms"] = sum.accumulate / n;
  state.counters["voxel_ms"] = sum.voxel / n;
  state.counters["ground_ms"] = sum.ground / n;
  state.counters["cluster_ms"] = sum.cluster / n;
  state.counters["motion_ms"] = sum.motion / n;
  state.counters["obb_ms"] = sum.obb / n;
  state.counters["track_ms"] = sum.track / n;
  state.counters["total_ms"] = sum.total / n;
  state.counters["median_total_ms"] = totals[totals.size() / 2];
  state.counters["raw_points"] = raw / n;
  state.counters["filtered_points"] = cloud / n;
  state.counters["clusters"] = clusters / n;
}

// Args: points per frame, method (0 paper, 1 dynobs).
BENCHMARK(BM_Pipeline)
    ->ArgsProduct({{12000, 24000, 48000, 96000}, {0, 1}})
    ->ArgNames({"points", "dynobs"})
    ->Iterations(kTimedFrames)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
