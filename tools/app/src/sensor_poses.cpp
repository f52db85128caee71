#include "dynobs/app/sensor_poses.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "dynobs/util/text.hpp"

namespace dynobs::app {

namespace {

// The pose `gap` s beyond `end`, continuing the motion from `from` to `end` (gap may be < 0).
Pose extrapolate(const Pose& from, const Pose& end, double gap) {
  Pose out = end;
  out.t = end.t + gap;
  const double dt = end.t - from.t;
  if (dt <= 0) return out;
  out.p = end.p + (end.p - from.p) * (gap / dt);
  const Eigen::AngleAxisd turn(from.q.inverse() * end.q);  // body-frame rotation over dt
  out.q = (end.q * Eigen::Quaterniond(Eigen::AngleAxisd(turn.angle() * gap / dt, turn.axis())))
              .normalized();
  return out;
}

}  // namespace

Pose parse_extrinsic(const std::string& text) {
  const std::vector<std::string> parts = text::split(text, ',');
  double v[7];
  bool ok = parts.size() == 7;
  for (std::size_t i = 0; ok && i < 7; ++i) {
    const auto x = text::to_double(parts[i]);
    ok = x.has_value();
    if (ok) v[i] = *x;
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (!ok || !(q.norm() > 1e-9))
    throw std::invalid_argument("--extrinsic '" + text +
                                "': expected tx,ty,tz,qx,qy,qz,qw (7 numbers, a non-zero "
                                "quaternion)");
  Pose p;
  p.p = Eigen::Vector3d(v[0], v[1], v[2]);
  p.q = q.normalized();
  return p;
}

Trajectory sensor_trajectory(const std::vector<Pose>& poses, const PoseOptions& o,
                             const std::string& source) {
  std::vector<Pose> sensor = poses;
  if (o.extrinsic)
    for (Pose& p : sensor) {
      p.p = p.p + p.q * o.extrinsic->p;
      p.q = (p.q * o.extrinsic->q).normalized();
    }
  Trajectory out;
  auto push = [&](const Pose& p) {
    try {
      out.push(p);
    } catch (const std::exception& e) {
      throw std::runtime_error(source + ": " + e.what());
    }
  };
  if (sensor.empty()) return out;
  const bool extend = o.max_extrapolation > 0;
  const std::size_t n = sensor.size();
  if (extend) push(extrapolate(sensor[n > 1 ? 1 : 0], sensor[0], -o.max_extrapolation));
  for (const Pose& p : sensor) push(p);
  if (extend) push(extrapolate(sensor[n > 1 ? n - 2 : 0], sensor[n - 1], o.max_extrapolation));
  return out;
}

}  // namespace dynobs::app
