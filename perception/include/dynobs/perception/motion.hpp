// §3.2, Algorithm 2: point-motion dynamic/static classification against the cloud of t - δ, with
// the two validity checks (field of view, occlusion).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/grid_index.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// A past filtered world cloud pcd_world(t - δ) with its time and sensor pose, indexed for queries:
/// a 3-D grid (cell = search_radius) and its projection on the normalised image plane of its own
/// sensor pose (u = y/x, v = z/x, depth = x; 2-D grid of cell occlusion_radius).
class ReferenceCloud {
 public:
  /// Copies and indexes `points` (world frame) observed from `pose` at `time`.
  ReferenceCloud(double time, const Pose& pose, std::vector<Eigen::Vector3f> points,
                 const MotionConfig& config);
  /// Time of the cloud (end of its accumulation window).
  double time() const { return time_; }
  /// Sensor pose at time().
  const Pose& pose() const { return pose_; }
  /// The world-frame points.
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// 3-D neighbour index over points() (cell = search_radius).
  const GridIndex& grid() const { return grid_; }
  /// Point in this cloud's sensor frame: R^T (p - P).
  Eigen::Vector3f to_sensor(const Eigen::Vector3f& p_world) const;
  /// Index of the reference point whose projection is nearest to (u, v) within occlusion_radius,
  /// or -1; its depth is written to `depth`.
  int nearest_projected(float u, float v, float& depth) const;

 private:
  double time_;
  Pose pose_;
  Eigen::Matrix3f rt_;  // R^T
  Eigen::Vector3f p_;
  std::vector<Eigen::Vector3f> points_;
  GridIndex grid_;
  std::vector<Eigen::Vector3f> uv_;  // (u, v, 0) of the projected points
  std::vector<float> depth_;
  std::vector<int> uv_index_;  // uv_[k] is points_[uv_index_[k]]
  GridIndex uv_grid_;
  float uv_radius2_;
};

/// Bounded history of reference clouds; the reference for time t is the one closest to t - δ.
class MotionHistory {
 public:
  /// Empty history.
  explicit MotionHistory(MotionConfig config = {});
  /// Adds the cloud of time `time` and drops clouds older than t - δ·delta_max_factor - δ.
  void add(double time, const Pose& pose, std::vector<Eigen::Vector3f> points);
  /// The cloud closest to t - δ whose age δ' = t - time lies in [f_min δ, f_max δ], or nullptr.
  std::shared_ptr<const ReferenceCloud> reference(double t) const;
  /// The newest cloud whose age lies in [min_age, f_min δ): the only kind a run's first frames
  /// have (decision.startup_age), or nullptr.
  std::shared_ptr<const ReferenceCloud> startup_reference(double t, double min_age) const;
  /// Number of stored clouds.
  std::size_t size() const { return clouds_.size(); }
  /// Drops everything.
  void reset() { clouds_.clear(); }

 private:
  MotionConfig config_;
  std::deque<std::shared_ptr<const ReferenceCloud>> clouds_;
};

/// Motion state of one cluster point.
enum class PointMotion : std::uint8_t { Invalid = 0, Static = 1, Dynamic = 2 };

/// Validity check 1: p (sensor frame at t - δ: x forward, y left, z up) lies within
/// [min_range, max_range] and inside the ellipse (az/(fov_h/2 - m))^2 + (el/(fov_v/2 - m))^2 <= 1,
/// az = atan2(y, x), el = atan2(z, hypot(x, y)).
bool in_fov(const Eigen::Vector3f& p_sensor, const MotionConfig& config);

/// Validity check 2: the nearest projected reference point is closer than the point's depth by more
/// than occlusion_margin, and does not lie inside `own_box` (the matched track's box, may be null).
bool is_occluded(const ReferenceCloud& ref, const Eigen::Vector3f& p_world, const Obb* own_box,
                 const MotionConfig& config);

/// Distance d from p to the least-squares plane of its k nearest reference neighbours (within
/// search_radius). min ||X~^T n||^2 over homogeneous neighbours X~ with ||(A,B,C)|| = 1 is solved
/// by D = -(A,B,C)·centroid and (A,B,C) = eigenvector of the smallest eigenvalue of the centred
/// neighbours' scatter matrix, so d = |n·(p - centroid)|. Falls back to the nearest-point distance
/// with fewer than 3 neighbours or collinear ones (config.line_distance: the distance to their
/// line, at most the nearest-point distance), and returns +inf with no neighbour at all. Collinear
/// neighbours are first searched for again within config.collinear_search_radius, if that is
/// larger than search_radius, and the plane fitted to those if there are more.
/// If the nearest point is within `static_shortcut` (= l_NN δ) that distance is returned directly:
/// a reference point that close already bounds p's motion below the threshold.
float plane_distance(const ReferenceCloud& ref, const Eigen::Vector3f& p_world,
                     const MotionConfig& config, float static_shortcut = 0.0f);

/// Distance from p to the nearest reference point within search_radius (+inf if none).
float nearest_distance(const ReferenceCloud& ref, const Eigen::Vector3f& p_world,
                       const MotionConfig& config);

/// Result of Algorithm 2 for one cluster before the consistency check.
struct ClusterMotion {
  int dyn = 0;    ///< dynamic valid points
  int total = 0;  ///< valid points
  bool dynamic = false;
};

/// Algorithm 2, lines 2-9, for points[idx]: per-point validity and velocity d/δ' > l_NN, written
/// to `state` (indexed like points); `own_box` is the matched track's box (may be null). A point
/// with no reference neighbour within search_radius is dynamic if the reference saw free space
/// there (2-D neighbour deeper by occlusion_margin), else invalid (not observed at t - δ).
/// Method::BaselineNearestPoint uses the nearest-point distance and no validity checks.
ClusterMotion classify_cluster(const ReferenceCloud& ref, double t,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<int>& idx, const Obb* own_box,
                               const MotionConfig& config, Method method,
                               std::vector<PointMotion>& state);

/// The decision of Algorithm 2 line 8 with guards: total >= min_valid, dyn >= min_dyn and
/// (dyn >= l_dyn_abs or dyn >= l_rel_abs * total).
bool is_dynamic_cluster(int dyn, int total, const MotionConfig& config);

}  // namespace dynobs
