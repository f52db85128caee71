#include "dynobs/sim/route.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynobs/util/rng.hpp"

namespace dynobs::sim {

double Footprint::distance(const Eigen::Vector2d& p) const {
  if (disc) return std::max(0.0, (p - center).norm() - half.x());
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d d = p - center;
  const Eigen::Vector2d q(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  return (q.cwiseAbs() - half).cwiseMax(0.0).norm();
}

bool Footprint::blocks(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const {
  // The distance from a convex footprint to a point on the segment is convex along it: a ternary
  // search finds its minimum (to a millimetre on legs of tens of metres).
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (distance(a + m1 * (b - a)) < distance(a + m2 * (b - a))) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return distance(a + 0.5 * (lo + hi) * (b - a)) <= clearance;
}

Route::Route(Eigen::Vector2d start, double heading)
    : start_(start), end_(start), heading0_(heading), heading_(heading) {}

void Route::move_to(const Eigen::Vector2d& target, double speed) {
  if (!(speed > 0)) throw std::invalid_argument("route: speed must be > 0");
  const double len = (target - end_).norm();
  if (len < 1e-9) return;
  const double t0 = end_time();
  Leg leg{t0,
          t0 + len / speed,
          end_,
          target,
          std::atan2(target.y() - end_.y(), target.x() - end_.x()),
          distance_};
  legs_.push_back(leg);
  distance_ += len;
  heading_ = leg.heading;
  end_ = target;
}

void Route::wait(double duration) {
  if (!(duration > 0)) return;
  const double t0 = end_time();
  legs_.push_back(Leg{t0, t0 + duration, end_, end_, heading_, distance_});
}

void Route::add_pause(double t, double duration) {
  if (!(duration > 0)) return;
  pauses_.emplace_back(t, duration);
  std::sort(pauses_.begin(), pauses_.end());
}

double Route::motion_time(double t) const {
  // Pauses are in absolute time; each one shifts the rest of the motion later by its duration.
  double shift = 0.0;
  for (const auto& [start, duration] : pauses_) {
    if (t <= start) break;
    shift += std::min(duration, t - start);
  }
  return t - shift;
}

void Route::repeat() {
  if (legs_.empty() || !(end_time() > legs_.front().t0)) return;
  period_ = end_time() - legs_.front().t0;
}

RouteState Route::at(double t) const {
  RouteState s;
  double tau = motion_time(t);
  double laps_distance = 0.0;  // distance of the whole cycles before tau (repeated routes)
  if (period_ > 0.0 && tau >= end_time()) {
    const double laps = std::floor((tau - legs_.front().t0) / period_);
    tau = std::min(tau - laps * period_, std::nextafter(end_time(), 0.0));
    laps_distance = laps * distance_;
  }
  const bool paused = tau < t && std::any_of(pauses_.begin(), pauses_.end(), [t](const auto& p) {
                        return t > p.first && t < p.first + p.second;
                      });
  if (legs_.empty() || tau < legs_.front().t0) {
    s.position = start_;
    s.heading = legs_.empty() ? heading0_ : legs_.front().heading;
    return s;
  }
  if (tau >= legs_.back().t1) {
    s.position = end_;
    s.heading = heading_;
    s.distance = distance_;
    return s;
  }
  auto it = std::upper_bound(legs_.begin(), legs_.end(), tau,
                             [](double v, const Leg& l) { return v < l.t1; });
  const Leg& leg = *it;
  const double a = (leg.t1 > leg.t0) ? (tau - leg.t0) / (leg.t1 - leg.t0) : 1.0;
  s.position = leg.p0 + a * (leg.p1 - leg.p0);
  s.heading = leg.heading;
  s.distance = laps_distance + leg.distance0 + a * (leg.p1 - leg.p0).norm();
  if (!paused && leg.t1 > leg.t0) s.velocity = (leg.p1 - leg.p0) / (leg.t1 - leg.t0);
  return s;
}

namespace {

/// Refuses a motion whose route would need more than kMaxRouteLegs legs.
[[noreturn]] void too_many_legs(const char* motion, double reached, double duration) {
  throw std::invalid_argument(
      std::string(motion) + ": " + std::to_string(kMaxRouteLegs) + " legs cover only " +
      std::to_string(reached) + " s of the " + std::to_string(duration) +
      " s duration (the region, or the legs in it, are too small for the speed)");
}

Route waypoints_route(const MotionSpec& m) {
  if (m.points.empty()) throw std::invalid_argument("waypoints: needs at least one point");
  Route r(m.points.front(), m.yaw);
  if (m.points.size() == 1) return r;
  std::vector<Eigen::Vector2d> cycle(m.points.begin() + 1, m.points.end());
  if (m.mode == "loop") {
    cycle.push_back(m.points.front());
  } else if (m.mode == "back_and_forth") {
    for (int i = static_cast<int>(m.points.size()) - 2; i >= 0; --i) cycle.push_back(m.points[i]);
  } else if (m.mode != "once") {
    throw std::invalid_argument("waypoints: mode must be once, loop or back_and_forth");
  }
  // One cycle; loop and back_and_forth end where they start, so the cycle repeats for ever
  // (stored once: no loop over the duration, which never ended for identical points).
  for (const auto& p : cycle) {
    r.move_to(p, m.speed);
    r.wait(m.dwell);
  }
  if (m.mode != "once") r.repeat();
  return r;
}

Route random_walk_route(const MotionSpec& m, double duration, std::uint64_t seed,
                        const std::vector<Footprint>& obstacles,
                        const std::vector<MovingObstacle>& movers, double radius) {
  rng::SplitMix64 rng(seed);
  const Eigen::Vector2d lo = m.region_min, hi = m.region_max;
  auto draw = [&]() {
    return Eigen::Vector2d(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
  };
  auto clear = [&](const Eigen::Vector2d& p) {
    for (const Footprint& f : obstacles)
      if (f.distance(p) < kWalkerClearance) return false;
    return true;
  };
  auto open_leg = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    for (const Footprint& f : obstacles)
      if (f.blocks(a, b, kWalkerClearance)) return false;
    return true;
  };
  // Whether the walker, at p at time t, would stand in another actor's way.
  auto meets = [&](const Eigen::Vector2d& p, double t) {
    for (const MovingObstacle& o : movers)
      if ((o.route->at(t).position - p).norm() < radius + o.radius + kActorSeparation) return true;
    return false;
  };
  // ... anywhere on the leg a -> b at `speed` from t0, or in the `wait` at b after it.
  auto leg_meets = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t0, double speed,
                       double wait) {
    if (movers.empty()) return false;
    const double t1 = t0 + (b - a).norm() / speed;
    const int n = static_cast<int>(std::ceil((t1 + wait - t0) / kMoverStep));
    for (int k = 0; k <= n; ++k) {
      const double t = std::min(t0 + k * kMoverStep, t1 + wait);
      const Eigen::Vector2d p = t < t1 ? Eigen::Vector2d(a + (b - a) * ((t - t0) / (t1 - t0))) : b;
      if (meets(p, t)) return true;
    }
    return false;
  };
  Eigen::Vector2d start = m.has_start ? m.start : draw();
  for (int k = 0; k < 256 && !m.has_start && (!clear(start) || meets(start, 0.0)); ++k)
    start = draw();
  Route r(start, m.yaw);
  const double diag = (hi - lo).norm();
  const double min_leg = std::min(m.min_leg, 0.5 * diag);
  std::size_t guard = 0;
  int met = 0;  // legs drawn in a row that met another actor
  while (r.end_time() <= duration) {
    if (++guard > kMaxRouteLegs) too_many_legs("random_walk", r.end_time(), duration);
    // A point clear of the obstacles, reached by a straight leg clear of them, at least min_leg
    // away when one can be found; with none in 64 draws, the walker stands for half a second.
    Eigen::Vector2d target = draw();
    bool found = false;
    for (int k = 0; k < 64 && !found; ++k) {
      if (k > 0) target = draw();
      found = (target - r.end_position()).norm() >= min_leg && clear(target) &&
              open_leg(r.end_position(), target);
    }
    for (int k = 0; k < 64 && !found; ++k) {
      target = draw();
      found = clear(target) && open_leg(r.end_position(), target);
    }
    if (!found) {
      r.wait(0.5);
      continue;
    }
    const double speed = rng.uniform(m.speed_min, m.speed_max);
    const double dwell = m.dwell_max > 0 ? rng.uniform(m.dwell_min, m.dwell_max) : 0.0;
    // A leg into another actor's way is drawn again; after 64 such legs in a row the walker
    // stands for half a second where it is.
    if (leg_meets(r.end_position(), target, r.end_time(), speed, dwell)) {
      if (++met < 64) continue;
      met = 0;
      r.wait(0.5);
      continue;
    }
    met = 0;
    r.move_to(target, speed);
    if (m.dwell_max > 0) r.wait(dwell);
  }
  return r;
}

Route constant_velocity_route(const MotionSpec& m, double duration) {
  Route r(m.start, m.velocity.norm() > 0 ? std::atan2(m.velocity.y(), m.velocity.x()) : m.yaw);
  const double speed = m.velocity.norm();
  if (speed <= 0) return r;
  Eigen::Vector2d p = m.start, v = m.velocity;
  double t = 0;
  std::size_t guard = 0;
  while (t <= duration) {
    if (++guard > kMaxRouteLegs) too_many_legs("constant_velocity", t, duration);
    // Time to the next wall of the region, or the rest of the duration when not bouncing.
    double dt = duration + 1.0 - t;
    int axis = -1;
    if (m.bounce) {
      for (int k = 0; k < 2; ++k) {
        if (v[k] > 0 && (m.region_max[k] - p[k]) / v[k] < dt)
          dt = (m.region_max[k] - p[k]) / v[k], axis = k;
        if (v[k] < 0 && (m.region_min[k] - p[k]) / v[k] < dt)
          dt = (m.region_min[k] - p[k]) / v[k], axis = k;
      }
      dt = std::max(dt, 1e-6);
    }
    p += v * dt;
    r.move_to(p, speed);
    t += dt;
    if (axis >= 0) v[axis] = -v[axis];
  }
  return r;
}

}  // namespace

Route build_route(const MotionSpec& m, double duration, std::uint64_t seed,
                  const std::vector<Footprint>& obstacles,
                  const std::vector<MovingObstacle>& movers, double radius) {
  Route r;
  switch (m.type) {
    case MotionSpec::Type::Static:
      r = Route(m.start, m.yaw);
      break;
    case MotionSpec::Type::Waypoints:
      r = waypoints_route(m);
      break;
    case MotionSpec::Type::RandomWalk:
      r = random_walk_route(m, duration, seed, obstacles, movers, radius);
      break;
    case MotionSpec::Type::ConstantVelocity:
      r = constant_velocity_route(m, duration);
      break;
  }
  for (const auto& [t, d] : m.pauses) r.add_pause(t, d);
  return r;
}

}  // namespace dynobs::sim
