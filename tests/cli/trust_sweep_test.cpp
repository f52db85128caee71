// Sweeps have bounds and never count a damaged result (issue 13, item 3): a job count above the
// limit is refused before the combinations are built, a key is swept once, and an unreadable job
// file is run again instead of merging as an empty row.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::dynobs_cli;
using dynobs::test::read_text;

namespace {

std::string values(int n) {
  std::string v;
  for (int i = 1; i <= n; ++i) v += (i > 1 ? "," : "") + std::to_string(i);
  return v;
}

}  // namespace

TEST(TrustSweep, TooManyJobsOrAKeySweptTwiceIsRefusedBeforeAnyJobRuns) {
  const dynobs::test::TempDir dir;
  const std::string out = " --quiet --duration 0.2 --out " + dir.file("s");
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : std::vector<Case>{
           {"--seeds 0..9999999", "--seeds: more than 10000 seeds"},
           {"--set perception.dbscan.eps=" + values(101) +
                " --set perception.dbscan.min_pts=" + values(101),
            "more than 10000 jobs (the limit of one sweep)"},
           {"--seeds 1..2 --set seed=1,2", "--set seed: swept by --seeds; use that"},
           {"--set method=paper", "--set method: swept by --methods"},
           {"--set drone.speed=1 --set drone.speed=2", "--set drone.speed: swept twice"},
       }) {
    SCOPED_TRACE(c.args);
    const auto r = dynobs_cli("sweep table2_cuboid " + c.args + out);
    EXPECT_NE(r.code, 0) << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir.file("s")));
  }
}

TEST(TrustSweep, ADamagedJobFileIsRunAgainNotMergedAsAnEmptyRow) {
  const dynobs::test::TempDir dir;
  const std::string cmd =
      "sweep table2_cuboid --duration 0.5 --seeds 1..1 --quiet --out " + dir.file("s");
  auto r = dynobs_cli(cmd);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string csv = read_text(dir.file("s/sweep.csv"));
  const std::string job = dir.file("s/jobs/seed-1__method-paper.json");
  ASSERT_TRUE(fs::exists(job));
  dynobs::test::write_text(job, "{\"metrics\": ");  // cut short, as by a full disk
  r = dynobs_cli(cmd);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("unreadable or without metrics; running the job again"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 jobs, 0 already complete"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(dir.file("s/sweep.csv")), csv);
}
