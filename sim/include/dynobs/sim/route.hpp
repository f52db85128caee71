// Kinematic motion of an actor on the ground plane: every motion model (waypoints, bounded random
// walk, constant velocity, standing still, timed pauses) compiles into one piecewise-linear Route.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace dynobs::sim {

/// The state of an actor on its route at one instant.
struct RouteState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double heading = 0.0;   ///< yaw (rad) the actor faces: its direction of travel
  double distance = 0.0;  ///< path length walked so far (drives the gait phase)
};

/// A list of straight legs and waits, each with its start and end time.
class Route {
 public:
  explicit Route(Eigen::Vector2d start = Eigen::Vector2d::Zero(), double heading = 0.0);
  /// Appends a straight leg to `target` at `speed` (m/s, > 0).
  void move_to(const Eigen::Vector2d& target, double speed);
  /// Appends a wait of `duration` seconds at the current position.
  void wait(double duration);
  /// Adds a pause [t, t + duration) in absolute time: the actor freezes, then carries on.
  void add_pause(double t, double duration);
  /// Makes the legs and waits so far repeat for ever (a closed route: it must end where it
  /// starts). A route that takes no time (identical points, no dwell) stays where it is.
  void repeat();
  /// State at absolute time t (clamped to the route's ends).
  RouteState at(double t) const;
  /// Time at which the last leg or wait ends (before pauses are added; one cycle if repeated).
  double end_time() const { return legs_.empty() ? 0.0 : legs_.back().t1; }
  /// Number of legs and waits stored (bounded: a repeated route stores one cycle).
  std::size_t legs() const { return legs_.size(); }
  Eigen::Vector2d end_position() const { return end_; }

 private:
  struct Leg {
    double t0, t1;
    Eigen::Vector2d p0, p1;
    double heading;
    double distance0;
  };
  double motion_time(double t) const;
  Eigen::Vector2d start_, end_;
  double heading0_, heading_;
  double distance_ = 0.0;
  double period_ = 0.0;  // > 0: the legs repeat every period_ seconds (repeat())
  std::vector<Leg> legs_;
  std::vector<std::pair<double, double>> pauses_;  // (start, duration), sorted
};

/// How an actor moves; which fields matter depends on `type`.
struct MotionSpec {
  enum class Type { Static, Waypoints, RandomWalk, ConstantVelocity };
  Type type = Type::Static;
  Eigen::Vector2d start =
      Eigen::Vector2d::Zero();  ///< static / constant velocity / random walk start
  bool has_start = false;       ///< random walk: start given (else random)
  double yaw = 0.0;             ///< initial heading (rad)
  // waypoints
  std::vector<Eigen::Vector2d> points;
  std::string mode = "loop";  ///< once | loop | back_and_forth
  double speed = 1.0;         ///< m/s (waypoints)
  double dwell = 0.0;         ///< s of standing at each waypoint (waypoints)
  // random walk: legs to uniformly drawn points of `region`, speeds in [speed_min, speed_max]
  Eigen::Vector2d region_min = Eigen::Vector2d::Zero(), region_max = Eigen::Vector2d::Zero();
  double speed_min = 0.5, speed_max = 1.5;
  double dwell_min = 0.0, dwell_max = 0.0;  ///< random wait at each reached point
  double min_leg = 1.0;                     ///< shortest leg (m)
  // constant velocity (bounces off `region` when one is given)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  bool bounce = false;
  // timed pauses (absolute time, any motion type): (start, duration)
  std::vector<std::pair<double, double>> pauses;
};

/// A static obstacle's footprint on the ground: a rectangle of half extents `half` turned by `yaw`
/// about `center`, or a disc of radius half.x() when `disc`.
struct Footprint {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  bool disc = false;
  /// Distance from p to the footprint (0 inside).
  double distance(const Eigen::Vector2d& p) const;
  /// True if the segment a-b passes within `clearance` of the footprint.
  bool blocks(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const;
};

/// Walkers keep this far (m) from static obstacles: a person's half width plus a little room.
constexpr double kWalkerClearance = 0.45;

/// The most legs a random walk or a bouncing constant-velocity route may need to cover its
/// duration; beyond it build_route() refuses the motion (its region or legs are too small).
constexpr std::size_t kMaxRouteLegs = 1000000;

/// Another actor that a random walk keeps away from: its route and the radius of its disc on the
/// ground (m).
struct MovingObstacle {
  const Route* route = nullptr;
  double radius = 0.0;
};

/// Room (m) a random walk keeps between its own disc and another actor's.
constexpr double kActorSeparation = 0.1;
/// Time between the checked samples of a random walk's leg against other actors (s).
constexpr double kMoverStep = 0.05;

/// Builds the route of `spec` covering at least [0, duration]; `seed` drives the random walk.
/// Waypoint loops are stored as one repeated cycle, so any duration (and identical or very close
/// points) costs one cycle of memory; std::invalid_argument if a route needs > kMaxRouteLegs.
/// A random walk draws its points and legs clear of `obstacles` (by kWalkerClearance): people walk
/// round boxes, not through them. Waypoint and constant-velocity routes are taken as given (the
/// world refuses one that enters a fixed geom: clearance.hpp). It also keeps its disc of
/// `radius` kActorSeparation clear of every actor of `movers`, at the same times, over each leg and
/// the wait after it: a leg that would meet one is drawn again, and the draws are the same as
/// without `movers` until one would. The walk's own timed pauses are not allowed for.
Route build_route(const MotionSpec& spec, double duration, std::uint64_t seed,
                  const std::vector<Footprint>& obstacles = {},
                  const std::vector<MovingObstacle>& movers = {}, double radius = 0.0);

}  // namespace dynobs::sim
