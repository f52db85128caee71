// gt.csv and tracks.csv: exact headers, round trips, column lookup by name, errors.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/io/gt.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "temp_dir.hpp"

using dynobs::io::GtRow;
using dynobs::io::TrackRow;
using dynobs::test::error_of;
using dynobs::test::TempDir;
using dynobs::test::write_text;

namespace {

std::vector<GtRow> some_gt() {
  std::vector<GtRow> rows;
  for (int f = 0; f < 3; ++f)
    for (int id = 1; id <= 2; ++id) {
      GtRow row;
      row.frame = f;
      row.time = 0.1 * f;
      dynobs::GtObject& g = row.object;
      g.id = id;
      g.cls = id == 1 ? "pedestrian" : "cuboid";
      g.moving = id == 1 || f > 0;
      g.visible_points = 100 * id + f;
      g.center = Eigen::Vector3d(f + 0.123456, -id, 0.9);
      g.velocity = Eigen::Vector3d(1.5, -0.25, 0);
      g.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * f, Eigen::Vector3d::UnitZ()));
      g.size = Eigen::Vector3d(0.5, 0.4, 1.75);
      rows.push_back(row);
    }
  return rows;
}

}  // namespace

TEST(IoGt, RoundTripWithExactHeader) {
  TempDir d;
  const auto rows = some_gt();
  dynobs::io::write_gt(d.file("gt.csv"), rows);
  const std::string text = dynobs::util::read_file(d.file("gt.csv"));
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "frame,time,id,class,moving,visible_points,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz");
  const auto back = dynobs::io::read_gt(d.file("gt.csv"));
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].frame, rows[i].frame);
    EXPECT_NEAR(back[i].time, rows[i].time, 1e-9);
    const dynobs::GtObject &b = back[i].object, &g = rows[i].object;
    EXPECT_EQ(b.id, g.id);
    EXPECT_EQ(b.cls, g.cls);
    EXPECT_EQ(b.moving, g.moving);
    EXPECT_EQ(b.visible_points, g.visible_points);
    EXPECT_LT((b.center - g.center).norm(), 1e-6);
    EXPECT_LT((b.velocity - g.velocity).norm(), 1e-6);
    EXPECT_LT(b.q.angularDistance(g.q), 1e-8);
    EXPECT_LT((b.size - g.size).norm(), 1e-6);
  }
  dynobs::io::write_gt(d.file("gt2.csv"), back);  // deterministic: same bytes again
  EXPECT_EQ(text, dynobs::util::read_file(d.file("gt2.csv")));
}

TEST(IoGt, ReadsColumnsByNameWithDefaults) {
  const auto rows = dynobs::io::parse_gt("z,id,moving,junk,x,frame,y\n3,7,1,q,1,4,2\n", "gt.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].frame, 4);
  const dynobs::GtObject& g = rows[0].object;
  EXPECT_EQ(g.id, 7);
  EXPECT_EQ(g.center, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(std::isnan(g.velocity.x()));                       // velocity not given
  EXPECT_EQ(g.visible_points, std::numeric_limits<int>::max());  // unknown: visible
}

TEST(IoGt, ErrorsNameFileLineAndColumn) {
  TempDir d;
  const std::string head = "frame,time,id,class,moving,visible_points,x,y,z,vx,vy,vz\n";
  write_text(d.file("gt.csv"), head + "0,0,1,p,1,5,0,0,0,0,0,0\n0,0,2,p,1,5,0,0,0,abc,0,0\n");
  EXPECT_EQ(error_of([&] { dynobs::io::read_gt(d.file("gt.csv")); }),
            d.file("gt.csv") + ":3: column 'vx': expected a number, got 'abc'");
  write_text(d.file("gt.csv"), head + "0,0,1,p,1,5,0,0,0,0,0,0\n0,0,1,p,1,5,0,0,0,0,0,0\n");
  EXPECT_EQ(error_of([&] { dynobs::io::read_gt(d.file("gt.csv")); }),
            d.file("gt.csv") + ":3: column 'id': duplicate id 1 in frame 0 (first on line 2)");
  write_text(d.file("gt.csv"), "frame,time,id,class,moving,x,y,z,vy,vz\n");
  EXPECT_EQ(error_of([&] { dynobs::io::read_gt(d.file("gt.csv")); }),
            d.file("gt.csv") + ": missing column 'vx'");
  write_text(d.file("gt.csv"), "frame,id,x,y,z\n");
  EXPECT_EQ(error_of([&] { dynobs::io::read_gt(d.file("gt.csv")); }),
            d.file("gt.csv") + ": missing column 'moving'");
  write_text(d.file("gt.csv"), head + "0,0,1,p,yes,5,0,0,0,0,0,0\n");
  EXPECT_EQ(error_of([&] { dynobs::io::read_gt(d.file("gt.csv")); }),
            d.file("gt.csv") + ":2: column 'moving': expected 0 or 1, got 'yes'");
  write_text(d.file("gt.csv"), head + "0,0,1,p,1,5,0,0\n");
  EXPECT_EQ(error_of([&] { dynobs::io::read_gt(d.file("gt.csv")); }),
            d.file("gt.csv") + ":2: expected 12 fields, got 8");
}

TEST(IoTracks, RoundTripQuaternionFromAxes) {
  TempDir d;
  std::vector<TrackRow> rows(3);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.2, -0.3, 1).normalized()).toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    rows[i].frame = 10 + i;
    rows[i].time = 1.0 + 0.1 * i;
    rows[i].track.id = 5;
    rows[i].track.label = i == 0 ? dynobs::ObjectLabel::Uncertain : dynobs::ObjectLabel::Dynamic;
    rows[i].track.box.center = Eigen::Vector3d(i, 2, 0.8);
    rows[i].track.box.axes = r;
    rows[i].track.box.size = Eigen::Vector3d(0.6, 0.5, 1.7);
    rows[i].track.velocity = Eigen::Vector3d(1.5, 0, 0);
  }
  rows[2].track.label = dynobs::ObjectLabel::Static;
  rows[2].track.box.axes.col(2) *= -1.0;  // a reflection (e.g. from PCA): same box
  dynobs::io::write_tracks(d.file("tracks.csv"), rows);
  const std::string text = dynobs::util::read_file(d.file("tracks.csv"));
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz");
  EXPECT_NE(text.find(",uncertain,"), std::string::npos);
  const auto back = dynobs::io::read_tracks(d.file("tracks.csv"));
  ASSERT_EQ(back.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].frame, rows[i].frame);
    EXPECT_EQ(back[i].track.label, rows[i].track.label);
    EXPECT_LT((back[i].track.box.center - rows[i].track.box.center).norm(), 1e-6);
    EXPECT_LT((back[i].track.velocity - rows[i].track.velocity).norm(), 1e-6);
    EXPECT_LT((back[i].track.box.axes - r).norm(), 1e-8) << i;  // proper rotation back
  }
  dynobs::io::write_tracks(d.file("t2.csv"), back);
  EXPECT_EQ(text, dynobs::util::read_file(d.file("t2.csv")));
}

TEST(IoTracks, OtherTrackersLayoutAndErrors) {
  // Only frame,id,x,y,z: label defaults to dynamic, velocity unknown (NaN); extra columns ignored.
  const auto rows = dynobs::io::parse_tracks("id,frame,score,x,y,z\n3,0,0.9,1,2,3\n", "t.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].track.label, dynobs::ObjectLabel::Dynamic);
  EXPECT_TRUE(std::isnan(rows[0].track.velocity.x()));
  EXPECT_EQ(error_of([] {
              dynobs::io::parse_tracks("frame,id,label,x,y,z\n0,1,moving,0,0,0\n", "t.csv");
            }),
            "t.csv:2: column 'label': expected dynamic, uncertain or static, got 'moving'");
  EXPECT_EQ(error_of([] {
              dynobs::io::parse_tracks("frame,id,x,y,z\n0,1,0,0,0\n1,1,0,0,0\n0,1,0,0,0\n",
                                       "t.csv");
            }),
            "t.csv:4: column 'id': duplicate id 1 in frame 0 (first on line 2)");
  EXPECT_EQ(error_of([] { dynobs::io::parse_tracks("frame,id,x,z\n", "t.csv"); }),
            "t.csv: missing column 'y'");
  EXPECT_EQ(error_of([] { dynobs::io::parse_tracks("frame,id,x,y,z\n-1,1,0,0,0\n", "t.csv"); }),
            "t.csv:2: column 'frame': expected a frame number >= 0, got '-1'");
}
