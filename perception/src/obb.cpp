#include "dynobs/perception/obb.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs {

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  if (idx.empty()) return c;
  for (int i : idx) c += points[i].cast<double>();
  return c / static_cast<double>(idx.size());
}

bool contains(const Obb& box, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector3d q = box.axes.transpose() * (p - box.center);
  return (q.cwiseAbs().array() <= (0.5 * box.size.array() + margin)).all();
}

bool segment_meets(const Obb& box, const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                   double margin) {
  const Eigen::Vector3d q = box.axes.transpose() * (p - box.center);
  const Eigen::Vector3d e = box.axes.transpose() * d;
  double lo = 0.0, hi = 1.0;
  for (int j = 0; j < 3; ++j) {
    const double h = 0.5 * box.size(j) + margin;
    if (std::abs(e(j)) < 1e-12) {
      if (std::abs(q(j)) > h) return false;
      continue;
    }
    const double a = (-h - q(j)) / e(j), b = (h - q(j)) / e(j);
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
    if (lo > hi) return false;
  }
  return true;
}

Obb fit_obb(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
            const ObbConfig& config) {
  Obb box;
  box.size = Eigen::Vector3d::Constant(config.min_size);
  if (idx.empty()) return box;
  const Eigen::Vector3d c = centroid(points, idx);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : idx) {
    const Eigen::Vector3d q = points[i].cast<double>() - c;
    cov += q * q.transpose();
  }
  cov /= static_cast<double>(idx.size());
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  if (cov.norm() > 1e-12) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    if (es.info() == Eigen::Success && es.eigenvectors().allFinite()) {
      // Eigen sorts eigenvalues ascending: reverse to long -> short.
      const Eigen::Matrix3d v = es.eigenvectors();
      axes.col(0) = v.col(2);
      axes.col(1) = v.col(1);
      // Repeated eigenvalues (1-2 points, collinear) leave the minor axes arbitrary but
      // orthonormal; re-orthonormalise and force a right-handed frame.
      axes.col(0).normalize();
      axes.col(1) = (axes.col(1) - axes.col(0).dot(axes.col(1)) * axes.col(0)).normalized();
      axes.col(2) = axes.col(0).cross(axes.col(1));
      if (!axes.allFinite()) axes.setIdentity();
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i : idx) {
    const Eigen::Vector3d q = axes.transpose() * (points[i].cast<double>() - c);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  box.axes = axes;
  box.center = c + axes * mid;
  box.size = (hi - lo).cwiseMax(config.min_size);
  return box;
}

Obb fit_upright_box(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
                    double floor, const ObbConfig& config) {
  Obb box;
  box.size = Eigen::Vector3d::Constant(config.min_size);
  if (idx.empty()) return box;
  const Eigen::Vector3d c = centroid(points, idx);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : idx) {
    const Eigen::Vector2d q = points[i].cast<double>().head<2>() - c.head<2>();
    cov += q * q.transpose();
  }
  Eigen::Vector2d major = Eigen::Vector2d::UnitX();
  if (cov.norm() > 1e-12) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    if (es.info() == Eigen::Success && es.eigenvectors().col(1).allFinite())
      major = es.eigenvectors().col(1).normalized();
  }
  Eigen::Matrix3d axes;
  axes.col(0) << major.x(), major.y(), 0.0;
  axes.col(1) << -major.y(), major.x(), 0.0;
  axes.col(2) = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i : idx) {
    const Eigen::Vector3d q = axes.transpose() * (points[i].cast<double>() - c);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (std::isfinite(floor)) {
    const double below = c.z() + lo.z() - floor;
    if (below > 0.0 && below <= config.to_ground_max) lo.z() = floor - c.z();
  }
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  box.axes = axes;
  box.center = c + axes * mid;
  box.size = (hi - lo).cwiseMax(config.min_size);
  return box;
}

}  // namespace dynobs
