// Long runs (issue 13, item 4): the simulated clock is steps × timestep and never drifts, and a
// run past 1200 s — simulated, perceived and scored frame by frame as `dynobs run` does — reaches
// its end. A coarse step and a sparse LiDAR keep it to seconds.
#include <gtest/gtest.h>

#include "dynobs/perception/pipeline.hpp"
#include "dynobs/sim/simulation.hpp"

using namespace dynobs::sim;

namespace {

SimConfig long_sparse_run(double duration) {
  SimConfig s;
  s.name = "long";
  s.scene = std::string(DYNOBS_SOURCE_DIR) + "/scenes/table2_world.xml";
  s.duration = duration;
  s.timestep = 0.01;
  s.seed = 3;
  s.lidar.points_per_frame = 50;
  s.drone.path = {{-3, 0, 2}, {3, 0, 2}};
  s.drone.loop = true;
  ActorSpec walker;
  walker.id = 1;
  walker.kind = "pedestrian";
  walker.motion.type = MotionSpec::Type::Waypoints;
  walker.motion.points = {{-1.5, -2}, {-1.5, 2}};
  walker.motion.mode = "back_and_forth";
  s.actors.push_back(walker);
  return s;
}

}  // namespace

TEST(SimLongRun, TheClockIsStepsTimesTheStepAndNeverDrifts) {
  // MuJoCo's running sum of 0.01 s steps is 1199.9999999990537 after 120000 steps.
  const SimConfig s = long_sparse_run(1201);
  World world(s);
  for (long k = 1; k <= 120000; ++k) {
    world.step();
    if (k % 10000 == 0) {
      ASSERT_EQ(world.time(), static_cast<double>(k) * 0.01) << k;
    }
  }
  EXPECT_EQ(world.time(), 1200.0);
  EXPECT_EQ(world.sensor_pose().t, 1200.0);
}

TEST(SimLongRun, ARunPast1200sIsPerceivedToItsLastFrame) {
  Simulation simulation(long_sparse_run(1210));
  dynobs::Pipeline pipeline;
  dynobs::Trajectory trajectory;
  std::size_t fed = 0;
  int frames = 0;
  double last_end = 0.0;
  SimFrame frame;
  while (simulation.next_frame(frame)) {
    const auto& poses = simulation.sensor_poses();
    for (; fed < poses.size(); ++fed) trajectory.push(poses[fed]);
    trajectory.trim_before(frame.scan.stamp - 2.0);
    ASSERT_NO_THROW(pipeline.process(frame.scan, trajectory)) << "frame " << frame.scan.index;
    last_end = frame.end_time;
    ++frames;
  }
  EXPECT_EQ(frames, 12100);
  EXPECT_NEAR(last_end, 1210.0, 1e-9);
}
