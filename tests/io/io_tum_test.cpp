#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/io/tum.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "temp_dir.hpp"

using dynobs::Pose;
using dynobs::test::error_of;
using dynobs::test::TempDir;
using dynobs::test::write_text;

TEST(IoTum, RoundTripsPosesExactly) {
  TempDir d;
  std::vector<Pose> poses;
  for (int i = 0; i < 50; ++i) {
    Pose p;
    p.t = 1.0e3 + i * 0.001;  // 1 ms physics steps at t ~ 1000 s
    p.p = Eigen::Vector3d(std::sin(i * 0.1), i * 0.01, -1.5);
    p.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    poses.push_back(p);
  }
  dynobs::io::write_tum(d.file("poses.txt"), poses);
  const std::vector<Pose> back = dynobs::io::read_tum(d.file("poses.txt"));
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].t, poses[i].t);  // time: the fewest decimals that read back exactly
    EXPECT_EQ(back[i].p, poses[i].p);  // pose: 17 significant digits, exact
    EXPECT_EQ(back[i].q.coeffs(), poses[i].q.coeffs());
  }
  // Deterministic bytes, TUM order: timestamp tx ty tz qx qy qz qw.
  dynobs::io::write_tum(d.file("again.txt"), back);
  EXPECT_EQ(dynobs::util::read_file(d.file("poses.txt")),
            dynobs::util::read_file(d.file("again.txt")));
  Pose one;
  one.t = 0.5;
  one.p = Eigen::Vector3d(1, 2, 3);
  one.q = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);  // (w, x, y, z)
  EXPECT_EQ(dynobs::io::format_tum({one}),
            "# timestamp tx ty tz qx qy qz qw\n"
            "0.5 1 2 3 0.5 -0.5 0.5 0.5\n");
  // Step 35 of 5 ms: 9 decimals ("0.175000000") would read back 1 ulp from it.
  one.t = 35 * 0.005;
  EXPECT_EQ(dynobs::io::format_tum({one}),
            "# timestamp tx ty tz qx qy qz qw\n"
            "0.17500000000000002 1 2 3 0.5 -0.5 0.5 0.5\n");
  // Files written with 9 decimals (before the times were exact) still read.
  write_text(d.file("old.txt"), "0.500000000 1 2 3 0.5 -0.5 0.5 0.5\n");
  const std::vector<Pose> old = dynobs::io::read_tum(d.file("old.txt"));
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].t, 0.5);
}

TEST(IoTum, CommentsBlankLinesAndUnnormalisedQuaternions) {
  const auto poses =
      dynobs::io::parse_tum("# header\n\n1 0 0 0 0 0 0 2\n  2\t1 1 1 0 0 2 0 \r\n", "p.txt");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[0].q.w(), 1.0);
  EXPECT_DOUBLE_EQ(poses[1].q.z(), 1.0);
  EXPECT_EQ(poses[1].p, Eigen::Vector3d(1, 1, 1));
}

TEST(IoTum, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of([] { dynobs::io::parse_tum("1 0 0 0 0 0 0 1\n2 0 0\n", "poses.txt"); }),
            "poses.txt:2: expected 8 fields (timestamp tx ty tz qx qy qz qw), got 3");
  EXPECT_EQ(error_of([] { dynobs::io::parse_tum("1 0 0 0 0 abc 0 1\n", "poses.txt"); }),
            "poses.txt:1: field 'qy': expected a number, got 'abc'");
  EXPECT_NE(error_of([] {
              dynobs::io::parse_tum("1 0 0 0 0 0 0 0\n", "poses.txt");
            }).find("poses.txt:1: field 'qw': quaternion (qx qy qz qw) has zero norm"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              dynobs::io::parse_tum("2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", "p.txt");
            }).find("p.txt:2: field 'timestamp'"),
            std::string::npos);
  TempDir d;
  EXPECT_NE(error_of([&] { dynobs::io::read_tum(d.file("none.txt")); }).find("none.txt"),
            std::string::npos);
}
