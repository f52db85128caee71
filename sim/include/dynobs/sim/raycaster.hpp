// Embree 3 mirror of a MuJoCo model's geoms, for casting LiDAR rays fast (rtcIntersect16 + TBB).
//
// Geometry: box and mesh are triangles (exact); plane, sphere, capsule, cylinder and ellipsoid are
// exact analytic user geometry (Embree's round curves miss rays parallel to a capsule's axis).
// Static geoms (bodies welded to the world and not under a mocap body) share one BVH built once;
// every moving rigid group (a body with joints or a mocap body, plus the joint-less bodies under
// it) is an instance whose transform update() copies from mjData (xpos, xmat) before recommitting;
// with set_time_steps(n > 1) the instances are motion-blurred (record() fills each time step) and
// every ray is intersected with the bodies at its own time.
//
// Semantics match mj_ray(m, d, pnt, vec, geomgroup = NULL, flg_static = 1, bodyexclude = -1, ...):
// the nearest surface point at distance >= tnear is hit (a ray starting inside a solid hits its
// exit point); geoms with rgba alpha 0 (or material alpha 0) are skipped, geom groups are not;
// planes are one-sided (hit only from their +z side) and bounded by size[0], size[1] when those
// are > 0. Differences: an infinite plane (size 0) is bounded at RayCasterConfig::plane_extent;
// hfield geoms are not mirrored (listed in skipped_geoms()); several bodies (and their subtrees)
// can be excluded instead of one.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

struct mjModel_;
struct mjData_;

namespace dynobs::sim {

/// Options of the ray caster.
struct RayCasterConfig {
  int threads = 1;               ///< TBB workers used by cast() when it is not told otherwise
  double plane_extent = 1000.0;  ///< m, half-size that bounds an infinite (size 0) MuJoCo plane
};

/// Embree scene of a MuJoCo model; cast() is const and safe to call from several threads, but
/// update() and exclude_body() must not run concurrently with cast().
class RayCaster {
 public:
  /// Mirrors every geom of `model` (which must outlive nothing: all data is copied).
  explicit RayCaster(const mjModel_* model, const RayCasterConfig& config = {});
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Copies the pose of every moving rigid group from `data` (after mj_kinematics) into every
  /// time step and recommits.
  void update(const mjData_* data);
  /// Motion blur: every moving instance holds `steps` >= 1 poses, pose i at ray time
  /// i / (steps − 1) (Embree interpolates the 3x4 transform linearly in between; for a part turning
  /// by θ between poses the interpolated matrix shrinks by at most 1 − cos(θ/2) ≈ θ²/8: 0.5%, i.e.
  /// 1 mm at 0.2 m from the part's origin, for a limb turning at 8 rad/s between poses 25 ms
  /// apart). steps = 1 (the default) is one pose for every ray time. Sets every step to the last
  /// pose given and recommits.
  void set_time_steps(int steps);
  /// Number of motion time steps.
  int time_steps() const;
  /// Copies the pose of every moving rigid group from `data` into time step `step` (no commit).
  void record(const mjData_* data, int step);
  /// Recommits the scene after record() (cast() sees recorded poses only after this).
  void commit();
  /// Stops rays hitting the geoms of `body` (and, if `subtree`, of every body below it).
  void exclude_body(int body, bool subtree = true);

  /// Casts n rays (origin, direction; t in units of |dir|); writes the nearest hit distance in
  /// [tnear, tfar] and its MuJoCo geom id, or -1 and -1 on a miss. threads <= 0: config.threads.
  void cast(const Eigen::Vector3f* origins, const Eigen::Vector3f* dirs, int n, float tnear,
            float tfar, float* dist_out, int* geom_out, int threads = 0) const;

  /// As cast() above, ray i at motion time times[i] in [0, 1] (times == nullptr: all 0).
  void cast(const Eigen::Vector3f* origins, const Eigen::Vector3f* dirs, const float* times, int n,
            float tnear, float tfar, float* dist_out, int* geom_out, int threads = 0) const;

  /// Number of geoms of the model (valid geom ids are below this).
  int num_geoms() const;
  /// Number of moving rigid groups (Embree instances, excluding the static scene).
  int num_instances() const;
  /// Body id of the root of each moving rigid group, in instance order.
  std::vector<int> instance_bodies() const;
  /// Geoms not mirrored (hfield, or zero alpha as mj_ray skips them).
  const std::vector<int>& skipped_geoms() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::sim
