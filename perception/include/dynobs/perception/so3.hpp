// Rotation helpers for the manifold Kalman filter: exponential and logarithm maps of SO(3).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dynobs {

/// Exp(w): rotation by |w| about w/|w| (identity for tiny w).
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

/// Log(R): rotation vector with angle in [0, pi].
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

/// Nearest rotation matrix to m (SVD projection), used to remove numerical drift.
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& m);

}  // namespace dynobs
