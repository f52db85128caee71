// ROS 1 bags in and out, through Debian's rosbag on bags the tests write themselves.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <pcl_conversions/pcl_conversions.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "dynobs/app/bag_exchange.hpp"
#include "dynobs/app/perceive.hpp"
#include "dynobs/app/record.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/app/score.hpp"
#include "dynobs/bag/bag_io.hpp"
#include "dynobs/io/pcl_cloud.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/util/file.hpp"
#include "livox_msg.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::TempDir;

namespace {

constexpr double kBase = 1700000000.0;  // a ROS clock (s)

/// A 3 s simulated recording of table2_pedestrians (seed 1), made once per test process.
const std::string& simulated() {
  static const TempDir dir("sim");
  static const std::string rec = [] {
    const std::string out = dir.file("rec");
    dynobs::app::RecordOptions o;
    o.out_dir = out;
    o.progress = false;
    dynobs::app::record_scenario(
        dynobs::app::load_scenario_with(DYNOBS_SOURCE_DIR "/scenarios/table2_pedestrians.yaml", "1",
                                        "3", {}),
        o);
    return out;
  }();
  return rec;
}

dynobs::eval::EvalReport perceive_and_score(const std::string& rec, const std::string& tracks,
                                            dynobs::app::PerceiveOptions o = {}) {
  o.recording = rec;
  o.tracks_csv = tracks;
  o.progress = false;
  o.notes = false;
  dynobs::app::perceive_recording(o);
  dynobs::app::ScoreOptions s;
  s.gt_csv = simulated() + "/gt.csv";
  s.tracks_csv = tracks;
  s.min_visible_points = 5;
  return dynobs::app::score_files(s);
}

ros::Time at(double s) {
  return ros::Time(s);
}

}  // namespace

TEST(DataBag, LivoxCustomMsgWithImuOdometryPerceivesLikeTheRecording) {
  // The simulated recording as a Livox AVIA driver and FAST-LIO would log it: CustomMsg frames
  // (timebase ns, offset_time ns, zero points in no-return slots, noise tagged by the sensor) on
  // an absolute clock, and nav_msgs/Odometry of the IMU at 10 Hz stamped at the end of each scan.
  TempDir d;
  const dynobs::io::RecordingReader rec(simulated());
  dynobs::Trajectory lidar;
  for (const auto& p : rec.poses()) lidar.push(p);
  dynobs::Pose extrinsic;  // T_imu_lidar: the LiDAR 4 cm ahead of and 3 cm above the IMU, pitched
  extrinsic.p = Eigen::Vector3d(0.04, 0.0, 0.03);
  extrinsic.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  const std::string bag_path = d.file("livox.bag");
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const dynobs::io::FrameInfo& f = rec.frames()[i];
      const dynobs::io::PcdCloud c =
          dynobs::io::read_pcd_cloud(dynobs::io::frame_path(simulated(), f.frame));
      livox_test::CustomMsg m;
      m.header.stamp = at(kBase + f.stamp);
      m.header.frame_id = "livox_frame";
      m.timebase = static_cast<std::uint64_t>(std::llround((kBase + f.stamp) * 1e9));
      const auto* t = c.find("t");
      const auto* line = c.find("line");
      for (std::size_t k = 0; k < c.points.size(); ++k) {
        livox_test::CustomPoint p;
        p.offset_time = static_cast<std::uint32_t>(std::llround(t->values[k] * 1e9));
        p.x = c.points[k].x();
        p.y = c.points[k].y();
        p.z = c.points[k].z();
        p.line = static_cast<std::uint8_t>(line->values[k]);
        p.reflectivity = 40;
        m.points.push_back(p);
        if (k % 10 == 0) {  // a no-return slot
          livox_test::CustomPoint zero = p;
          zero.x = zero.y = zero.z = 0;
          m.points.push_back(zero);
        }
        if (k % 50 == 0) {  // noise the sensor flags: a point in mid-air 1.5 m ahead
          livox_test::CustomPoint noise = p;
          noise.x = 1.5f;
          noise.y = 0.2f * static_cast<float>(k % 7);
          noise.z = 0.1f;
          noise.tag = 0x01;
          m.points.push_back(noise);
        }
      }
      m.point_num = static_cast<std::uint32_t>(m.points.size());
      bag.write("/livox/lidar", m.header.stamp, m);
    }
    for (int k = 1; k <= static_cast<int>(rec.size()); ++k) {
      const double t = 0.1 * k;
      if (t > lidar.end()) break;
      const dynobs::Pose l = lidar.at(t);
      const Eigen::Isometry3d imu = Eigen::Translation3d(l.p) * l.q *
                                    (Eigen::Translation3d(extrinsic.p) * extrinsic.q).inverse();
      nav_msgs::Odometry o;
      o.header.stamp = at(kBase + t);
      o.header.frame_id = "camera_init";
      o.child_frame_id = "body";
      const Eigen::Quaterniond q(imu.rotation());
      o.pose.pose.position.x = imu.translation().x();
      o.pose.pose.position.y = imu.translation().y();
      o.pose.pose.position.z = imu.translation().z();
      o.pose.pose.orientation.w = q.w();
      o.pose.pose.orientation.x = q.x();
      o.pose.pose.orientation.y = q.y();
      o.pose.pose.orientation.z = q.z();
      bag.write("/Odometry", o.header.stamp, o);
    }
  }
  dynobs::app::BagImportOptions io;
  io.bag = bag_path;
  io.out_dir = d.file("imported");
  io.progress = false;
  const auto imp = dynobs::app::import_bag(io);
  EXPECT_EQ(imp.frames, rec.size());
  EXPECT_EQ(imp.cloud_topic, "/livox/lidar");
  EXPECT_EQ(imp.pose_topic, "/Odometry");
  EXPECT_EQ(imp.world_frame, "camera_init");
  EXPECT_EQ(imp.sensor_frame, "livox_frame");
  ASSERT_FALSE(imp.notes.empty());
  EXPECT_NE(imp.notes.back().find("give dynobs perceive --extrinsic"), std::string::npos);
  const auto meta = dynobs::io::read_meta(io.out_dir + "/meta.yaml");
  EXPECT_EQ(meta.at("sensor_frame"), "livox_frame");
  EXPECT_EQ(meta.at("poses_frame"), "body");

  // The importer keeps the Livox fields; the reader finds offset_time in ns, drops the zero and
  // the tagged points.
  const dynobs::io::RecordingReader imported(io.out_dir);
  EXPECT_NE(imported.time_decoding().summary.find("'offset_time' (U4) in ns"), std::string::npos)
      << imported.time_decoding().summary;
  const dynobs::Scan s = imported.frame(3), ref = rec.frame(3);
  ASSERT_EQ(s.points.size(), ref.points.size());
  EXPECT_EQ(s.points, ref.points);
  for (std::size_t k = 0; k < s.time.size(); ++k) ASSERT_NEAR(s.time[k], ref.time[k], 1e-8);
  EXPECT_GT(imported.dropped_zero_points(), 0u);
  EXPECT_GT(imported.dropped_noise_points(), 0u);

  // Perceived with the extrinsic, it scores like the recording itself; the first scan needs the
  // bounded extrapolation (the first pose is at its end) and says so.
  const auto original = perceive_and_score(simulated(), d.file("orig.csv"));
  dynobs::app::PerceiveOptions with;
  with.poses.extrinsic = extrinsic;
  with.recording = io.out_dir;
  with.tracks_csv = d.file("imported.csv");
  with.progress = with.notes = false;
  const auto result = dynobs::app::perceive_recording(with);
  EXPECT_GE(result.extrapolated, 1u);
  EXPECT_EQ(result.skipped, 0u);
  // Scored against the simulator's truth, shifted onto the bag's clock.
  {
    std::vector<dynobs::io::GtRow> rows = dynobs::io::read_gt(simulated() + "/gt.csv");
    for (auto& r : rows) r.time += kBase;
    dynobs::io::write_gt(d.file("gt.csv"), rows);
  }
  dynobs::app::ScoreOptions sc;
  sc.gt_csv = d.file("gt.csv");
  sc.tracks_csv = d.file("imported.csv");
  sc.min_visible_points = 5;
  const auto scored = dynobs::app::score_files(sc);
  EXPECT_GT(original.mot.num_gt, 20);
  EXPECT_NEAR(scored.mot.mota, original.mot.mota, 0.05)
      << "original " << original.mot.mota << ", from the Livox bag " << scored.mot.mota;
  // Reading offset_time as seconds instead (0.1 s frames spanning 1e8 s) is refused outright.
  dynobs::app::PerceiveOptions bad;
  bad.read.time_field = dynobs::io::parse_time_field("offset_time:s");
  bad.recording = io.out_dir;
  bad.tracks_csv = d.file("bad.csv");
  bad.progress = bad.notes = false;
  EXPECT_THROW(dynobs::app::perceive_recording(bad), std::runtime_error);
}

TEST(DataBag, PointCloud2WithVelodyneTimeAndTfPoses) {
  // sensor_msgs/PointCloud2 with a Velodyne-style `time` (f32 s, relative to the header stamp,
  // negative: before it), an intensity field, and poses on /tf (map -> velodyne, plus an
  // unrelated transform that must be ignored).
  TempDir d;
  const std::string path = d.file("velo.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int k = 0; k < 5; ++k) {
      dynobs::io::PcdCloud c;
      dynobs::io::PcdField time{"time", 'F', 4, {}}, intensity{"intensity", 'F', 4, {}};
      for (int i = 0; i < 200; ++i) {
        c.points.emplace_back(3.f + 0.01f * i, 0.5f, 0.2f);
        time.values.push_back(-0.1 + 0.0005 * i);
        intensity.values.push_back(i);
      }
      c.fields = {time, intensity};
      sensor_msgs::PointCloud2 msg;
      pcl_conversions::fromPCL(dynobs::io::to_pcl(c), msg);
      msg.header.stamp = at(kBase + 0.1 * (k + 1));
      msg.header.frame_id = "velodyne";
      bag.write("/velodyne_points", msg.header.stamp, msg);
    }
    for (int k = 0; k <= 60; ++k) {
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped t;
      t.header.stamp = at(kBase + 0.01 * k);
      t.header.frame_id = "map";
      t.child_frame_id = "velodyne";
      t.transform.translation.x = 0.01 * k;
      t.transform.rotation.w = 1;
      tf.transforms.push_back(t);
      t.child_frame_id = "wheel";
      t.transform.translation.y = 5;
      tf.transforms.push_back(t);
      bag.write("/tf", t.header.stamp, tf);
    }
  }
  dynobs::app::BagImportOptions o;
  o.bag = path;
  o.out_dir = d.file("rec");
  o.progress = false;
  const auto r = dynobs::app::import_bag(o);
  EXPECT_EQ(r.frames, 5u);
  EXPECT_EQ(r.pose_topic, "/tf");
  EXPECT_EQ(r.poses, 61u);
  EXPECT_TRUE(r.notes.empty());  // the poses are of the clouds' frame
  const dynobs::io::RecordingReader rec(o.out_dir);
  EXPECT_NE(rec.time_decoding().summary.find("'time' (F4) in s"), std::string::npos);
  EXPECT_FALSE(rec.time_decoding().absolute);
  const dynobs::Scan s = rec.frame(0);
  EXPECT_NEAR(s.stamp, kBase + 0.1, 1e-6);
  EXPECT_NEAR(s.time.front(), -0.1, 1e-7);
  EXPECT_DOUBLE_EQ(rec.poses().back().p.y(), 0.0);  // the wheel's transforms were left out
  EXPECT_NEAR(rec.poses().back().p.x(), 0.6, 1e-12);
  // A missing bag is refused by name.
  dynobs::app::BagImportOptions none;
  none.bag = d.file("missing.bag");
  none.out_dir = d.file("x");
  none.progress = false;
  try {
    dynobs::app::import_bag(none);
    ADD_FAILURE() << "a missing bag was imported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.bag: cannot open as a ROS 1 bag"),
              std::string::npos)
        << e.what();
  }
  // Two candidate cloud topics and none chosen: the error lists the topics.
  {
    rosbag::Bag bag(path, rosbag::bagmode::Append);
    sensor_msgs::PointCloud2 msg;
    dynobs::io::PcdCloud c;
    c.points.emplace_back(1.f, 0.f, 0.f);
    pcl_conversions::fromPCL(dynobs::io::to_pcl(c), msg);
    msg.header.stamp = at(kBase + 1);
    bag.write("/second_points", msg.header.stamp, msg);
  }
  o.out_dir = d.file("rec2");
  try {
    dynobs::app::import_bag(o);
    ADD_FAILURE() << "an ambiguous bag was imported";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("several point cloud topics; choose one with --cloud-topic"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("/second_points (sensor_msgs/PointCloud2)"), std::string::npos) << m;
    EXPECT_NE(m.find("/velodyne_points (sensor_msgs/PointCloud2)"), std::string::npos) << m;
  }
  o.cloud_topic = "/velodyne_points";
  EXPECT_EQ(dynobs::app::import_bag(o).frames, 5u);
}

TEST(DataBag, SimExportImportPerceiveGivesTheSameTracks) {
  TempDir d;
  const std::string rec = d.file("rec");
  fs::copy(simulated(), rec, fs::copy_options::recursive);
  dynobs::app::PerceiveOptions p;
  p.recording = rec;
  p.tracks_csv = rec + "/tracks.csv";
  p.labels_dir = rec + "/labels";
  p.progress = p.notes = false;
  dynobs::app::perceive_recording(p);

  dynobs::app::BagExportOptions e;
  e.recording = rec;
  e.out_bag = d.file("out.bag");
  e.progress = false;
  const auto ex = dynobs::app::export_bag(e);
  EXPECT_EQ(ex.world_frame, "map");
  EXPECT_EQ(ex.sensor_frame, "lidar");
  EXPECT_GT(ex.track_frames, 0u);
  EXPECT_EQ(ex.label_frames, ex.frames);

  // What RViz would see: the types, frames and the label field, read back with rosbag.
  std::map<std::string, std::string> types;
  std::map<std::string, int> counts;
  rosbag::Bag bag(e.out_bag, rosbag::bagmode::Read);
  bool label_field = false, cubes = false;
  std::string meta;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    types[m.getTopic()] = m.getDataType();
    ++counts[m.getTopic()];
    if (m.getTopic() == "/dynobs/labelled") {
      const auto c = m.instantiate<sensor_msgs::PointCloud2>();
      EXPECT_EQ(c->header.frame_id, "map");
      for (const auto& f : c->fields) label_field |= f.name == "label";
    }
    if (m.getTopic() == "/dynobs/points") {
      EXPECT_EQ(m.instantiate<sensor_msgs::PointCloud2>()->header.frame_id, "lidar");
    }
    if (m.getTopic() == "/dynobs/tracks")
      for (const auto& mk : m.instantiate<visualization_msgs::MarkerArray>()->markers)
        cubes |= mk.type == visualization_msgs::Marker::CUBE && mk.header.frame_id == "map";
    if (m.getTopic() == "/tf") {
      const auto tf = m.instantiate<tf2_msgs::TFMessage>();
      EXPECT_EQ(tf->transforms.at(0).header.frame_id, "map");
      EXPECT_EQ(tf->transforms.at(0).child_frame_id, "lidar");
    }
    if (m.getTopic() == "/dynobs/meta") meta = m.instantiate<std_msgs::String>()->data;
  }
  EXPECT_EQ(types["/dynobs/points"], "sensor_msgs/PointCloud2");
  EXPECT_EQ(types["/dynobs/tracks"], "visualization_msgs/MarkerArray");
  EXPECT_EQ(types["/dynobs/gt"], "visualization_msgs/MarkerArray");
  EXPECT_EQ(types["/dynobs/odom"], "nav_msgs/Odometry");
  EXPECT_EQ(types["/tf"], "tf2_msgs/TFMessage");
  EXPECT_TRUE(label_field);
  EXPECT_TRUE(cubes);
  EXPECT_NE(meta.find("world_frame: map"), std::string::npos);
  EXPECT_NE(meta.find("sensor_frame: lidar"), std::string::npos);

  // Back in, and perceived: the very same tracks.
  dynobs::app::BagImportOptions i;
  i.bag = e.out_bag;
  i.out_dir = d.file("imported");
  i.progress = false;
  const auto im = dynobs::app::import_bag(i);
  EXPECT_EQ(im.cloud_topic, "/dynobs/points");
  EXPECT_EQ(im.pose_topic, "/dynobs/odom");
  EXPECT_EQ(im.sensor_frame, "lidar");
  p.recording = i.out_dir;
  p.tracks_csv = d.file("imported_tracks.csv");
  p.labels_dir.clear();
  dynobs::app::perceive_recording(p);
  EXPECT_EQ(dynobs::util::read_file(rec + "/tracks.csv"),
            dynobs::util::read_file(d.file("imported_tracks.csv")));
}
