// merge_shadowed (shadow_merge.hpp): two pieces of an object that a nearer occluder's shadow cuts
// apart are merged; pieces whose gap was seen empty, pieces of no moving track or of a static
// track, and pieces too close behind the occluder to be told from it are not. The scene is laid out
// by hand in front of a sensor at (0, 0, 1) looking along +x, so which case holds is known by
// construction.
#include <gtest/gtest.h>

#include <vector>

#include "dynobs/perception/pipeline.hpp"
#include "dynobs/perception/shadow_merge.hpp"
#include "synthetic_scene.hpp"

namespace dynobs {
namespace {

/// A vertical sheet of points at x from y0 to y1 and z0 to z1, 2 cm apart; appends them to
/// `points` with cluster id `id` (-1: a return that is in the frame but in no cluster).
void sheet(std::vector<Eigen::Vector3f>& points, std::vector<int>& ids, float x, float y0, float y1,
           float z0, float z1, int id) {
  for (float y = y0; y <= y1 + 1e-6f; y += 0.02f)
    for (float z = z0; z <= z1 + 1e-6f; z += 0.02f) {
      points.emplace_back(x, y, z);
      ids.push_back(id);
    }
}

SplitBox track_box(const Eigen::Vector3d& c, const Eigen::Vector3d& s, bool moving) {
  SplitBox b;
  b.box.center = c;
  b.box.size = s;
  b.moving = moving;
  return b;
}

/// What lies between the cuboid's two faces (x = face_x, |y| in [0.5, 0.9], 1 m apart) as seen
/// from the sensor: a 0.9 m pillar at x = 8 whose shadow covers the whole gap; a pillar covering
/// its +y half only, and a wall at x = 12 seen through the other half; or that half pillar alone.
enum class Between { Pillar, HalfPillarAndWall, HalfPillar };

/// The frame: clusters 0 and 1 are the faces, 2 the pillar; the wall is unclustered.
struct Frame {
  std::vector<Eigen::Vector3f> points;  // every return
  std::vector<Eigen::Vector3f> obstacle;
  DbscanResult clusters;  // over `obstacle`
};

/// `pillar_x`: where the pillar stands; `joined`: the pillar is part of cluster 0 (DBSCAN joined it
/// to the +y face) instead of a cluster of its own.
Frame frame(Between between, float pillar_x = 8.0f, bool joined = false) {
  const float face_x = 10.0f;
  Frame f;
  std::vector<int> ids;
  sheet(f.points, ids, face_x, 0.5f, 0.9f, 0.0f, 0.9f, 0);
  sheet(f.points, ids, face_x, -0.9f, -0.5f, 0.0f, 0.9f, 1);
  if (between == Between::Pillar) {
    sheet(f.points, ids, pillar_x, -0.45f, 0.45f, 0.0f, 3.0f, joined ? 0 : 2);
  } else {
    sheet(f.points, ids, 8.0f, 0.0f, 0.4f, 0.0f, 3.0f, 2);
  }
  if (between == Between::HalfPillarAndWall)
    sheet(f.points, ids, 12.0f, -0.6f, 0.0f, -0.5f, 1.5f, -1);
  f.clusters.num_clusters = joined ? 2 : 3;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    if (ids[i] < 0) continue;
    f.obstacle.push_back(f.points[i]);
    f.clusters.cluster_id.push_back(ids[i]);
  }
  return f;
}

DepthImage image_of(const std::vector<Eigen::Vector3f>& points) {
  Pose pose;
  pose.p = Eigen::Vector3d(0.0, 0.0, 1.0);
  return DepthImage(1.0, pose, points, 70.4, 77.2, 0.0, FreeSpaceConfig{}, 12.0);
}

/// The moving track's box around the +y face at x.
SplitBox face_track(double x = 10.0) {
  return track_box(Eigen::Vector3d(x, 0.7, 0.45), Eigen::Vector3d(0.2, 0.5, 1.0), true);
}

TEST(PerceptionShadowMerge, APieceOfAMovingTrackJoinsThePieceAcrossAShadow) {
  Frame f = frame(Between::Pillar);
  const DepthImage now = image_of(f.points);
  EXPECT_EQ(merge_shadowed(f.obstacle, now, {face_track()}, ShadowMergeConfig{}, f.clusters), 1);
  ASSERT_EQ(f.clusters.num_clusters, 2);
  for (std::size_t i = 0; i < f.obstacle.size(); ++i) {
    const bool face = f.obstacle[i].x() > 9.0f;
    ASSERT_EQ(f.clusters.cluster_id[i], face ? 0 : 1) << "point " << i;
  }
}

TEST(PerceptionShadowMerge, AGapSeenEmptyAnywhereIsAGap) {
  ShadowMergeConfig config;
  config.min_shadowed = 0.4;  // the half pillar shadows half the gap
  Frame half = frame(Between::HalfPillar);
  EXPECT_EQ(
      merge_shadowed(half.obstacle, image_of(half.points), {face_track()}, config, half.clusters),
      1);
  // The same, with the wall seen through the other half of the gap.
  Frame seen = frame(Between::HalfPillarAndWall);
  EXPECT_EQ(
      merge_shadowed(seen.obstacle, image_of(seen.points), {face_track()}, config, seen.clusters),
      0);
  EXPECT_EQ(seen.clusters.num_clusters, 3);
  // Nor when most of the gap must be in shadow.
  config.min_shadowed = 0.8;
  Frame f = frame(Between::HalfPillar);
  EXPECT_EQ(merge_shadowed(f.obstacle, image_of(f.points), {face_track()}, config, f.clusters), 0);
}

TEST(PerceptionShadowMerge, PiecesOfNoMovingTrackOrOfAStaticTrackStayApart) {
  Frame f = frame(Between::Pillar);
  const DepthImage now = image_of(f.points);
  EXPECT_EQ(merge_shadowed(f.obstacle, now, {}, ShadowMergeConfig{}, f.clusters), 0);
  // The -y face is a static track's (a box the walker comes out from behind).
  const SplitBox box =
      track_box(Eigen::Vector3d(10.0, -0.7, 0.45), Eigen::Vector3d(0.2, 0.5, 1.0), false);
  EXPECT_EQ(merge_shadowed(f.obstacle, now, {face_track(), box}, ShadowMergeConfig{}, f.clusters),
            0);
  EXPECT_EQ(f.clusters.num_clusters, 3);
}

TEST(PerceptionShadowMerge, TheShadowMustBeCastByAThirdObjectNearerThanBoth) {
  // A box holding the +y face and the pillar 1.5 m in front of the faces.
  const SplitBox track =
      track_box(Eigen::Vector3d(9.25, 0.2, 1.5), Eigen::Vector3d(1.7, 1.6, 3.2), true);
  Frame apart = frame(Between::Pillar, 8.5f);
  EXPECT_EQ(merge_shadowed(apart.obstacle, image_of(apart.points), {track}, ShadowMergeConfig{},
                           apart.clusters),
            1);
  // The pillar in the +y face's cluster: the gap lies in the shadow of that cluster itself (a
  // walker and the walker it hides), and nothing nearer than both clusters casts it.
  Frame joined = frame(Between::Pillar, 8.5f, true);
  EXPECT_EQ(merge_shadowed(joined.obstacle, image_of(joined.points), {track}, ShadowMergeConfig{},
                           joined.clusters),
            0);
  EXPECT_EQ(joined.clusters.num_clusters, 2);
}

TEST(PerceptionShadowMerge, GapAndExtentBoundTheMergeAndZeroTurnsItOff) {
  Frame f = frame(Between::Pillar);
  const DepthImage now = image_of(f.points);
  ShadowMergeConfig config;
  config.max_gap = 0.9;  // the faces' nearest points are 1.0 m apart
  EXPECT_EQ(merge_shadowed(f.obstacle, now, {face_track()}, config, f.clusters), 0);
  config = ShadowMergeConfig{};
  config.max_extent = 1.7;  // merged, the faces span 1.8 m in y
  EXPECT_EQ(merge_shadowed(f.obstacle, now, {face_track()}, config, f.clusters), 0);
  config = ShadowMergeConfig{};
  config.max_gap = 0.0;
  EXPECT_EQ(merge_shadowed(f.obstacle, now, {face_track()}, config, f.clusters), 0);
  EXPECT_EQ(f.clusters.num_clusters, 3);
}

/// Frames of a 1.5 x 1.0 x 0.9 m cuboid passing at 1.5 m/s behind a 0.35 m pillar standing at
/// (pillar_x, 2.5), 0.3-0.5 m in front of it, seen from 10-12 m by a sensor flown along y =
/// sensor_y at 1 m/s (table2_cuboids3's cuboid 3 behind pillar1): frames in which more than one
/// dynamic track lies on the cuboid, and frames in which none does.
struct PassBehind {
  int duplicated = 0, missed = 0;
};

PassBehind pass_behind_pillar(double max_gap, double pillar_x, double sensor_y) {
  synth::Scene scene;
  synth::Box pillar;
  pillar.center = Eigen::Vector3d(pillar_x, 2.5, 1.5);
  pillar.size = Eigen::Vector3d(0.35, 0.35, 3.0);
  scene.boxes.push_back(pillar);
  synth::Box cuboid;
  cuboid.center = Eigen::Vector3d(9.7, 5.7, 0.45);
  cuboid.size = Eigen::Vector3d(1.5, 1.0, 0.9);
  cuboid.velocity = Eigen::Vector3d(0.0, -1.5, 0.0);
  cuboid.label = 3;
  scene.boxes.push_back(cuboid);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(-3.0, sensor_y, 2.0);
  path.v = Eigen::Vector3d(1.0, 0.0, 0.0);
  synth::ScanConfig sc;
  sc.range_noise = 0.02;
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.shadow_merge.max_gap = max_gap;
  Pipeline p(cfg);
  const int frames = 40;
  const Trajectory poses = synth::trajectory(path, 0.0, frames * sc.frame_period + 0.05);
  PassBehind n;
  for (int k = 0; k < frames; ++k) {
    const FrameResult r = p.process(synth::cast_frame(scene, path, sc, k), poses);
    const Eigen::Vector3d c = cuboid.center_at(r.time - 0.05);
    int on = 0;
    for (const Track& t : r.tracks)
      on += t.label == ObjectLabel::Dynamic && (t.box.center - c).head<2>().norm() < 1.0;
    if (k < 5) continue;  // the run's first frames
    n.duplicated += on > 1;
    n.missed += on == 0;
  }
  return n;
}

TEST(PerceptionShadowMerge, ACuboidPassingBehindAPillarIsTrackedTwiceLessOften) {
  // Over the pillar two places and the flight three lines (none of them the scenario's): the
  // front face and the side face, apart in the pillar's shadow, start two tracks less often. The
  // pieces that sparse sampling keeps apart at this range (the top, the far edge) are not in
  // shadow, and stay a cause of duplicates either way.
  PassBehind off, on;
  for (double pillar_x : {8.2, 8.4}) {
    for (double sensor_y : {-0.5, 0.0, 0.5}) {
      const PassBehind a = pass_behind_pillar(0.0, pillar_x, sensor_y);
      const PassBehind b = pass_behind_pillar(ShadowMergeConfig{}.max_gap, pillar_x, sensor_y);
      off.duplicated += a.duplicated;
      off.missed += a.missed;
      on.duplicated += b.duplicated;
      on.missed += b.missed;
    }
  }
  EXPECT_LE(on.duplicated, off.duplicated * 2 / 3) << "off " << off.duplicated;
  EXPECT_LE(on.missed, off.missed) << "off " << off.missed;
}

}  // namespace
}  // namespace dynobs
