// CLEAR MOT on the reference cases of py-motmetrics (test_mota_motp, test_ids) and of Bernardin &
// Stiefelhagen 2008 (Figure 3), rebuilt as gt.csv / tracks.csv text with Euclidean distances that
// reproduce the suites' distance matrices. Objects o1, o2, o3 are GT ids 1, 2, 3; hypotheses
// h1, h2, h3 are track ids 1, 2, 3. A pair the suite marks NaN (not allowed) is placed farther
// apart than the threshold T.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "temp_dir.hpp"

using dynobs::eval::MotAccumulator;
using dynobs::eval::MotMetrics;
using dynobs::eval::MotOptions;
using dynobs::test::TempDir;
using dynobs::test::write_text;

namespace {

const std::string kGtHead =
    "frame,time,id,class,moving,visible_points,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz\n";
const std::string kTrHead = "frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz\n";
// Velocity, orientation and size columns, irrelevant to CLEAR MOT.
std::string row(const std::string& s) {
  return s + ",0,0,0,1,0,0,0,0.5,0.5,1.7\n";
}

MotMetrics score_text(const std::string& gt, const std::string& tracks, const MotOptions& opt) {
  TempDir d;
  write_text(d.file("gt.csv"), kGtHead + gt);
  write_text(d.file("tracks.csv"), kTrHead + tracks);
  return dynobs::eval::score_mot(dynobs::io::read_gt(d.file("gt.csv")),
                                 dynobs::io::read_tracks(d.file("tracks.csv")), opt);
}

// py-motmetrics test_mota_motp. The suite has no threshold; T = 6 allows its largest distance 5.
const std::string kMotaMotpGt =
    // frame 0: "all FP": no objects.
    // frame 1: "all miss": o1, o2 with no hypothesis.
    row("1,0.1,1,pedestrian,1,40,0,0,0") + row("1,0.1,2,pedestrian,1,40,3,0,0") +
    // frame 2: "match": d(o1,h1)=1, d(o1,h2)=0.5, d(o2,h1)=0.3, d(o2,h2)=1 -> o1-h2, o2-h1.
    row("2,0.2,1,pedestrian,1,40,0,0,0") + row("2,0.2,2,pedestrian,1,40,1.3,0,0") +
    // frame 3: "switch": d(o1,h1)=0.2, d(o2,h2)=0.1, crosses ~10 > T -> o1-h1, o2-h2: 2 switches.
    row("3,0.3,1,pedestrian,1,40,0,0,0") + row("3,0.3,2,pedestrian,1,40,10,0,0") +
    // frame 4: d(o1,h1)=5, d(o1,h2)=1, d(o2,h1)=1, d(o2,h2)=5: the better crossing is available
    // but the last correspondences (o1-h1, o2-h2) are still within T and are kept.
    row("4,0.4,1,pedestrian,1,40,0,0,0") + row("4,0.4,2,pedestrian,1,40,4,0,0") +
    // frame 5: "no data": only a static actor, which is not a GT object.
    row("5,0.5,3,cuboid,0,80,20,20,0");
const std::string kMotaMotpTracks =
    row("0,0.0,1,dynamic,0,0,0") + row("0,0.0,2,dynamic,1,0,0") + row("2,0.2,1,dynamic,1,0,0") +
    row("2,0.2,2,dynamic,0.361538461538,0.345383758779,0") + row("3,0.3,1,dynamic,0.2,0,0") +
    row("3,0.3,2,dynamic,10.1,0,0") + row("4,0.4,1,dynamic,5,0,0") + row("4,0.4,2,dynamic,-1,0,0") +
    // frame 5: a track labelled static is not a hypothesis.
    row("5,0.5,8,static,20,20,0");

// py-motmetrics test_ids. T = 1.5 allows every finite distance of the suite (at most 1).
const std::string kIdsGt =
    // frame 0: "no data": one moving actor with 0 visible points is not a GT object.
    row("0,0.0,9,pedestrian,1,0,50,50,0") +
    // frame 1: "match": d = [[1,0],[0,1]] -> o1-h2, o2-h1 (distance 0).
    row("1,0.1,1,pedestrian,1,40,0,0,0") + row("1,0.1,2,pedestrian,1,40,1,0,0") +
    // frame 2: "switch": d = [[0.4,NaN],[NaN,0.4]] -> o1-h1, o2-h2: 2 switches.
    row("2,0.2,1,pedestrian,1,40,0,0,0") + row("2,0.2,2,pedestrian,1,40,10,0,0") +
    // frame 3: "match": d = [[0,1],[1,0]] -> history o1-h1, o2-h2 kept.
    row("3,0.3,1,pedestrian,1,40,0,0,0") + row("3,0.3,2,pedestrian,1,40,1,0,0") +
    // frame 4: "ascend": hyps h2, h3; d = [[1,0],[0.4,0.7]]: o2 keeps h2 (0.4); o1's last track
    // h1 is gone, it takes h3 (0): 1 switch.
    row("4,0.4,1,pedestrian,1,40,0,0,0") + row("4,0.4,2,pedestrian,1,40,0.7,0,0") +
    // frame 5: "migrate": objects o1, o3; same distances: o1 keeps h3; new o3 takes h2 (0.4), no
    // switch (o3 had no previous track).
    row("5,0.5,1,pedestrian,1,40,0,0,0") + row("5,0.5,3,pedestrian,1,40,0.7,0,0");
const std::string kIdsTracks =
    row("1,0.1,1,dynamic,1,0,0") + row("1,0.1,2,dynamic,0,0,0") + row("2,0.2,1,dynamic,0.4,0,0") +
    row("2,0.2,2,dynamic,10.4,0,0") + row("3,0.3,1,dynamic,0,0,0") + row("3,0.3,2,dynamic,1,0,0") +
    row("4,0.4,2,dynamic,0.95,0.31224989992,0") + row("4,0.4,3,dynamic,0,0,0") +
    row("5,0.5,2,dynamic,0.95,0.31224989992,0") + row("5,0.5,3,dynamic,0,0,0") +
    // frame 6: "no data": an uncertain track is not a hypothesis unless counted.
    row("6,0.6,7,uncertain,60,60,0");

}  // namespace

TEST(EvalMot, PyMotmetricsMotaMotp) {
  MotOptions opt;
  opt.max_dist = 6.0;
  const MotMetrics m = score_text(kMotaMotpGt, kMotaMotpTracks, opt);
  EXPECT_EQ(m.num_frames, 6);
  EXPECT_EQ(m.num_gt, 8);
  EXPECT_EQ(m.num_matches, 4);
  EXPECT_EQ(m.num_switches, 2);
  EXPECT_EQ(m.num_detections, 6);
  EXPECT_EQ(m.num_fp, 2);
  EXPECT_EQ(m.num_misses, 2);
  EXPECT_EQ(m.num_hypotheses, 8);  // py-motmetrics num_predictions
  EXPECT_NEAR(m.mota, 1.0 - (2 + 2 + 2) / 8.0, 1e-12);
  EXPECT_NEAR(m.motp, 11.1 / 6.0, 1e-9);
  EXPECT_NEAR(m.miss_rate, 0.25, 1e-12);
  EXPECT_NEAR(m.fp_rate, 0.25, 1e-12);
  EXPECT_NEAR(m.mismatch_rate, 0.25, 1e-12);
}

TEST(EvalMot, PyMotmetricsIds) {
  MotOptions opt;
  opt.max_dist = 1.5;
  const MotMetrics m = score_text(kIdsGt, kIdsTracks, opt);
  EXPECT_EQ(m.num_frames, 7);
  EXPECT_EQ(m.num_gt, 10);
  EXPECT_EQ(m.num_matches, 7);
  EXPECT_EQ(m.num_switches, 3);
  EXPECT_EQ(m.num_detections, 10);
  EXPECT_EQ(m.num_fp, 0);
  EXPECT_EQ(m.num_misses, 0);
  EXPECT_EQ(m.num_objects, 3);
  EXPECT_NEAR(m.mota, 0.70, 1e-12);
  EXPECT_NEAR(m.motp, 1.6 / 10.0, 1e-9);
  // Counting uncertain tracks turns frame 6's track into a false positive.
  opt.count_uncertain = true;
  const MotMetrics u = score_text(kIdsGt, kIdsTracks, opt);
  EXPECT_EQ(u.num_fp, 1);
  EXPECT_NEAR(u.mota, 0.60, 1e-12);
}

TEST(EvalMot, BernardinStiefelhagenFigure3Averaging) {
  // Frames 0-3: four objects, no track (16 misses). Frames 4-7: only o4, tracked exactly
  // (4 matches). MOTA sums errors over all frames first: 1 - 16/20 = 0.2 (averaging per-frame
  // MOTAs would wrongly give (0*4 + 1*4)/8 = 0.5).
  std::string gt, tracks;
  for (int f = 0; f < 4; ++f)
    for (int id = 1; id <= 4; ++id)
      gt += row(std::to_string(f) + ",0," + std::to_string(id) + ",pedestrian,1,10," +
                std::to_string(10 * (id - 1)) + ",0,0");
  for (int f = 4; f < 8; ++f) {
    gt += row(std::to_string(f) + ",0,4,pedestrian,1,10,30,0,0");
    tracks += row(std::to_string(f) + ",0,4,dynamic,30,0,0");
  }
  const MotMetrics m = score_text(gt, tracks, MotOptions{});
  EXPECT_EQ(m.num_gt, 20);
  EXPECT_EQ(m.num_misses, 16);
  EXPECT_EQ(m.num_matches, 4);
  EXPECT_NEAR(m.mota, 0.2, 1e-12);
  EXPECT_NEAR(m.motp, 0.0, 1e-12);
}

TEST(EvalMot, HypothesesNearOccludedObstaclesAreExcused) {
  // Frame 0: a moving actor with 3 points (K = 5: not a GT object) and a dynamic track 0.5 m
  // from it (a tracker coasting through the occlusion); a second track far from anything.
  const std::string gt = row("0,0,1,pedestrian,1,3,0,0,0");
  const std::string tracks = row("0,0,1,dynamic,0.5,0,0") + row("0,0,2,dynamic,9,9,0");
  MotOptions opt;
  opt.min_visible_points = 5;
  MotMetrics m = score_text(gt, tracks, opt);
  EXPECT_EQ(m.num_gt, 0);
  EXPECT_EQ(m.num_ignored, 1);
  EXPECT_EQ(m.num_fp, 1);
  EXPECT_TRUE(std::isnan(m.mota));  // undefined without GT objects
  opt.ignore_near_occluded = false;
  m = score_text(gt, tracks, opt);
  EXPECT_EQ(m.num_ignored, 0);
  EXPECT_EQ(m.num_fp, 2);
  // With K = 3 the actor is a GT object and track 1 matches it.
  opt.min_visible_points = 3;
  m = score_text(gt, tracks, opt);
  EXPECT_EQ(m.num_gt, 1);
  EXPECT_EQ(m.num_matches, 1);
  EXPECT_EQ(m.num_fp, 1);
  EXPECT_NEAR(m.motp, 0.5, 1e-12);
}

TEST(EvalMot, ThresholdIsInclusiveAndStaticActorsAreNotObjects) {
  // d = 1.0 exactly matches with T = 1; a static actor reported dynamic is a false positive.
  const std::string gt = row("0,0,1,pedestrian,1,10,0,0,0") + row("0,0,2,cuboid,0,10,5,0,0");
  const std::string tracks = row("0,0,1,dynamic,1,0,0") + row("0,0,2,dynamic,5,0,0");
  const MotMetrics m = score_text(gt, tracks, MotOptions{});
  EXPECT_EQ(m.num_gt, 1);
  EXPECT_EQ(m.num_matches, 1);
  EXPECT_EQ(m.num_fp, 1);
  EXPECT_NEAR(m.mota, 0.0, 1e-12);
}

TEST(EvalMot, IncrementalApiValidatesFrames) {
  MotAccumulator acc;
  dynobs::GtObject g;
  g.id = 1;
  g.moving = true;
  g.visible_points = 10;
  dynobs::Track t;
  t.id = 4;
  acc.add_frame(3, 0.3, {g}, {t});
  EXPECT_EQ(acc.metrics().num_matches, 1);
  EXPECT_THROW(acc.add_frame(3, 0.3, {g}, {t}), std::invalid_argument);    // not increasing
  EXPECT_THROW(acc.add_frame(4, 0.4, {g, g}, {}), std::invalid_argument);  // duplicate GT id
  EXPECT_THROW(acc.add_frame(5, 0.5, {}, {t, t}), std::invalid_argument);  // duplicate track id
  EXPECT_THROW(MotAccumulator(MotOptions{-1.0}), std::invalid_argument);
}

// Every miss is listed with its position, its points, the frames since the object last counted
// and the nearest hypothesis: the facts a user needs to tell a range-limit miss from one on
// reappearance.
TEST(EvalMot, MissesAreListedWithGapAndNearestHypothesis) {
  auto object = [](double x, int points) {
    dynobs::GtObject g;
    g.id = 7;
    g.moving = true;
    g.visible_points = points;
    g.center = Eigen::Vector3d(x, 2.0, 0.9);
    return g;
  };
  auto track = [](double x) {
    dynobs::Track t;
    t.id = 3;
    t.box.center = Eigen::Vector3d(x, 2.0, 0.9);
    return t;
  };
  MotOptions opt;
  opt.min_visible_points = 5;
  MotAccumulator acc(opt);
  acc.add_frame(0, 0.0, {object(0.0, 20)}, {});            // first frame, no hypothesis
  acc.add_frame(1, 0.1, {object(0.1, 20)}, {track(3.1)});  // a hypothesis 3 m away
  acc.add_frame(2, 0.2, {object(0.2, 2)}, {});             // too few points: not an object
  acc.add_frame(3, 0.3, {object(0.3, 20)}, {track(0.5)});  // matched
  acc.add_frame(6, 0.6, {object(0.6, 9)}, {});             // back after two frames out
  const std::vector<dynobs::eval::MotMiss>& misses = acc.misses();
  ASSERT_EQ(misses.size(), 3u);
  EXPECT_EQ(static_cast<long>(misses.size()), acc.metrics().num_misses);
  EXPECT_EQ(misses[0].frame, 0);
  EXPECT_EQ(misses[0].gap, -1);
  EXPECT_TRUE(std::isnan(misses[0].nearest));
  EXPECT_EQ(misses[1].frame, 1);
  EXPECT_EQ(misses[1].gap, 1);
  EXPECT_NEAR(misses[1].nearest, 3.0, 1e-12);
  EXPECT_EQ(misses[2].frame, 6);
  EXPECT_EQ(misses[2].gap, 3);  // last counted in frame 3
  EXPECT_EQ(misses[2].visible_points, 9);
  EXPECT_EQ(misses[2].gt_id, 7);
  EXPECT_NEAR(misses[2].gt_p.x(), 0.6, 1e-12);
  // Without history only the last frame's misses are kept, like the matched pairs.
  opt.keep_history = false;
  MotAccumulator flat(opt);
  flat.add_frame(0, 0.0, {object(0.0, 20)}, {});
  flat.add_frame(1, 0.1, {object(0.1, 20)}, {track(0.1)});
  EXPECT_TRUE(flat.misses().empty());
  EXPECT_EQ(flat.metrics().num_misses, 1);
}
