// plan_sweep: every combination once, named by its swept values, with its full settings; the
// old defects (repeated --set keys, --set seed, unbounded sweeps) refused or defined.
#include <gtest/gtest.h>

#include <fstream>

#include "dynobs/app/sweep_plan.hpp"
#include "temp_dir.hpp"

using namespace dynobs::app;
using dynobs::test::error_of;

namespace {

const std::string kScenario = DYNOBS_SOURCE_DIR "/scenarios/table2_cuboid.yaml";

SweepSpec spec_of(std::vector<SweepAxis> sets, std::vector<std::uint64_t> seeds = {1, 2}) {
  SweepSpec s;
  s.scenario = kScenario;
  s.seeds = std::move(seeds);
  s.sets = std::move(sets);
  s.duration = "2";
  return s;
}

std::vector<std::string> names(const SweepPlan& p) {
  std::vector<std::string> out;
  for (const auto& j : p.jobs) out.push_back(j.name);
  return out;
}

}  // namespace

TEST(AppSweepPlan, EveryCombinationSeedMajorWithFullSettings) {
  auto spec = spec_of({{"perception.dbscan.eps", {"0.3", "0.4"}}});
  spec.methods = {"paper", "baseline-nn"};
  const SweepPlan p = plan_sweep(spec);
  EXPECT_EQ(p.axes, (std::vector<std::string>{"seed", "method", "perception.dbscan.eps"}));
  ASSERT_EQ(p.jobs.size(), 8u);
  EXPECT_EQ(p.jobs[0].name, "seed-1__method-paper__perception.dbscan.eps-0.3");
  EXPECT_EQ(p.jobs[1].name, "seed-1__method-paper__perception.dbscan.eps-0.4");
  EXPECT_EQ(p.jobs[2].name, "seed-1__method-baseline-nn__perception.dbscan.eps-0.3");
  EXPECT_EQ(p.jobs[7].name, "seed-2__method-baseline-nn__perception.dbscan.eps-0.4");
  const Settings& s = p.jobs[3].settings;
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0], (std::pair<std::string, std::string>{"scenario", "table2_cuboid"}));
  EXPECT_EQ(s[1].first, "scenario_digest");
  EXPECT_EQ(s[1].second.size(), 16u);
  EXPECT_EQ(s[2], (std::pair<std::string, std::string>{"duration", "2"}));
  EXPECT_EQ(s[3], (std::pair<std::string, std::string>{"seed", "1"}));
  EXPECT_EQ(s[4], (std::pair<std::string, std::string>{"method", "baseline-nn"}));
  EXPECT_EQ(s[5], (std::pair<std::string, std::string>{"perception.dbscan.eps", "0.4"}));
  EXPECT_TRUE(std::filesystem::path(p.scenario_file).is_absolute());
  // The job runs exactly what its settings say.
  const JobScenario js = job_scenario(p.scenario_file, p.jobs[3]);
  EXPECT_EQ(js.method, "baseline-nn");
  EXPECT_EQ(js.scenario.sim.seed, 1u);
  EXPECT_DOUBLE_EQ(js.scenario.sim.duration, 2.0);
  EXPECT_DOUBLE_EQ(js.scenario.perception.dbscan.eps, 0.4);
}

TEST(AppSweepPlan, WithoutSeedsTheScenarioSeedIsTheOnlyOne) {
  const SweepPlan p = plan_sweep(spec_of({}, {}));
  ASSERT_EQ(p.jobs.size(), 1u);
  EXPECT_EQ(p.jobs[0].name.rfind("seed-", 0), 0u);
}

TEST(AppSweepPlan, AKeyGivenTwiceIsOneAxisWithAllItsValues) {
  // --set K=a --set K=b used to make one job named K-a__K-b that ran only b.
  const SweepPlan p = plan_sweep(spec_of({{"drone.speed", {"1"}}, {"drone.speed", {"2"}}}, {1}));
  EXPECT_EQ(names(p), (std::vector<std::string>{"seed-1__method-paper__drone.speed-1",
                                                "seed-1__method-paper__drone.speed-2"}));
  EXPECT_EQ(p.axes.size(), 3u);
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"drone.speed", {"1"}}, {"drone.speed", {"1"}}}));
            }).find("value '1' given twice"),
            std::string::npos);
}

TEST(AppSweepPlan, SeedsMethodsAndDurationHaveOneWayEach) {
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"seed", {"3", "4"}}}));
            }).find("--seeds"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"method", {"paper"}}}));
            }).find("--methods"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"duration", {"3"}}}));
            }).find("give one of them"),
            std::string::npos);
  auto spec = spec_of({{"duration", {"1", "2"}}});
  spec.duration.clear();
  EXPECT_EQ(plan_sweep(spec).jobs.size(), 4u);  // duration as an axis is fine on its own
  spec.methods = {"paper", "paper"};
  EXPECT_NE(error_of([&] { plan_sweep(spec); }).find("given twice"), std::string::npos);
}

TEST(AppSweepPlan, BadValuesFailBeforeAnyJobWithTheirKey) {
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"drone.sped", {"1"}}}));
            }).find("drone.sped"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"drone.speed", {"1", "fast"}}}));
            }).find("drone.speed=fast"),
            std::string::npos);
  auto spec = spec_of({});
  spec.methods = {"paper", "nope"};
  EXPECT_NE(error_of([&] { plan_sweep(spec); }).find("--methods nope"), std::string::npos);
  EXPECT_NE(error_of([] {
              plan_sweep(spec_of({{"drone.speed", {"1\"2"}}}));
            }).find("drone.speed"),
            std::string::npos);
}

TEST(AppSweepPlan, HugeSweepsAreRefusedAtOnceWithTheirShape) {
  // 2,000,000 jobs: refused from the axis sizes, before any job is made.
  std::vector<std::string> values;
  for (int i = 0; i < 2000; ++i) values.push_back(std::to_string(0.1 + i * 1e-4));
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 0; s < 1000; ++s) seeds.push_back(s);
  const std::string e = error_of([&] {
    plan_sweep(spec_of({{"perception.dbscan.eps", values}}, seeds));
  });
  EXPECT_NE(e.find("1000 seeds x 1 methods x 2000 values of perception.dbscan.eps"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("more than 100000 jobs"), std::string::npos) << e;
}

TEST(AppSweepPlan, TheLimitIsInclusive) {
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 1; s <= 50000; ++s) seeds.push_back(s);
  const SweepPlan p = plan_sweep(spec_of({{"drone.speed", {"1", "2"}}}, seeds));
  EXPECT_EQ(p.jobs.size(), kMaxSweepJobs);
}

TEST(AppSweepPlan, JobNamesAreFileNamesAndLongOnesStayUnique) {
  EXPECT_EQ(sweep_job_name({{"seed", "3"}, {"sensor.preset", "a/b c"}}),
            "seed-3__sensor.preset-a_b_c");
  const std::string a = sweep_job_name({{"k", std::string(300, 'x') + "1"}});
  const std::string b = sweep_job_name({{"k", std::string(300, 'x') + "2"}});
  EXPECT_LE(a.size(), 200u);
  EXPECT_NE(a, b);
}

TEST(AppSweepPlan, AJobRefusesAScenarioThatChangedSinceThePlan) {
  dynobs::test::TempDir dir;
  const std::string copy = dir.file("s.yaml");
  std::string text = dynobs::test::read_text(kScenario);
  const std::string rel = "../scenes/";
  text.replace(text.find(rel), rel.size(), DYNOBS_SOURCE_DIR "/scenes/");
  dynobs::test::write_text(copy, text);
  auto spec = spec_of({});
  spec.scenario = copy;
  const SweepPlan p = plan_sweep(spec);
  std::ofstream(copy, std::ios::app) << "\n# edited\n";
  EXPECT_NE(error_of([&] { job_scenario(p.scenario_file, p.jobs[0]); }).find("changed since"),
            std::string::npos);
}
