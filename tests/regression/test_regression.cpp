// Scenario regressions: thresholds checked in beside each scenario, set just below what the code
// reaches, so that a change that loses objects or invents them fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dynobs/app/run.hpp"
#include "dynobs/sim/scenario.hpp"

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

double get(const std::map<std::string, double>& m, const std::string& k, double fallback) {
  auto it = m.find(k);
  return it == m.end() ? fallback : it->second;
}

}  // namespace

TEST_P(Regression, StaysAboveItsThresholds) {
  dynobs::sim::Scenario s = dynobs::sim::load_scenario(GetParam());
  const auto& r = s.regression;
  if (r.empty()) GTEST_SKIP() << GetParam() << " has no regression: block";
  s.duration = get(r, "duration", s.duration);
  s.seed = static_cast<std::uint64_t>(get(r, "seed", static_cast<double>(s.seed)));
  dynobs::app::RunOptions o;
  o.progress = false;
  o.method = "paper";
  const auto res = dynobs::app::run_scenario(s, o);
  const auto& mot = res.report.mot;
  const auto& e = res.report.motion.overall;
  RecordProperty("mota", std::to_string(mot.mota));
  std::printf(
      "%s: MOTA %.4f miss %.4f fp %.4f mm %.4f, pos err %.3f m, vel err %.3f m/s, dynamic reports "
      "%ld\n",
      s.name.c_str(), mot.mota, mot.miss_rate, mot.fp_rate, mot.mismatch_rate, e.position.mean,
      e.velocity.mean, res.dynamic_track_frames);
  if (r.count("mota_min")) {
    EXPECT_GE(mot.mota, r.at("mota_min"));
  }
  if (r.count("miss_rate_max")) {
    EXPECT_LE(mot.miss_rate, r.at("miss_rate_max"));
  }
  if (r.count("fp_rate_max")) {
    EXPECT_LE(mot.fp_rate, r.at("fp_rate_max"));
  }
  if (r.count("position_error_max")) {
    EXPECT_LE(e.position.mean, r.at("position_error_max"));
  }
  if (r.count("velocity_error_max")) {
    EXPECT_LE(e.velocity.mean, r.at("velocity_error_max"));
  }
  if (r.count("dynamic_reports_max")) {
    EXPECT_LE(static_cast<double>(res.dynamic_track_frames), r.at("dynamic_reports_max"));
  }
  if (r.count("min_matches")) {
    EXPECT_GE(static_cast<double>(mot.num_matches), r.at("min_matches"));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Regression, ::testing::ValuesIn(scenario_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = fs::path(info.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
