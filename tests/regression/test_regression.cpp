// Scenario regressions: thresholds checked in beside each scenario, set just below what the code
// reaches, so that a change that loses objects or invents them fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynobs/app/run.hpp"
#include "dynobs/io/scenario.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> scenario_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(std::string(DYNOBS_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

class Regression : public ::testing::TestWithParam<std::string> {};

}  // namespace

/// Runs `method` on the scenario at the regression's seed and duration and checks `limits`.
void check(dynobs::io::Scenario s, const std::string& method,
           const dynobs::io::RegressionThresholds& r) {
  dynobs::app::RunOptions o;
  o.progress = false;
  o.method = method;
  const auto res = dynobs::app::run_scenario(s, o);
  const auto& mot = res.report.mot;
  const auto& e = res.report.motion.overall;
  ::testing::Test::RecordProperty(method + "_mota", std::to_string(mot.mota));
  std::printf(
      "%s [%s]: MOTA %.4f miss %.4f fp %.4f mm %.4f, pos err %.3f m, vel err %.3f m/s, dynamic "
      "reports %ld\n",
      s.name().c_str(), method.c_str(), mot.mota, mot.miss_rate, mot.fp_rate, mot.mismatch_rate,
      e.position.mean, e.velocity.mean, res.dynamic_track_frames);
  if (r.mota_min) {
    EXPECT_GE(mot.mota, *r.mota_min) << method;
  }
  if (r.miss_rate_max) {
    EXPECT_LE(mot.miss_rate, *r.miss_rate_max) << method;
  }
  if (r.fp_rate_max) {
    EXPECT_LE(mot.fp_rate, *r.fp_rate_max) << method;
  }
  if (r.position_error_max) {
    EXPECT_LE(e.position.mean, *r.position_error_max) << method;
  }
  if (r.velocity_error_max) {
    EXPECT_LE(e.velocity.mean, *r.velocity_error_max) << method;
  }
  if (r.dynamic_reports_max) {
    EXPECT_LE(res.dynamic_track_frames, *r.dynamic_reports_max) << method;
  }
  if (r.min_matches) {
    EXPECT_GE(mot.num_matches, *r.min_matches) << method;
  }
}

TEST_P(Regression, StaysAboveItsThresholds) {
  dynobs::io::Scenario s = dynobs::io::load_scenario(GetParam());
  const auto& r = s.regression;
  if (r.empty()) GTEST_SKIP() << GetParam() << " has no regression: block";
  s.sim.duration = r.duration.value_or(s.sim.duration);
  s.sim.seed = r.seed.value_or(s.sim.seed);
  if (!r.RegressionThresholds::empty()) check(s, "paper", r);
  if (r.dynobs) check(s, "dynobs", *r.dynobs);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Regression, ::testing::ValuesIn(scenario_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = fs::path(info.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(SharedSimulation, EveryMethodGetsWhatItsOwnRunGives) {
  // dynobs table2/table3 simulate a seed once and give its frames to every method: each method's
  // result must be the one of a run of its own (perception keeps no state across methods).
  dynobs::io::Scenario s =
      dynobs::io::load_scenario(std::string(DYNOBS_SOURCE_DIR) + "/scenarios/table2_cuboid.yaml");
  s.sim.duration = 2.0;
  s.sim.seed = 3;
  dynobs::app::RunOptions o;
  o.progress = false;
  o.threads = 1;
  const std::vector<std::string> methods = {"paper", "baseline-nn", "dynobs"};
  const auto shared = dynobs::app::run_scenario_methods(s, o, methods);
  ASSERT_EQ(shared.size(), methods.size());
  for (std::size_t i = 0; i < methods.size(); ++i) {
    SCOPED_TRACE(methods[i]);
    o.method = methods[i];
    const auto alone = dynobs::app::run_scenario(s, o);
    EXPECT_EQ(shared[i].method, methods[i]);
    EXPECT_EQ(dynobs::app::run_json(shared[i]).dump(), dynobs::app::run_json(alone).dump());
  }
  // The methods differ, so the comparison above could tell them apart.
  EXPECT_NE(dynobs::app::run_json(shared[0]).dump(), dynobs::app::run_json(shared[1]).dump());
  o.method.clear();
  o.json = "x.json";
  EXPECT_THROW(dynobs::app::run_scenario_methods(s, o, methods), std::invalid_argument);
}
