// Bounds on what a user can make huge (issue 13, item 3): file sizes, list lengths, coordinates,
// physics steps and scan-pattern rows have documented limits and clear errors, checked before
// the work (or the memory) they would take.
#include <gtest/gtest.h>

#include <filesystem>

#include "dynobs/io/csv.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/params_file.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/scan_pattern_csv.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/io/tum.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::error_of;

namespace {

const std::string kScene = std::string(DYNOBS_SOURCE_DIR) + "/scenes/table2_world.xml";

std::string scenario_with(const std::string& actor_motion, const std::string& extra = "") {
  return "name: t\nscene: " + kScene + "\nduration: 3\ndrone:\n  path: [[0, 0], [5, 0]]\n" + extra +
         "actors:\n  - type: pedestrian\n    motion: " + actor_motion + "\n";
}

std::string load_error(const std::string& text) {
  const dynobs::test::TempDir dir("s");
  dynobs::test::write_text(dir.file("s.yaml"), text);
  return error_of([&] { dynobs::io::load_scenario(dir.file("s.yaml")); });
}

}  // namespace

TEST(IoBounds, FilesAboveTheirSizeLimitAreRefusedBeforeTheyAreRead) {
  const dynobs::test::TempDir dir;
  // Sparse files: the size is what counts, nothing is read.
  for (const char* name : {"gt.csv", "poses.txt", "p.yaml"}) {
    std::ofstream(dir.file(name)) << "x";
    fs::resize_file(dir.file(name), std::string(name) == "p.yaml" ? (std::uintmax_t{16} << 20) + 1
                                                                  : dynobs::io::kMaxTextBytes + 1);
  }
  std::string e = error_of([&] { dynobs::io::read_gt(dir.file("gt.csv")); });
  EXPECT_NE(e.find("gt.csv: file of 2147483649 bytes is larger than the limit"), std::string::npos)
      << e;
  e = error_of([&] { dynobs::io::read_tum(dir.file("poses.txt")); });
  EXPECT_NE(e.find("larger than the limit"), std::string::npos) << e;
  dynobs::PipelineConfig c;
  e = error_of([&] { dynobs::io::apply_params_file(c, dir.file("p.yaml")); });
  EXPECT_NE(e.find("larger than the limit for a configuration file"), std::string::npos) << e;
}

TEST(IoBounds, ScenarioCoordinatesAndListsAreBounded) {
  EXPECT_EQ(load_error(scenario_with("{type: waypoints, points: [[0, 0], [1, 0]]}")), "");
  std::string e = load_error(scenario_with("{type: waypoints, points: [[0, 0], [1e300, 0]]}"));
  EXPECT_NE(e.find("actors[0].motion.points: expected values within ±1e+05, got 1e+300"),
            std::string::npos)
      << e;
  e = load_error(scenario_with("{type: static, start: [0, 2e5]}"));
  EXPECT_NE(e.find("motion.start"), std::string::npos) << e;
  e = load_error(scenario_with("{type: static, yaw_deg: 1e9}"));
  EXPECT_NE(e.find("motion.yaw_deg"), std::string::npos) << e;
  e = load_error(scenario_with("{type: static}", "  mount: {xyz: [0, 0, 1e6]}\n"));
  EXPECT_NE(e.find("drone.mount.xyz"), std::string::npos) << e;
  std::string pauses = "[";
  for (int i = 0; i < 100001; ++i) pauses += (i ? ",[" : "[") + std::to_string(i) + ",1]";
  e = load_error(scenario_with("{type: static, pauses: " + pauses + "]}"));
  EXPECT_NE(e.find("motion.pauses: expected at most 100000 entries"), std::string::npos) << e;
}

TEST(IoBounds, PhysicsStepsAreBounded) {
  const dynobs::test::TempDir dir;
  dynobs::test::write_text(dir.file("s.yaml"), scenario_with("{type: static}"));
  dynobs::io::Scenario s = dynobs::io::load_scenario(dir.file("s.yaml"));
  dynobs::io::set_scenario_value(s, "duration", "36000");
  const std::string e = error_of([&] { dynobs::io::set_scenario_value(s, "timestep", "0.0001"); });
  EXPECT_NE(e.find("more than 20000000 physics steps"), std::string::npos) << e;
  EXPECT_EQ(s.sim.timestep, 0.005);  // refused: unchanged
}

TEST(IoBounds, AScanPatternFileIsBounded) {
  const dynobs::test::TempDir dir;
  const auto pattern = dynobs::sim::ScanPattern::rosette(dynobs::sim::lidar_preset("avia"));
  const std::string e = error_of([&] {
    dynobs::io::write_scan_pattern_csv(dir.file("p.csv"), pattern,
                                       dynobs::io::kMaxScanPatternRows + 1);
  });
  EXPECT_NE(e.find("more than a scan-pattern file may hold"), std::string::npos) << e;
  EXPECT_TRUE(dir.entries().empty());  // no file, no temporary
}

TEST(IoBounds, AFrameClaimingTooManyPointsIsRefusedBeforeItIsRead) {
  const dynobs::test::TempDir dir;
  {
    dynobs::io::RecordingWriter w(dir.str());
    dynobs::Scan scan;
    scan.points.emplace_back(1, 2, 3);
    scan.time.push_back(0.01f);
    w.write_frame(scan);
    w.write_poses({dynobs::Pose{}});
  }
  dynobs::test::write_text(dir.file("frames.csv"), "frame,stamp,points\n0,0,20000000\n");
  const dynobs::io::RecordingReader r(dir.str());
  const std::string e = error_of([&] { r.frame(0); });
  EXPECT_NE(e.find("more than a frame may hold (10000000)"), std::string::npos) << e;
}
