// Scenario regressions: thresholds checked in beside each scenario, set just below what the code
// reaches, so that a change that loses objects or invents them fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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
