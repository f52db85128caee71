// Speed of the recording formats and of scoring: PCD write/read of one AVIA frame (24,000 points),
// CLEAR MOT over a 300-frame run, and the Hungarian assignment.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/io/pcd.hpp"
#include "dynobs/perception/hungarian.hpp"

namespace {

dynobs::Scan make_scan(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-12.f, 12.f);
  dynobs::Scan s;
  for (std::size_t i = 0; i < n; ++i) {
    s.points.emplace_back(u(rng), u(rng), u(rng));
    s.time.push_back(static_cast<float>(i) * 4e-6f);
    s.line.push_back(static_cast<std::uint8_t>(i % 6));
    s.label.push_back(static_cast<std::int32_t>(i % 4) - 1);
  }
  return s;
}

std::string bench_path() {
  return (std::filesystem::temp_directory_path() /
          ("dynobs_bench_" + std::to_string(::getpid()) + ".pcd"))
      .string();
}

void BM_WritePcdBinary(benchmark::State& state) {
  const dynobs::Scan s = make_scan(24000);
  const std::string path = bench_path();
  for (auto _ : state) dynobs::io::write_pcd(path, s);
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations() * 24000);
}
BENCHMARK(BM_WritePcdBinary)->Unit(benchmark::kMillisecond);

void BM_ReadPcdBinary(benchmark::State& state) {
  const std::string path = bench_path();
  dynobs::io::write_pcd(path, make_scan(24000));
  for (auto _ : state) benchmark::DoNotOptimize(dynobs::io::read_pcd(path));
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations() * 24000);
}
BENCHMARK(BM_ReadPcdBinary)->Unit(benchmark::kMillisecond);

void BM_Hungarian(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 10);
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c(i, j) = u(rng);
  for (auto _ : state) benchmark::DoNotOptimize(dynobs::solve_assignment(c));
}
BENCHMARK(BM_Hungarian)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

// 300 frames, 10 moving objects, 12 dynamic tracks per frame (noisy, 2 spurious).
void BM_ScoreMot300Frames(benchmark::State& state) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<dynobs::io::GtRow> gt;
  std::vector<dynobs::io::TrackRow> tracks;
  for (int f = 0; f < 300; ++f) {
    for (int id = 1; id <= 12; ++id) {
      const Eigen::Vector3d p(id * 3.0 + 0.01 * f, 0.015 * f * (id % 3), 0.9);
      if (id <= 10) {
        dynobs::io::GtRow g;
        g.frame = f;
        g.time = 0.1 * f;
        g.object.id = id;
        g.object.moving = true;
        g.object.visible_points = 50;
        g.object.center = p;
        gt.push_back(g);
      }
      dynobs::io::TrackRow t;
      t.frame = f;
      t.time = 0.1 * f;
      t.track.id = id;
      t.track.box.center = p + Eigen::Vector3d(noise(rng), noise(rng), 0) +
                           (id > 10 ? Eigen::Vector3d(0, 40, 0) : Eigen::Vector3d::Zero());
      tracks.push_back(t);
    }
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(dynobs::eval::score_mot(gt, tracks, dynobs::eval::MotOptions{}));
}
BENCHMARK(BM_ScoreMot300Frames)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
