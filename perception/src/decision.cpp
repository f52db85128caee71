#include "dynobs/perception/decision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs {

double test_llr(int k, int n, double p_static, double p_moving) {
  if (n <= 0) return 0.0;
  k = std::clamp(k, 0, n);
  return k * std::log(p_moving / p_static) +
         (n - k) * std::log((1.0 - p_moving) / (1.0 - p_static));
}

double frame_score(const TestCounts& n, bool use_free, const DecisionConfig& config,
                   bool silence_contradicts) {
  const int plane_moved = n.plane_moved, plane_tested = n.plane_tested;
  const int free_moved = n.free_moved, free_tested = n.free_tested;
  const bool plane = plane_tested > 0, free = use_free && free_tested > 0;
  if (!plane && !free) return 0.0;
  double plane_llr = -std::numeric_limits<double>::infinity();
  double free_llr = -std::numeric_limits<double>::infinity();
  if (plane) {
    // Sparse clusters pass Algorithm 2 more often by chance; never more often than moving ones.
    const double p_static = std::min(config.plane_p_static + config.plane_p_static_n / plane_tested,
                                     config.plane_p_moving);
    plane_llr = test_llr(plane_moved, plane_tested, p_static, config.plane_p_moving);
  }
  if (free)
    free_llr = test_llr(free_moved, free_tested, config.free_p_static, config.free_p_moving);
  const double llr = std::max(plane_llr, free_llr) / config.correlation;
  // Algorithm 2 alone, contradicted by a free-space test that had a good look: its systematic
  // false passes (corners) must persist for two frames — unless many points passed and the
  // free-space test found some free (decision.plane_only_release_*).
  const bool released = config.plane_only_release_moved > 0 &&
                        plane_moved >= config.plane_only_release_moved &&
                        free_moved >= config.plane_only_release_free;
  const bool contradicted = silence_contradicts && !(free_llr > 0.0) && free &&
                            free_tested >= config.plane_only_tested * n.points && !released;
  const double clamp =
      contradicted ? std::min(config.frame_clamp, config.plane_only_clamp) : config.frame_clamp;
  return std::clamp(llr, -config.frame_clamp, clamp);
}

namespace {

/// [min, max] of the box's corners projected on the unit vector u.
Eigen::Vector2d extent_along(const Obb& b, const Eigen::Vector3d& u) {
  const Eigen::Vector3d half = 0.5 * b.size;
  const double c = u.dot(b.center);
  double r = 0.0;
  for (int j = 0; j < 3; ++j) r += std::abs(u.dot(b.axes.col(j))) * half(j);
  return {c - r, c + r};
}

/// Index of the box axis closest to vertical (the first of equals).
int vertical_axis(const Obb& b) {
  int up = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(b.axes(2, j)) > std::abs(b.axes(2, up))) up = j;
  return up;
}

}  // namespace

bool ends_follow(const Obb& before, const Obb& now) {
  Eigen::Vector3d d = now.center - before.center;
  d.z() = 0.0;
  const double dist = d.norm();
  if (!(dist > 0.0)) return false;
  const Eigen::Vector3d u = d / dist;
  const Eigen::Vector2d a = extent_along(before, u), b = extent_along(now, u);
  return b(0) - a(0) >= 0.5 * dist && b(1) - a(1) >= 0.5 * dist;
}

Obb with_bottom_of(const Obb& before, const Obb& now, double top_tolerance) {
  if (!(top_tolerance > 0.0)) return before;
  const int up = vertical_axis(before), up_now = vertical_axis(now);
  const double top_before = before.center.z() + 0.5 * before.size(up);
  const double top_now = now.center.z() + 0.5 * now.size(up_now);
  if (!(std::abs(top_before - top_now) <= top_tolerance) || !(now.size(up_now) > before.size(up)))
    return before;
  Obb out = before;
  out.size(up) = now.size(up_now);
  out.center.z() = now.center.z();
  return out;
}

bool overlaps_xy(const Obb& a, const Obb& b, double margin) {
  for (int d = 0; d < 2; ++d) {
    const Eigen::Vector3d u = Eigen::Vector3d::Unit(d);
    const Eigen::Vector2d ea = extent_along(a, u), eb = extent_along(b, u);
    if (ea(0) > eb(1) + margin || eb(0) > ea(1) + margin) return false;
  }
  return true;
}

bool inside_xy(const Obb& inner, const Obb& outer, double margin) {
  for (int d = 0; d < 2; ++d) {
    const Eigen::Vector3d u = Eigen::Vector3d::Unit(d);
    const Eigen::Vector2d i = extent_along(inner, u), o = extent_along(outer, u);
    if (i(0) < o(0) - margin || i(1) > o(1) + margin) return false;
  }
  return true;
}

bool upright_compact(const Obb& box, double min_height, double max_footprint) {
  const int up = vertical_axis(box);
  double footprint = 0.0;
  for (int j = 0; j < 3; ++j)
    if (j != up) footprint = std::max(footprint, box.size(j));
  const Eigen::Vector2d z = extent_along(box, Eigen::Vector3d::UnitZ());
  return z(1) - z(0) >= min_height && footprint <= max_footprint;
}

bool upright_body(const Obb& box, double min_height, double max_footprint, double min_depth) {
  if (!upright_compact(box, min_height, max_footprint)) return false;
  const int up = vertical_axis(box);
  double depth = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 3; ++j)
    if (j != up) depth = std::min(depth, box.size(j));
  return depth >= min_depth;
}

bool rigid_translation(const Obb& before, const Obb& now, const DecisionConfig& config,
                       double trailing) {
  Eigen::Vector3d d = now.center - before.center;
  d.z() = 0.0;
  const double dist = d.norm();
  if (!(dist >= config.kin_displacement) || !(dist > 0.0)) return false;
  const Eigen::Vector3d u = d / dist;
  const Eigen::Vector2d a = extent_along(before, u), b = extent_along(now, u);
  // The ends along the motion (ends_follow for trailing = 0.5).
  if (!(b(0) - a(0) >= trailing * dist && b(1) - a(1) >= 0.5 * dist)) return false;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector2d za = extent_along(before, up), zb = extent_along(now, up);
  return std::abs((b(1) - b(0)) - (a(1) - a(0))) <= config.kin_size_tolerance &&
         std::abs((zb(1) - zb(0)) - (za(1) - za(0))) <= config.kin_size_tolerance;
}

bool beyond_sensor_drift(const Eigen::Vector3d& moved, const Eigen::Vector3d& sensor_moved,
                         double tolerance) {
  // A static surface cut by the range sphere shows the part within range; when the sphere's centre
  // moves by s, that part's centre moves by s projected on the surface, a point of the circle with
  // diameter [0, s] (Thales). A box displacement farther than tolerance from that circle is not
  // the sensor's drift.
  const Eigen::Vector2d d = moved.head<2>(), half = 0.5 * sensor_moved.head<2>();
  return std::abs((d - half).norm() - half.norm()) > tolerance;
}

}  // namespace dynobs
