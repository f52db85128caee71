#include "dynobs/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace dynobs::sim {

namespace {
/// `config` if the simulator can run it (else std::invalid_argument naming the configuration).
const SimConfig& checked(const SimConfig& config) {
  try {
    validate(config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(config.name + ": " + e.what());
  }
  return config;
}
}  // namespace

Simulation::Simulation(const SimConfig& config, int threads)
    : config_(checked(config)), world_(std::make_unique<World>(config)), lidar_cfg_(config.lidar) {
  if (threads > 0) lidar_cfg_.threads = threads;
  steps_per_frame_ = static_cast<int>(std::lround(lidar_cfg_.frame_period / world_->timestep()));
  lidar_ = config.pattern ? std::make_unique<Lidar>(lidar_cfg_, config.seed, *config.pattern)
                          : std::make_unique<Lidar>(lidar_cfg_, config.seed);
  caster_ = std::make_unique<RayCaster>(world_->model());
  caster_->exclude_body(world_->drone_body());
  caster_->update(world_->data());
  // Motion blur over one frame: the actors' poses every motion_stride_ physics steps (at most
  // kMaxMotionStep apart), linearly interpolated by Embree at each ray's time. Each time step
  // costs ~25 µs per frame commit; at 25 ms the interpolation error is below a·h²/8 (7 mm for a
  // shin tip of a 2 m/s walker, a ≈ 90 m/s²; ~0 for the walkers' steady translation), against up
  // to one physics step of motion (10 mm body, 36 mm shin tip) when actors stood at the end of
  // each 5 ms slice.
  constexpr double kMaxMotionStep = 0.025;
  const int max_stride =
      std::max(1, static_cast<int>(std::floor(kMaxMotionStep / world_->timestep() + 1e-9)));
  motion_stride_ = 1;
  for (int d = 1; d <= steps_per_frame_; ++d)
    if (steps_per_frame_ % d == 0 && d <= max_stride) motion_stride_ = d;
  caster_->set_time_steps(steps_per_frame_ / motion_stride_ + 1);
  poses_.push_back(world_->sensor_pose());
  current_.index = 0;
  current_.stamp = 0.0;
}

bool Simulation::step() {
  world_->step();
  ++step_count_;
  const Pose after = world_->sensor_pose();
  poses_.push_back(after);
  // Every motion_stride_-th physics step records the actors' poses as one motion time step of
  // the ray caster; the frame is cast when its last step is done, all rays in one parallel batch:
  // each ray from the sensor pose interpolated at its own time between the two physics steps
  // around it, against the actors interpolated (linearly, by Embree) at the same time.
  const int j = static_cast<int>(step_count_ % steps_per_frame_);
  if (j % motion_stride_ == 0)
    caster_->record(world_->data(), (j == 0 ? steps_per_frame_ : j) / motion_stride_);
  if (j != 0) return false;
  caster_->commit();
  path_.assign(poses_.end() - (steps_per_frame_ + 1), poses_.end());
  lidar_->scan_path(path_, *caster_, world_->geom_labels(), current_);
  caster_->record(world_->data(), 0);  // the next frame starts here

  // The finished frame goes out; current_ takes the buffers of the frame the caller last gave
  // back (take_frame(SimFrame&)), so that frames reuse their memory.
  std::swap(ready_.scan, current_);
  ready_.end_time = after.t;
  ready_.gt = world_->ground_truth();
  std::map<int, int> counts;
  for (auto l : ready_.scan.label)
    if (l >= 1) ++counts[l];
  for (auto& g : ready_.gt) g.visible_points = counts[g.id];
  ++frame_index_;
  current_.points.clear();
  current_.time.clear();
  current_.line.clear();
  current_.label.clear();
  current_.index = frame_index_;
  current_.stamp = static_cast<double>(frame_index_) * lidar_cfg_.frame_period;
  return true;
}

void Simulation::release_poses() {
  // The frame being cast needs the pose at its start and every one after it.
  const std::size_t needed = static_cast<std::size_t>(step_count_ % steps_per_frame_) + 1;
  if (poses_.size() <= needed) return;
  const std::size_t drop = poses_.size() - needed;
  poses_.erase(poses_.begin(), poses_.begin() + static_cast<std::ptrdiff_t>(drop));
  released_ += drop;
}

SimFrame Simulation::take_frame() {
  return std::move(ready_);
}

void Simulation::take_frame(SimFrame& out) {
  std::swap(out, ready_);
}

bool Simulation::done() const {
  return static_cast<double>(frame_index_ + 1) * lidar_cfg_.frame_period > config_.duration + 1e-9;
}

bool Simulation::next_frame(SimFrame& out) {
  if (done()) return false;
  while (!step()) {
  }
  take_frame(out);
  return true;
}

}  // namespace dynobs::sim
