// Poses the pipeline would interpolate across blindly (issue 13): a long hole or an impossible
// jump in poses.txt is named in a note, and the recording is still perceived.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::dynobs_cli;
using dynobs::test::read_text;

TEST(TrustPoses, AHoleOrAJumpInThePosesIsNoted) {
  const dynobs::test::TempDir dir;
  const std::string rec = dir.file("rec");
  ASSERT_EQ(dynobs_cli("sim table2_cuboid --duration 1 --quiet --out " + rec).code, 0);
  auto perceive = [&] { return dynobs_cli("perceive " + rec + " --out " + dir.file("t.csv")); };
  auto r = perceive();
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("poses.txt: "), std::string::npos) << r.out;  // a clean recording: no note
  // Cut the poses of (0.3, 0.9) s and move those after 0.95 s by 1 km.
  std::istringstream in(read_text(rec + "/poses.txt"));
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
      continue;
    }
    std::istringstream f(line);
    double t = 0, x = 0;
    std::string rest;
    f >> t >> x;
    std::getline(f, rest);
    if (t > 0.3 && t < 0.9) continue;
    std::ostringstream row;
    row.precision(17);
    row << t << " " << (t > 0.95 ? x + 1000.0 : x) << rest;
    out += row.str() + "\n";
  }
  dynobs::test::write_text(rec + "/poses.txt", out);
  r = perceive();
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("poses.txt: 1 gap(s) longer than 0.5 s (first: 0.6"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("poses.txt: 1 jump(s) faster than 100 m/s (first: 1000.0"),
            std::string::npos)
      << r.out;
}
