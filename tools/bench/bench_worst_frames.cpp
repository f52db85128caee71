// Worst frames: a drone's perception must answer every frame, not only the median one. For every
// shipped scenario (scenarios/*.yaml, `avia` preset) and method, this records the scenario once,
// perceives the recording on this thread while timing every frame with the thread's CPU clock,
// and replays the `--worst` slowest frames `--repeats` times each from a copy of the pipeline's
// state just before the frame. A frame whose replay is as slow as its first pass is slow work; a
// frame that replays fast was slow because the thread lost its core (scheduling, page faults of a
// first touch), which no change to the pipeline removes.
//   build/tools/bench/bench_worst_frames [--seconds 20] [--worst 10] [--repeats 5]
//       [--methods paper,dynobs] [--scenarios a,b] --benchmark_format=json --benchmark_out=F.json
// One benchmark per (scenario, method); counters: frames, median/p99/max CPU ms of the first pass,
// and the median replay CPU ms of the slowest frame and of the worst frames.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/sensor_poses.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/perception/pipeline.hpp"

namespace fs = std::filesystem;

namespace {

double g_seconds = 20.0;
int g_worst = 10;
int g_repeats = 5;
std::vector<std::string> g_methods = {"paper", "dynobs"};
std::vector<std::string> g_scenarios;  // empty: every shipped one

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

using dynobs::bench::quantile;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t a = 0;
  while (a <= s.size()) {
    const std::size_t b = std::min(s.find(',', a), s.size());
    if (b > a) out.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return out;
}

void BM_WorstFrames(benchmark::State& state, const std::string& scenario_file,
                    const std::string& method) {
  auto s = dynobs::io::load_scenario(scenario_file);
  dynobs::io::set_scenario_value(s, "sensor.preset", "avia");
  if (s.sim.duration > g_seconds)
    dynobs::io::set_scenario_value(s, "duration", std::to_string(g_seconds));
  for (auto _ : state) {
    const dynobs::bench::ScratchDir tmp("dynobs-worst");
    dynobs::app::RunOptions o;
    o.method = method;
    o.progress = false;
    o.out_dir = (tmp.path() / "rec").string();
    dynobs::app::run_scenario(s, o);  // the recording the replays read
    const dynobs::io::RecordingReader rec(o.out_dir);
    const dynobs::Trajectory poses = dynobs::app::sensor_trajectory(
        rec.poses(), dynobs::app::PoseOptions{}, o.out_dir + "/poses.txt");
    const dynobs::PipelineConfig config = dynobs::app::pipeline_config(s, o);
    std::vector<dynobs::Scan> scans;
    for (std::size_t i = 0; i < rec.size(); ++i) scans.push_back(rec.frame(i));

    // First pass: every frame once, on this thread's CPU clock.
    std::vector<double> cpu(scans.size());
    {
      dynobs::Pipeline p(config);
      for (std::size_t i = 0; i < scans.size(); ++i) {
        const double t0 = thread_cpu_ms();
        benchmark::DoNotOptimize(p.process(scans[i], poses));
        cpu[i] = thread_cpu_ms() - t0;
      }
    }
    std::vector<std::size_t> order(scans.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cpu[a] > cpu[b]; });
    order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(g_worst)));
    std::vector<bool> worst(scans.size(), false);
    for (std::size_t i : order) worst[i] = true;

    // Second pass: the same frames; each worst frame replayed from a copy of the state before it.
    std::vector<double> replay(scans.size(), 0.0);
    {
      dynobs::Pipeline p(config);
      for (std::size_t i = 0; i < scans.size(); ++i) {
        if (worst[i]) {
          std::vector<double> runs;
          for (int r = 0; r < g_repeats; ++r) {
            dynobs::Pipeline copy = p;
            const double t0 = thread_cpu_ms();
            benchmark::DoNotOptimize(copy.process(scans[i], poses));
            runs.push_back(thread_cpu_ms() - t0);
          }
          replay[i] = quantile(runs, 0.5);
        }
        p.process(scans[i], poses);
      }
    }
    std::vector<double> worst_replays;
    for (std::size_t i : order) worst_replays.push_back(replay[i]);
    state.counters["frames"] = static_cast<double>(scans.size());
    state.counters["median_cpu_ms"] = quantile(cpu, 0.5);
    state.counters["p99_cpu_ms"] = quantile(cpu, 0.99);
    state.counters["max_cpu_ms"] = quantile(cpu, 1.0);
    state.counters["slowest_frame"] =
        order.empty() ? -1.0 : static_cast<double>(scans[order[0]].index);
    state.counters["slowest_points"] =
        order.empty() ? 0.0 : static_cast<double>(scans[order[0]].points.size());
    state.counters["slowest_replay_ms"] = order.empty() ? 0.0 : replay[order[0]];
    state.counters["worst_replay_median_ms"] = quantile(worst_replays, 0.5);
    state.counters["worst_replay_max_ms"] = quantile(worst_replays, 1.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--seconds" && has_value) {
      g_seconds = std::atof(argv[++i]);
    } else if (a == "--worst" && has_value) {
      g_worst = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--repeats" && has_value) {
      g_repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--methods" && has_value) {
      g_methods = split(argv[++i]);
    } else if (a == "--scenarios" && has_value) {
      g_scenarios = split(argv[++i]);
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!(g_seconds > 0.0)) {
    std::fprintf(stderr, "bench_worst_frames: --seconds must be positive\n");
    return 2;
  }
  std::vector<std::string> files;
  const fs::path dir = fs::path(DYNOBS_SOURCE_DIR) / "scenarios";
  if (g_scenarios.empty()) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  } else {
    for (const auto& n : g_scenarios) files.push_back((dir / (n + ".yaml")).string());
  }
  for (const auto& f : files)
    for (const auto& m : g_methods)
      benchmark::RegisterBenchmark(
          ("BM_WorstFrames/" + fs::path(f).stem().string() + "/" + m).c_str(),
          [f, m](benchmark::State& st) { BM_WorstFrames(st, f, m); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
