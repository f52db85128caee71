#include "dynobs/sim/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs::sim {

namespace {

/// Unit axes of a footprint's rectangle (a disc has none: its axis is the one to the other shape).
void axes_of(const Footprint& f, Eigen::Vector2d out[2]) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  out[0] = {c, s};
  out[1] = {-s, c};
}

/// The interval a footprint covers along unit axis u.
void project(const Footprint& f, const Eigen::Vector2d& u, double& lo, double& hi) {
  const double mid = f.center.dot(u);
  double reach = f.half.x();
  if (!f.disc) {
    Eigen::Vector2d ax[2];
    axes_of(f, ax);
    reach = f.half.x() * std::abs(ax[0].dot(u)) + f.half.y() * std::abs(ax[1].dot(u));
  }
  lo = mid - reach;
  hi = mid + reach;
}

/// Overlap of the two footprints along u (<= 0: u separates them).
double overlap_along(const Footprint& a, const Footprint& b, const Eigen::Vector2d& u) {
  double alo, ahi, blo, bhi;
  project(a, u, alo, ahi);
  project(b, u, blo, bhi);
  return std::min(ahi - blo, bhi - alo);
}

bool is_ground_name(const std::string& n) {
  return n.rfind("ground", 0) == 0 || n.rfind("floor", 0) == 0;
}

}  // namespace

bool round_extent(int type, const mjtNum* size, Footprint& f, double& half_height) {
  if (type == mjGEOM_CYLINDER || type == mjGEOM_CAPSULE) {
    f.disc = true;
    f.half = {size[0], 0.0};
    half_height = size[1] + (type == mjGEOM_CAPSULE ? size[0] : 0.0);
    return true;
  }
  if (type == mjGEOM_SPHERE || type == mjGEOM_ELLIPSOID) {
    f.disc = true;
    f.half = {std::max(size[0], type == mjGEOM_ELLIPSOID ? size[1] : size[0]), 0.0};
    half_height = type == mjGEOM_ELLIPSOID ? size[2] : size[0];
    return true;
  }
  return false;
}

std::vector<StaticObstacle> static_obstacles(const mjModel* m) {
  std::vector<StaticObstacle> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) continue;  // only the world body's geoms are fixed
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    StaticObstacle o;
    o.name = gname ? gname : "geom " + std::to_string(g);
    if (is_ground_name(o.name)) continue;
    const int type = m->geom_type[g];
    const mjtNum* pos = m->geom_pos + 3 * g;
    const mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* q = m->geom_quat + 4 * g;
    Footprint& f = o.footprint;
    f.center = {pos[0], pos[1]};
    double half_height = 0.0;
    if (type == mjGEOM_BOX) {
      // A box turned only about z keeps a rectangle footprint; tilted ones are bounded by the
      // rectangle of their corners (conservative: larger, never smaller).
      const Eigen::Matrix3d r =
          Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      f.yaw = std::atan2(r(1, 0), r(0, 0));
      const Eigen::Matrix3d rz =
          Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose() * r;
      const Eigen::Vector3d h(size[0], size[1], size[2]);
      const Eigen::Vector3d reach = rz.cwiseAbs() * h;
      f.half = {reach.x(), reach.y()};
      half_height = reach.z();
    } else if (!round_extent(type, size, f, half_height)) {
      continue;
    }
    o.z_lo = pos[2] - half_height;
    o.z_hi = pos[2] + half_height;
    out.push_back(std::move(o));
  }
  return out;
}

StaticObstacle actor_extent(const ActorSpec& spec, const RouteState& s) {
  StaticObstacle e;
  e.name = "actor " + std::to_string(spec.id);
  e.footprint.center = s.position;
  e.footprint.yaw = spec.face_motion ? s.heading : spec.motion.yaw;
  if (spec.kind == "pedestrian") {
    const double k = spec.height / 1.75;
    e.footprint.half = {0.15 * k, 0.25 * k};
    e.z_lo = 0.0;
    e.z_hi = spec.height;
  } else {
    e.footprint.half = {0.5 * spec.size.x(), 0.5 * spec.size.y()};
    e.z_lo = spec.elevation;
    e.z_hi = spec.elevation + spec.size.z();
  }
  return e;
}

double ground_radius(const ActorSpec& spec) {
  if (spec.kind == "pedestrian") return 0.25 * spec.height / 1.75;
  return 0.5 * std::hypot(spec.size.x(), spec.size.y());
}

double overlap_depth(const Footprint& a, const Footprint& b) {
  if (a.disc && b.disc)
    return std::max(0.0, a.half.x() + b.half.x() - (a.center - b.center).norm());
  if (a.disc || b.disc) {
    const Footprint& disc = a.disc ? a : b;
    const Footprint& rect = a.disc ? b : a;
    const double gap = rect.distance(disc.center);
    if (gap > 0.0) return std::max(0.0, disc.half.x() - gap);
    // The disc's centre is inside the rectangle: the push out through the nearest side.
    Eigen::Vector2d ax[2];
    axes_of(rect, ax);
    double depth = std::numeric_limits<double>::infinity();
    for (const auto& u : ax) depth = std::min(depth, overlap_along(rect, disc, u));
    return std::max(0.0, depth);
  }
  Eigen::Vector2d axes[4];
  axes_of(a, axes);
  axes_of(b, axes + 2);
  double depth = std::numeric_limits<double>::infinity();
  for (const auto& u : axes) depth = std::min(depth, overlap_along(a, b, u));
  return std::max(0.0, depth);
}

namespace {

/// How deep two extents overlap, or 0 when they are apart on the ground or in height.
double clash_depth(const StaticObstacle& e, const StaticObstacle& o) {
  if (std::min(e.z_hi, o.z_hi) - std::max(e.z_lo, o.z_lo) <= kClashTolerance) return 0.0;
  return overlap_depth(e.footprint, o.footprint);
}

/// The sample times of [0, duration], every kClashStep s and the end.
template <typename F>
void for_each_sample(double duration, F&& f) {
  const long samples = static_cast<long>(std::floor(duration / kClashStep + 1e-9));
  for (long i = 0; i <= samples + 1; ++i)
    if (f(std::min(duration, static_cast<double>(i) * kClashStep))) return;
}

}  // namespace

std::optional<Clash> first_clash(const Actor& actor, const std::vector<StaticObstacle>& obstacles,
                                 double duration) {
  std::optional<Clash> out;
  if (obstacles.empty()) return out;
  for_each_sample(duration, [&](double t) {
    const StaticObstacle e = actor_extent(actor.spec(), actor.route().at(t));
    for (const StaticObstacle& o : obstacles) {
      const double depth = clash_depth(e, o);
      if (depth > kClashTolerance) {
        out = Clash{o.name, t, e.footprint.center, depth};
        return true;
      }
    }
    return false;
  });
  return out;
}

std::optional<ActorClash> first_clash(const Actor& a, const Actor& b, double duration) {
  std::optional<ActorClash> out;
  for_each_sample(duration, [&](double t) {
    const StaticObstacle ea = actor_extent(a.spec(), a.route().at(t));
    const double depth = clash_depth(ea, actor_extent(b.spec(), b.route().at(t)));
    if (depth > kClashTolerance) out = ActorClash{t, ea.footprint.center, depth};
    return out.has_value();
  });
  return out;
}

}  // namespace dynobs::sim
