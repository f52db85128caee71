// Synthetic LiDAR scenes with known answers for the perception tests and benchmark: a ground plane
// and boxes (static or moving at constant velocity) ray cast analytically from a moving sensor with
// a rosette-like or random scan pattern. Header-only, test/bench support (not part of the library).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "dynobs/perception/trajectory.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs::synth {

/// A box with yaw about z, moving with constant velocity: centre(t) = center + velocity * t.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  double yaw = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  std::int32_t label = kGtStatic;  ///< actor id (>= 1) for moving boxes
  Eigen::Vector3d center_at(double t) const { return center + velocity * t; }
};

/// Scene: optional ground plus boxes. The ground is z = ground_z for x <= ground_break_x and
/// z = ground_z + ground_slope_x * (x - ground_break_x) beyond (a slope starting at the break;
/// ground_break_x = -inf: one plane of that slope everywhere).
struct Scene {
  bool ground = true;
  double ground_z = 0.0;
  double ground_slope_x = 0.0;  ///< dz/dx of the ground beyond the break (0: flat)
  double ground_break_x = -std::numeric_limits<double>::infinity();
  std::vector<Box> boxes;
  /// Ground height at x.
  double ground_at(double x) const {
    if (!std::isfinite(ground_break_x)) return ground_z + ground_slope_x * x;
    return x <= ground_break_x ? ground_z : ground_z + ground_slope_x * (x - ground_break_x);
  }
};

/// Sensor motion: position p0 + v t, yaw psi0 + yaw_rate t, fixed pitch (rad, positive = nose
/// down).
struct SensorPath {
  Eigen::Vector3d p0 = Eigen::Vector3d(0, 0, 1.5);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  double yaw0 = 0.0, yaw_rate = 0.0, pitch = 0.0;
  Pose at(double t) const {
    Pose p;
    p.t = t;
    p.p = p0 + v * t;
    p.q = Eigen::AngleAxisd(yaw0 + yaw_rate * t, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY());
    return p;
  }
};

/// Ray-box slab test in the box frame; returns the entry distance or +inf.
inline double hit_box(const Box& b, double t, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d lo = r.transpose() * (o - b.center_at(t));
  const Eigen::Vector3d ld = r.transpose() * d;
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double h = 0.5 * b.size(k);
    if (std::abs(ld(k)) < 1e-12) {
      if (std::abs(lo(k)) > h) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (-h - lo(k)) / ld(k), c = (h - lo(k)) / ld(k);
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 1e-6 ? t0 : std::numeric_limits<double>::infinity();
}

/// Scan generator. Pattern: rosette (two counter-rotating prisms, with per-frame phase so frames
/// differ) or uniformly random directions inside the FOV ellipse.
struct ScanConfig {
  int points_per_frame = 12000;
  double frame_period = 0.1;
  double fov_h_deg = 70.4, fov_v_deg = 77.2;
  double min_range = 0.2, max_range = 12.0;
  double range_noise = 0.0;  ///< 1-sigma (m)
  bool rosette = true;
  std::uint32_t seed = 7;
};

/// Casts frame `index` (stamp = index * frame_period) and returns the scan (sensor frame points).
inline Scan cast_frame(const Scene& scene, const SensorPath& path, const ScanConfig& cfg,
                       int index) {
  Scan s;
  s.index = index;
  s.stamp = index * cfg.frame_period;
  std::mt19937 rng(cfg.seed * 7919u + static_cast<std::uint32_t>(index));
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double ha = 0.5 * cfg.fov_h_deg * M_PI / 180.0, va = 0.5 * cfg.fov_v_deg * M_PI / 180.0;
  const double w1 = 7294.0 / 60.0 * 2 * M_PI, w2 = -4664.0 / 60.0 * 2 * M_PI;
  const int n = cfg.points_per_frame;
  s.points.reserve(n);
  s.time.reserve(n);
  s.label.reserve(n);
  s.line.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double tau = cfg.frame_period * i / n;
    const double t = s.stamp + tau;
    double az, el;
    if (cfg.rosette) {
      const double tt = t + 0.37 * (i % 6);  // six interleaved lines
      const double x = 0.5 * (std::cos(w1 * tt) + std::cos(w2 * tt));
      const double y = 0.5 * (std::sin(w1 * tt) + std::sin(w2 * tt));
      az = ha * x;
      el = va * y;
    } else {
      const double r = std::sqrt(uni(rng)), a = 2 * M_PI * uni(rng);
      az = ha * r * std::cos(a);
      el = va * r * std::sin(a);
    }
    const Eigen::Vector3d dir_s(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
    const Pose pose = path.at(t);
    const Eigen::Vector3d o = pose.p, d = pose.q * dir_s;
    double best = std::numeric_limits<double>::infinity();
    std::int32_t label = kGtStatic;
    if (scene.ground) {
      // The flat part (x <= break) and the sloped part n.x = c with n = (-slope, 0, 1).
      const bool sloped = scene.ground_slope_x != 0.0;
      const double bx = std::isfinite(scene.ground_break_x) ? scene.ground_break_x : 0.0;
      for (int part = 0; part < (sloped ? 2 : 1); ++part) {
        const bool slope_part = sloped && part == 1;
        if (!slope_part && sloped && !std::isfinite(scene.ground_break_x)) continue;
        const Eigen::Vector3d n(slope_part ? -scene.ground_slope_x : 0.0, 0.0, 1.0);
        const double c = slope_part ? scene.ground_z - scene.ground_slope_x * bx : scene.ground_z;
        const double den = n.dot(d);
        if (!(den < -1e-9)) continue;
        const double tg = (c - n.dot(o)) / den;
        const double x = o.x() + tg * d.x();
        const bool on_part =
            !sloped || (slope_part ? x >= scene.ground_break_x : x <= scene.ground_break_x);
        if (tg > 0 && on_part && tg < best) {
          best = tg;
          label = kGtGround;
        }
      }
    }
    for (const Box& b : scene.boxes) {
      const double tb = hit_box(b, t, o, d);
      if (tb < best) {
        best = tb;
        label = b.label;
      }
    }
    if (!(best >= cfg.min_range && best <= cfg.max_range)) continue;
    const double range = best + cfg.range_noise * noise(rng);
    s.points.push_back((dir_s * range).cast<float>());
    s.time.push_back(static_cast<float>(tau));
    s.label.push_back(label);
    s.line.push_back(static_cast<std::uint8_t>(i % 6));
  }
  return s;
}

/// Poses of `path` every `step` seconds over [t0, t1].
inline Trajectory trajectory(const SensorPath& path, double t0, double t1, double step = 0.01) {
  Trajectory tr;
  const int k = static_cast<int>(std::ceil((t1 - t0) / step));
  for (int i = 0; i <= k; ++i) tr.push(path.at(t0 + i * step));
  return tr;
}

/// An indoor-like scene: ground, four walls of a 16 x 12 m room, static boxes.
inline Scene room() {
  Scene s;
  auto wall = [&](double x, double y, double sx, double sy) {
    Box b;
    b.center = Eigen::Vector3d(x, y, 1.5);
    b.size = Eigen::Vector3d(sx, sy, 3.0);
    s.boxes.push_back(b);
  };
  wall(9.0, 0.0, 0.2, 12.0);
  wall(-7.0, 0.0, 0.2, 12.0);
  wall(1.0, 6.0, 16.0, 0.2);
  wall(1.0, -6.0, 16.0, 0.2);
  Box pillar;
  pillar.center = Eigen::Vector3d(4.0, -2.5, 1.0);
  pillar.size = Eigen::Vector3d(0.6, 0.6, 2.0);
  s.boxes.push_back(pillar);
  Box crate;
  crate.center = Eigen::Vector3d(6.0, 3.0, 0.5);
  crate.size = Eigen::Vector3d(1.0, 1.5, 1.0);
  crate.yaw = 0.4;
  s.boxes.push_back(crate);
  return s;
}

/// A people-sized moving box (0.5 x 0.4 x 1.7 m) standing on the ground.
inline Box person(const Eigen::Vector2d& xy, const Eigen::Vector2d& v, std::int32_t id) {
  Box b;
  b.center = Eigen::Vector3d(xy.x(), xy.y(), 0.85);
  b.size = Eigen::Vector3d(0.5, 0.4, 1.7);
  b.velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
  b.yaw = std::atan2(v.y(), v.x());
  b.label = id;
  return b;
}

}  // namespace dynobs::synth
