#include "dynobs/sim/simulation.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace dynobs::sim {

LidarConfig scenario_lidar(const Scenario& s) {
  LidarConfig c = lidar_preset(s.sensor_preset);
  for (const auto& [k, v] : s.sensor_overrides) set_lidar_param(c, k, v);
  return c;
}

Simulation::Simulation(const Scenario& scenario, int threads)
    : scenario_(scenario), world_(std::make_unique<World>(scenario)), lidar_cfg_(scenario_lidar(scenario)) {
  if (threads > 0) lidar_cfg_.threads = threads;
  const double ratio = lidar_cfg_.frame_period / world_->timestep();
  steps_per_frame_ = static_cast<int>(std::lround(ratio));
  if (steps_per_frame_ < 1 || std::fabs(ratio - steps_per_frame_) > 1e-6)
    throw std::invalid_argument(scenario.file + ": the LiDAR frame period (" + std::to_string(lidar_cfg_.frame_period) +
                                " s) must be a whole number of physics steps (" +
                                std::to_string(world_->timestep()) + " s)");
  lidar_ = std::make_unique<Lidar>(lidar_cfg_, scenario.seed);
  caster_ = std::make_unique<RayCaster>(world_->model());
  caster_->exclude_body(world_->drone_body());
  caster_->update(world_->data());
  poses_.push_back(world_->sensor_pose());
  current_.index = 0;
  current_.stamp = 0.0;
}

bool Simulation::step() {
  const Pose before = world_->sensor_pose();
  world_->step();
  ++step_count_;
  const Pose after = world_->sensor_pose();
  poses_.push_back(after);
  // The slice [before.t, after.t): actors are in the ray caster at the end of the slice (an offset
  // of at most one physics step, 5 mm at 1 m/s with the default 5 ms step), the sensor pose is
  // interpolated per ray between the two ends.
  caster_->update(world_->data());
  lidar_->scan(before.t, after.t, before, after, *caster_, world_->geom_labels(), current_);
  if (step_count_ % steps_per_frame_ != 0) return false;

  ready_.scan = std::move(current_);
  ready_.end_time = after.t;
  ready_.gt = world_->ground_truth();
  std::map<int, int> counts;
  for (auto l : ready_.scan.label)
    if (l >= 1) ++counts[l];
  for (auto& g : ready_.gt) g.visible_points = counts[g.id];
  ++frame_index_;
  current_ = Scan{};
  current_.index = frame_index_;
  current_.stamp = static_cast<double>(frame_index_) * lidar_cfg_.frame_period;
  return true;
}

SimFrame Simulation::take_frame() { return std::move(ready_); }

bool Simulation::done() const {
  return static_cast<double>(frame_index_ + 1) * lidar_cfg_.frame_period > scenario_.duration + 1e-9;
}

bool Simulation::next_frame(SimFrame& out) {
  if (done()) return false;
  while (!step()) {
  }
  out = take_frame();
  return true;
}

}  // namespace dynobs::sim
