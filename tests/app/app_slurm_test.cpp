// What a sweep hands to Slurm: array lists, the batch script, the sbatch command line, the
// manifest every task reads, and running programs without a shell.
#include <gtest/gtest.h>

#include "dynobs/app/process.hpp"
#include "dynobs/app/slurm.hpp"
#include "dynobs/app/sweep_manifest.hpp"
#include "temp_dir.hpp"

using namespace dynobs::app;
using dynobs::test::error_of;
using Tasks = std::vector<std::size_t>;

TEST(AppSlurm, ArrayListsMergeRangesAndReadBack) {
  EXPECT_EQ(array_spec({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(array_spec({3}), "3");
  EXPECT_EQ(parse_array_spec("0-2,5,7-8"), Tasks({0, 1, 2, 5, 7, 8}));
  EXPECT_EQ(parse_array_spec("[4-6]"), Tasks({4, 5, 6}));
  EXPECT_EQ(parse_array_spec("0-3%2"), Tasks({0, 1, 2, 3}));  // a throttle selects nothing
  for (const char* bad : {"", "a", "3-1", "1-", "1,,2"}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(error_of([&] { parse_array_spec(bad); }).find("expected N or N-M"),
              std::string::npos);
  }
}

TEST(AppSlurm, TheScriptRunsOneTaskOfTheSweepAndTheCommandPassesArgsThrough) {
  const std::string s =
      sbatch_script("/opt/dyn obs/dynobs", "/data/sw", "/data/sw/logs", "dynobs-sw");
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --output=/data/sw/logs/task-%a.out\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --job-name=dynobs-sw\n"), std::string::npos);
  EXPECT_NE(s.find("exec '/opt/dyn obs/dynobs' sweep-task '/data/sw' \"${SLURM_ARRAY_TASK_ID"),
            std::string::npos);
  EXPECT_EQ(sbatch_command("/d/sweep.sbatch", {0, 1, 4}, {"--partition=short", "--mem=2G"}),
            (std::vector<std::string>{"sbatch", "--parsable", "--array=0-1,4", "--partition=short",
                                      "--mem=2G", "/d/sweep.sbatch"}));
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
}

TEST(AppSlurm, ManifestRoundTripsAndCutsJobsIntoTasks) {
  SweepManifest m;
  m.plan.scenario_file = "/s.yaml";
  m.plan.axes = {"seed", "method"};
  for (int i = 0; i < 7; ++i)
    m.plan.jobs.push_back(SweepJob{"j" + std::to_string(i), {{"seed", std::to_string(i)}}});
  m.backend = SweepBackend::Slurm;
  m.jobs_per_task = 3;
  m.slurm_args = {"--time=5"};
  m.dynobs = "/bin/dynobs";
  EXPECT_EQ(m.tasks(), 3u);
  EXPECT_EQ(m.task_jobs(0), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(m.task_jobs(2), (std::pair<std::size_t, std::size_t>{6, 7}));
  const SweepManifest back = manifest_from_json(manifest_json(m), "m.json");
  EXPECT_EQ(dynobs::eval::json_text(manifest_json(back)),
            dynobs::eval::json_text(manifest_json(m)));
  EXPECT_EQ(back.plan.jobs[4].settings, m.plan.jobs[4].settings);

  dynobs::eval::Json j = manifest_json(m);
  j["jobs_per_task"] = 0;
  EXPECT_NE(error_of([&] { manifest_from_json(j, "m.json"); }).find("m.json: jobs_per_task"),
            std::string::npos);
  j = manifest_json(m);
  j.erase("jobs");
  EXPECT_NE(error_of([&] { manifest_from_json(j, "m.json"); }).find("m.json: not a sweep manifest"),
            std::string::npos);
}

TEST(AppProcess, RunsAProgramWithoutAShellAndCapturesIt) {
  const CommandResult r = run_command({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  // Arguments arrive as they are: no splitting, no expansion.
  EXPECT_EQ(run_command({"printf", "%s|", "a b", "$HOME", "*"}).out, "a b|$HOME|*|");
  EXPECT_EQ(run_command({"sh", "-c", "kill -9 $$"}).status, 128 + 9);
  const CommandResult missing = run_command({"dynobs-no-such-program"});
  EXPECT_FALSE(missing.started);
  EXPECT_NE(missing.err.find("dynobs-no-such-program"), std::string::npos);
}
