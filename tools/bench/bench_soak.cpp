// Soak: one long `dynobs run` in this process (table2_pedestrians, paper preset, no output
// directory, as `dynobs run SCENARIO` runs it), with the resident memory read from
// /proc/self/status at 20 s and at the end, and the per-frame perception latency of an early and
// a late minute. Memory must stay flat (issue 13, item 9): nothing may grow with the run's length.
//   build/tools/bench/bench_soak [--duration 600] [--timestep 0.01] [--method paper]
//       --benchmark_format=json --benchmark_out=results/bench_soak.json
// --timestep coarsens the physics step (the scenario's is 5 ms) to make the soak quicker; the
// memory a run keeps does not depend on it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/io/scenario.hpp"

namespace {

double g_duration = 600.0;
std::string g_timestep = "0.01";
std::string g_method = "paper";

// A field of /proc/self/status in MB (VmRSS: resident now, VmHWM: the peak so far).
double status_mb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::atof(line.c_str() + key.size()) / 1024.0;
  return 0.0;
}

using dynobs::bench::quantile;

void BM_Soak(benchmark::State& state) {
  auto s = dynobs::io::load_scenario(std::string(DYNOBS_SOURCE_DIR) +
                                     "/scenarios/table2_pedestrians.yaml");
  dynobs::io::set_scenario_value(s, "duration", std::to_string(g_duration));
  if (!g_timestep.empty()) dynobs::io::set_scenario_value(s, "timestep", g_timestep);
  const double warm = 20.0, window = std::min(60.0, g_duration / 4);
  for (auto _ : state) {
    double rss_warm = 0, hwm_warm = 0;
    std::vector<double> early, late;
    dynobs::app::RunOptions o;
    o.method = g_method;
    o.progress = false;
    o.keep_history = false;  // as `dynobs run` without --out
    o.on_step = [&](const dynobs::app::StepEvent& e) {
      if (!e.new_frame) return;
      const double t = e.frame->end_time;
      if (rss_warm == 0 && t >= warm - 1e-9) {
        rss_warm = status_mb("VmRSS");
        hwm_warm = status_mb("VmHWM");
      }
      if (t > warm && t <= warm + window) early.push_back(e.result->timings.total);
      if (t > g_duration - window) late.push_back(e.result->timings.total);
    };
    const auto r = dynobs::app::run_scenario(s, o);
    const double rss_end = status_mb("VmRSS"), hwm_end = status_mb("VmHWM");
    state.counters["sim_seconds"] = r.sim_time;
    state.counters["frames"] = r.frames;
    state.counters["rss_mb_at_20s"] = rss_warm;
    state.counters["peak_rss_mb_at_20s"] = hwm_warm;
    state.counters["rss_mb_at_end"] = rss_end;
    state.counters["peak_rss_mb_at_end"] = hwm_end;
    state.counters["rss_growth_kb_per_sim_s"] =
        (rss_end - rss_warm) * 1024.0 / std::max(1e-9, r.sim_time - warm);
    state.counters["early_latency_median_ms"] = quantile(early, 0.5);
    state.counters["early_latency_p99_ms"] = quantile(early, 0.99);
    state.counters["late_latency_median_ms"] = quantile(late, 0.5);
    state.counters["late_latency_p99_ms"] = quantile(late, 0.99);
    state.counters["mota"] = r.report.mot.mota;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Our flags first; the rest go to Google Benchmark.
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--duration" || a == "--timestep" || a == "--method") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--duration") g_duration = std::atof(v.c_str());
      if (a == "--timestep") g_timestep = v == "scenario" ? "" : v;
      if (a == "--method") g_method = v;
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!(g_duration > 20.0)) {
    std::fprintf(stderr, "bench_soak: --duration must exceed 20 s\n");
    return 2;
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RegisterBenchmark("BM_Soak", BM_Soak)
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
