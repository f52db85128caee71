// Quaternions read from text are unit whatever their scale: components near the double range
// (1e200) once squared to an infinite norm and were "normalised" to a zero quaternion, which the
// readers then passed on as a pose or a box orientation.
#include <gtest/gtest.h>

#include <string>

#include "dynobs/io/gt.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/io/tum.hpp"

namespace {

TEST(IoQuaternion, TumHugeComponentsAreNormalisedNotZeroed) {
  const auto poses = dynobs::io::parse_tum("0 1 2 3 0 0 1e200 1e200\n1 0 0 0 0 0 0 1e300\n", "p");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_NEAR(poses[0].q.norm(), 1.0, 1e-12);
  EXPECT_NEAR(poses[0].q.z(), 0.70710678118654752, 1e-12);
  EXPECT_NEAR(poses[0].q.w(), 0.70710678118654752, 1e-12);
  EXPECT_EQ(poses[1].q.w(), 1.0);
}

TEST(IoQuaternion, TumUnitQuaternionsStayBitForBit) {
  const auto poses = dynobs::io::parse_tum("0 0 0 0 0.6 0 0 0.8\n", "p");
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].q.x(), 0.6);
  EXPECT_EQ(poses[0].q.w(), 0.8);
}

TEST(IoQuaternion, GtHugeComponentsAreNormalisedNotZeroed) {
  const auto rows =
      dynobs::io::parse_gt("frame,id,moving,x,y,z,qw,qx,qy,qz\n0,1,1,0,0,0,1e300,0,0,1e300\n", "g");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].object.q.norm(), 1.0, 1e-12);
  EXPECT_NEAR(rows[0].object.q.w(), 0.70710678118654752, 1e-12);
}

TEST(IoQuaternion, TracksHugeComponentsGiveTheirRotation) {
  // (qw,qx,qy,qz) = (0,0,0,-1e308): half a turn about z. A zero quaternion gave the identity.
  const auto rows =
      dynobs::io::parse_tracks("frame,id,x,y,z,qw,qx,qy,qz\n0,1,0,0,0,0,0,0,-1e308\n", "t");
  ASSERT_EQ(rows.size(), 1u);
  const Eigen::Matrix3d expected = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  EXPECT_TRUE(rows[0].track.box.axes.isApprox(expected, 1e-12)) << rows[0].track.box.axes;
}

}  // namespace
