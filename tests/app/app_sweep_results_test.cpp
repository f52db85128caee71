// The result files of a sweep and their merge: a result counts only for exactly its job's
// settings and with its metrics; sweep.csv is in plan order whatever order the files came in.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "dynobs/app/sweep_results.hpp"
#include "dynobs/app/sweep_summary.hpp"
#include "temp_dir.hpp"

using namespace dynobs::app;
using dynobs::eval::Json;

namespace {

/// Two seeds x two values of k, without a scenario: the merge needs only names and settings.
SweepPlan small_plan() {
  SweepPlan p;
  p.scenario_file = "/nowhere/s.yaml";
  p.axes = {"seed", "method", "k"};
  for (const char* seed : {"1", "2"})
    for (const char* k : {"0.3", "0.4"}) {
      const Settings swept = {{"seed", seed}, {"method", "paper"}, {"k", k}};
      SweepJob job{sweep_job_name(swept), {{"scenario", "s"}, {"scenario_digest", "00"}}};
      job.settings.insert(job.settings.end(), swept.begin(), swept.end());
      p.jobs.push_back(job);
    }
  return p;
}

/// A result file of `job` with MOTA `mota` (null if NaN) and a few counts.
void write_result(const SweepDir& dir, const SweepJob& job, double mota) {
  Json j = Json::object();
  j["job"] = job.name;
  Json s = Json::object();
  for (const auto& [k, v] : job.settings) s[k] = v;
  j["settings"] = s;
  Json m = Json::object();
  m["mota"] = std::isnan(mota) ? Json(nullptr) : Json(mota);
  m["num_gt"] = 10;
  j["metrics"] = m;
  dynobs::eval::write_json(dir.result(job), j);
}

}  // namespace

TEST(AppSweepResults, MergeIsInPlanOrderWhateverTheOrderOfCompletion) {
  dynobs::test::TempDir tmp;
  const SweepDir dir{tmp.str()};
  std::filesystem::create_directories(dir.jobs());
  const SweepPlan p = small_plan();
  const double mota[4] = {0.5, 0.25, 0.75, std::nan("")};
  for (std::size_t i = 4; i-- > 0;) write_result(dir, p.jobs[i], mota[i]);  // last job first
  const auto results = read_results(dir, p, 2);
  for (const auto& r : results) EXPECT_EQ(r.state, ResultState::Complete) << r.problem;
  const std::string csv = sweep_csv(p, results);
  const std::string header =
      "job,seed,method,k,mota,motp,miss_rate,fp_rate,mismatch_rate,num_gt,num_matches,"
      "num_misses,num_fp,num_switches,position_error_mean,velocity_error_mean\n";
  EXPECT_EQ(csv, header +
                     "seed-1__method-paper__k-0.3,1,paper,0.3,0.500000,,,,,10,,,,,,\n"
                     "seed-1__method-paper__k-0.4,1,paper,0.4,0.250000,,,,,10,,,,,,\n"
                     "seed-2__method-paper__k-0.3,2,paper,0.3,0.750000,,,,,10,,,,,,\n"
                     "seed-2__method-paper__k-0.4,2,paper,0.4,null,,,,,10,,,,,,\n");
  // The same files read again give the same bytes.
  EXPECT_EQ(sweep_csv(p, read_results(dir, p, 1)), csv);
}

TEST(AppSweepResults, OnlyACompleteResultOfTheSameSettingsCounts) {
  dynobs::test::TempDir tmp;
  const SweepDir dir{tmp.str()};
  std::filesystem::create_directories(dir.jobs());
  const SweepPlan p = small_plan();
  EXPECT_EQ(read_job_result(dir.result(p.jobs[0]), p.jobs[0]).state, ResultState::Missing);

  write_result(dir, p.jobs[0], 0.5);
  const std::string text = dynobs::test::read_text(dir.result(p.jobs[0]));
  dynobs::test::write_text(dir.result(p.jobs[0]), text.substr(0, text.size() / 2));  // cut short
  EXPECT_EQ(read_job_result(dir.result(p.jobs[0]), p.jobs[0]).state, ResultState::Unreadable);

  SweepJob other = p.jobs[1];
  other.settings.emplace_back("duration", "5");  // e.g. a sweep rerun with --duration
  write_result(dir, other, 0.5);
  const JobResult r = read_job_result(dir.result(p.jobs[1]), p.jobs[1]);
  EXPECT_EQ(r.state, ResultState::OtherSettings);
  EXPECT_EQ(r.problem, "made with other settings");

  SweepJob reordered = p.jobs[2];
  std::swap(reordered.settings[0], reordered.settings[1]);
  write_result(dir, reordered, 0.5);
  EXPECT_EQ(read_job_result(dir.result(p.jobs[2]), p.jobs[2]).state, ResultState::OtherSettings);

  Json j = Json::object();
  Json s = Json::object();
  for (const auto& [k, v] : p.jobs[3].settings) s[k] = v;
  j["settings"] = s;
  dynobs::eval::write_json(dir.result(p.jobs[3]), j);  // no metrics
  EXPECT_EQ(read_job_result(dir.result(p.jobs[3]), p.jobs[3]).state, ResultState::Unreadable);
}

TEST(AppSweepSummary, StudentTQuantilesAndIntervals) {
  EXPECT_NEAR(student_t975(1), 12.706205, 1e-6);
  EXPECT_NEAR(student_t975(4), 2.776445, 1e-6);
  EXPECT_NEAR(student_t975(40), 2.021075, 1e-5);
  EXPECT_NEAR(student_t975(120), 1.979930, 1e-5);
  EXPECT_TRUE(std::isnan(student_t975(0)));

  const MeanInterval s = mean_interval({1, 2, 3, std::nan("")});  // NaN: left out
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.std, 1);
  EXPECT_NEAR(s.high - s.mean, 4.302653 / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(s.mean - s.low, 4.302653 / std::sqrt(3.0), 1e-6);
  const MeanInterval one = mean_interval({0.5});
  EXPECT_DOUBLE_EQ(one.mean, 0.5);
  EXPECT_TRUE(std::isnan(one.std) && std::isnan(one.low) && std::isnan(one.high));
  EXPECT_TRUE(std::isnan(mean_interval({}).mean));
}

TEST(AppSweepSummary, OneRowPerSettingOverTheSeeds) {
  dynobs::test::TempDir tmp;
  const SweepDir dir{tmp.str()};
  std::filesystem::create_directories(dir.jobs());
  const SweepPlan p = small_plan();
  const double mota[4] = {0.5, 0.25, 0.8, std::nan("")};
  for (std::size_t i = 0; i < 4; ++i) write_result(dir, p.jobs[i], mota[i]);
  const std::string csv = summary_csv(p, read_results(dir, p));
  std::vector<std::string> lines;
  std::istringstream in(csv);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(
      lines[0].rfind("method,k,seeds,mota_mean,mota_std,mota_ci95_low,mota_ci95_high,mota_n,", 0),
      0u);
  // k=0.3 over seeds 1 and 2: MOTA 0.5 and 0.8, mean 0.65, std 0.212132, t(1) 12.706205.
  EXPECT_EQ(lines[1].rfind("paper,0.3,2,0.650000,0.212132,-1.255931,2.555931,2,", 0), 0u)
      << lines[1];
  // k=0.4: seed 2 undefined, one value: no spread, no interval.
  EXPECT_EQ(lines[2].rfind("paper,0.4,2,0.250000,null,null,null,1,", 0), 0u) << lines[2];
  EXPECT_NE(summary_text(p, read_results(dir, p)).find("k=0.3: MOTA 65.0 ± 21.2 %"),
            std::string::npos);
}
