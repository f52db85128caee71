#include "dynobs/sim/sim_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dynobs::sim {

void validate(const SimConfig& c) {
  validate(c.lidar);
  if (!(c.timestep > 0.0)) throw std::invalid_argument("timestep: expected a positive step");
  if (!(c.duration > 0.0)) throw std::invalid_argument("duration: expected a positive duration");
  if (c.duration / c.timestep > static_cast<double>(kMaxPhysicsSteps))
    throw std::invalid_argument("duration: " + std::to_string(c.duration) + " s at a " +
                                std::to_string(c.timestep) + " s timestep is more than " +
                                std::to_string(kMaxPhysicsSteps) + " physics steps");
  const double ratio = c.lidar.frame_period / c.timestep;
  if (std::fabs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1)
    throw std::invalid_argument(
        "timestep: the LiDAR frame period (" + std::to_string(c.lidar.frame_period) +
        " s) must be a whole number of physics steps (" + std::to_string(c.timestep) + " s)");
}

}  // namespace dynobs::sim
