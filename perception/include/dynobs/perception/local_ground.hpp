// Local ground model (the dynobs method, not in the paper): ground that real data has — slopes, a
// sensor pitched down, steps — is not one plane. The world is cut into square cells; each cell's
// low point is its ground height candidate; ground cells grow from the lowest cells to neighbours
// whose height differs by at most tan(max_slope) * distance + max_step (so box tops, which stand
// higher than a step above the ground around them, are not ground); each ground cell gets the
// least-squares plane of the low points of its 3x3 ground neighbourhood, and a point is ground if
// it lies less than inlier_threshold above its cell's plane.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs {

/// Summary of one local-ground segmentation.
struct LocalGroundResult {
  int cells = 0;         ///< occupied cells
  int ground_cells = 0;  ///< cells reached by the growth
  int inliers = 0;       ///< points labelled ground
};

/// The local ground model of the last segmented frame.
class LocalGround {
 public:
  /// No ground known.
  explicit LocalGround(GroundConfig config = {});
  /// Sets is_ground[i] = 1 for the ground points of `points` (world frame, z up) under the local
  /// model (GroundConfig::local_*; inlier_threshold, max_tilt_deg as for the plane) and keeps the
  /// ground cells for height_at().
  LocalGroundResult segment(const std::vector<Eigen::Vector3f>& points,
                            std::vector<std::uint8_t>& is_ground);
  /// Ground height under (x, y): the plane of its ground cell, else of the nearest ground cell
  /// among its 5x5 neighbourhood; false when there is none.
  bool height_at(double x, double y, double& z) const;
  /// Forgets the ground.
  void reset() { planes_.clear(); }

 private:
  struct Plane {
    std::int64_t key;
    int cx, cy;
    Eigen::Vector3d normal;
    double d;
  };
  GroundConfig config_;
  std::vector<Plane> planes_;  // sorted by key
};

}  // namespace dynobs
