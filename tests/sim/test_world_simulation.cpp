// The simulation loop: frames of the right length, labels that match the geometry hit, ground truth
// that counts the points, and bit-identical output for the same seed.
#include <gtest/gtest.h>

#include <cstring>

#include "dynobs/perception/trajectory.hpp"
#include "dynobs/sim/simulation.hpp"

using namespace dynobs::sim;

namespace {
SimConfig small_scene(std::uint64_t seed) {
  SimConfig s;
  s.name = "small";
  s.scene = std::string(DYNOBS_SOURCE_DIR) + "/scenes/table2_world.xml";
  s.duration = 1.0;
  s.seed = seed;
  s.drone.path = {{-6, 0, 2}, {6, 0, 2}};
  ActorSpec walker;
  walker.id = 1;
  walker.kind = "pedestrian";
  walker.motion.type = MotionSpec::Type::Waypoints;
  walker.motion.points = {{-1.5, -2}, {-1.5, 2}};
  walker.motion.speed = 1.5;
  s.actors.push_back(walker);
  ActorSpec box;
  box.id = 2;
  box.kind = "cuboid";
  box.size = {0.8, 0.8, 1.2};
  box.motion.type = MotionSpec::Type::ConstantVelocity;
  box.motion.start = {-3.5, 1.5};
  box.motion.velocity = {0, -1};
  s.actors.push_back(box);
  return s;
}

std::vector<SimFrame> run(const SimConfig& s, int threads = 0) {
  Simulation sim(s, threads);
  std::vector<SimFrame> frames;
  SimFrame f;
  while (sim.next_frame(f)) frames.push_back(f);
  return frames;
}
}  // namespace

TEST(WorldSimulation, FramesHaveTheSensorsRateAndTiming) {
  Simulation sim(small_scene(1));
  SimFrame f;
  int n = 0;
  while (sim.next_frame(f)) {
    EXPECT_EQ(f.scan.index, n);
    EXPECT_NEAR(f.scan.stamp, 0.1 * n, 1e-9);
    EXPECT_NEAR(f.end_time, 0.1 * (n + 1), 1e-9);
    ASSERT_EQ(f.scan.points.size(), f.scan.time.size());
    ASSERT_EQ(f.scan.points.size(), f.scan.line.size());
    ASSERT_EQ(f.scan.points.size(), f.scan.label.size());
    EXPECT_GT(f.scan.points.size(),
              3000u);  // ground and obstacles; rays above the 12 m walls find nothing
    EXPECT_LE(f.scan.points.size(), 12000u);
    for (float t : f.scan.time) {
      ASSERT_GE(t, 0.0f);
      ASSERT_LT(t, 0.1f + 1e-6f);
    }
    ++n;
  }
  EXPECT_EQ(n, 10);
  EXPECT_EQ(sim.sensor_poses().size(), 201u);  // t = 0 and every 5 ms step
}

TEST(WorldSimulation, LabelsMatchTheGeometryHit) {
  const SimConfig s = small_scene(1);
  Simulation sim(s);
  dynobs::Trajectory traj;
  std::size_t fed = 0;
  SimFrame f;
  int actor_points = 0;
  while (sim.next_frame(f)) {
    for (; fed < sim.sensor_poses().size(); ++fed) traj.push(sim.sensor_poses()[fed]);
    std::map<int, int> count;
    for (std::size_t i = 0; i < f.scan.points.size(); ++i) {
      const auto pose = traj.at(f.scan.stamp + f.scan.time[i]);
      const Eigen::Vector3d w = pose.q * f.scan.points[i].cast<double>() + pose.p;
      const int label = f.scan.label[i];
      if (label == dynobs::kGtGround) {
        ASSERT_NEAR(w.z(), 0.0, 0.1) << "ground point off the ground";
      } else if (label >= 1) {
        ++count[label];
        ++actor_points;
        // Inside the actor's true box at the frame end, grown by its motion within the frame and
        // noise.
        const dynobs::GtObject* g = nullptr;
        for (const auto& o : f.gt)
          if (o.id == label) g = &o;
        ASSERT_NE(g, nullptr);
        const Eigen::Vector3d local = g->q.conjugate() * (w - g->center);
        const Eigen::Vector3d half = 0.5 * g->size + Eigen::Vector3d::Constant(0.1 * 1.5 + 0.1);
        ASSERT_TRUE((local.cwiseAbs().array() <= half.array()).all())
            << "label " << label << " at " << w.transpose();
      }
    }
    for (const auto& g : f.gt) EXPECT_EQ(g.visible_points, count[g.id]);
  }
  EXPECT_GT(actor_points, 200);
}

TEST(WorldSimulation, SameSeedSameBytesAnyThreadCount) {
  const auto a = run(small_scene(3), 1), b = run(small_scene(3), 2), c = run(small_scene(4), 1);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].scan.points.size(), b[k].scan.points.size());
    EXPECT_EQ(0, std::memcmp(a[k].scan.points.data(), b[k].scan.points.data(),
                             a[k].scan.points.size() * sizeof(Eigen::Vector3f)));
    EXPECT_EQ(a[k].scan.time, b[k].scan.time);
    EXPECT_EQ(a[k].scan.label, b[k].scan.label);
    differs |= a[k].scan.points.size() != c[k].scan.points.size() ||
               std::memcmp(a[k].scan.points.data(), c[k].scan.points.data(),
                           a[k].scan.points.size() * sizeof(Eigen::Vector3f)) != 0;
  }
  EXPECT_TRUE(differs) << "another seed must give other noise";
}

TEST(WorldSimulation, RejectsPeriodNotAMultipleOfTheStep) {
  SimConfig s = small_scene(1);
  s.timestep = 0.003;
  EXPECT_THROW(Simulation{s}, std::invalid_argument);
}

TEST(WorldSimulation, EachRaySeesActorsWhereTheyAreAtItsOwnTime) {
  // A cuboid crossing the view at 4 m/s moves 0.4 m within one frame. Without noise, every point
  // that hits it lies on its box at the point's own time (motion distortion of the actors), and
  // many would miss the box taken at the end of the frame.
  SimConfig s = small_scene(1);
  s.actors.resize(1);
  s.actors[0].id = 1;
  s.actors[0].kind = "cuboid";
  s.actors[0].size = {0.6, 0.6, 1.5};
  s.actors[0].face_motion = false;
  s.actors[0].motion = MotionSpec{};
  s.actors[0].motion.type = MotionSpec::Type::ConstantVelocity;
  s.actors[0].motion.start = {-2.5, -3.0};  // 0.1 m clear of box4
  s.actors[0].motion.velocity = {0.0, 4.0};
  s.drone.path = {{-6, 0, 1.5}};
  s.lidar.range_noise_sigma = 0;
  s.lidar.angle_noise_sigma_deg = 0;
  s.lidar.range_resolution = 0;
  Simulation sim(s);
  dynobs::Trajectory traj;
  std::size_t fed = 0;
  SimFrame f;
  int hits = 0, off_at_end = 0;
  while (sim.next_frame(f)) {
    for (; fed < sim.sensor_poses().size(); ++fed) traj.push(sim.sensor_poses()[fed]);
    const Actor& actor = sim.world().actors()[0];
    for (std::size_t i = 0; i < f.scan.points.size(); ++i) {
      if (f.scan.label[i] != 1) continue;
      const double t = f.scan.stamp + f.scan.time[i];
      const auto pose = traj.at(t);
      const Eigen::Vector3d w = pose.q * f.scan.points[i].cast<double>() + pose.p;
      auto outside = [&](const dynobs::GtObject& g, double tol) {
        const Eigen::Vector3d local = g.q.conjugate() * (w - g.center);
        return ((local.cwiseAbs() - 0.5 * g.size).array() > tol).any();
      };
      ASSERT_FALSE(outside(actor.ground_truth(t, 0.2), 0.01))
          << "point at t=" << t << " off its box";
      off_at_end += outside(actor.ground_truth(f.end_time, 0.2), 0.01);
      ++hits;
    }
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(off_at_end, hits / 4) << "the test must be able to tell ray time from frame time";
}

TEST(WorldSimulation, ReleasedPosesChangeNoFrameAndKeepMemoryBounded) {
  // A run that forgets its poses after every frame (dynobs run without --out) casts the very
  // same frames and holds one pose between frames, not one per physics step so far.
  const SimConfig s = small_scene(2);
  Simulation keep(s), release(s);
  SimFrame a, b;
  std::size_t seen = 0;
  while (keep.next_frame(a)) {
    ASSERT_TRUE(release.next_frame(b));
    ASSERT_EQ(release.sensor_poses().size(), 21u);  // the frame's 20 steps and its start
    EXPECT_EQ(release.sensor_poses().back().t, keep.sensor_poses().back().t);
    EXPECT_TRUE(release.sensor_poses().back().p == keep.sensor_poses().back().p);
    seen += release.sensor_poses().size() - (seen == 0 ? 0 : 1);
    release.release_poses();
    EXPECT_EQ(release.sensor_poses().size(), 1u);
    ASSERT_EQ(a.scan.points.size(), b.scan.points.size());
    EXPECT_EQ(std::memcmp(a.scan.points.data(), b.scan.points.data(),
                          a.scan.points.size() * sizeof(a.scan.points[0])),
              0);
    EXPECT_EQ(a.scan.time, b.scan.time);
  }
  EXPECT_FALSE(release.next_frame(b));
  EXPECT_EQ(seen, keep.sensor_poses().size());
  EXPECT_EQ(release.released_poses() + 1, keep.sensor_poses().size());
}
