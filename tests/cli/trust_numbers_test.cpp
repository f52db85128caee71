// Numbers on the command line (issue 13, item 2): the whole text, in range, before it is narrowed
// — never a seed 1.5 run as seed 1, an fps that wraps to 1, or a duration 0 that means "default".
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "cli_run.hpp"

using dynobs::test::dynobs_cli;

TEST(TrustNumbers, BadNumbersOnTheCommandLineAreRefusedNamingTheFlag) {
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : std::vector<Case>{
           {"run table2_cuboid --seed 1.5", "--seed 1.5: expected an integer"},
           {"run table2_cuboid --seed -1", "--seed -1: expected an integer"},
           {"run table2_cuboid --seed 1e99", "--seed 1e99"},
           {"run table2_cuboid --duration 0", "--duration 0: expected a number in [0.1, 36000]"},
           {"run table2_cuboid --duration -1", "--duration -1"},
           {"run table2_cuboid --duration 2x", "--duration 2x"},
           {"run table2_cuboid --duration nan", "--duration nan"},
           {"sim table2_cuboid --duration 36001 --out /tmp/never", "--duration 36001"},
           {"table2 --duration 0 --quiet --out /tmp/never", "--duration 0"},
           {"table3 --duration -1 --quiet --out /tmp/never", "--duration -1"},
           {"render table2_cuboid --fps 4294967297 --out /tmp/never.mp4", "--fps"},
           {"table2 --seeds 4294967297 --out /tmp/never", "--seeds"},
           {"table2 --first-seed 1.5 --out /tmp/never", "--first-seed"},
           {"run table2_cuboid --threads 2.5", "--threads"},
           {"run table2_cuboid --set drone.speed=1,5", "drone.speed=1,5"},
           {"run table2_cuboid --set perception.dbscan.min_pts=4294967300", "dbscan.min_pts"},
           {"score --gt a.csv --tracks b.csv --max-dist 0x1", "--max-dist"},
           {"score --gt a.csv --tracks b.csv --min-visible-points 1.5", "--min-visible-points"},
       }) {
    SCOPED_TRACE(c.args);
    const auto r = dynobs_cli(c.args);
    EXPECT_NE(r.code, 0) << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << r.out;
  }
}

TEST(TrustNumbers, ASecondPositionalArgumentIsAnError) {
  for (const char* args : {"run table2_cuboid table2_pedestrians --duration 0.2 --quiet",
                           "perceive a b --out /tmp/never.csv"}) {
    SCOPED_TRACE(args);
    const auto r = dynobs_cli(args);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("not expected"), std::string::npos) << r.out;
  }
}

TEST(TrustNumbers, AHugeScanPatternIsRefusedBeforeAnythingIsWritten) {
  // 100000 frames of 24000 samples: this wrote until the disk was full.
  const std::string out = "/tmp/dynobs_trust_pattern_" + std::to_string(::getpid()) + ".csv";
  for (const char* args : {"--frames 100000", "--frames 2 --set points_per_frame=10000000"}) {
    SCOPED_TRACE(args);
    const auto r = dynobs_cli(std::string("scan-pattern --preset avia --out ") + out + " " + args);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("rows a scan-pattern file may hold"), std::string::npos) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}
