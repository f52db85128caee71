// Simulated seconds per wall second of the simulator (MuJoCo physics + Embree LiDAR, in frames),
// in the Table 2 scene with the avia (24,000 points per 0.1 s) and paper (12,000) presets, on one
// and on two ray-casting threads; plus the same loop writing the recording as `dynobs sim` does.
//   build/tools/bench/bench_sim --benchmark_format=json --benchmark_out=results/bench_sim.json
#include <benchmark/benchmark.h>

#include <filesystem>

#include "dynobs/app/convert.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/sim/simulation.hpp"

namespace {

constexpr double kSimSeconds = 4.0;

dynobs::sim::SimConfig scenario(const char* preset) {
  auto s = dynobs::io::load_scenario(std::string(DYNOBS_SOURCE_DIR) +
                                     "/scenarios/table2_pedestrians.yaml");
  dynobs::io::set_scenario_value(s, "sensor.preset", preset);
  s.sim.duration = kSimSeconds;
  return s.sim;
}

void BM_Simulate(benchmark::State& state, const char* preset) {
  const auto s = scenario(preset);
  const int threads = static_cast<int>(state.range(0));
  long points = 0;
  for (auto _ : state) {
    dynobs::sim::Simulation sim(s, threads);
    dynobs::sim::SimFrame f;
    while (sim.next_frame(f)) points += static_cast<long>(f.scan.points.size());
    benchmark::DoNotOptimize(points);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      kSimSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}

// The fixed cost inside every BM_Simulate iteration: building the world (MJCF, MuJoCo model and
// data) and the ray caster (Embree scene), no step.
void BM_SimulationSetup(benchmark::State& state) {
  const auto s = scenario("avia");
  for (auto _ : state) {
    dynobs::sim::Simulation sim(s, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(sim.time());
  }
}

// The per-frame cost of the ray caster's motion blur: 21 recorded poses of every actor part and
// one commit of the top-level scene (Arg: time steps).
void BM_CasterFrameCommit(benchmark::State& state) {
  const auto s = scenario("avia");
  dynobs::sim::Simulation sim(s, 1);
  dynobs::sim::RayCaster caster(sim.world().model());
  const int steps = static_cast<int>(state.range(0));
  caster.set_time_steps(steps);
  for (auto _ : state) {
    for (int j = 0; j < steps; ++j) caster.record(sim.world().data(), j);
    caster.commit();
  }
}

void BM_SimulateAndRecord(benchmark::State& state) {
  const auto s = scenario("avia");
  const std::string dir = (std::filesystem::temp_directory_path() / "dynobs_bench_sim").string();
  for (auto _ : state) {
    dynobs::sim::Simulation sim(s, static_cast<int>(state.range(0)));
    dynobs::io::RecordingWriter writer(dir);
    std::vector<dynobs::io::GtRow> gt;
    dynobs::sim::SimFrame f;
    while (sim.next_frame(f)) {
      writer.write_frame(f.scan);
      for (auto& r : dynobs::app::gt_rows(f)) gt.push_back(r);
    }
    writer.write_poses(sim.sensor_poses());
    writer.write_gt(gt);
    writer.finish();
  }
  std::filesystem::remove_all(dir);
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      kSimSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Simulate, avia, "avia")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Simulate, paper, "paper")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SimulationSetup)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CasterFrameCommit)->Arg(1)->Arg(5)->Arg(21)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimulateAndRecord)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
