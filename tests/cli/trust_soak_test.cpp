// Long runs (issue 13, item 9): `dynobs run` past 1200 s — the command itself, which forgets the
// sensor poses and the matched pairs as it goes — reaches its last frame. A coarse step and a
// sparse LiDAR keep it to seconds; bench_soak measures the memory of a full-density run.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "temp_dir.hpp"

using dynobs::test::dynobs_cli;
using dynobs::test::read_text;

TEST(TrustSoak, RunGoesPast1200sToItsLastFrame) {
  const dynobs::test::TempDir dir;
  const std::string json = dir.file("run.json");
  const auto r = dynobs_cli(
      "run table2_pedestrians --duration 1210 --set timestep=0.01 "
      "--set sensor.points_per_frame=100 --quiet --json " +
      json);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(read_text(json));
  EXPECT_EQ(j.at("frames"), 12100);
  EXPECT_EQ(j.at("sim_time").get<double>(), 1210.0);
  EXPECT_EQ(j.at("metrics").at("num_frames"), 12100);
}
