// The dynobs method against the paper's on the cases that separate them (issue 8, section 5):
// surfaces that slide along themselves, free-space evidence on static structure and on surfaces
// revealed from behind an occluder, point labels that follow object decisions, global
// association on a crossing, and ground that is not one plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dynobs/perception/association.hpp"
#include "dynobs/perception/decision.hpp"
#include "dynobs/perception/free_space.hpp"
#include "dynobs/perception/ground.hpp"
#include "dynobs/perception/local_ground.hpp"
#include "dynobs/perception/pipeline.hpp"
#include "dynobs/perception/tracker.hpp"
#include "synthetic_scene.hpp"

namespace dynobs {
namespace {

/// A walker-sized box or a cuboid face crossing the sensor's view side-on, in front of a wall.
struct SideOnCase {
  synth::Scene scene;
  synth::Box mover;
  synth::SensorPath path;
  synth::ScanConfig scan;
};

SideOnCase side_on(bool cuboid) {
  SideOnCase c;
  synth::Box wall;
  wall.center = Eigen::Vector3d(9.0, 0.0, 1.5);
  wall.size = Eigen::Vector3d(0.2, 14.0, 3.0);
  c.scene.boxes.push_back(wall);
  if (cuboid) {
    // A cuboid whose long face (1.5 m) faces the sensor and slides along itself at 1.2 m/s.
    c.mover.center = Eigen::Vector3d(5.0, -1.0, 0.7);
    c.mover.size = Eigen::Vector3d(0.6, 1.5, 1.4);
    c.mover.velocity = Eigen::Vector3d(0.0, 1.2, 0.0);
  } else {
    // A walker seen exactly side-on: it walks across the line of sight at 1.2 m/s.
    c.mover = synth::person({5.0, -1.0}, {0.0, 1.2}, 1);
  }
  c.mover.label = 1;
  c.scene.boxes.push_back(c.mover);
  c.path.p0 = Eigen::Vector3d(0.0, 0.0, 1.5);
  c.scan.points_per_frame = 12000;
  c.scan.range_noise = 0.02;
  return c;
}

/// First frame (index) at which a dynamic track lies within 0.6 m of the mover, or -1.
int first_detection(const SideOnCase& c, const PipelineConfig& cfg, int frames) {
  Pipeline p(cfg);
  const Trajectory poses = synth::trajectory(c.path, 0.0, frames * c.scan.frame_period + 0.05);
  for (int k = 0; k < frames; ++k) {
    const FrameResult r = p.process(synth::cast_frame(c.scene, c.path, c.scan, k), poses);
    const Eigen::Vector3d truth = c.mover.center_at(r.time);
    for (const Track& t : r.tracks)
      if (t.label == ObjectLabel::Dynamic && (t.box.center - truth).head<2>().norm() < 0.6)
        return k;
  }
  return -1;
}

int first_detection(const SideOnCase& c, Method method, int frames) {
  PipelineConfig cfg;
  cfg.method = method;
  return first_detection(c, cfg, frames);
}

TEST(Dynobs, WalkerSeenSideOnIsDetectedWithinThreeFramesAndThePaperIsNot) {
  const SideOnCase c = side_on(false);
  // The first frame has no past to compare with; three frames later (0.3 s) dynobs reports it.
  const int dyn = first_detection(c, Method::Dynobs, 10);
  EXPECT_GE(dyn, 1);
  EXPECT_LE(dyn, 3);
  // The documented limit of Algorithm 2: the moved points land on the old local plane.
  const int paper = first_detection(c, Method::Paper, 10);
  EXPECT_TRUE(paper < 0 || paper > 3) << "paper detected it at frame " << paper;
}

/// First frame (of 8) at which the dynobs method with `decision` reports `mover`, which takes the
/// side-on walker's place in front of the wall, seen by the static sensor.
int first_detection_of(const synth::Box& mover, const DecisionConfig& decision) {
  SideOnCase c = side_on(false);
  c.scene.boxes.back() = mover;
  c.mover = mover;
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.decision = decision;
  return first_detection(c, cfg, 8);
}

/// ... with decision.young_free_age `young` (`mover` walking towards the sensor at 0.8 m/s).
int first_detection_approaching(const synth::Box& mover, double young) {
  DecisionConfig d;
  d.young_free_age = young;
  return first_detection_of(mover, d);
}

TEST(Dynobs, ARunsFirstFramesDoNotHoldBackAnApproachingWalker) {
  // In a run's first frames no depth image is old enough for a walker at 0.8 m/s to have left the
  // free-space margin: the test's silence does not clamp Algorithm 2 for a walker-sized cluster ...
  synth::Box walker = synth::person({6.0, 0.0}, {-0.8, 0.0}, 1);
  const int young = first_detection_approaching(walker, 0.3);
  const int clamped = first_detection_approaching(walker, 0.0);
  EXPECT_GE(young, 0);
  EXPECT_LT(young, clamped);
  // ... but it still does for a wide box moving the same way.
  synth::Box cuboid = walker;
  cuboid.size = Eigen::Vector3d(0.6, 1.5, 1.4);
  cuboid.center.z() = 0.7;
  EXPECT_EQ(first_detection_approaching(cuboid, 0.3), first_detection_approaching(cuboid, 0.0));
}

/// ... with decision.startup_age `age`.
int first_detection_at_startup(const synth::Box& mover, double age) {
  DecisionConfig d;
  d.startup_age = age;
  return first_detection_of(mover, d);
}

TEST(Dynobs, ABodyInViewFromTheStartIsJudgedBeforeTheReferenceIsOldEnough) {
  // At the second frame no cloud is δ old yet; the first one, 0.1 s old, judges a walker-sized
  // body with the distance threshold of δ ...
  const synth::Box walker = synth::person({6.0, 0.0}, {-1.2, 0.0}, 1);
  EXPECT_EQ(first_detection_at_startup(walker, 0.1), 1);
  EXPECT_GT(first_detection_at_startup(walker, 0.0), 1);
  // ... and so is a cuboid of many points ...
  synth::Box cuboid = walker;
  cuboid.size = Eigen::Vector3d(0.6, 1.5, 1.4);
  cuboid.center.z() = 0.7;
  EXPECT_GE(first_detection_at_startup(cuboid, 0.1), 1);
  EXPECT_LT(first_detection_at_startup(cuboid, 0.1), first_detection_at_startup(cuboid, 0.0));
  // ... but not a thin pole moving the same way (too shallow for startup_min_depth) ...
  synth::Box pole = walker;
  pole.size = Eigen::Vector3d(0.1, 0.1, 1.7);
  EXPECT_EQ(first_detection_at_startup(pole, 0.1), first_detection_at_startup(pole, 0.0));
  // ... nor a low box of a few points (under startup_min_points, not walker-sized).
  synth::Box low = walker;
  low.size = Eigen::Vector3d(0.3, 0.3, 0.3);
  low.center.z() = 0.15;
  EXPECT_EQ(first_detection_at_startup(low, 0.1), first_detection_at_startup(low, 0.0));
}

/// First frame (of 14) at which dynobs with decision.kin_walker_min_points `min_points` reports a
/// walker at (x, y) going the sensor's way at 1.5 m/s, the sensor flying along x at 2 m/s.
int first_detection_going_along(int min_points, double x, double y) {
  SideOnCase c;
  c.mover = synth::person({x, y}, {1.5, 0.0}, 1);
  c.scene.boxes.push_back(c.mover);
  c.path.p0 = Eigen::Vector3d(0.0, 0.0, 2.0);
  c.path.v = Eigen::Vector3d(2.0, 0.0, 0.0);
  c.scan.points_per_frame = 12000;
  c.scan.range_noise = 0.02;
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.decision.kin_walker_min_points = min_points;
  return first_detection(c, cfg, 14);
}

TEST(Dynobs, AWalkerGoingTheSensorsWayIsReportedFromItsBoxAlone) {
  // 8 m ahead and 5.5 m aside, near the edge of the view: neither point test reports it (its new
  // surface lies behind its old one, and Algorithm 2 judges too few of its points for the
  // kinematic evidence of decision.kin_judged), but its box translates rigidly, which the sensor's
  // own motion does not explain.
  const int kinematic = first_detection_going_along(10, 8.0, -5.5);
  EXPECT_GE(kinematic, 1);
  EXPECT_LE(kinematic, 4);
  const int without = first_detection_going_along(0, 8.0, -5.5);
  EXPECT_TRUE(without < 0 || without > kinematic) << kinematic << " vs " << without;
  // Nearer the middle of the view (7 m ahead, 4.5 m aside) it is reported a frame earlier too.
  EXPECT_LT(first_detection_going_along(10, 7.0, -4.5), first_detection_going_along(0, 7.0, -4.5));
}

TEST(Dynobs, CuboidFaceSlidingAlongItselfIsDetectedWithinThreeFramesAndThePaperIsNot) {
  const SideOnCase c = side_on(true);
  const int dyn = first_detection(c, Method::Dynobs, 10);
  EXPECT_GE(dyn, 1);
  EXPECT_LE(dyn, 3);
  const int paper = first_detection(c, Method::Paper, 10);
  EXPECT_TRUE(paper < 0 || paper > 3) << "paper detected it at frame " << paper;
}

/// Runs the dynobs pipeline over a static scene and counts free-space points on static structure.
struct FreeCount {
  long free = 0, tested = 0, dynamic_points = 0, points = 0;
  long plane_moved = 0;  ///< points above the ground (z > 0.2 m) that passed Algorithm 2
  int dynamic_tracks = 0;
};

/// The dynobs pipeline `cfg` over `frames` frames of `scene` cast with `sc` along `path`.
FreeCount run_static(const synth::Scene& scene, const synth::SensorPath& path, int frames,
                     const synth::ScanConfig& sc, const PipelineConfig& cfg) {
  Pipeline p(cfg);
  const Trajectory poses = synth::trajectory(path, 0.0, frames * sc.frame_period + 0.05);
  FreeCount n;
  for (int k = 0; k < frames; ++k) {
    const FrameResult r = p.process(synth::cast_frame(scene, path, sc, k), poses);
    for (std::size_t i = 0; i < r.cloud.size(); ++i) {
      n.free += (r.point_evidence[i] & kFreeMoved) != 0;
      n.tested += (r.point_evidence[i] & kFreeTested) != 0;
      n.plane_moved += (r.point_evidence[i] & kPlaneMoved) != 0 && r.cloud[i].z() > 0.2f;
      n.dynamic_points += r.point_label[i] == PointLabel::Dynamic;
      ++n.points;
    }
    for (const Track& t : r.tracks) n.dynamic_tracks += t.label == ObjectLabel::Dynamic;
  }
  return n;
}

/// `max_range` is the pipeline's motion.max_range; the synthetic sensor returns up to 12 m.
FreeCount run_static(const synth::Scene& scene, const synth::SensorPath& path, int frames,
                     bool rosette, double max_range = 12.0) {
  synth::ScanConfig sc;
  sc.rosette = rosette;
  sc.range_noise = 0.02;
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.motion.max_range = max_range;
  return run_static(scene, path, frames, sc, cfg);
}

/// A static 1 x 1 x 2 m box coming into range ahead of a sensor flown at 3 m and 2.5 m/s, with
/// decision.collinear_search_radius `radius`. The sensor casts 3000 points a frame: a face a
/// quarter as far away under a 12k pattern is sampled as sparsely, one stroke at a time.
FreeCount static_box_flown_past(double radius) {
  synth::Scene scene;
  synth::Box box;
  box.center = Eigen::Vector3d(14.0, 1.5, 1.0);
  box.size = Eigen::Vector3d(1.0, 1.0, 2.0);
  scene.boxes.push_back(box);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(0.0, 0.0, 3.0);
  path.v = Eigen::Vector3d(2.5, 0.0, 0.0);
  synth::ScanConfig sc;
  sc.range_noise = 0.02;
  sc.points_per_frame = 3000;
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.decision.collinear_search_radius = radius;
  return run_static(scene, path, 16, sc, cfg);
}

TEST(Dynobs, AStaticFaceSampledStrokeByStrokeIsNotReported) {
  // Read against one stroke's line, the next stroke's returns on the face pass Algorithm 2, and
  // the box is reported; found again from the next stroke (0.6 m) they do not, most of them.
  const FreeCount line = static_box_flown_past(0.0);
  const FreeCount wide = static_box_flown_past(0.6);
  EXPECT_GT(line.dynamic_tracks, 0);
  EXPECT_EQ(wide.dynamic_tracks, 0);
  EXPECT_LT(wide.plane_moved, line.plane_moved * 3 / 4)
      << wide.plane_moved << " vs " << line.plane_moved;
}

TEST(Dynobs, FreeSpaceIsQuietOnStaticStructureUnderTheRosette) {
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(-3.0, 0.5, 1.6);
  path.v = Eigen::Vector3d(1.0, 0.0, 0.0);
  path.yaw_rate = 0.1;
  const FreeCount n = run_static(synth::room(), path, 40, true);
  EXPECT_GT(n.tested, 50000) << "the test must have judged static points";
  EXPECT_EQ(n.free, 0);
  EXPECT_EQ(n.dynamic_tracks, 0);
  EXPECT_LT(n.dynamic_points, n.points / 200);
}

TEST(Dynobs, FreeSpaceDoesNotFireOnSurfacesRevealedFromBehindAnOccluder) {
  // The sensor slides sideways past a near pillar; the wall behind it is revealed frame by frame.
  // Those wall points were hidden (rays ended on the pillar in front), never seen as free.
  synth::Scene scene;
  synth::Box wall;
  wall.center = Eigen::Vector3d(8.0, 0.0, 1.5);
  wall.size = Eigen::Vector3d(0.2, 16.0, 3.0);
  scene.boxes.push_back(wall);
  synth::Box pillar;
  pillar.center = Eigen::Vector3d(2.0, 0.0, 1.5);
  pillar.size = Eigen::Vector3d(0.5, 0.5, 3.0);
  scene.boxes.push_back(pillar);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(0.0, -2.0, 1.5);
  path.v = Eigen::Vector3d(0.0, 2.0, 0.0);  // 2 m/s sideways: 0.2 m of wall revealed per frame
  const FreeCount n = run_static(scene, path, 20, true);
  EXPECT_GT(n.tested, 10000);
  EXPECT_EQ(n.free, 0);
}

/// A post carried sideways at 3 m/s, 9 m out (a fast cuboid's visible part at range), with nothing
/// behind it within range (no wall, no ground): first frame of its dynamic report with
/// free_space.empty_radius `radius`.
int first_detection_in_open_space(int radius) {
  SideOnCase c = side_on(true);
  c.mover.center = Eigen::Vector3d(9.0, -1.5, 0.8);
  c.mover.size = Eigen::Vector3d(0.2, 0.2, 1.6);
  c.mover.velocity = Eigen::Vector3d(0.0, 3.0, 0.0);
  c.scene.ground = false;
  c.scene.boxes = {c.mover};
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.free_space.empty_radius = radius;
  // The post's box alone would report it as soon (decision.kin_walker_min_points): off, so that
  // the free-space claims are what is tested.
  cfg.decision.kin_walker_min_points = 0;
  return first_detection(c, cfg, 12);
}

TEST(Dynobs, FreeSpaceSeesAMoverAgainstOpenSpaceAsNoReturn) {
  // No past ray ended behind the post, so the free-space test proper never judges it: the rays that
  // went out of range where it now stands show that the space was empty, a frame or two before
  // Algorithm 2's few valid points and the box's translation add up.
  const int with = first_detection_in_open_space(2);
  const int without = first_detection_in_open_space(0);
  EXPECT_GE(with, 1);
  EXPECT_LE(with, 4);
  EXPECT_TRUE(without < 0 || without > with) << "without the no-return claims: frame " << without;
}

/// A walker coming into range head-on (from 14.5 m at 1.3 m/s, the sensor flying towards it at
/// 1 m/s), with ground and nothing else within range: the first frame of its dynamic report with
/// decision.range_silence `silence`.
int first_detection_coming_into_range(bool silence) {
  SideOnCase c = side_on(false);
  c.mover = synth::person({14.5, 0.3}, {-1.3, 0.0}, 1);
  c.mover.label = 1;
  c.scene.boxes = {c.mover};
  c.path.v = Eigen::Vector3d(1.0, 0.0, 0.0);
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.decision.range_silence = silence;
  // The point tests alone: the box's translation (kinematic evidence) reports it too.
  cfg.decision.kin_score = 0.0;
  cfg.decision.kin_early_span = 0.0;
  return first_detection(c, cfg, 20);
}

TEST(Dynobs, FreeSpaceSilenceAtTheRangeLimitDoesNotHoldBackAWalker) {
  // Its background lies beyond range: the free-space test finds nothing free on it whether it
  // moves or not, and must not halve what Algorithm 2 found.
  const int with = first_detection_coming_into_range(true);
  const int without = first_detection_coming_into_range(false);
  EXPECT_GE(with, 1);
  EXPECT_LT(with, without);
}

/// Free points and dynamic reports over 40 frames of a static scene of boxes, some coming into
/// range, flown towards at 2 m/s while turning, under the rosette; the sensor returns up to 12 m,
/// the pipeline is told `max_range` (motion.max_range).
FreeCount open_static_scene(double max_range) {
  synth::Scene scene;
  const double xs[] = {6.0, 9.0, 12.5, 15.0};
  for (int k = 0; k < 4; ++k) {
    synth::Box b;
    b.center = Eigen::Vector3d(xs[k], (k % 2 ? 1.5 : -1.5), 0.8);
    b.size = Eigen::Vector3d(0.8, 0.8, 1.6);
    scene.boxes.push_back(b);
  }
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(0.0, 0.0, 1.5);
  path.v = Eigen::Vector3d(2.0, 0.0, 0.0);
  path.yaw_rate = 0.15;
  return run_static(scene, path, 40, true, max_range);
}

TEST(Dynobs, NoReturnClaimsNothingOnStaticStructureComingIntoRange) {
  // Boxes enter the range as the drone approaches: from the older poses they were beyond
  // max_range, so those images make no claim; open sky and the far ground around them are gaps
  // in no image's returns that a static point could fill.
  const FreeCount n = open_static_scene(12.0);
  EXPECT_GT(n.tested, 15000);
  EXPECT_EQ(n.free, 0);
  EXPECT_EQ(n.dynamic_tracks, 0);
}

TEST(Dynobs, NoReturnClaimsOnlyWhereASurfaceWouldHaveReturned) {
  // The same flight with the pipeline told that the sensor reaches 20 m while it returns nothing
  // beyond 12 m: the boxes coming into range fill space that was only out of range, and are
  // claimed.
  EXPECT_GT(open_static_scene(20.0).free, 0);
}

TEST(Dynobs, ManyPlanePassesWithAFreePointAreNotHeldBackAsACorner) {
  DecisionConfig dc;
  const double clamp = dc.plane_only_clamp;
  // A terrain cuboid in a run's third frame: 96 of 213 points pass Algorithm 2, 3 of 205 are free
  // (too few for the free-space test's own evidence). It scores the full frame clamp ...
  const TestCounts cuboid{222, 213, 96, 205, 3};
  EXPECT_DOUBLE_EQ(frame_score(cuboid, true, dc, true), dc.frame_clamp);
  // ... which the plane-only clamp held back before.
  DecisionConfig off = dc;
  off.plane_only_release_moved = 0;
  EXPECT_DOUBLE_EQ(frame_score(cuboid, true, off, true), clamp);
  // A corner strip passing 25 of 28 points with none free stays clamped, and so does a static box
  // passing 60 of 193 at 2.5 m/s, 0 of 173 free.
  EXPECT_DOUBLE_EQ(frame_score({30, 28, 25, 29, 0}, true, dc, true), clamp);
  EXPECT_DOUBLE_EQ(frame_score({204, 193, 60, 173, 0}, true, dc, true), clamp);
}

TEST(Dynobs, PointLabelsFollowTheObjectDecisions) {
  const SideOnCase c = side_on(false);
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  Pipeline p(cfg);
  const Trajectory poses = synth::trajectory(c.path, 0.0, 1.55);
  int dynamic_clusters = 0;
  for (int k = 0; k < 15; ++k) {
    const FrameResult r = p.process(synth::cast_frame(c.scene, c.path, c.scan, k), poses);
    for (const Cluster& cl : r.clusters) {
      ObjectLabel reported = ObjectLabel::Static;
      for (const Track& t : r.tracks)
        if (t.id == cl.track_id) reported = t.label;
      const PointLabel want = reported == ObjectLabel::Dynamic     ? PointLabel::Dynamic
                              : reported == ObjectLabel::Uncertain ? PointLabel::Uncertain
                                                                   : PointLabel::Static;
      dynamic_clusters += reported == ObjectLabel::Dynamic;
      for (int i : cl.indices) ASSERT_EQ(r.point_label[i], want) << "frame " << k;
    }
  }
  EXPECT_GT(dynamic_clusters, 5);
}

TEST(Dynobs, HungarianKeepsBothObjectsWhereGreedyLosesOne) {
  // Tracks at x = 0 and x = 1; boxes at x = 0.6 and x = 1.7. Greedy pairs the closest pair first
  // (track 1 with the box at 0.6) and leaves track 0 and the box at 1.7 out of the 1 m gate; the
  // assignment pairs both.
  Eigen::MatrixXd d(2, 2);
  d << 0.6, 1.7, 0.4, 0.7;
  EXPECT_EQ(associate(d, 1.0, AssociationPolicy::Greedy), (std::vector<int>{1, -1}));
  EXPECT_EQ(associate(d, 1.0, AssociationPolicy::Hungarian), (std::vector<int>{0, 1}));
}

/// Two walkers in single file, 1 m apart, come out of a 0.5 s occlusion faster than their tracks
/// predicted (both tracks had just started, v = 0): the front walker's box is now 1.7 m ahead,
/// the rear one's 0.6 m. Returns the identity switches over the two objects.
int identity_switches(bool hungarian) {
  TrackerConfig tc;
  tc.hungarian = hungarian;
  DecisionConfig dc;
  Tracker tracker(tc, Tracker::Model::RigidBody, &dc);
  auto frame = [&](double t, double rear, double front) {
    std::vector<TrackMeasurement> m(2);
    for (int j = 0; j < 2; ++j) {
      m[j].box.center = Eigen::Vector3d(j == 0 ? rear : front, 0.0, 0.9);
      m[j].box.size = Eigen::Vector3d(0.5, 0.4, 1.7);
      m[j].centroid = m[j].box.center;
      m[j].evidence = Evidence::Moving;
      m[j].score = 2.0;
    }
    tracker.predict(t);
    return tracker.update(t, m, Eigen::Vector3d(0, -5, 1.5));
  };
  const std::vector<int> before = frame(0.0, 0.0, 1.0);
  const std::vector<int> after = frame(0.5, 0.6, 1.7);
  return (after[0] != before[0]) + (after[1] != before[1]);
}

/// An object walks along x at 1 m/s, reported dynamic, then is hidden for 0.8 s (frames 1.0-1.7 s)
/// and comes out 1.1 m to the side of where its track predicts (it turned while hidden), with
/// a static box standing 0.6 m from that prediction. Returns whether the object keeps its track
/// id, and (in static_id) the id of the box's cluster on its way out.
bool keeps_identity_after_turn(const Eigen::Vector3d& size, double growth, int* static_id) {
  DecisionConfig dc;
  dc.lost_gate_growth = growth;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  auto measurement = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& s, double score) {
    TrackMeasurement m;
    m.box.center = c;
    m.box.size = s;
    m.centroid = c;
    m.evidence = score > 0.0 ? Evidence::Moving : Evidence::Static;
    m.score = score;
    m.points = 100;
    m.judged = 1.0;
    return m;
  };
  const Eigen::Vector3d sensor(0.0, -6.0, 1.5), box_size(1.0, 1.0, 1.0);
  const Eigen::Vector3d box_at(1.8 + 0.6, 0.0, 0.5);
  int id = -1;
  for (int k = 0; k <= 9; ++k) {
    const double t = 0.1 * k;
    tracker.predict(t);
    const std::vector<int> ids =
        tracker.update(t,
                       {measurement(Eigen::Vector3d(t, 0.0, 0.5 * size.z()), size, 2.0),
                        measurement(box_at, box_size, -2.0)},
                       sensor);
    id = ids[0];
  }
  for (int k = 10; k <= 17; ++k) {
    tracker.predict(0.1 * k);
    tracker.update(0.1 * k, {measurement(box_at, box_size, -2.0)}, sensor);
  }
  // Predicted at x = 1.8; the object is 1.1 m to the side of that, the box 0.6 m from it.
  const double t = 1.8;
  tracker.predict(t);
  const std::vector<int> ids =
      tracker.update(t,
                     {measurement(Eigen::Vector3d(1.8, 1.1, 0.5 * size.z()), size, 0.0),
                      measurement(box_at, box_size, -2.0)},
                     sensor);
  if (static_id != nullptr) *static_id = ids[1];
  return ids[0] == id;
}

/// A walker walks along x at 1 m/s, reported dynamic, then is hidden for `hidden` s and comes out
/// `offset` from where its track predicts, with no evidence of its own in that frame. Returns
/// whether it comes out under its old track id and reported dynamic, with
/// decision.walker_lost_life `life`.
bool reported_on_coming_out(double life, double hidden, const Eigen::Vector3d& offset) {
  DecisionConfig dc;
  dc.walker_lost_life = life;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  const Eigen::Vector3d size(0.5, 0.4, 1.7), sensor(0.0, -6.0, 1.5);
  auto walker_at = [&](double x, double score) {
    TrackMeasurement m;
    m.box.center = Eigen::Vector3d(x, 0.0, 0.85);
    m.box.size = size;
    m.centroid = m.box.center;
    m.evidence = score > 0.0 ? Evidence::Moving : Evidence::Unknown;
    m.score = score;
    m.points = 100;
    m.judged = 1.0;
    return m;
  };
  int id = -1;
  for (int k = 0; k <= 9; ++k) {
    tracker.predict(0.1 * k);
    id = tracker.update(0.1 * k, {walker_at(0.1 * k, 2.0)}, sensor)[0];
  }
  const int hidden_frames = static_cast<int>(std::lround(hidden / 0.1));
  for (int k = 10; k < 10 + hidden_frames; ++k) {
    tracker.predict(0.1 * k);
    tracker.update(0.1 * k, {}, sensor);
  }
  const double t = 0.1 * (10 + hidden_frames);
  tracker.predict(t);
  TrackMeasurement out = walker_at(t, 0.0);
  out.box.center += offset;
  out.centroid = out.box.center;
  const int got = tracker.update(t, {out}, sensor)[0];
  for (const Track& tr : tracker.tracks(t))
    if (tr.id == got) return got == id && tr.label == ObjectLabel::Dynamic;
  return false;
}

/// The side-on walker, reported, is then hidden but for one return in each of the height bands
/// `bands` (world z ranges) from frame 10 on; and, with `stray`, 3 returns of it are also moved 2 m
/// away; `max_age` is split.gather_max_age. Returns, per frame from 10 to 14, whether a dynamic
/// track lies within 0.6 m of the walker and holds at least two dynamic points, as a string of 'D'
/// and '.'.
std::string sparse_walker_frames(double gather_margin, const std::vector<Eigen::Vector2d>& bands,
                                 bool stray = false, double max_age = 0.2) {
  const SideOnCase c = side_on(false);
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.split.gather_margin = gather_margin;
  cfg.split.gather_max_age = max_age;
  Pipeline p(cfg);
  const Trajectory poses = synth::trajectory(c.path, 0.0, 1.55);
  std::string out;
  for (int k = 0; k < 15; ++k) {
    Scan scan = synth::cast_frame(c.scene, c.path, c.scan, k);
    if (k >= 10) {
      Scan thin = scan;
      thin.points.clear();
      thin.time.clear();
      thin.label.clear();
      thin.line.clear();
      // Per band, the return nearest the walker's middle (y); the strays are its first returns
      // above 0.5 m that no band kept.
      const double mid_y = c.mover.center_at(scan.stamp + 0.05).y();
      std::vector<int> chosen(bands.size(), -1);
      for (std::size_t i = 0; i < scan.points.size(); ++i) {
        if (scan.label[i] != c.mover.label) continue;
        const double z = scan.points[i].z() + c.path.p0.z();
        for (std::size_t b = 0; b < bands.size(); ++b) {
          if (z < bands[b](0) || z >= bands[b](1)) continue;
          const int& j = chosen[b];
          if (j < 0 || std::abs(scan.points[i].y() - mid_y) <
                           std::abs(scan.points[static_cast<std::size_t>(j)].y() - mid_y))
            chosen[b] = static_cast<int>(i);
        }
      }
      int strays = 0;
      for (std::size_t i = 0; i < scan.points.size(); ++i) {
        Eigen::Vector3f q = scan.points[i];
        if (scan.label[i] == c.mover.label) {
          const bool keep =
              std::find(chosen.begin(), chosen.end(), static_cast<int>(i)) != chosen.end();
          if (!keep && stray && strays < 3 && q.z() + c.path.p0.z() > 0.5) {
            q.x() += 2.0f;
            ++strays;
          } else if (!keep) {
            continue;
          }
        }
        thin.points.push_back(q);
        thin.time.push_back(scan.time[i]);
        thin.label.push_back(scan.label[i]);
        thin.line.push_back(scan.line[i]);
      }
      scan = thin;
    }
    const FrameResult r = p.process(scan, poses);
    if (k < 10) continue;
    const Eigen::Vector3d truth = c.mover.center_at(r.time);
    bool reported = false;
    for (const Track& t : r.tracks) {
      if (t.label != ObjectLabel::Dynamic || (t.box.center - truth).head<2>().norm() >= 0.6)
        continue;
      int dynamic_points = 0;
      for (const Cluster& cl : r.clusters)
        if (cl.track_id == t.id)
          for (int i : cl.indices) dynamic_points += r.point_label[i] == PointLabel::Dynamic;
      reported = reported || dynamic_points >= 2;
    }
    out += reported ? 'D' : '.';
  }
  return out;
}

TEST(Dynobs, AMoversSparsePointsKeepItsTrackReported) {
  // Three returns a frame, 0.4-0.6 m apart: DBSCAN (minPts 5) leaves them as noise. The walker's
  // track, reported, takes them (split.gather_*) for gather_max_age (0.2 s) after its last fitted
  // box, with their points labelled dynamic; without, it has no cluster and is lost.
  const std::vector<Eigen::Vector2d> three = {{0.3, 0.6}, {0.9, 1.2}, {1.4, 1.7}};
  EXPECT_EQ(sparse_walker_frames(0.2, three), "DD...");
  EXPECT_EQ(sparse_walker_frames(-1.0, three), ".....");
  EXPECT_EQ(sparse_walker_frames(0.2, three, false, 0.4), "DDDD.");
  // One return is too few (gather_min_points 2), two are enough.
  EXPECT_EQ(sparse_walker_frames(0.2, {{0.9, 1.2}}), ".....");
  EXPECT_EQ(sparse_walker_frames(0.2, {{0.3, 0.6}, {1.4, 1.7}}), "DD...");
  // Three of its returns moved 2 m off the track's box are not taken.
  EXPECT_EQ(sparse_walker_frames(0.2, {}, true), ".....");
}

TEST(Dynobs, AWalkerHiddenLongerThanTdKeepsItsTrack) {
  // Hidden 1.5 s, longer than tracker.t_d (1 s): with walker_lost_life 2 s its track is still
  // there and takes it back at once; with the old lifetime it starts over.
  EXPECT_TRUE(reported_on_coming_out(2.0, 1.5, Eigen::Vector3d(0.3, 0.2, 0.0)));
  EXPECT_FALSE(reported_on_coming_out(1.0, 1.5, Eigen::Vector3d(0.3, 0.2, 0.0)));
  // The gate stops growing at t_d: 1 m + 0.3 m/s x 0.9 s = 1.27 m, however long it was hidden.
  EXPECT_TRUE(reported_on_coming_out(2.0, 1.9, Eigen::Vector3d(0.0, 1.2, 0.0)));
  EXPECT_FALSE(reported_on_coming_out(2.0, 1.9, Eigen::Vector3d(0.0, 1.4, 0.0)));
}

TEST(Dynobs, LostWalkerReachesFartherTheLongerItIsHidden) {
  // A walker-sized track lost for 0.9 s reaches 1 m + 0.3 m/s x (0.9 - 0.1) s = 1.24 m: it keeps
  // its identity (and its dynamic state) when the walker comes out 1.1 m off its prediction; with
  // the gate fixed at 1 m the walker starts a new track. The static box 0.6 m from the prediction
  // keeps its own track: the lost walker takes only clusters that no track took within the 1 m
  // gate, not the nearest one.
  const Eigen::Vector3d walker(0.5, 0.4, 1.7), cuboid(1.0, 0.8, 1.2);
  int box_id = -1, box_id_fixed = -1;
  EXPECT_TRUE(keeps_identity_after_turn(walker, 0.3, &box_id));
  EXPECT_FALSE(keeps_identity_after_turn(walker, 0.0, &box_id_fixed));
  EXPECT_EQ(box_id, box_id_fixed);
  // Only walker-sized tracks: a cuboid's track lost while fused with a box must not take back a
  // cluster the box's track lost.
  EXPECT_FALSE(keeps_identity_after_turn(cuboid, 0.3, nullptr));
}

/// A box sliding rigidly at 1 m/s for 1.5 s with no point evidence at all (frame score 0):
/// whether its track is ever reported dynamic, for a cluster of `points` points.
bool kinematic_alone_reports(int points) {
  DecisionConfig dc;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  bool dynamic = false;
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    std::vector<TrackMeasurement> m(1);
    m[0].box.center = Eigen::Vector3d(2.0 + 1.0 * t, 3.0, 0.6);
    m[0].box.size = Eigen::Vector3d(0.8, 0.1, 0.8);
    m[0].centroid = m[0].box.center;
    m[0].evidence = Evidence::Unknown;
    m[0].score = 0.0;
    m[0].points = points;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0, 0, 2));
    for (const Track& tr : tracker.tracks(t)) dynamic |= tr.label == ObjectLabel::Dynamic;
  }
  return dynamic;
}

TEST(Dynobs, KinematicEvidenceAloneNeedsEnoughPoints) {
  // A well-sampled face that translates rigidly is moving even when neither point test fires
  // (the sliding face); a patch of a few points whose visible stretch slides with the drone (a
  // thin terrace face) is not reported on that evidence alone.
  EXPECT_TRUE(kinematic_alone_reports(60));
  EXPECT_FALSE(kinematic_alone_reports(10));
}

/// One upright box measurement that no point test judged (frame score 0), of `points` points.
TrackMeasurement unjudged_box(const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                              int points, bool range_limit) {
  TrackMeasurement m;
  m.box.center = center;
  m.box.size = size;
  m.centroid = center;
  m.evidence = Evidence::Unknown;
  m.score = 0.0;
  m.judged = 0.0;
  m.points = points;
  m.range_limit = range_limit;
  return m;
}

/// A box 11.8 m out, at the range limit, that neither point test judges (judged 0, score 0)
/// while the drone flies along +x at 1 m/s and the box moves at `speed` along `dir`: whether its
/// track is ever reported dynamic within 1.5 s.
bool range_limit_kinematics_report(double speed, const Eigen::Vector3d& dir, int points,
                                   bool range_limit = true, double tolerance = 0.1,
                                   const Eigen::Vector3d& size = Eigen::Vector3d(0.5, 0.3, 0.8),
                                   int upright_min_points = 5) {
  DecisionConfig dc;
  dc.kin_range_tolerance = tolerance;
  dc.kin_range_upright_min_points = upright_min_points;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  bool dynamic = false;
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d sensor(t, 0.0, 2.0);
    const std::vector<TrackMeasurement> m{
        unjudged_box(Eigen::Vector3d(8.0, 8.5, 0.5) + speed * t * dir, size, points, range_limit)};
    tracker.predict(t);
    tracker.update(t, m, sensor);
    for (const Track& tr : tracker.tracks(t)) dynamic |= tr.label == ObjectLabel::Dynamic;
  }
  return dynamic;
}

/// A cuboid at the range limit, reported dynamic for 1 s while moving at 1.4 m/s along +x, goes
/// out of range for 1.7 s (its track is deleted after tracker.t_d) and a box of 8 points that no
/// point test judges appears at the range limit 0.8 m beside where it would be, moving at
/// `speed` along +x (0: a static surface). First time (s) the new box is reported dynamic, or -1.
double reappearing_box_first_report(double speed, double ghost_life) {
  DecisionConfig dc;
  dc.ghost_life = ghost_life;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  const Eigen::Vector3d size(1.5, 1.0, 0.9), sensor(0.0, 0.0, 2.0);
  for (int k = 0; k <= 35; ++k) {
    const double t = 0.1 * k;
    std::vector<TrackMeasurement> m;
    if (t < 1.05) {
      TrackMeasurement seen =
          unjudged_box(Eigen::Vector3d(9.0 + 1.4 * t, 5.0, 0.45), size, 40, true);
      seen.score = 2.0;
      seen.evidence = Evidence::Moving;
      m.push_back(seen);
    } else if (t > 2.75) {
      const double x = 9.0 + 1.4 * 2.8 + speed * (t - 2.8);
      m.push_back(unjudged_box(Eigen::Vector3d(x, 5.8, 0.45), size, 8, true));
    }
    tracker.predict(t);
    tracker.update(t, m, sensor);
    if (t > 2.75)
      for (const Track& tr : tracker.tracks(t))
        if (tr.label == ObjectLabel::Dynamic) return t;
  }
  return -1.0;
}

TEST(Dynobs, AMoverComingBackIntoRangeTakesTheGhostOfItsTrack) {
  // The deleted track's ghost, moved on at its velocity, lies 0.8 m from the new box: the new
  // track takes it and is reported once its box has followed the ghost's velocity for 0.2 s ...
  EXPECT_NEAR(reappearing_box_first_report(1.4, 2.0), 3.0, 1e-6);
  // ... which nothing else reports (8 points are too few for the kinematic evidence alone) ...
  EXPECT_LT(reappearing_box_first_report(1.4, 0.0), 0.0);
  // ... and a static surface coming into range there does not follow it.
  EXPECT_LT(reappearing_box_first_report(0.0, 2.0), 0.0);
  // After ghost_life the ghost is gone.
  EXPECT_LT(reappearing_box_first_report(1.4, 0.5), 0.0);
}

/// A box that both point tests judged in full, with this frame score and evidence.
TrackMeasurement scored_box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, int points,
                            double score, Evidence evidence) {
  TrackMeasurement m = unjudged_box(center, size, points, false);
  m.judged = 1.0;
  m.score = score;
  m.evidence = evidence;
  return m;
}

/// Frames 0..20 (0.1 s apart) of the measurements `at(k, t)` gives, the drone 8 m out: in how many
/// of those from frame `from` on the track of measurement `watched` is reported dynamic.
template <typename At>
int frames_reported_dynamic(const DecisionConfig& dc, int from, std::size_t watched, At&& at) {
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  int frames = 0;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    tracker.predict(t);
    const std::vector<int> ids = tracker.update(t, at(k, t), Eigen::Vector3d(-8.0, 0.0, 2.0));
    if (k < from) continue;
    for (const Track& tr : tracker.tracks(t))
      if (tr.id == ids[watched] && tr.label == ObjectLabel::Dynamic) ++frames;
  }
  return frames;
}

/// A box's track made dynamic by a mover fused with it: for 0.5 s the box's cluster also holds
/// part of a mover (2.3 m long instead of 1.5, its centre 0.4 m off the box's, motion in its
/// points: score +2); from then on it is the box alone (score -2) while the mover, tracked on its
/// own from the start `gap_y` m to the side (score +2 every frame), stays beside it. How many
/// frames of the following 1.5 s the box's track is still reported dynamic.
int fused_box_frames_dynamic(double gap_y, double margin) {
  DecisionConfig dc;
  dc.beside_mover_margin = margin;
  // The box stands still from frame 6, so decision.stationary_window would release it after 0.2 s
  // whatever the mover does: off, so that this rule is what is tested.
  dc.stationary_window = 0.0;
  return frames_reported_dynamic(dc, 6, 0, [&](int k, double) {
    const bool fused = k <= 5;
    return std::vector<TrackMeasurement>{
        scored_box(Eigen::Vector3d(fused ? 0.4 : 0.0, 0.0, 1.0),
                   Eigen::Vector3d(fused ? 2.3 : 1.5, 1.0, 2.0), 200, fused ? 2.0 : -2.0,
                   fused ? Evidence::Moving : Evidence::Static),
        scored_box(Eigen::Vector3d(0.9, gap_y, 0.7), Eigen::Vector3d(0.8, 0.8, 1.4), 150, 2.0,
                   Evidence::Moving)};
  });
}

TEST(Dynobs, ABoxsTrackLetsGoOnceTheMoverBesideItHasItsOwn) {
  // The mover's track, 1 m to the side (0.1 m from the box), is matched with motion beside the
  // box's: the box's static frames count in full, and its track is released within two frames ...
  const int released = fused_box_frames_dynamic(1.0, 0.2);
  EXPECT_LE(released, 2);
  // ... instead of the negative clamp's slow decay (4 -> 0.5 at 0.5 a frame) ...
  const int protected_frames = fused_box_frames_dynamic(1.0, -1.0);
  EXPECT_GE(protected_frames, released + 4);
  // ... which a track keeps when no mover is beside it (an object turning round: its tests fall
  // silent for a moment).
  EXPECT_EQ(fused_box_frames_dynamic(3.0, 0.2), protected_frames);
}

/// A cuboid (1.0 x 0.8 x 1.0 m) going +x at 1 m/s and a walker going -x at `walker_speed`, side
/// by side across the line of sight 0.1 m apart (DBSCAN joins them while they pass), seen by a
/// static sensor; split.movers_speed `movers`. Returns, per frame from 12 to 27, whether a dynamic
/// track lies within 0.6 m of the walker (D) or not (.).
std::string passing_walker_frames(double movers) {
  const double walker_speed = 1.0;
  SideOnCase c = side_on(false);  // its wall 9 m ahead, sensor and scan; its walker replaced
  c.scene.boxes.pop_back();
  synth::Box cuboid;
  cuboid.center = Eigen::Vector3d(4.0, -0.45, 0.5);
  cuboid.size = Eigen::Vector3d(1.0, 0.8, 1.0);
  cuboid.velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
  cuboid.label = 2;
  c.scene.boxes.push_back(cuboid);
  c.mover = synth::person({4.0 + 4.0 * walker_speed, 0.25}, {-walker_speed, 0.0}, 1);
  c.scene.boxes.push_back(c.mover);
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.split.movers_speed = movers;
  Pipeline p(cfg);
  const Trajectory poses = synth::trajectory(c.path, 0.0, 28 * c.scan.frame_period + 0.05);
  std::string out;
  for (int k = 0; k < 28; ++k) {
    const FrameResult r = p.process(synth::cast_frame(c.scene, c.path, c.scan, k), poses);
    if (k < 12) continue;
    const Eigen::Vector3d truth = c.mover.center_at(r.time);
    bool reported = false;
    for (const Track& t : r.tracks)
      reported = reported ||
                 (t.label == ObjectLabel::Dynamic && (t.box.center - truth).head<2>().norm() < 0.6);
    out += reported ? 'D' : '.';
  }
  return out;
}

TEST(Dynobs, AWalkerPassingAMovingCuboidKeepsItsTrack) {
  // The two tracks, reported, go 2 m/s apart: the cluster DBSCAN makes of both is split by their
  // boxes (split.movers_speed), and the walker stays reported while they pass.
  const std::string split = passing_walker_frames(1.2);
  EXPECT_EQ(split, std::string(16, 'D')) << split << " / " << passing_walker_frames(0.0);
  // Without the rule the cuboid's track takes the joint cluster and the walker is lost for 4
  // of the 16 frames.
  const std::string joint = passing_walker_frames(0.0);
  EXPECT_EQ(joint, "DDDD..DDDD..DDDD");
  // Tracks closer in velocity than split.movers_speed are kept joint, like two tracks on one
  // object: with the bound above their 2 m/s, as without the rule.
  EXPECT_EQ(passing_walker_frames(2.5), joint);
}

TEST(Dynobs, RangeLimitKinematicsSeparateAMoverFromTheDronesDrift) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  // A cuboid keeping pace 1.5 m/s ahead of the 1 m/s drone, and a walker crossing at 1 m/s ...
  EXPECT_TRUE(range_limit_kinematics_report(1.5, x, 20));
  EXPECT_TRUE(range_limit_kinematics_report(1.0, y, 20));
  // ... but not the part of a static wall inside the range sphere, which slides with the drone,
  EXPECT_FALSE(range_limit_kinematics_report(1.0, x, 20));
  // ... nor a cluster of few points, nor one away from the range limit that nothing judged.
  EXPECT_FALSE(range_limit_kinematics_report(1.5, x, 10));
  EXPECT_FALSE(range_limit_kinematics_report(1.5, x, 20, /*range_limit=*/false));
  // kin_range_tolerance 0 switches it off.
  EXPECT_FALSE(range_limit_kinematics_report(1.5, x, 20, true, /*tolerance=*/0.0));
}

TEST(Dynobs, RangeLimitKinematicsTrustAFewPointsOfAWalkerSizedBox) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d walker(0.5, 0.3, 1.6), low_face(1.5, 0.3, 0.4), slab(1.5, 0.3, 1.6);
  // A walker at the range limit seen by 8 points (below kin_range_min_points) ...
  EXPECT_TRUE(range_limit_kinematics_report(1.0, y, 8, true, 0.1, walker));
  EXPECT_FALSE(range_limit_kinematics_report(1.0, y, 8, true, 0.1, walker, /*upright=*/0));
  EXPECT_FALSE(range_limit_kinematics_report(1.0, y, 4, true, 0.1, walker));
  // ... but not a low strip of a terrace face, nor a wide slab, moving the same way ...
  EXPECT_FALSE(range_limit_kinematics_report(1.0, y, 8, true, 0.1, low_face));
  EXPECT_FALSE(range_limit_kinematics_report(1.0, y, 8, true, 0.1, slab));
  // ... and a walker-sized box drifting with the drone is still the drone's drift.
  EXPECT_FALSE(range_limit_kinematics_report(1.0, x, 8, true, 0.1, walker));
}

/// The first frame k (of 0..15, 0.1 s apart) at which the one box `box_at(k, t)` gives is reported
/// dynamic while the drone flies along x at 1 m/s (-1: never).
template <typename BoxAt>
int first_dynamic_frame(const DecisionConfig& dc, BoxAt&& box_at) {
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    tracker.predict(t);
    tracker.update(t, {box_at(k, t)}, Eigen::Vector3d(t, 0.0, 2.0));
    for (const Track& tr : tracker.tracks(t))
      if (tr.label == ObjectLabel::Dynamic) return k;
  }
  return -1;
}

/// The first frame at which a walker-sized box of 8 points at the range limit, judged by neither
/// point test, moving at `velocity` (m/s) while the drone flies along x at 1 m/s, is reported
/// dynamic (-1: never within 1.5 s). `wobble` (m) moves the box back and forth along y, frame by
/// frame; `judged` is the fraction of its points Algorithm 2 judged (with a score of 0).
int range_limit_walker_first_report(const DecisionConfig& dc, const Eigen::Vector3d& velocity,
                                    double wobble = 0.0,
                                    const Eigen::Vector3d& size = Eigen::Vector3d(0.5, 0.3, 1.6),
                                    int points = 8, double judged = 0.0) {
  return first_dynamic_frame(dc, [&](int k, double t) {
    const Eigen::Vector3d shake(0.0, k % 2 == 0 ? wobble : -wobble, 0.0);
    TrackMeasurement m =
        unjudged_box(Eigen::Vector3d(8.0, 8.5, 0.85) + t * velocity + shake, size, points, true);
    m.judged = judged;
    return m;
  });
}

TEST(Dynobs, AWalkerKeepingPaceWithTheDroneIsReportedFromItsBoxAlone) {
  // A walker-sized box of 12 points, 6 m out and nowhere near the range limit, that neither
  // point test judges, going the drone's way at its 1 m/s: its box moves exactly as the range
  // sphere's cut of a static surface would drift, but there is no cut to drift here
  // (decision.kin_walker_drift off) ...
  DecisionConfig dc;
  auto paced = [&](const Eigen::Vector3d& v) {
    return first_dynamic_frame(dc, [&](int, double t) {
      return unjudged_box(Eigen::Vector3d(4.0, 4.5, 0.85) + t * v, Eigen::Vector3d(0.5, 0.3, 1.6),
                          12, false);
    });
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const int off = paced(x);
  EXPECT_GE(off, 1);
  EXPECT_LE(off, 5);
  // ... while with the drift test there too it is never reported ...
  dc.kin_walker_drift = true;
  EXPECT_EQ(paced(x), -1);
  // ... though a walker crossing the drone's way is, either way.
  EXPECT_GE(paced(Eigen::Vector3d::UnitY()), 1);
  dc.kin_walker_drift = false;
  // A box standing still is not reported: away from the range limit nothing drifts.
  EXPECT_EQ(paced(Eigen::Vector3d::Zero()), -1);
}

TEST(Dynobs, RangeLimitWalkerIsReportedAtItsFirstKinematicFrame) {
  const Eigen::Vector3d crossing(0.0, 1.0, 0.0);
  DecisionConfig fast, slow;
  slow.kin_range_upright_score = 0.0;
  fast.kin_entry = false;  // the window's own rule (decision.kin_entry: the next test)
  // The kinematic window opens 0.3 s after the track's birth: one frame of it reports the walker
  // whose box keeps moving ...
  EXPECT_EQ(range_limit_walker_first_report(fast, crossing), 3);
  // ... where kin_score alone needs three frames ...
  EXPECT_EQ(range_limit_walker_first_report(slow, crossing), 5);
  // ... and a box that jumps back and forth on its way (the strip of a static face beside a moving
  // shadow edge looks so) gains nothing from it.
  const int wobbling = range_limit_walker_first_report(slow, crossing, 0.12);
  EXPECT_GT(wobbling, 3);
  EXPECT_EQ(range_limit_walker_first_report(fast, crossing, 0.12), wobbling);
}

/// The first frame at which a box at the range limit, judged by neither point test, is reported
/// dynamic while the drone flies along x at 1 m/s (-1: never within 1.5 s). The box grows along y
/// from 0.1 m to 0.5 m long at its leading end (0.17 m a frame) while its trailing end moves by
/// `trailing` m a frame, then moves whole by `after` m a frame; `depth` and `height` are its other
/// sides.
int growing_box_first_report(const DecisionConfig& dc, double trailing, double after = 0.1,
                             double depth = 0.3, double height = 1.6, int points = 8) {
  return first_dynamic_frame(dc, [&](int k, double) {
    double lo = 8.5, hi = 8.6;
    for (int j = 0; j < k; ++j) {
      const bool growing = hi - lo < 0.5;
      lo += growing ? trailing : after;
      hi = growing ? std::min(hi + 0.17, lo + 0.5) : hi + after;
    }
    return unjudged_box(Eigen::Vector3d(8.0, 0.5 * (lo + hi), 0.5 * height),
                        Eigen::Vector3d(depth, hi - lo, height), points, true);
  });
}

TEST(Dynobs, AWalkerComingIntoRangeIsReportedWhileItsBoxStillGrows) {
  DecisionConfig on, off, no_lag;
  off.kin_entry = false;
  no_lag.kin_entry_trailing = 0.0;
  // A walker coming into range is a sliver first and grows at its leading end as it walks (its
  // trailing end moves at 0.4 m/s, its centre at 1 m/s): the window's rigid-translation test
  // waits until the growth has left the window; the window's later boxes report it at once.
  const int late = growing_box_first_report(off, 0.04);
  EXPECT_GT(late, 4);
  EXPECT_EQ(growing_box_first_report(on, 0.04), 2);
  // A static pole growing into range keeps its trailing end where it is: not reported, unless
  // the trailing end's share is 0 (flown at 3 m, 15 false frames in static_only) ...
  EXPECT_EQ(growing_box_first_report(on, 0.0, 0.0), -1);
  EXPECT_EQ(growing_box_first_report(no_lag, 0.0, 0.0), 2);
  // ... nor is the face of a wall (0.08 m deep), a slab taller than a walker, or a box of fewer
  // than kin_entry_min_points points.
  // (each of which the rule would report at once without its own bound).
  DecisionConfig any_depth, any_height, any_points;
  any_depth.kin_entry_min_depth = 0.0;
  any_height.kin_entry_max_height = 3.0;
  any_points.kin_entry_min_points = 5;
  EXPECT_EQ(growing_box_first_report(any_depth, 0.04, 0.1, 0.08), 2);
  EXPECT_EQ(growing_box_first_report(any_height, 0.04, 0.1, 0.3, 2.5), 2);
  EXPECT_EQ(growing_box_first_report(any_points, 0.04, 0.1, 0.3, 1.6, 5), 2);
  EXPECT_EQ(growing_box_first_report(on, 0.04, 0.1, 0.08),
            growing_box_first_report(off, 0.04, 0.1, 0.08));
  EXPECT_EQ(growing_box_first_report(on, 0.04, 0.1, 0.3, 2.5),
            growing_box_first_report(off, 0.04, 0.1, 0.3, 2.5));
  EXPECT_EQ(growing_box_first_report(on, 0.04, 0.1, 0.3, 1.6, 5),
            growing_box_first_report(off, 0.04, 0.1, 0.3, 1.6, 5));
}

TEST(Dynobs, RangeLimitTallBoxIsReportedAtItsFirstKinematicFrame) {
  const Eigen::Vector3d crossing(0.0, 1.0, 0.0);
  DecisionConfig tall, off;
  off.kin_range_tall_height = 0.0;
  tall.kin_early_span = off.kin_early_span = 0.0;  // the window's own rule (see the next test)
  // A cuboid 1.4 m tall seen by 20 points coming into range: one frame, where kin_score needs
  // three ...
  const Eigen::Vector3d cuboid(1.0, 0.8, 1.4), low_face(1.5, 0.3, 0.6);
  EXPECT_EQ(range_limit_walker_first_report(tall, crossing, 0.0, cuboid, 20), 3);
  EXPECT_EQ(range_limit_walker_first_report(off, crossing, 0.0, cuboid, 20), 5);
  // ... not with fewer than kin_range_min_points (15) ...
  EXPECT_EQ(range_limit_walker_first_report(tall, crossing, 0.0, cuboid, 10), -1);
  // ... and a low terrace face moving the same way still needs three.
  EXPECT_EQ(range_limit_walker_first_report(tall, crossing, 0.0, low_face, 20), 5);
}

TEST(Dynobs, RangeLimitTallBoxIsReportedBeforeItsKinematicWindowOpens) {
  const Eigen::Vector3d crossing(0.0, 1.0, 0.0), cuboid(1.0, 0.8, 1.4);
  DecisionConfig early, at_window;
  at_window.kin_early_span = 0.0;
  // Unjudged, it moved 0.2 m in 0.2 s: reported then, a frame before the window opens ...
  EXPECT_EQ(range_limit_walker_first_report(early, crossing, 0.0, cuboid, 20), 2);
  EXPECT_EQ(range_limit_walker_first_report(at_window, crossing, 0.0, cuboid, 20), 3);
  // ... not when it moved less than kin_early_displacement (0.1 m at 0.5 m/s) ...
  const int slow = range_limit_walker_first_report(early, 0.5 * crossing, 0.0, cuboid, 20);
  EXPECT_TRUE(slow < 0 || slow > 2) << slow;
  // ... nor when Algorithm 2 judged most of it and found no motion (a static box's cut).
  const int judged = range_limit_walker_first_report(early, crossing, 0.0, cuboid, 20, 0.8);
  EXPECT_TRUE(judged < 0 || judged > 2) << judged;
}

TEST(Dynobs, ABoxGrowingDownwardsIsTheUpperPartOfTheSameObject) {
  Obb top;
  top.center = Eigen::Vector3d(3.0, -2.0, 0.92);
  top.size = Eigen::Vector3d(0.8, 0.1, 0.96);  // z from 0.44 to 1.40
  Obb full = top;
  full.center = Eigen::Vector3d(3.0, -1.7, 0.70);
  full.size = Eigen::Vector3d(0.9, 0.4, 1.40);  // z from 0 to 1.40
  const Obb grown = with_bottom_of(top, full, 0.1);
  EXPECT_DOUBLE_EQ(grown.size.z(), 1.40);
  EXPECT_DOUBLE_EQ(grown.center.z(), 0.70);
  EXPECT_EQ(grown.center.head<2>(), top.center.head<2>());  // only its vertical extent changes
  EXPECT_EQ(grown.size.head<2>(), top.size.head<2>());
  // Tops apart by more than the tolerance, a shorter box now, or the rule off: unchanged.
  Obb lower = full;
  lower.center.z() -= 0.2;
  EXPECT_EQ(with_bottom_of(top, lower, 0.1).size.z(), 0.96);
  EXPECT_EQ(with_bottom_of(full, top, 0.1).size.z(), 1.40);
  EXPECT_EQ(with_bottom_of(top, full, 0.0).size.z(), 0.96);
}

/// The first frame at which a cuboid (1.0 x 0.8 m, 1.4 m tall, 40 points, judged by neither point
/// test) crossing at 1.2 m/s into range is reported, while the drone flies along x at 1 m/s: the
/// range sphere shows its top 0.96 m first, and its box grows down to the ground over three
/// frames.
int cuboid_growing_down_first_report(const DecisionConfig& dc) {
  return first_dynamic_frame(dc, [](int k, double t) {
    const double height = std::min(1.4, 0.96 + 0.15 * k);
    const Eigen::Vector3d centre(8.0, 8.5 + 1.2 * t, 1.4 - 0.5 * height);
    return unjudged_box(centre, Eigen::Vector3d(1.0, 0.8, height), 40, true);
  });
}

TEST(Dynobs, RangeLimitCuboidSeenTopFirstIsReportedAsEarlyAsAWholeOne) {
  DecisionConfig top_first, off;
  off.kin_range_top_tolerance = 0.0;
  // Its first box is its top: compared as reaching down as far, it translated rigidly by 0.24 m
  // at 0.2 s (kin_early_span) ...
  EXPECT_EQ(cuboid_growing_down_first_report(top_first), 2);
  // ... where its height seemed to change by more than kin_size_tolerance until the window's
  // first box was no longer the top alone, and kin_score then needed three frames.
  EXPECT_EQ(cuboid_growing_down_first_report(off), 6);
}

TEST(Dynobs, RangeLimitWalkerStandsOutFromTheDriftByLess) {
  // Walking away at 1.1 m/s, 30 degrees off the drone's course: its box lies 0.064 m from the
  // circle of the drone's drift 0.3 s on and 0.085 m 0.4 s on, beyond kin_range_upright_tolerance
  // (0.05), and passes kin_range_tolerance (0.1) only 0.5 s on (0.106 m).
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  const Eigen::Vector3d away = 1.1 * Eigen::Vector3d(c, s, 0.0);
  DecisionConfig walker, like_any_box;
  like_any_box.kin_range_upright_tolerance = like_any_box.kin_range_tolerance;
  EXPECT_EQ(range_limit_walker_first_report(walker, away), 3);
  EXPECT_EQ(range_limit_walker_first_report(like_any_box, away), 5);
  // A box drifting with the drone (the part of a wall inside the range sphere) is still the drift.
  EXPECT_EQ(range_limit_walker_first_report(walker, Eigen::Vector3d::UnitX()), -1);
}

/// Two walkers start side by side, their boxes 0.1 m apart (one DBSCAN cluster), and walk away
/// from the static sensor at 0.8 m/s, parting at 0.6 m/s. Returns the frames of the second second
/// (frames 10-19) in which each walker has its own dynamic track within 0.4 m.
int frames_both_walkers_tracked(double whole_height) {
  synth::Scene scene;
  const synth::Box a = synth::person({5.0, -0.25}, {0.8, -0.3}, 1);
  const synth::Box b = synth::person({5.0, 0.25}, {0.8, 0.3}, 2);
  scene.boxes = {a, b};
  synth::SensorPath path;
  synth::ScanConfig scan;
  scan.points_per_frame = 12000;
  PipelineConfig cfg;
  cfg.method = Method::Dynobs;
  cfg.split.absorb_whole_height = whole_height;
  Pipeline p(cfg);
  const int frames = 20;
  const Trajectory poses = synth::trajectory(path, 0.0, frames * scan.frame_period + 0.05);
  int both = 0;
  for (int k = 0; k < frames; ++k) {
    const FrameResult r = p.process(synth::cast_frame(scene, path, scan, k), poses);
    if (k < 10) continue;
    int found = 0;
    for (const synth::Box* w : {&a, &b}) {
      for (const Track& t : r.tracks) {
        if (t.label == ObjectLabel::Dynamic &&
            (t.box.center - w->center_at(r.time)).head<2>().norm() < 0.4) {
          ++found;
          break;
        }
      }
    }
    both += found == 2;
  }
  return both;
}

TEST(Dynobs, TwoWalkersWhoStartTogetherAreTrackedApart) {
  // With split.absorb_whole_height the second walker, a whole body standing inside the first
  // one's grown track box, is not absorbed as a fragment once the two clusters part. Without it,
  // one track's box grows with both and takes the second walker every frame.
  const int kept_apart = frames_both_walkers_tracked(1.6);
  const int absorbed = frames_both_walkers_tracked(0.0);
  EXPECT_GE(kept_apart, 8);
  EXPECT_LE(absorbed, 2);
}

TEST(Dynobs, AnUprightBodyHasDepthAndABoxFaceHasNot) {
  Obb walker, face;
  walker.size = Eigen::Vector3d(0.5, 0.2, 1.7);
  face.size = Eigen::Vector3d(0.6, 0.05, 1.8);
  EXPECT_TRUE(upright_body(walker, 1.6, 0.8, 0.1));
  EXPECT_FALSE(upright_body(face, 1.6, 0.8, 0.1));
  EXPECT_TRUE(upright_compact(face, 1.6, 0.8));
  EXPECT_FALSE(upright_body(walker, 1.8, 0.8, 0.1));  // not tall enough
}

/// A static box's settled track (one frame of false motion, then static) beside a walker-sized
/// mover whose track is dynamic, walking along the box's face 0.4 m from it at 1 m/s. At 0.8 s the
/// mover goes behind the box: its track's nearest cluster is now a sliver at (`sliver_x`, 0.45),
/// scoring -0.5 (a few points, no motion). How many frames of the following 1.2 s the mover's
/// track is still reported dynamic.
int hidden_mover_frames_dynamic(double sliver_x, double margin) {
  DecisionConfig dc;
  dc.inside_static_margin = margin;
  // The still sliver, walker-sized in the track's box, would also be let go by the stop rule
  // (decision.stop_by_box) from its fourth frame: off, so that the margin is what is tested.
  dc.stop_by_box = false;
  return frames_reported_dynamic(dc, 8, 1, [&](int k, double t) {
    const TrackMeasurement box =
        scored_box(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(1.0, 1.0, 2.0), 300,
                   k == 0 ? 1.0 : -2.0, k == 0 ? Evidence::Moving : Evidence::Static);
    if (k >= 8)
      return std::vector<TrackMeasurement>{
          box, scored_box(Eigen::Vector3d(sliver_x, 0.45, 0.8), Eigen::Vector3d(0.05, 0.3, 1.2), 12,
                          -0.5, Evidence::Unknown)};
    return std::vector<TrackMeasurement>{
        box, scored_box(Eigen::Vector3d(-0.9, 1.5 - t, 0.8), Eigen::Vector3d(0.5, 0.5, 1.6), 120,
                        2.0, Evidence::Moving)};
  });
}

TEST(Dynobs, AMoverHiddenBehindABoxDoesNotLeaveItsTrackOnTheBox) {
  // The sliver lies on the box's face, inside its settled track's box: a part of the box. The
  // mover's track, given it, is released within two frames ...
  const int released = hidden_mover_frames_dynamic(-0.5, 0.1);
  EXPECT_LE(released, 2);
  // ... instead of decaying at 0.5 a frame under negative_clamp ...
  const int protected_frames = hidden_mover_frames_dynamic(-0.5, -1.0);
  EXPECT_GE(protected_frames, released + 4);
  // ... which a mover's track still does on a cluster of its own beside the box (an object whose
  // tests fall silent for a moment).
  EXPECT_EQ(hidden_mover_frames_dynamic(-0.9, 0.1), protected_frames);
}

TEST(Dynobs, OverlapsXyComparesTheRotatedBoxesShadows) {
  Obb a, b;
  a.size = Eigen::Vector3d(2.0, 1.0, 2.0);  // x in [-1, 1], y in [-0.5, 0.5]
  b.size = Eigen::Vector3d(1.0, 1.0, 1.0);
  b.center = Eigen::Vector3d(0.0, 1.1, 5.0);  // 0.1 m beside a in y, far above it
  EXPECT_FALSE(overlaps_xy(a, b, 0.05));
  EXPECT_TRUE(overlaps_xy(a, b, 0.15));
  EXPECT_TRUE(overlaps_xy(b, a, 0.15));
  // Turned 90 degrees about z, a reaches 1 m along y: now the two overlap without a margin ...
  a.axes = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(overlaps_xy(a, b, 0.0));
  // ... but not when b lies beyond a's reach along x.
  b.center.x() = 1.6;  // a's x extent is now [-0.5, 0.5], b's [1.1, 2.1]
  EXPECT_FALSE(overlaps_xy(a, b, 0.55));
  EXPECT_TRUE(overlaps_xy(a, b, 0.65));
}

TEST(Dynobs, UprightCompactMeasuresTheVerticalSideWhateverItsAxis) {
  Obb b;
  b.size = Eigen::Vector3d(0.5, 0.3, 1.6);
  EXPECT_TRUE(upright_compact(b, 1.2, 0.8));
  EXPECT_FALSE(upright_compact(b, 1.7, 0.8));
  EXPECT_FALSE(upright_compact(b, 1.2, 0.4));
  // The same box with its axes permuted (the tall side along the first axis) ...
  Obb p;
  p.size = Eigen::Vector3d(1.6, 0.5, 0.3);
  p.axes.col(0) = Eigen::Vector3d::UnitZ();
  p.axes.col(1) = Eigen::Vector3d::UnitX();
  p.axes.col(2) = Eigen::Vector3d::UnitY();
  EXPECT_TRUE(upright_compact(p, 1.2, 0.8));
  // ... and a box lying down is not upright.
  Obb lying;
  lying.size = Eigen::Vector3d(1.6, 0.5, 0.3);
  EXPECT_FALSE(upright_compact(lying, 1.2, 0.8));
}

/// Whether a track at the range limit is still listed after 1.5 s. It starts with some motion
/// evidence (two frames of +0.6), then only the free-space test judges it and finds no free space
/// (-0.4 a frame); its box, of too few points for kinematic evidence, moves at `speed` along `dir`
/// while the drone flies along x at 1 m/s. A track whose evidence falls to 0 is not listed.
bool listed_after_free_space_silence(double speed, const Eigen::Vector3d& dir, bool moving_floor) {
  DecisionConfig dc;
  dc.free_only_moving = moving_floor;
  dc.kin_range_upright_min_points = 0;  // no kinematic evidence for its few points either
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  bool listed = false;
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d sensor(t, 0.0, 2.0);
    std::vector<TrackMeasurement> m{unjudged_box(Eigen::Vector3d(11.0, 3.0, 0.85) + speed * t * dir,
                                                 Eigen::Vector3d(0.4, 0.3, 1.6), 10, true)};
    m[0].score = k < 2 ? 0.6 : -0.4;
    m[0].evidence = k < 2 ? Evidence::Moving : Evidence::Unknown;
    tracker.predict(t);
    tracker.update(t, m, sensor);
    listed = !tracker.tracks(t).empty();
  }
  return listed;
}

TEST(Dynobs, FreeSpaceSilenceDoesNotSinkAMoverAtTheRangeLimit) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  // A walker walking away at the range limit moves into space its own body hid: the free-space
  // test cannot see it move. While its box moves in a way the drone does not explain, that silence
  // does not lower its evidence ...
  EXPECT_TRUE(listed_after_free_space_silence(1.5, y, true));
  EXPECT_FALSE(listed_after_free_space_silence(1.5, y, false));
  // ... but the part of a static surface inside the range sphere, sliding with the drone, sinks.
  EXPECT_FALSE(listed_after_free_space_silence(1.0, x, true));
  EXPECT_FALSE(listed_after_free_space_silence(0.0, x, true));
}

/// The frame at which a box crossing at 1.2 m/s at the range limit, judged by neither point test,
/// is first reported dynamic, with frame k stamped 0.1 k - jitter(k) (-1: never within 1.5 s).
template <class Jitter>
int first_dynamic_frame(Jitter jitter) {
  DecisionConfig dc;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k - jitter(k);
    const Eigen::Vector3d sensor(t, 0.0, 2.0);
    std::vector<TrackMeasurement> m(1);
    m[0].box.center = Eigen::Vector3d(8.0, 8.5, 0.5) + 1.2 * t * Eigen::Vector3d::UnitY();
    m[0].box.size = Eigen::Vector3d(0.5, 0.3, 0.8);
    m[0].centroid = m[0].box.center;
    m[0].points = 40;
    m[0].range_limit = true;
    tracker.predict(t);
    tracker.update(t, m, sensor);
    for (const Track& tr : tracker.tracks(t))
      if (tr.label == ObjectLabel::Dynamic) return k;
  }
  return -1;
}

TEST(Dynobs, KinematicWindowCountsFramesDespiteFrameTimeJitter) {
  // A frame's time is its last return's: it falls a fraction of a millisecond short of 0.1 k when
  // the last rays of the frame return nothing. The kinematic window (0.3 s of the 0.5 s) must
  // still open at the third frame after birth, not one frame later.
  const int exact = first_dynamic_frame([](int) { return 0.0; });
  const int jittered = first_dynamic_frame([](int k) { return 1e-4 * ((7 * k) % 5); });
  ASSERT_GT(exact, 0);
  EXPECT_EQ(jittered, exact);
  EXPECT_EQ(first_dynamic_frame([](int k) { return k == 3 ? 3e-5 : 0.0; }), exact);
}

/// Frames after t = 2 s, in a 3.5 s run at 10 Hz, in which the one track fed `frame(k, t)` (a box
/// with no kinematic evidence: only its frame score and the stop rule decide) is not reported
/// dynamic.
template <typename Frame>
int frames_not_dynamic_after_2s(const DecisionConfig& dc, Frame&& frame) {
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  int not_dynamic = 0;
  for (int k = 0; k <= 35; ++k) {
    const double t = 0.1 * k;
    std::vector<TrackMeasurement> m(1, frame(k, t));
    m[0].centroid = m[0].box.center;
    m[0].points = 150;
    m[0].judged = 0.0;
    m[0].evidence = m[0].score > 0.0 ? Evidence::Moving : Evidence::Unknown;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0.0, 0.0, 2.0));
    const std::vector<Track> tracks = tracker.tracks(t);
    EXPECT_EQ(tracks.size(), 1u) << t;
    if (t > 2.0 + 1e-9 && (tracks.empty() || tracks[0].label != ObjectLabel::Dynamic))
      ++not_dynamic;
  }
  return not_dynamic;
}

/// A box of `size` standing on the ground at x along the line y = 5, with frame score `score`.
TrackMeasurement box_at(double x, const Eigen::Vector3d& size, double score) {
  TrackMeasurement m;
  m.box.center = Eigen::Vector3d(x, 5.0, 0.5 * size.z());
  m.box.size = size;
  m.score = score;
  return m;
}

/// Its box moves along x at 1 m/s for 2 s with motion evidence (reported from the second frame),
/// then, with no more point evidence, either turns round and walks back at 1 m/s, or jumps back
/// 0.6 m and stands there (a track left on a static box by the object it was fused with).
int frames_not_dynamic_after_2s(bool turns, double turn_window) {
  DecisionConfig dc;
  dc.turn_window = turn_window;
  // Its box's rigid translation alone would keep it dynamic too (decision.kin_walker_min_points:
  // no point of it is judged): off, so that the turn rule is what is tested.
  dc.kin_walker_min_points = 0;
  return frames_not_dynamic_after_2s(dc, [&](int, double t) {
    const bool before = t <= 2.0 + 1e-9;
    return box_at(before  ? t
                  : turns ? 4.0 - t
                          : 1.4,
                  Eigen::Vector3d(0.5, 0.4, 1.7), before ? 1.0 : 0.0);
  });
}

TEST(Dynobs, AWalkerTurningRoundStaysDynamicWhileItsFilterCatchesUp) {
  // The filtered velocity passes through zero for a few frames after the turn: the stop rule
  // alone reports the walker stopped; its box, still moving, keeps it dynamic.
  EXPECT_GT(frames_not_dynamic_after_2s(true, 0.0), 0);
  EXPECT_EQ(frames_not_dynamic_after_2s(true, 0.2), 0);
  // A box that jumps back once and then stands is not kept: it stops as soon as without the rule
  // (without the rule's test of every step, one frame later).
  const int standing = frames_not_dynamic_after_2s(false, 0.0);
  EXPECT_GT(standing, 0);
  EXPECT_EQ(frames_not_dynamic_after_2s(false, 0.2), standing);
}

/// The same, when its box of `size` moves along x at `speed` for 2 s and then turns round at once,
/// its points passing the motion test all the way (frame score +1, below evidence_on). Its x extent
/// swings by 0.3 m every other frame pair, as a walker's legs do, so its ends do not both follow
/// the box over turn_window (0.2 s).
int frames_stopped_after_a_turn(double turn_recent_window, const Eigen::Vector3d& size,
                                double speed, bool stop_by_box = false) {
  DecisionConfig dc;
  dc.turn_recent_window = turn_recent_window;
  dc.stop_by_box = stop_by_box;
  return frames_not_dynamic_after_2s(dc, [&](int k, double t) {
    TrackMeasurement m = box_at(speed * (t <= 2.0 + 1e-9 ? t : 4.0 - t), size, 1.0);
    m.box.size.x() += (k / 2) % 2 == 0 ? 0.0 : 0.3;
    return m;
  });
}

TEST(Dynobs, AWalkerWhosePointsStillMoveIsTurningNotStopped) {
  const Eigen::Vector3d walker(0.5, 0.4, 1.7);
  // Without the rule the filter's pass through v = 0 reports the walker stopped.
  EXPECT_GT(frames_stopped_after_a_turn(0.0, walker, 1.0), 0);
  EXPECT_EQ(frames_stopped_after_a_turn(0.5, walker, 1.0), 0);
  // Not for a walker-sized track that never moved fast (a static object once reported) ...
  const int slow = frames_stopped_after_a_turn(0.0, walker, 0.2);
  EXPECT_GT(slow, 0);
  EXPECT_EQ(frames_stopped_after_a_turn(0.5, walker, 0.2), slow);
  // ... nor for a box that is not walker-sized (a low sliver of a face).
  const Eigen::Vector3d sliver(0.6, 0.05, 0.5);
  const int sliver_stopped = frames_stopped_after_a_turn(0.0, sliver, 1.0);
  EXPECT_GT(sliver_stopped, 0);
  EXPECT_EQ(frames_stopped_after_a_turn(0.5, sliver, 1.0), sliver_stopped);
  // decision.stop_by_box does not take a walker turning round for one who stops, down to the
  // slowest walkers of the shipped scenes (0.5 m/s; the filter's speed stops that one anyway, as
  // turn_recent_speed is above it).
  for (double v : {0.5, 0.7, 1.0, 1.5}) {
    EXPECT_EQ(frames_stopped_after_a_turn(0.5, walker, v, true),
              frames_stopped_after_a_turn(0.5, walker, v, false))
        << v << " m/s";
  }
  EXPECT_EQ(frames_stopped_after_a_turn(0.5, walker, 0.7, true), 0);
}

/// A walker's box moves along x at 1.2 m/s for 2 s, its points showing motion (frame score +1),
/// then stops where it is, its points showing none (frame score -2): the frames of the 1.5 s after
/// the stop in which it is still reported dynamic.
int frames_dynamic_after_stopping(double stationary_window) {
  DecisionConfig dc;
  dc.stationary_window = stationary_window;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  int dynamic = 0;
  for (int k = 0; k <= 35; ++k) {
    const double t = 0.1 * k;
    const bool before = t <= 2.0 + 1e-9;
    std::vector<TrackMeasurement> m(
        1, box_at(1.2 * (before ? t : 2.0), Eigen::Vector3d(0.5, 0.4, 1.7), before ? 1.0 : -2.0));
    m[0].centroid = m[0].box.center;
    m[0].points = 150;
    m[0].judged = 1.0;
    m[0].evidence = before ? Evidence::Moving : Evidence::Static;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0.0, 0.0, 2.0));
    for (const Track& tr : tracker.tracks(t))
      if (t > 2.0 + 1e-9 && tr.label == ObjectLabel::Dynamic) ++dynamic;
  }
  return dynamic;
}

TEST(Dynobs, AWalkerWhoStopsIsLetGoOnceItsBoxStandsStill) {
  // Over the 0.5 s kinematic window the box still moved, so its "no motion" counts for little
  // (decision.negative_clamp) and its evidence drains slowly; over the last 0.2 s it stood still,
  // so the frame counts in full (decision.stationary_window).
  const int window = frames_dynamic_after_stopping(0.0);
  const int recent = frames_dynamic_after_stopping(0.2);
  EXPECT_LT(recent, window);
  EXPECT_LE(recent, 3);  // let go within 0.3 s of the stop
}

/// What a walker who stops and walks on shows the tracker (crossing_stop_go's walker 3): its box
/// moves along x at 1.2 m/s for 2 s (frame score +2), stands for 1.5 s, 2 cm of jitter frame to
/// frame, and walks on. For the first 0.4 s of the stand its legs still close, so its points pass
/// the motion test (+1); then they show none (-2). Walking on, its points show motion at once (+1,
/// then +2 from the third frame). With Stand::Hiding, it is going out of sight instead, its box
/// pinned at an occluder's edge: its 150 points fall to 60 % each frame of the stand. With
/// Stand::Passed, another walker passes in front of it 0.4-0.6 s into the stand: 60 of its points
/// are seen, and they show the passer's motion (+1). With Stand::Fidgets, its legs swing once
/// 0.9 s into the stand (+1), its box staying where it is.
enum class Stand { Still, Hiding, Passed, Fidgets };

struct StopAndGo {
  int dynamic_while_standing = 0;  ///< frames reported dynamic in the stand's first 0.7 s
  int dynamic_late = 0;            ///< ... and in the rest of it
  int missed_walking_on = 0;       ///< frames not reported dynamic in the 0.5 s after it
};

StopAndGo stop_and_go(const DecisionConfig& dc, Stand stand = Stand::Still) {
  const bool hiding = stand == Stand::Hiding;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  StopAndGo out;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    const bool walking = t <= 2.0 + 1e-9, standing = !walking && t <= 3.5 + 1e-9;
    const double x = walking    ? 1.2 * t
                     : standing ? 2.4 + (k % 2 == 0 ? 0.02 : 0.0)
                                : 2.4 + 1.2 * (t - 3.5);
    double score = 2.0;
    if (standing) score = t <= 2.4 + 1e-9 ? 1.0 : -2.0;
    if (!walking && !standing && t <= 3.7 + 1e-9) score = 1.0;
    const bool passed = stand == Stand::Passed && k >= 24 && k <= 26;
    if (passed || (stand == Stand::Fidgets && k == 29)) score = 1.0;
    std::vector<TrackMeasurement> m(1, box_at(x, Eigen::Vector3d(0.5, 0.4, 1.7), score));
    m[0].centroid = m[0].box.center;
    m[0].points = standing && hiding ? static_cast<int>(150 * std::pow(0.6, k - 20)) : 150;
    if (passed) m[0].points = 60;
    m[0].judged = 1.0;
    m[0].evidence = score > 0.0 ? Evidence::Moving : Evidence::Static;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0.0, 0.0, 2.0));
    const std::vector<Track> tracks = tracker.tracks(t);
    const bool dynamic = !tracks.empty() && tracks[0].label == ObjectLabel::Dynamic;
    if (standing) (t <= 2.7 + 1e-9 ? out.dynamic_while_standing : out.dynamic_late) += dynamic;
    if (!walking && !standing && t <= 4.0 + 1e-9) out.missed_walking_on += !dynamic;
  }
  return out;
}

TEST(Dynobs, AWalkerWhoStopsIsLetGoWhileItsLegsSettleAndReportedAgainWhenItWalksOn) {
  DecisionConfig off;
  off.stop_by_box = false;
  off.stopped_floor = off.evidence_min;
  off.turn_recent_window = 0.0;
  const StopAndGo before = stop_and_go(off);
  // Without the rules the settling legs keep it dynamic while they move, and walking on,
  // its evidence climbs back from evidence_min.
  EXPECT_GE(before.dynamic_while_standing, 4);
  EXPECT_GE(before.missed_walking_on, 2);
  // decision.stop_by_box: its median box stood still over two stationary_windows, so its filtered
  // velocity, still decaying, no longer counts: let go 0.2 s after the stop.
  DecisionConfig by_box = off;
  by_box.stop_by_box = true;
  const int by_box_standing = stop_and_go(by_box).dynamic_while_standing;
  EXPECT_LE(by_box_standing, 2);
  // ... also while a walker passing in front hides most of it and lends it motion: once stopped,
  // it stays stopped while its box does.
  EXPECT_EQ(stop_and_go(by_box, Stand::Passed).dynamic_while_standing, by_box_standing);
  // ... but not when its box stands still because it is going out of sight.
  EXPECT_EQ(stop_and_go(by_box, Stand::Hiding).dynamic_while_standing,
            stop_and_go(off, Stand::Hiding).dynamic_while_standing);
  // The turning rule (decision.turn_recent_window: a walker whose points move and who was fast a
  // moment ago) does not hold back the stop by box; it holds back the filter's stop.
  DecisionConfig turning = off;
  turning.turn_recent_window = 0.5;
  EXPECT_GT(stop_and_go(turning).dynamic_while_standing, by_box_standing);
  turning.stop_by_box = true;
  EXPECT_EQ(stop_and_go(turning).dynamic_while_standing, by_box_standing);
  // decision.stopped_floor: walking on, its second frame of motion reports it again (0.4 + 1 + 1
  // reaches evidence_on) ...
  DecisionConfig floor = off;
  floor.stopped_floor = 0.4;
  floor.stopped_on = floor.evidence_on;
  EXPECT_EQ(stop_and_go(floor).missed_walking_on, 1);
  // ... and with decision.stopped_on its first (0.4 + 1), as its box steps ...
  floor.stopped_on = 1.4;
  EXPECT_EQ(stop_and_go(floor).missed_walking_on, 0);
  // ... but not a frame of swinging legs while its box stays.
  EXPECT_EQ(stop_and_go(floor, Stand::Fidgets).dynamic_late, 0);
  floor.stop_by_box_step = 0.0;  // (every step counts: the fidget reports it)
  EXPECT_EQ(stop_and_go(floor, Stand::Fidgets).dynamic_late, 1);
  // The defaults: all three.
  const DecisionConfig defaults;
  EXPECT_EQ(stop_and_go(defaults).dynamic_while_standing, by_box_standing);
  EXPECT_EQ(stop_and_go(defaults).missed_walking_on, 0);
}

/// A walker-sized box reported dynamic for 1.5 s (score +2), let go while it stands (-2 for
/// 0.5 s), then one frame of +1.2: whether that frame reports it again. It moves at `speed` along x
/// while reported.
bool reported_again_after_one_frame(double speed) {
  DecisionConfig dc;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  bool reported = false;
  for (int k = 0; k <= 21; ++k) {
    const double t = 0.1 * k;
    const double score = t <= 1.5 + 1e-9 ? 2.0 : t <= 2.0 + 1e-9 ? -2.0 : 1.2;
    std::vector<TrackMeasurement> m(
        1, box_at(speed * std::min(t, 1.5), Eigen::Vector3d(0.5, 0.4, 1.7), score));
    m[0].centroid = m[0].box.center;
    m[0].points = 150;
    m[0].judged = 1.0;
    m[0].evidence = score > 0.0 ? Evidence::Moving : Evidence::Static;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0.0, 0.0, 2.0));
    const std::vector<Track> tracks = tracker.tracks(t);
    reported = !tracks.empty() && tracks[0].label == ObjectLabel::Dynamic;
  }
  return reported;
}

TEST(Dynobs, OnlyAMoverThatWentSomewhereKeepsTheStoppedFloor) {
  EXPECT_TRUE(reported_again_after_one_frame(1.2));  // walked 1.8 m, stopped, walks on
  // A static pillar falsely reported (pose noise) went nowhere (decision.stopped_min_travel).
  EXPECT_FALSE(reported_again_after_one_frame(0.0));
}

TEST(Dynobs, EndsFollowABoxThatMovesNotOneThatShrinksAtOneEnd) {
  Obb before;
  before.center = Eigen::Vector3d(1.0, 0.0, 0.5);
  before.size = Eigen::Vector3d(0.6, 0.4, 1.0);
  Obb moved = before;
  moved.center.x() += 0.1;
  EXPECT_TRUE(ends_follow(before, moved));
  // The far end stays where it was and the near end recedes by 0.2 m: the centre moves 0.1 m.
  Obb shrunk = before;
  shrunk.center.x() += 0.1;
  shrunk.size.x() -= 0.2;
  EXPECT_FALSE(ends_follow(before, shrunk));
  EXPECT_FALSE(ends_follow(before, before));  // no motion, no direction
}

TEST(Dynobs, SensorDriftIsTheThalesCircleOfTheDronesDisplacement) {
  const Eigen::Vector3d s(0.5, 0.0, 0.0);
  // The drone's displacement projected on any vertical surface lies on the circle ...
  for (double deg = 0.0; deg < 180.0; deg += 15.0) {
    const double a = deg * M_PI / 180.0;
    const Eigen::Vector3d u(std::cos(a), std::sin(a), 0.0);
    EXPECT_FALSE(beyond_sensor_drift(s.dot(u) * u + Eigen::Vector3d(0, 0, 0.3), s, 0.1)) << deg;
  }
  // ... and a displacement off it by more than the tolerance is not drift.
  EXPECT_TRUE(beyond_sensor_drift(Eigen::Vector3d(0.75, 0.0, 0.0), s, 0.1));
  EXPECT_TRUE(beyond_sensor_drift(Eigen::Vector3d(0.0, 0.5, 0.0), s, 0.1));
  EXPECT_TRUE(beyond_sensor_drift(Eigen::Vector3d(-0.2, 0.0, 0.0), s, 0.1));
  EXPECT_FALSE(beyond_sensor_drift(Eigen::Vector3d(0.55, 0.0, 0.0), s, 0.1));
  // A still drone: any displacement beyond the tolerance.
  EXPECT_TRUE(beyond_sensor_drift(Eigen::Vector3d(0.0, 0.15, 0.0), Eigen::Vector3d::Zero(), 0.1));
  EXPECT_FALSE(beyond_sensor_drift(Eigen::Vector3d(0.0, 0.05, 0.0), Eigen::Vector3d::Zero(), 0.1));
}

TEST(Dynobs, HungarianBeatsGreedyOnACrossing) {
  EXPECT_EQ(identity_switches(true), 0);
  EXPECT_GT(identity_switches(false), 0);
}

/// A walker at 1.5 m/s along x whose box centre rises 0.5 m/s as more of it comes into view
/// (legs, then torso): the reported velocity after 1 s, with decision.horizontal_velocity on/off.
Eigen::Vector3d reported_velocity(bool horizontal) {
  DecisionConfig dc;
  dc.horizontal_velocity = horizontal;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  Eigen::Vector3d v = Eigen::Vector3d::Constant(std::nan(""));
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    std::vector<TrackMeasurement> m(1);
    m[0].box.center = Eigen::Vector3d(1.5 * t, 3.0, 0.4 + 0.5 * t);
    m[0].box.size = Eigen::Vector3d(0.5, 0.4, 0.8 + 1.0 * t);
    m[0].centroid = m[0].box.center;
    m[0].evidence = Evidence::Moving;
    m[0].score = 2.0;
    m[0].points = 80;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0, -5, 1.5));
    for (const Track& tr : tracker.tracks(t))
      if (tr.label == ObjectLabel::Dynamic) v = tr.velocity;
  }
  return v;
}

TEST(Dynobs, GroundBoundTracksReportHorizontalVelocity) {
  const Eigen::Vector3d on = reported_velocity(true), off = reported_velocity(false);
  ASSERT_TRUE(on.allFinite());
  ASSERT_TRUE(off.allFinite());
  EXPECT_EQ(on.z(), 0.0);
  EXPECT_GT(off.z(), 0.1);  // the filter's own v_z follows the rising centre (clamped at 0.3)
  EXPECT_NEAR(on.x(), 1.5, 0.3);
  EXPECT_EQ(on.x(), off.x());  // only the output changes
  EXPECT_EQ(on.y(), off.y());
}

/// A track walking at 1.5 m/s along x whose box centre swings 0.1 m ahead and behind with the
/// limbs every frame while its centroid moves steadily: the mean error of the reported velocity
/// over frames 2-10, with decision.centroid_velocity on/off, for a walker-sized box (footprint
/// 0.5 m) or a cuboid-sized one (1.2 m).
double swinging_velocity_error(bool centroid_velocity, double footprint) {
  DecisionConfig dc;
  dc.centroid_velocity = centroid_velocity;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k, swing = k % 2 == 0 ? 0.1 : -0.1;
    std::vector<TrackMeasurement> m(1);
    m[0].box.center = Eigen::Vector3d(1.5 * t + swing, 3.0, 0.85);
    m[0].box.size = Eigen::Vector3d(footprint + 2.0 * std::abs(swing), 0.4, 1.7);
    m[0].centroid = Eigen::Vector3d(1.5 * t, 2.9, 0.9);
    m[0].evidence = Evidence::Moving;
    m[0].score = 2.0;
    m[0].points = 80;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0, -5, 1.5));
    const std::vector<Track> tracks = tracker.tracks(t);
    if (k < 2 || tracks.size() != 1) continue;
    sum += (tracks[0].velocity - Eigen::Vector3d(1.5, 0.0, 0.0)).norm();
    ++n;
  }
  return n == 9 ? sum / n : std::nan("");
}

TEST(Dynobs, AWalkerReportsItsCentroidsVelocityAndACuboidItsBoxs) {
  const double walker_on = swinging_velocity_error(true, 0.5);
  const double walker_off = swinging_velocity_error(false, 0.5);
  ASSERT_TRUE(std::isfinite(walker_on) && std::isfinite(walker_off));
  EXPECT_LT(walker_on, 0.12);              // the steady centroid: only the start-up lag (0.09 m/s)
  EXPECT_GT(walker_off, 2.0 * walker_on);  // the swinging box: 0.25 m/s
  // A box too wide for a walker keeps its box filter's velocity.
  EXPECT_EQ(swinging_velocity_error(true, 1.2), swinging_velocity_error(false, 1.2));
}

/// Fraction of the true ground points labelled ground, and the obstacle points more than 0.15 m
/// above the true ground that were labelled ground (the bottom strip within the inlier threshold
/// of any ground model is not counted).
struct GroundScore {
  double ground_recall = 0;
  long raised_as_ground = 0, raised = 0;
};

GroundScore score_ground(const synth::Scene& scene, const synth::SensorPath& path, bool local) {
  synth::ScanConfig sc;
  const Trajectory poses = synth::trajectory(path, 0.0, 0.25);
  const Scan s = synth::cast_frame(scene, path, sc, 0);
  std::vector<Eigen::Vector3f> world;
  std::vector<std::int32_t> labels;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Pose p = poses.at(s.stamp + s.time[i]);
    world.push_back((p.q * s.points[i].cast<double>() + p.p).cast<float>());
    labels.push_back(s.label[i]);
  }
  std::vector<std::uint8_t> g;
  if (local) {
    LocalGround(GroundConfig{}).segment(world, g);
  } else {
    GroundSegmenter(GroundConfig{}).segment(world, g);
  }
  GroundScore out;
  long gt = 0, hit = 0;
  for (std::size_t i = 0; i < world.size(); ++i) {
    if (labels[i] == kGtGround) {
      ++gt;
      hit += g[i];
    } else if (world[i].z() - scene.ground_at(world[i].x()) > 0.15) {
      ++out.raised;
      out.raised_as_ground += g[i];
    }
  }
  out.ground_recall = static_cast<double>(hit) / gt;
  return out;
}

TEST(Dynobs, LocalGroundFollowsABreakOfSlopeThatOnePlaneCannot) {
  // Flat ground up to x = 3 m, then 15 degrees down-hill; a crate stands on the slope; the
  // sensor is pitched down about 29 degrees.
  synth::Scene scene;
  scene.ground_break_x = 3.0;
  scene.ground_slope_x = -std::tan(15.0 * M_PI / 180.0);
  synth::Box crate;
  crate.center = Eigen::Vector3d(6.0, 0.0, scene.ground_at(6.5) + 0.5);
  crate.size = Eigen::Vector3d(1.0, 1.0, 1.0);
  scene.boxes.push_back(crate);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(0.0, 0.0, 1.5);
  path.pitch = 0.5;
  const GroundScore local = score_ground(scene, path, true);
  const GroundScore plane = score_ground(scene, path, false);
  std::printf("ground recall: local %.3f, one plane %.3f\n", local.ground_recall,
              plane.ground_recall);
  EXPECT_GT(local.ground_recall, 0.75);
  ASSERT_GT(local.raised, 150);
  EXPECT_EQ(local.raised_as_ground, 0);
  // The paper's single plane on the same frame keeps only one of the two parts.
  EXPECT_LT(plane.ground_recall, local.ground_recall - 0.1);
}

TEST(Dynobs, LocalGroundClimbsAStepButNotABoxTop) {
  synth::Scene scene;
  synth::Box step;  // a 15 cm kerb: the ground continues on top of it
  step.center = Eigen::Vector3d(6.0, 0.0, 0.075);
  step.size = Eigen::Vector3d(6.0, 12.0, 0.15);
  scene.boxes.push_back(step);
  synth::Box crate;  // a 60 cm crate on the low side
  crate.center = Eigen::Vector3d(2.0, 1.5, 0.3);
  crate.size = Eigen::Vector3d(0.8, 0.8, 0.6);
  scene.boxes.push_back(crate);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(-1.0, 0.0, 1.8);
  path.pitch = 0.3;
  synth::ScanConfig sc;
  const Trajectory poses = synth::trajectory(path, 0.0, 0.25);
  const Scan s = synth::cast_frame(scene, path, sc, 0);
  std::vector<Eigen::Vector3f> world;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Pose p = poses.at(s.stamp + s.time[i]);
    world.push_back((p.q * s.points[i].cast<double>() + p.p).cast<float>());
  }
  LocalGround lg(GroundConfig{});
  std::vector<std::uint8_t> g;
  lg.segment(world, g);
  long kerb_top = 0, kerb_top_ground = 0, crate_top = 0, crate_top_ground = 0;
  for (std::size_t i = 0; i < world.size(); ++i) {
    const Eigen::Vector3f& p = world[i];
    if (p.x() > 3.2 && std::abs(p.z() - 0.15f) < 0.01f) {
      ++kerb_top;
      kerb_top_ground += g[i];
    }
    if (std::abs(p.x() - 2.0f) < 0.35f && std::abs(p.y() - 1.5f) < 0.35f && p.z() > 0.55f) {
      ++crate_top;
      crate_top_ground += g[i];
    }
  }
  ASSERT_GT(kerb_top, 200);
  ASSERT_GT(crate_top, 20);
  EXPECT_GT(kerb_top_ground, 0.85 * kerb_top);
  EXPECT_EQ(crate_top_ground, 0);
  double z = 0;
  ASSERT_TRUE(lg.height_at(6.0, 0.0, z));
  EXPECT_NEAR(z, 0.15, 0.05);
}

TEST(Dynobs, TiltedStaticSensorOverSlopedGroundReportsNothing) {
  // The real-data case: a static AVIA-pattern sensor pitched down over a slope, nothing moving.
  synth::Scene scene;
  scene.ground_break_x = 2.0;
  scene.ground_slope_x = -std::tan(10.0 * M_PI / 180.0);
  synth::Box rock;
  rock.center = Eigen::Vector3d(6.0, -1.0, scene.ground_at(6.0) + 0.4);
  rock.size = Eigen::Vector3d(1.2, 0.9, 0.8);
  scene.boxes.push_back(rock);
  synth::SensorPath path;
  path.p0 = Eigen::Vector3d(0.0, 0.0, 2.0);
  path.pitch = 0.4;
  const FreeCount n = run_static(scene, path, 30, true);
  EXPECT_EQ(n.dynamic_tracks, 0);
  EXPECT_LT(n.dynamic_points, n.points / 50);  // < 2 % of the points
}

/// A box at the range limit that barely seems to move (its visible part grows as it slides), seen
/// by the free-space test alone (no point judged by Algorithm 2, score -1.5) in `silent` frames
/// starting at frame `first`, then judged moving by Algorithm 2 (+1 a frame). Returns the first
/// frame its track is reported dynamic, or -1 within 1.5 s.
int first_dynamic_frame(bool range_limit, int first, int silent, double free_only_clamp = 0.0) {
  DecisionConfig dc;
  dc.free_only_clamp = free_only_clamp;
  Tracker tracker(TrackerConfig{}, Tracker::Model::RigidBody, &dc);
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    std::vector<TrackMeasurement> m(1);
    m[0].box.center = Eigen::Vector3d(11.0, 0.01 * k, 0.7);
    m[0].box.size = Eigen::Vector3d(0.8, 1.0, 1.4);
    m[0].centroid = m[0].box.center;
    const bool free_only = k >= first && k < first + silent;
    m[0].evidence = free_only ? Evidence::Static : k < first ? Evidence::Unknown : Evidence::Moving;
    m[0].score = free_only ? -1.5 : k < first ? 0.0 : 1.0;
    m[0].judged = free_only ? 0.0 : 1.0;
    m[0].points = 50;
    m[0].range_limit = range_limit;
    tracker.predict(t);
    tracker.update(t, m, Eigen::Vector3d(0, 0, 2));
    for (const Track& tr : tracker.tracks(t))
      if (tr.label == ObjectLabel::Dynamic) return k;
  }
  return -1;
}

TEST(Dynobs, FreeSpaceSilenceAtTheRangeLimitDoesNotHoldBackAYoungTrack) {
  // An object coming into range, whose background lies beyond it, shows no free space whether it
  // moves or not: while its track is young that silence does not count against it ...
  EXPECT_EQ(first_dynamic_frame(true, 0, 3), 4);
  EXPECT_EQ(first_dynamic_frame(true, 0, 3, /*free_only_clamp=*/2.0), -1);  // the old behaviour
  // ... elsewhere in range it does (the same frames then need a third Algorithm 2 pass and more),
  EXPECT_EQ(first_dynamic_frame(false, 0, 3), -1);
  // ... and so it does on an older track (past decision.free_only_age).
  EXPECT_EQ(first_dynamic_frame(true, 6, 3), -1);
  EXPECT_EQ(first_dynamic_frame(false, 6, 3), -1);
}

}  // namespace
}  // namespace dynobs
