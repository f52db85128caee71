#include "dynobs/perception/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dynobs {

void Trajectory::push(const Pose& pose) {
  if (!std::isfinite(pose.t) || !pose.p.allFinite() || !pose.q.coeffs().allFinite() ||
      pose.q.norm() < 1e-9) {
    std::ostringstream msg;
    msg << "Trajectory::push: pose at t=" << pose.t
        << " is not finite (expected finite time, position and a non-zero quaternion)";
    throw std::invalid_argument(msg.str());
  }
  if (!poses_.empty() && !(pose.t > poses_.back().t)) {
    std::ostringstream msg;
    msg.precision(9);
    msg << "Trajectory::push: time " << pose.t << " is not after the previous time "
        << poses_.back().t << " (expected strictly increasing times)";
    throw std::invalid_argument(msg.str());
  }
  Pose p = pose;
  p.q.normalize();
  poses_.push_back(p);
}

Pose Trajectory::at(double t) const {
  if (poses_.empty() ||
      !(t >= poses_.front().t - kTimeTolerance && t <= poses_.back().t + kTimeTolerance)) {
    std::ostringstream msg;
    msg.precision(9);
    if (poses_.empty()) {
      msg << "Trajectory::at: no poses (asked for t=" << t << ")";
    } else {
      msg << "Trajectory::at: t=" << t << " is outside the pose range [" << poses_.front().t << ", "
          << poses_.back().t << "]";
    }
    throw std::out_of_range(msg.str());
  }
  if (t < poses_.front().t || t > poses_.back().t) {  // within the tolerance: the end pose
    Pose end = t < poses_.front().t ? poses_.front() : poses_.back();
    end.t = t;
    return end;
  }
  auto hi = std::lower_bound(poses_.begin(), poses_.end(), t,
                             [](const Pose& p, double value) { return p.t < value; });
  if (hi == poses_.begin()) return *hi;
  const Pose& b = *hi;
  const Pose& a = *(hi - 1);
  const double s = (t - a.t) / (b.t - a.t);
  Pose out;
  out.t = t;
  out.p = (1.0 - s) * a.p + s * b.p;
  out.q = a.q.slerp(s, b.q);
  return out;
}

bool Trajectory::covers(double t0, double t1) const {
  if (poses_.empty()) return false;
  return t0 >= poses_.front().t - kTimeTolerance && t1 <= poses_.back().t + kTimeTolerance &&
         t0 <= t1;
}

void Trajectory::trim_before(double t) {
  auto it = std::upper_bound(poses_.begin(), poses_.end(), t,
                             [](double value, const Pose& p) { return value < p.t; });
  // it: first pose with time > t. Keep the one before it (the last with time <= t).
  if (it == poses_.begin()) return;
  const auto keep_from = it - 1;
  poses_.erase(poses_.begin(), keep_from);
}

}  // namespace dynobs
