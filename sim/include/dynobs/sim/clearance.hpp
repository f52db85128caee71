// Actors against the scene's fixed geometry: a waypoint or constant-velocity route is taken as the
// scenario gives it, and nothing in the simulator stops a kinematic actor from going through a
// pillar. Such a scene is not physical (the LiDAR sees one body inside the other), so the world
// refuses it, naming the actor, the geom, the time and the place.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/sim/actor.hpp"
#include "dynobs/sim/route.hpp"

namespace dynobs::sim {

/// A fixed geom of the scene that actors must not enter: its ground footprint and height span.
struct StaticObstacle {
  std::string name;  ///< the geom's name ("geom N" if it has none)
  Footprint footprint;
  double z_lo = 0.0, z_hi = 0.0;
};

/// For a cylinder, capsule, sphere or ellipsoid geom of MuJoCo `size`: its ground disc (f.disc,
/// f.half.x() the radius) and its half height, and true; false for any other type.
bool round_extent(int type, const mjtNum* size, Footprint& f, double& half_height);

/// The world body's box, cylinder, capsule, sphere and ellipsoid geoms, except those named
/// ground* or floor* (walkable ground: ramps, steps, terraces). Planes, meshes and height fields
/// are not included.
std::vector<StaticObstacle> static_obstacles(const mjModel* model);

/// The actor's footprint and height span at route state s: a cuboid's box; a walker's torso and
/// shoulders (0.30 m deep, 0.50 m wide for a 1.75 m person, scaled with its height).
StaticObstacle actor_extent(const ActorSpec& spec, const RouteState& s);

/// The radius of the actor's disc on the ground (m), about its footprint: a walker's half shoulder
/// width (0.25 m at 1.75 m), a cuboid's half diagonal. Random walks keep these discs apart.
double ground_radius(const ActorSpec& spec);

/// How far two footprints overlap (m): the least push along any separating axis that would part
/// them; 0 when they are apart or just touch.
double overlap_depth(const Footprint& a, const Footprint& b);

/// Where an actor first enters an obstacle.
struct Clash {
  std::string geom;
  double t = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double depth = 0.0;  ///< m, the ground overlap
};

/// Overlaps deeper than this (m) on the ground and in height are clashes: touching is allowed.
constexpr double kClashTolerance = 0.02;
/// Time between the samples of a route that are checked (s): 6 cm of travel at 3 m/s.
constexpr double kClashStep = 0.02;

/// The first time in [0, duration] (sampled every kClashStep s) at which `actor` overlaps one of
/// `obstacles` by more than kClashTolerance, or nothing.
std::optional<Clash> first_clash(const Actor& actor, const std::vector<StaticObstacle>& obstacles,
                                 double duration);

/// Where two actors first overlap: the time, and the first actor's centre then.
struct ActorClash {
  double t = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double depth = 0.0;  ///< m, the ground overlap of their extents (actor_extent)
};

/// The first time in [0, duration] (sampled every kClashStep s) at which the extents of `a` and
/// `b` overlap by more than kClashTolerance on the ground and in height, or nothing.
std::optional<ActorClash> first_clash(const Actor& a, const Actor& b, double duration);

}  // namespace dynobs::sim
