// Actors: kinematic obstacles moved along their Route. A pedestrian is an articulated body whose
// limbs swing with a gait phase tied to the distance walked; a cuboid is one box.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "dynobs/perception/types.hpp"
#include "dynobs/sim/route.hpp"
#include "dynobs/sim/sim_config.hpp"

namespace dynobs::sim {

/// One rigid part of an actor's body, as a MuJoCo geom: shape, size parameters and world pose.
struct BodyPart {
  enum class Shape { Box, Sphere, Capsule };
  std::string name;
  Shape shape = Shape::Box;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  ///< MuJoCo size: box half-extents; sphere r; capsule r, half-length
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
};

/// Limb poses of a walking person of `height` at route state `s`; `stride` is the fraction of a
/// full stride amplitude (0 standing, 1 walking at or above normal pace).
std::vector<BodyPart> pedestrian_parts(double height, const RouteState& s, double stride);

/// An actor: its spec and its compiled route.
class Actor {
 public:
  /// A random walk keeps clear of `obstacles` and of the actors `movers` (build_route, with this
  /// actor's ground_radius).
  Actor(const ActorSpec& spec, double duration, std::uint64_t seed,
        const std::vector<Footprint>& obstacles = {},
        const std::vector<MovingObstacle>& movers = {});
  const ActorSpec& spec() const { return spec_; }
  const Route& route() const { return route_; }
  /// The actor's parts at time t (same count and shapes at every t).
  std::vector<BodyPart> parts(double t) const;
  /// Ground truth at time t; `moving` is speed > moving_threshold; visible_points left 0.
  GtObject ground_truth(double t, double moving_threshold) const;

 private:
  double stride_amount(double t) const;
  ActorSpec spec_;
  Route route_;
};

}  // namespace dynobs::sim
