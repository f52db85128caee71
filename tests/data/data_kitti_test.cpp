// KITTI / SemanticKITTI sequences in: a three-scan sequence the test writes itself (velodyne bins,
// labels, camera poses, calib with a real velodyne -> camera rotation, times).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dynobs/app/kitti_import.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/kitti.hpp"
#include "dynobs/io/recording.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::TempDir;

namespace {

// 3x4 row-major, as KITTI writes it.
std::string row_major(const Eigen::Isometry3d& m) {
  std::string s;
  char b[32];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(b, sizeof b, "%s%.12e", s.empty() ? "" : " ", m(r, c));
      s += b;
    }
  return s;
}

void write_bytes(const std::string& path, const void* data, std::size_t n) {
  std::ofstream f(path, std::ios::binary);
  f.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
}

// The LiDAR's pose in the world (the first scan's velodyne axes) at scan i: driving forward
// 0.5 m per scan, turning 0.1 rad per scan.
Eigen::Isometry3d lidar_pose(int i) {
  return Eigen::Translation3d(0.5 * i, 0.1 * i, 0.0) *
         Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ());
}

// velodyne -> camera 0: x forward -> z, y left -> -x, z up -> -y, and an offset.
Eigen::Isometry3d velo_to_cam() {
  Eigen::Matrix3d r;
  r << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  Eigen::Isometry3d tr = Eigen::Isometry3d::Identity();
  tr.linear() = r;
  tr.translation() = Eigen::Vector3d(-0.004, -0.076, -0.27);
  return tr;
}

struct WorldPoint {
  Eigen::Vector3d p;
  std::uint32_t label;  // SemanticKITTI: class | instance << 16
};

// Scan i of the scene in world coordinates: road (class 40), a building (50), a moving person
// (254, instance 7) walking 0.3 m per scan, a moving car without instance (252).
std::vector<WorldPoint> scene(int i) {
  std::vector<WorldPoint> w;
  for (int k = 0; k < 20; ++k) w.push_back({{2.0 + 0.5 * k, -1.0, -1.7}, 40});
  for (int k = 0; k < 10; ++k) w.push_back({{12.0, -2.0 + 0.4 * k, 0.5}, 50});
  for (int k = 0; k < 6; ++k)
    w.push_back({{6.0 + 0.3 * i + 0.05 * k, 2.0, -1.0 + 0.3 * k}, 254u | (7u << 16)});
  for (int k = 0; k < 4; ++k) w.push_back({{9.0, -4.0 - 0.5 * k, -1.0}, 252});
  return w;
}

// Writes SEQ/velodyne, labels, poses.txt, calib.txt, times.txt for three scans.
void write_sequence(const std::string& seq) {
  fs::create_directories(seq + "/velodyne");
  fs::create_directories(seq + "/labels");
  const Eigen::Isometry3d tr = velo_to_cam();
  std::ofstream poses(seq + "/poses.txt"), times(seq + "/times.txt"), calib(seq + "/calib.txt");
  calib << "P0: " << row_major(Eigen::Isometry3d::Identity()) << "\n";
  calib << "Tr: " << row_major(tr) << "\n";
  for (int i = 0; i < 3; ++i) {
    const Eigen::Isometry3d l = lidar_pose(i);
    poses << row_major(tr * l * tr.inverse()) << "\n";
    times << 0.1036 * i << "\n";
    std::vector<float> bin;
    std::vector<std::uint32_t> labels;
    for (const WorldPoint& p : scene(i)) {
      const Eigen::Vector3d s = l.inverse() * p.p;
      bin.insert(bin.end(), {static_cast<float>(s.x()), static_cast<float>(s.y()),
                             static_cast<float>(s.z()), 0.25f});
      labels.push_back(p.label);
    }
    char name[16];
    std::snprintf(name, sizeof name, "%06d", i);
    write_bytes(seq + "/velodyne/" + name + ".bin", bin.data(), bin.size() * sizeof(float));
    write_bytes(seq + "/labels/" + name + ".label", labels.data(), labels.size() * 4);
  }
}

}  // namespace

TEST(DataKitti, SemanticKittiSequenceBecomesARecordingWithMovingGroundTruth) {
  TempDir d;
  const std::string seq = d.file("sequences/05"), out = d.file("rec");
  write_sequence(seq);
  dynobs::app::KittiImportOptions o;
  o.sequence = seq;
  o.out_dir = out;
  o.progress = false;
  const auto r = dynobs::app::import_kitti(o);
  EXPECT_EQ(r.frames, 3u);
  EXPECT_TRUE(r.labelled);
  EXPECT_EQ(r.gt_rows, 6u);  // the person and the car in each of three scans

  const dynobs::io::RecordingReader rec(out);
  ASSERT_EQ(rec.size(), 3u);
  EXPECT_NEAR(rec.frames()[2].stamp, 0.2072, 1e-9);
  // No per-point time in KITTI: said, not silently zero.
  bool said = false;
  for (const auto& n : rec.notes()) said |= n.find("no per-point time field") != std::string::npos;
  EXPECT_TRUE(said);
  ASSERT_EQ(rec.poses().size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const dynobs::Pose& p = rec.poses()[static_cast<std::size_t>(i)];
    const Eigen::Isometry3d world_lidar = Eigen::Translation3d(p.p) * p.q;
    const dynobs::Scan s = rec.frame(static_cast<std::size_t>(i));
    const std::vector<WorldPoint> w = scene(i);
    ASSERT_EQ(s.points.size(), w.size());
    ASSERT_EQ(s.label.size(), w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      // The imported pose puts each point back where the scene has it.
      EXPECT_LT((world_lidar * s.points[k].cast<double>() - w[k].p).norm(), 1e-5) << i << " " << k;
      const std::uint32_t cls = w[k].label & 0xffffu;
      const int expected = cls == 40 ? -1 : cls == 254 ? 7 : cls == 252 ? 100252 : 0;
      EXPECT_EQ(s.label[k], expected) << "point " << k << " class " << cls;
    }
  }
  const std::vector<dynobs::io::GtRow> gt = rec.gt();
  ASSERT_EQ(gt.size(), 6u);
  const dynobs::io::GtRow& person = gt[2].object.id == 7 ? gt[2] : gt[3];
  EXPECT_EQ(person.frame, 1);
  EXPECT_EQ(person.object.cls, "moving-person");
  EXPECT_TRUE(person.object.moving);
  EXPECT_EQ(person.object.visible_points, 6);
  EXPECT_NEAR(person.object.center.x(), 6.0 + 0.3 + 0.125, 1e-5);
  EXPECT_NEAR(person.object.size.z(), 1.5, 1e-5);
  const auto meta = dynobs::io::read_meta(out + "/meta.yaml");
  EXPECT_EQ(meta.at("sensor_frame"), "velodyne");
}

TEST(DataKitti, DamagedFilesAreRefusedByName) {
  TempDir d;
  const std::string seq = d.file("seq");
  write_sequence(seq);
  dynobs::app::KittiImportOptions o;
  o.sequence = seq;
  o.out_dir = d.file("rec");
  o.progress = false;
  auto message = [&] {
    try {
      dynobs::app::import_kitti(o);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A label file for another scan's point count.
  fs::copy_file(seq + "/labels/000000.label", seq + "/labels/000001.label",
                fs::copy_options::overwrite_existing);
  {
    std::ofstream f(seq + "/labels/000001.label", std::ios::binary | std::ios::app);
    f.write("\0\0\0\0", 4);
  }
  EXPECT_NE(message().find("000001.label: 41 labels for 40 points"), std::string::npos)
      << message();
  // A scan whose size is not whole points.
  {
    std::ofstream f(seq + "/velodyne/000002.bin", std::ios::binary | std::ios::app);
    f.write("\0", 1);
  }
  EXPECT_THROW(dynobs::io::read_kitti_scan(seq + "/velodyne/000002.bin"), std::runtime_error);
  // Fewer poses than scans.
  fs::remove_all(seq + "/labels");
  {
    std::ofstream f(seq + "/poses.txt");
    f << row_major(Eigen::Isometry3d::Identity()) << "\n";
  }
  EXPECT_NE(message().find("poses.txt: 1 poses, but scan 2 exists"), std::string::npos)
      << message();
  // A calib.txt without Tr.
  {
    std::ofstream f(seq + "/calib.txt");
    f << "P0: " << row_major(Eigen::Isometry3d::Identity()) << "\n";
  }
  EXPECT_NE(message().find("calib.txt: no 'Tr:' line"), std::string::npos) << message();
}
