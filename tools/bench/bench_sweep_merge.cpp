// Cost of merging a wide sweep: 100,000 job result files (the real format, written by
// write_job_result) read, checked against their settings and merged into sweep.csv and
// summary.csv; and the manifest of as many jobs written and read back.
//   build/tools/bench/bench_sweep_merge --benchmark_format=json --benchmark_out=F.json
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "dynobs/app/sweep_manifest.hpp"
#include "dynobs/app/sweep_results.hpp"
#include "dynobs/app/sweep_summary.hpp"

namespace fs = std::filesystem;
using namespace dynobs::app;

namespace {

constexpr std::size_t kJobs = 100'000;

/// 10,000 seeds x 10 values of one key, as plan_sweep() names and orders them.
SweepPlan wide_plan() {
  SweepPlan p;
  p.scenario_file = "/bench/table2_pedestrians.yaml";
  p.axes = {"seed", "method", "perception.dbscan.eps"};
  p.jobs.reserve(kJobs);
  for (std::size_t seed = 1; seed <= kJobs / 10; ++seed)
    for (int k = 0; k < 10; ++k) {
      const Settings swept = {{"seed", std::to_string(seed)},
                              {"method", "paper"},
                              {"perception.dbscan.eps", "0." + std::to_string(20 + k)}};
      SweepJob job{sweep_job_name(swept),
                   {{"scenario", "table2_pedestrians"},
                    {"scenario_digest", "8674d4f985cd0ca8"},
                    {"duration", "20"}}};
      job.settings.insert(job.settings.end(), swept.begin(), swept.end());
      p.jobs.push_back(std::move(job));
    }
  return p;
}

/// A sweep directory holding every job's result, written once per process.
struct WideSweep {
  SweepDir dir;
  SweepPlan plan = wide_plan();
  WideSweep() {
    dir.root =
        (fs::temp_directory_path() / ("dynobs_bench_sweep_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir.jobs());
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
      RunResult run;
      run.scenario = "table2_pedestrians";
      run.method = "paper";
      run.seed = i / 10 + 1;
      run.frames = 200;
      auto& mot = run.report.mot;
      mot.num_gt = 400 + static_cast<long>(i % 37);
      mot.num_misses = static_cast<long>(i % 53);
      mot.num_matches = mot.num_gt - mot.num_misses;
      mot.num_fp = static_cast<long>(i % 11);
      mot.miss_rate = static_cast<double>(mot.num_misses) / static_cast<double>(mot.num_gt);
      mot.fp_rate = static_cast<double>(mot.num_fp) / static_cast<double>(mot.num_gt);
      mot.mota = 1 - mot.miss_rate - mot.fp_rate;
      mot.motp = 0.1 + 1e-6 * static_cast<double>(i);
      write_job_result(dir.result(plan.jobs[i]), plan.jobs[i], run);
    }
  }
  ~WideSweep() {
    std::error_code ec;
    fs::remove_all(dir.root, ec);
  }
};

WideSweep& wide() {
  static WideSweep sweep;
  return sweep;
}

void BM_MergeSweep(benchmark::State& state) {
  WideSweep& w = wide();
  const int workers = static_cast<int>(state.range(0));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto results = read_results(w.dir, w.plan, workers);
    const std::string csv = sweep_csv(w.plan, results);
    const std::string summary = summary_csv(w.plan, results);
    bytes = csv.size() + summary.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kJobs));
  state.counters["jobs"] = static_cast<double>(kJobs);
  state.counters["csv_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_MergeSweep)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

void BM_ManifestWriteRead(benchmark::State& state) {
  WideSweep& w = wide();
  SweepManifest m;
  m.plan = w.plan;
  m.backend = SweepBackend::Slurm;
  m.jobs_per_task = 100;
  m.dynobs = "/usr/bin/dynobs";
  for (auto _ : state) {
    write_manifest(w.dir, m);
    benchmark::DoNotOptimize(read_manifest(w.dir).plan.jobs.size());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kJobs));
}
BENCHMARK(BM_ManifestWriteRead)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
