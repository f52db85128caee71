// Pipeline: input errors, degenerate frames, and an end-to-end synthetic scene with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dynobs/perception/pipeline.hpp"
#include "synthetic_scene.hpp"

namespace dynobs {
namespace {

Trajectory still_poses(double t0, double t1) {
  synth::SensorPath path;
  return synth::trajectory(path, t0, t1);
}

Scan small_scan(int index, double stamp, int n) {
  Scan s;
  s.index = index;
  s.stamp = stamp;
  for (int i = 0; i < n; ++i) {
    s.points.emplace_back(3.0f, 0.01f * i, 0.0f);
    s.time.push_back(0.09f * i / std::max(1, n));
  }
  return s;
}

TEST(PerceptionPipeline, RejectsBackwardsTimeAndUncoveredPoses) {
  Pipeline p;
  const Trajectory poses = still_poses(0.0, 1.0);
  p.process(small_scan(0, 0.5, 10), poses);
  try {
    p.process(small_scan(1, 0.4, 10), poses);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos) << e.what();
  }
  try {
    p.process(small_scan(7, 0.95, 10), poses);  // points up to 1.031 s, poses end at 1.0
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("frame 7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[0, 1]"), std::string::npos) << msg;
  }
  Scan bad = small_scan(2, 0.6, 10);
  bad.time.pop_back();
  EXPECT_THROW(p.process(bad, poses), std::invalid_argument);
  EXPECT_THROW(p.process(small_scan(3, 0.7, 5), Trajectory{}), std::out_of_range);
  // After the errors the pipeline still works.
  EXPECT_NO_THROW(p.process(small_scan(4, 0.8, 10), poses));
}

TEST(PerceptionPipeline, AFrameOfALongRunWhoseLastPointRoundsPastTheLastPoseIsProcessed) {
  // `run --duration 1200` exited 1 at frame 11091: its last point lay ~1e-9 s past the last pose.
  Pipeline p;
  const Trajectory poses = still_poses(1199.0, 1200.0);
  Scan s = small_scan(11999, 1199.9, 10);
  s.time.back() = 0.1f;  // 0.100000001490116 s: past the frame's end
  ASSERT_GT(s.stamp + s.time.back(), poses.end());
  EXPECT_NO_THROW(p.process(s, poses));
}

TEST(PerceptionPipeline, EmptyFramesNonFinitePointsAndTinyClusters) {
  Pipeline p;
  const Trajectory poses = still_poses(0.0, 2.0);
  Scan empty;
  empty.stamp = 0.0;
  FrameResult r = p.process(empty, poses);
  EXPECT_TRUE(r.cloud.empty());
  EXPECT_TRUE(r.clusters.empty());
  EXPECT_TRUE(r.tracks.empty());
  // NaN / inf points (and a NaN time) are dropped.
  Scan s = small_scan(1, 0.1, 20);
  s.points[3] = Eigen::Vector3f(NAN, 0, 0);
  s.points[4] = Eigen::Vector3f(0, INFINITY, 0);
  s.time[5] = NAN;
  s.label.assign(20, 0);
  s.label[6] = 3;
  r = p.process(s, poses);
  EXPECT_EQ(r.dropped_points, 3u);
  for (const auto& q : r.cloud) EXPECT_TRUE(q.allFinite());
  EXPECT_EQ(r.gt_label.size(), r.cloud.size());
  EXPECT_EQ(r.point_label.size(), r.cloud.size());
  EXPECT_EQ(r.cluster_id.size(), r.cloud.size());
  // Tiny clusters: with minPts 1 every isolated point is a 1-point cluster with a finite box.
  PipelineConfig c;
  c.dbscan.min_pts = 1;
  c.ground.enabled = false;
  Pipeline q(c);
  Scan three;
  three.stamp = 0.0;
  three.points = {{3, 0, 0}, {3, 2, 0}, {3, 2.1f, 0}, {5, -2, 1}};
  three.time = {0.0f, 0.01f, 0.02f, 0.03f};
  for (int k = 0; k < 6; ++k) {
    three.stamp = 0.1 * k;
    three.index = k;
    r = q.process(three, poses);
    EXPECT_EQ(r.clusters.size(), 3u);
    for (const Cluster& cl : r.clusters) {
      EXPECT_TRUE(cl.box.center.allFinite() && cl.box.size.allFinite());
      EXPECT_EQ(cl.label, ObjectLabel::Static);
    }
  }
  // All points non-finite: an empty result, not an error.
  Scan nan_only = small_scan(9, 0.7, 5);
  for (auto& pt : nan_only.points) pt = Eigen::Vector3f(NAN, NAN, NAN);
  r = q.process(nan_only, poses);
  EXPECT_EQ(r.dropped_points, 5u);
}

/// Runs the end-to-end scene and returns per-frame results.
struct E2eStats {
  int frames_tracked = 0;  // frames (after warm-up) where one dynamic track is on the mover
  double vel_err = 0.0;    // mean |v - v_true| over those frames
  double pos_err = 0.0;
  int wall_dynamic_points = 0;  // static-scene points labelled dynamic (after warm-up)
  int static_points = 0;
  int mover_dynamic_points = 0, mover_points = 0;
  int false_tracks = 0;  // dynamic tracks farther than 1 m from the mover (after warm-up)
};

E2eStats run_e2e(Method method, int frames, bool dropped) {
  synth::Scene scene = synth::room();
  synth::Box mover = synth::person({3.0, -2.5}, {0.0, 1.5}, 1);  // walks +y at 1.5 m/s
  scene.boxes.push_back(mover);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(-2.0, 0.5, 1.6);
  path.v = Eigen::Vector3d(0.5, -0.1, 0.0);
  path.yaw_rate = 0.05;
  path.pitch = 0.1;
  synth::ScanConfig sc;
  sc.points_per_frame = 12000;
  sc.rosette = false;  // random directions
  sc.range_noise = 0.01;
  const Trajectory poses = synth::trajectory(path, 0.0, frames * sc.frame_period + 0.05);
  PipelineConfig cfg;
  cfg.method = method;
  Pipeline p(cfg);
  E2eStats st;
  for (int k = 0; k < frames; ++k) {
    if (dropped && (k == 12 || k == 13 || k == 20)) continue;  // dropped frames
    const Scan s = synth::cast_frame(scene, path, sc, k);
    const FrameResult r = p.process(s, poses);
    if (k < 8) continue;  // warm-up: history and track initialisation
    const Eigen::Vector3d truth = mover.center_at(r.time);
    for (std::size_t i = 0; i < r.cloud.size(); ++i) {
      const bool is_mover = r.gt_label[i] == 1;
      const bool dyn = r.point_label[i] == PointLabel::Dynamic;
      if (is_mover) {
        ++st.mover_points;
        st.mover_dynamic_points += dyn;
      } else if (r.gt_label[i] == kGtStatic) {
        ++st.static_points;
        st.wall_dynamic_points += dyn;
      }
    }
    bool on_mover = false;
    for (const Track& t : r.tracks) {
      if (t.label != ObjectLabel::Dynamic || t.lost) continue;
      const double d = (t.box.center - truth).norm();
      if (d < 0.6 && !on_mover) {
        on_mover = true;
        st.vel_err += (t.velocity - mover.velocity).norm();
        st.pos_err += d;
      } else if (d >= 1.0) {
        ++st.false_tracks;
      }
    }
    st.frames_tracked += on_mover;
  }
  if (st.frames_tracked > 0) {
    st.vel_err /= st.frames_tracked;
    st.pos_err /= st.frames_tracked;
  }
  return st;
}

TEST(PerceptionPipeline, EndToEndMovingBoxIsTrackedAndWallsStayStatic) {
  const int frames = 30;
  const E2eStats st = run_e2e(Method::Paper, frames, false);
  EXPECT_GE(st.frames_tracked, frames - 8 - 3) << "tracked frames";
  EXPECT_LT(st.vel_err, 0.3) << "mean velocity error (m/s)";
  EXPECT_LT(st.pos_err, 0.3) << "mean position error (m)";
  EXPECT_GT(st.mover_dynamic_points, st.mover_points / 2);
  EXPECT_LT(st.wall_dynamic_points, st.static_points / 200)
      << st.wall_dynamic_points << " of " << st.static_points;
  EXPECT_EQ(st.false_tracks, 0);
}

TEST(PerceptionPipeline, EndToEndSurvivesDroppedFrames) {
  const E2eStats st = run_e2e(Method::Paper, 30, true);
  EXPECT_GE(st.frames_tracked, 30 - 8 - 3 - 5);
  EXPECT_LT(st.vel_err, 0.4);
  EXPECT_EQ(st.false_tracks, 0);
}

TEST(PerceptionPipeline, BaselinesRunOnTheSameScene) {
  const E2eStats nn = run_e2e(Method::BaselineNearestPoint, 20, false);
  const E2eStats kf = run_e2e(Method::BaselineCentroidKf, 20, false);
  const E2eStats paper = run_e2e(Method::Paper, 20, false);
  // The nearest-point baseline (no local plane, no validity checks) flags more static points.
  EXPECT_GT(nn.wall_dynamic_points, paper.wall_dynamic_points);
  EXPECT_GT(kf.frames_tracked, 0);
}

TEST(PerceptionPipeline, ResetForgetsState) {
  Pipeline p;
  const Trajectory poses = still_poses(0.0, 1.0);
  p.process(small_scan(0, 0.5, 10), poses);
  p.reset();
  EXPECT_NO_THROW(p.process(small_scan(1, 0.1, 10), poses));  // earlier stamp is fine after reset
}

}  // namespace
}  // namespace dynobs
