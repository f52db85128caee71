// §2.2: RANSAC ground segmentation with 3-point plane hypotheses among the points near the ground.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "dynobs/perception/config.hpp"

namespace dynobs {

/// A plane n·x + d = 0 with unit normal n pointing up (n.z() > 0).
struct GroundPlane {
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  int inliers = 0;  ///< inliers among all points
  int hypotheses =
      0;  ///< RANSAC samples drawn (max_iterations unless ground.confidence stopped it)
  /// Signed height of p above the plane.
  double height(const Eigen::Vector3f& p) const { return normal.dot(p.cast<double>()) + d; }
};

/// RANSAC iterations after which a plane holding `inliers` of `candidates` has been drawn with
/// probability `confidence` from an all-inlier sample of 3: ceil(log(1 - p) / log(1 - w^3)),
/// w = inliers / candidates (at least 1; INT_MAX when confidence <= 0 or w = 0).
int needed_iterations(int inliers, int candidates, double confidence);

/// One RANSAC run on `points` restricted to `candidates`: best plane (most candidate inliers) among
/// hypotheses whose normal is within max_tilt_deg of vertical, refined by least squares on its
/// inliers; `found` is false if it has fewer than min_inliers inliers.
GroundPlane fit_ground_plane(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<int>& candidates, const GroundConfig& config);

/// Stateful ground segmentation: the candidate band "below height_band" is measured from the last
/// found plane (or, when there is none, from a low percentile of the heights), so it works from any
/// altitude and on sloped ground.
class GroundSegmenter {
 public:
  /// Creates a segmenter with no ground estimate.
  explicit GroundSegmenter(GroundConfig config = {});
  /// Sets is_ground[i] = 1 for the inliers of the ground plane (all 0 when none is found).
  GroundPlane segment(const std::vector<Eigen::Vector3f>& points,
                      std::vector<std::uint8_t>& is_ground);
  /// Forgets the ground estimate.
  void reset() { last_ = GroundPlane{}; }
  /// The last plane found (found == false when there is none).
  const GroundPlane& last() const { return last_; }

 private:
  GroundConfig config_;
  GroundPlane last_;
};

}  // namespace dynobs
