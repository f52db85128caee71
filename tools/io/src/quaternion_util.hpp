// Internal helper of the readers that take quaternions from text (TUM, gt.csv, tracks.csv).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace dynobs::io::detail {

/// `q` scaled so that its norm is finite. Components near the double range (1e200) square past
/// it: the norm is then infinite, and normalising divides by it to a zero quaternion. Unchanged
/// when the norm is finite (so every result that was right stays bit for bit the same).
inline Eigen::Quaterniond with_finite_norm(Eigen::Quaterniond q) {
  if (std::isinf(q.norm())) q.coeffs() /= q.coeffs().cwiseAbs().maxCoeff();
  return q;
}

}  // namespace dynobs::io::detail
