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

RouteState Route::at(double t) const {
  RouteState s;
  const double tau = motion_time(t);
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
  s.distance = leg.distance0 + a * (leg.p1 - leg.p0).norm();
  if (!paused && leg.t1 > leg.t0) s.velocity = (leg.p1 - leg.p0) / (leg.t1 - leg.t0);
  return s;
}

namespace {

Route waypoints_route(const MotionSpec& m, double duration) {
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
  do {
    for (const auto& p : cycle) {
      r.move_to(p, m.speed);
      r.wait(m.dwell);
    }
  } while (m.mode != "once" && r.end_time() <= duration);
  return r;
}

Route random_walk_route(const MotionSpec& m, double duration, std::uint64_t seed,
                        const std::vector<Footprint>& obstacles) {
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
  Eigen::Vector2d start = m.has_start ? m.start : draw();
  for (int k = 0; k < 256 && !m.has_start && !clear(start); ++k) start = draw();
  Route r(start, m.yaw);
  const double diag = (hi - lo).norm();
  const double min_leg = std::min(m.min_leg, 0.5 * diag);
  int guard = 0;
  while (r.end_time() <= duration && guard < 100000) {
    ++guard;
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
    r.move_to(target, rng.uniform(m.speed_min, m.speed_max));
    if (m.dwell_max > 0) r.wait(rng.uniform(m.dwell_min, m.dwell_max));
  }
  return r;
}

Route constant_velocity_route(const MotionSpec& m, double duration) {
  Route r(m.start, m.velocity.norm() > 0 ? std::atan2(m.velocity.y(), m.velocity.x()) : m.yaw);
  const double speed = m.velocity.norm();
  if (speed <= 0) return r;
  Eigen::Vector2d p = m.start, v = m.velocity;
  double t = 0;
  int guard = 0;
  while (t <= duration && guard < 100000) {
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
    ++guard;
  }
  return r;
}

}  // namespace

Route build_route(const MotionSpec& m, double duration, std::uint64_t seed,
                  const std::vector<Footprint>& obstacles) {
  Route r;
  switch (m.type) {
    case MotionSpec::Type::Static:
      r = Route(m.start, m.yaw);
      break;
    case MotionSpec::Type::Waypoints:
      r = waypoints_route(m, duration);
      break;
    case MotionSpec::Type::RandomWalk:
      r = random_walk_route(m, duration, seed, obstacles);
      break;
    case MotionSpec::Type::ConstantVelocity:
      r = constant_velocity_route(m, duration);
      break;
  }
  for (const auto& [t, d] : m.pauses) r.add_pause(t, d);
  return r;
}

}  // namespace dynobs::sim
