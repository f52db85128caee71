#include "dynobs/perception/motion.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "dynobs/perception/obb.hpp"

namespace dynobs {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Local-plane distance given the sorted neighbours (see plane_distance); `widen`: collinear
/// neighbours may be searched for again within config.collinear_search_radius.
float plane_distance_of(const ReferenceCloud& ref, const Eigen::Vector3f& p,
                        const std::vector<std::pair<float, int>>& nn, const MotionConfig& config,
                        float static_shortcut, bool widen = true) {
  if (nn.empty()) return kInf;
  const float d_nn = std::sqrt(nn.front().first);
  if (nn.size() < 3 || d_nn <= static_shortcut) return d_nn;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& e : nn) mean += ref.points()[e.second].cast<double>();
  mean /= static_cast<double>(nn.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& e : nn) {
    const Eigen::Vector3d q = ref.points()[e.second].cast<double>() - mean;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);
  const Eigen::Vector3d lambda = es.eigenvalues();  // ascending
  if (!(lambda(2) > 1e-12)) return d_nn;
  if (lambda(1) < config.degenerate_ratio * lambda(2)) {
    if (widen && config.collinear_search_radius > config.search_radius) {
      // One stroke of the pattern: the surface may still be found from more of the reference.
      thread_local std::vector<std::pair<float, int>> wide;
      const float r = static_cast<float>(config.collinear_search_radius);
      ref.grid().knearest(p, r * r, config.k_neighbors, wide);
      if (wide.size() > nn.size())
        return plane_distance_of(ref, p, wide, config, static_shortcut, false);
    }
    if (!config.line_distance) return d_nn;
    // Collinear neighbours (a thin pole, a terrace edge): the distance to their line.
    const Eigen::Vector3d u = es.eigenvectors().col(2);
    const Eigen::Vector3d r = p.cast<double>() - mean;
    const double d = (r - u.dot(r) * u).norm();
    return std::isfinite(d) ? static_cast<float>(std::min<double>(d, d_nn)) : d_nn;
  }
  const Eigen::Vector3d n = es.eigenvectors().col(0);
  const double d = std::abs(n.dot(p.cast<double>() - mean));
  return std::isfinite(d) ? static_cast<float>(d) : d_nn;
}

/// 2-D nearest projected reference point of p (index or -1) with both depths.
int projected_neighbour(const ReferenceCloud& ref, const Eigen::Vector3f& p_world, float& depth_p,
                        float& depth_q) {
  const Eigen::Vector3f s = ref.to_sensor(p_world);
  depth_p = s.x();
  if (!(s.x() > 1e-3f)) return -1;  // behind the sensor: the FOV check handles it
  return ref.nearest_projected(s.y() / s.x(), s.z() / s.x(), depth_q);
}

}  // namespace

ReferenceCloud::ReferenceCloud(double time, const Pose& pose, std::vector<Eigen::Vector3f> points,
                               const MotionConfig& config)
    : time_(time), pose_(pose), points_(std::move(points)) {
  rt_ = pose.q.toRotationMatrix().transpose().cast<float>();
  p_ = pose.p.cast<float>();
  grid_.build(points_, static_cast<float>(config.search_radius));
  uv_.reserve(points_.size());
  depth_.reserve(points_.size());
  uv_index_.reserve(points_.size());
  const float min_depth = std::max(1e-3f, static_cast<float>(config.min_range) * 0.5f);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3f s = to_sensor(points_[i]);
    if (!(s.x() > min_depth)) continue;
    uv_.emplace_back(s.y() / s.x(), s.z() / s.x(), 0.0f);
    depth_.push_back(s.x());
    uv_index_.push_back(static_cast<int>(i));
  }
  const float r = static_cast<float>(config.occlusion_radius);
  uv_radius2_ = r * r;
  uv_grid_.build(uv_, r);
}

Eigen::Vector3f ReferenceCloud::to_sensor(const Eigen::Vector3f& p_world) const {
  return rt_ * (p_world - p_);
}

int ReferenceCloud::nearest_projected(float u, float v, float& depth) const {
  // The least (squared distance, index) within the radius: ties go to the lower index.
  const int best = uv_grid_.nearest(Eigen::Vector3f(u, v, 0.0f), uv_radius2_, true).second;
  if (best < 0) return -1;
  depth = depth_[best];
  return uv_index_[best];
}

MotionHistory::MotionHistory(MotionConfig config) : config_(config) {}

void MotionHistory::add(double time, const Pose& pose, std::vector<Eigen::Vector3f> points) {
  clouds_.push_back(std::make_shared<const ReferenceCloud>(time, pose, std::move(points), config_));
  const double keep_from = time - config_.delta * (config_.delta_max_factor + 1.0);
  while (clouds_.size() > 1 && clouds_.front()->time() < keep_from) clouds_.pop_front();
}

std::shared_ptr<const ReferenceCloud> MotionHistory::reference(double t) const {
  std::shared_ptr<const ReferenceCloud> best;
  double best_err = std::numeric_limits<double>::infinity();
  const double lo = config_.delta * config_.delta_min_factor;
  const double hi = config_.delta * config_.delta_max_factor;
  for (const auto& c : clouds_) {
    const double age = t - c->time();
    if (age < lo - 1e-9 || age > hi + 1e-9) continue;
    const double err = std::abs(age - config_.delta);
    if (err < best_err) {
      best_err = err;
      best = c;
    }
  }
  return best;
}

std::shared_ptr<const ReferenceCloud> MotionHistory::startup_reference(double t,
                                                                       double min_age) const {
  std::shared_ptr<const ReferenceCloud> best;
  const double lo = config_.delta * config_.delta_min_factor;
  for (const auto& c : clouds_) {
    const double age = t - c->time();
    if (age >= min_age - 1e-9 && age < lo - 1e-9) best = c;
  }
  return best;
}

bool in_fov(const Eigen::Vector3f& s, const MotionConfig& config) {
  // Single precision throughout: this runs for every cluster point (angles to ~1e-6 rad).
  const float range = s.norm();
  if (!(range >= static_cast<float>(config.min_range) &&
        range <= static_cast<float>(config.max_range))) {
    return false;
  }
  const float ha = static_cast<float>((0.5 * config.fov_h_deg - config.fov_margin_deg) * kDeg);
  const float va = static_cast<float>((0.5 * config.fov_v_deg - config.fov_margin_deg) * kDeg);
  if (ha <= 0.0f || va <= 0.0f) return false;
  const float az = std::atan2(s.y(), s.x()) / ha;
  const float el = std::atan2(s.z(), std::sqrt(s.x() * s.x() + s.y() * s.y())) / va;
  return az * az + el * el <= 1.0f;
}

bool is_occluded(const ReferenceCloud& ref, const Eigen::Vector3f& p_world, const Obb* own_box,
                 const MotionConfig& config) {
  float depth_p = 0.0f, depth_q = 0.0f;
  const int q = projected_neighbour(ref, p_world, depth_p, depth_q);
  if (q < 0) return false;  // nothing seen in that direction at t - δ
  if (!(depth_q < depth_p - static_cast<float>(config.occlusion_margin))) return false;
  if (own_box != nullptr &&
      contains(*own_box, ref.points()[q].cast<double>(), config.track_box_margin)) {
    return false;  // the occluder is the tracked object itself (Fig. 2 exception)
  }
  return true;
}

float nearest_distance(const ReferenceCloud& ref, const Eigen::Vector3f& p,
                       const MotionConfig& config) {
  const float r = static_cast<float>(config.search_radius);
  const std::pair<float, int> nn = ref.grid().nearest(p, r * r);
  return nn.second < 0 ? kInf : std::sqrt(nn.first);
}

float plane_distance(const ReferenceCloud& ref, const Eigen::Vector3f& p,
                     const MotionConfig& config, float static_shortcut) {
  thread_local std::vector<std::pair<float, int>> nn;
  const float r = static_cast<float>(config.search_radius);
  ref.grid().knearest(p, r * r, config.k_neighbors, nn);
  return plane_distance_of(ref, p, nn, config, static_shortcut);
}

bool is_dynamic_cluster(int dyn, int total, const MotionConfig& config) {
  if (total < config.min_valid || dyn < config.min_dyn) return false;
  return dyn >= config.l_dyn_abs || static_cast<double>(dyn) >= config.l_rel_abs * total;
}

ClusterMotion classify_cluster(const ReferenceCloud& ref, double t,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<int>& idx, const Obb* own_box,
                               const MotionConfig& config, Method method,
                               std::vector<PointMotion>& state) {
  ClusterMotion out;
  const double delta = t - ref.time();
  if (!(delta > 0.0)) return out;
  const float threshold = static_cast<float>(config.l_nn * delta);  // d > l_NN δ'
  const bool checks = method != Method::BaselineNearestPoint;
  thread_local std::vector<std::pair<float, int>> nn;
  const GridIndex& grid = ref.grid();
  const float radius = static_cast<float>(config.search_radius);
  const float threshold2 = threshold * threshold;
  for (int i : idx) {
    const Eigen::Vector3f& p = points[i];
    state[i] = PointMotion::Invalid;
    float d = 0.0f;
    if (checks) {
      if (config.check_fov && !in_fov(ref.to_sensor(p), config)) continue;
      float depth_p = 0.0f, depth_q = 0.0f;
      const int q = projected_neighbour(ref, p, depth_p, depth_q);
      const float margin = static_cast<float>(config.occlusion_margin);
      if (config.check_occlusion && q >= 0 && depth_q < depth_p - margin &&
          !(own_box != nullptr &&
            contains(*own_box, ref.points()[q].cast<double>(), config.track_box_margin))) {
        continue;  // validity check 2: occluded at t - δ
      }
      if (grid.any_within(p, threshold2)) {
        d = 0.0f;  // a reference point within l_NN δ' bounds p's motion below the threshold
      } else {
        grid.knearest(p, radius * radius, config.k_neighbors, nn);
        d = plane_distance_of(ref, p, nn, config, threshold);
      }
      // No reference point near p: moved only if the reference saw free space at p (its ray in
      // that direction ended behind p); otherwise p was simply not observed at t - δ.
      if (std::isinf(d) && !(q >= 0 && depth_q > depth_p + std::max(threshold, 0.5f * margin))) {
        continue;
      }
    } else if (grid.any_within(p, threshold2)) {
      d = 0.0f;
    } else {
      const std::pair<float, int> nearest = grid.nearest(p, radius * radius);
      d = nearest.second < 0 ? kInf : std::sqrt(nearest.first);
    }
    ++out.total;
    if (d > threshold) {
      ++out.dyn;
      state[i] = PointMotion::Dynamic;
    } else {
      state[i] = PointMotion::Static;
    }
  }
  out.dynamic = is_dynamic_cluster(out.dyn, out.total, config);
  return out;
}

}  // namespace dynobs
