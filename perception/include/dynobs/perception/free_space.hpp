// Free-space evidence (the dynobs method, not in the paper): a point that now lies where an earlier
// ray passed through to a farther return occupies space that was seen empty, so it has moved there.
// This is the principle of M-detector's occlusion events and Dynablox's ever-free space, kept to a
// handful of past depth images. It sees what Algorithm 2's local-plane distance cannot: a surface
// that slides along itself (a walker seen side-on, a cuboid face moving sideways), whose moved
// points land on the old local plane.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/direction_cells.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// What one past depth image says about a point.
enum class RayTest : std::uint8_t {
  Unseen = 0,    ///< not surrounded by past rays (outside the image, sparse rim, silhouette)
  Occluded = 1,  ///< a past return in its direction lies clearly in front of it
  Seen = 2,      ///< past returns around its direction end near it: consistent with no motion
  Free = 3,      ///< every past return around its direction lies clearly behind it
};

/// A past frame's returns as a depth image in the sensor frame of one pose: azimuth/elevation
/// cells of edge cell_deg over the sensor's field of view, the nearest range per cell, per cell
/// the nearest range of its (2r+1)^2 neighbourhood for r = 1..kMaxRadius, and which of the four
/// sides of its 3x3 block hold returns.
///
/// The frame's rays left from positions up to `parallax` metres from the pose's: a ray that passed
/// beside a near occluder appears, from the pose, to pass through its edge. The test therefore
/// widens the neighbourhood whose returns must all lie behind a point to cover that offset at the
/// point's range (a sensor sliding past a pillar at 2 m/s otherwise "saw through" the pillar's
/// edge).
class DepthImage {
 public:
  /// Neighbourhoods up to (2 kMaxRadius + 1)^2 cells; a point needing more is Unseen.
  static constexpr int kMaxRadius = 4;
  /// Projects the world-frame `points` (every return of the frame, ground included) from `pose`.
  /// fov_h_deg / fov_v_deg bound the image (the sensor's field of view); `parallax` (m) bounds the
  /// distance of the frame's ray origins from pose.p; `max_range` (m) is the farthest return the
  /// frame can hold (0: unknown, and empty() never holds).
  DepthImage(double time, const Pose& pose, const std::vector<Eigen::Vector3f>& points,
             double fov_h_deg, double fov_v_deg, double parallax, const FreeSpaceConfig& config,
             double max_range = 0.0);
  /// Time of the frame (end of its accumulation window).
  double time() const { return time_; }
  /// World-frame position the image is projected from.
  const Eigen::Vector3f& origin() const { return origin_; }
  /// The test for a world-frame point p. Free needs returns on all four sides of p's cell (so a
  /// point at the silhouette of an object whose side was not sampled is Unseen, not Free) and the
  /// nearest of them farther than |p| + margin + margin_per_m |p|.
  RayTest test(const Eigen::Vector3f& p_world) const;
  /// test() of points[idx[k]] into out[k], k < idx.size(): the same results, the projection done
  /// in one batch (direction_cells).
  void test(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
            RayTest* out) const;
  /// No return within config.empty_radius cells of p's direction, which lies inside the ellipse
  /// inscribed in the field of view, at a range below max_range - config.empty_range_margin: the
  /// rays around p went out of range without meeting anything where p now is.
  bool empty(const Eigen::Vector3f& p_world) const;

 private:
  /// Sensor-frame coordinates, ranges and cells of a batch of points.
  struct Projection {
    std::vector<float> x, y, z, range;
    std::vector<int> cell;
  };
  int cell_of(const Eigen::Vector3f& s, float& range) const;
  void project(const std::vector<Eigen::Vector3f>& points, const int* idx, std::size_t n,
               Projection& out) const;
  RayTest judge(int cell, float range) const;
  double time_;
  Eigen::Matrix3f rt_;  // R^T: world -> sensor
  Eigen::Vector3f origin_;
  CellGrid grid_;  // the image's cells: width x height, row-major
  float cell_rad_ = 1;
  float margin_ = 0, margin_per_m_ = 0, parallax_ = 0;
  float az_half_ = 1, el_half_ = 1, empty_limit_ = 0;  // rad, rad, m
  int empty_radius_ = 0;
  std::vector<float> nearest_;                // per cell: nearest range (inf: no return)
  std::vector<float> block_min_[kMaxRadius];  // [r-1] per cell: nearest range in its (2r+1)^2
  std::vector<std::uint8_t> sides_;  // per cell: bit 0 left, 1 right, 2 below, 3 above hold returns
};

/// Per point result of the free-space test over several past depth images.
struct FreeSpaceCounts {
  int tested = 0;  ///< points seen (Seen or Free) in at least one image and occluded in none
  int free = 0;    ///< of those, points Free in at least one image, or empty in all of them
};

/// The depth images of the last frames, kept while their age is at most max_age.
class FreeSpaceHistory {
 public:
  /// Empty history.
  explicit FreeSpaceHistory(FreeSpaceConfig config = {});
  /// Adds the depth image of the frame ending at `time`; drops images older than time - max_age.
  void add(std::shared_ptr<const DepthImage> image);
  /// Images with age t - time in [min_age, max_age], oldest first.
  std::vector<const DepthImage*> images(double t) const;
  /// Tests points[idx] against `images`; writes per point 1 (tested, not free), 2 (free) or 0
  /// (untested) into `state` (indexed like points) and returns the counts. A point no image judges
  /// is free when it is empty() in every image and there are at least config.empty_images of them
  /// (config.empty_radius > 0).
  static FreeSpaceCounts test(const std::vector<const DepthImage*>& images,
                              const std::vector<Eigen::Vector3f>& points,
                              const std::vector<int>& idx, std::vector<std::uint8_t>& state,
                              const FreeSpaceConfig& config);
  /// Number of stored images.
  std::size_t size() const { return images_.size(); }
  /// Drops every image.
  void reset() { images_.clear(); }

 private:
  FreeSpaceConfig config_;
  std::deque<std::shared_ptr<const DepthImage>> images_;
};

/// The cluster-level reading of the counts: free >= min_points and free >= min_fraction * tested.
bool has_free_space_evidence(const FreeSpaceCounts& counts, const FreeSpaceConfig& config);

}  // namespace dynobs
