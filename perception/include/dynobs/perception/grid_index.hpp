// Neighbour search behind a small interface: a uniform grid whose cell edge is the search radius,
// so every point within the radius of q lies in the 3x3x3 cells around q's cell. Cells are found
// through a dense table over the points' bounding box when that box is small (the usual case: a
// LiDAR frame spans a few hundred thousand cells at most), else through a hash table.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

#include "dynobs/perception/voxel_key.hpp"

namespace dynobs {

/// Uniform grid over a point set; O(n) build, O(1) cell look-up.
class GridIndex {
 public:
  /// Indexes `points` (kept by reference: they must outlive the index) with cells of edge `cell`.
  void build(const std::vector<Eigen::Vector3f>& points, float cell);
  /// Number of occupied cells.
  int cell_count() const { return static_cast<int>(cell_begin_.size()) - 1; }
  /// Cell of indexed point i.
  int cell_of(std::size_t i) const { return point_cell_[i]; }
  /// Cell containing an arbitrary position, or -1 when that cell is empty.
  int find_cell(const Eigen::Vector3f& p) const { return find(voxel_coord(p, inv_)); }
  /// Occupied cells among the 27 around (and including) `cell`, written to `out`.
  void neighbour_cells(int cell, std::vector<int>& out) const;
  /// Occupied cells among the 27 around the cell containing p (p need not be indexed); with
  /// `planar` only the 9 cells of p's z layer (for 2-D data stored with z = 0).
  void neighbour_cells(const Eigen::Vector3f& p, std::vector<int>& out, bool planar = false) const;
  /// The indexed point nearest to p within sqrt(r2): (squared distance, index), the least such
  /// pair (ties go to the lower index); index -1 when none is that close. p's own cell is scanned
  /// first, and a neighbour cell only if its bound can still beat the best so far. Searches the 27
  /// cells around p, so it is exact for r2 <= cell_size()^2; with `planar` only the 9 cells of p's
  /// z layer (for 2-D data stored with z = 0).
  std::pair<float, int> nearest(const Eigen::Vector3f& p, float r2, bool planar = false) const;
  /// The k indexed points nearest to p within sqrt(r2), sorted by (squared distance, index): the k
  /// least pairs, as sorting every pair within the radius would give them. Same search as nearest.
  void knearest(const Eigen::Vector3f& p, float r2, int k,
                std::vector<std::pair<float, int>>& out) const;
  /// True if some indexed point lies within sqrt(r2) of p (exact for r2 <= cell_size()^2).
  bool any_within(const Eigen::Vector3f& p, float r2) const;
  /// Point indices of cell c are order()[cell_begin(c)] .. order()[cell_begin(c + 1) - 1].
  int cell_begin(int c) const { return cell_begin_[c]; }
  /// Indices of the points, grouped by cell.
  const std::vector<int>& order() const { return order_; }
  /// The points in the same order as order() (contiguous per cell, for cache-friendly scans).
  const std::vector<Eigen::Vector3f>& sorted_points() const { return sorted_; }
  /// Squared distance from p to the axis-aligned box of cell c (0 inside), for pruning.
  float cell_distance2(int c, const Eigen::Vector3f& p) const {
    const Eigen::Vector3f& lo = cell_lo_[c];
    const Eigen::Vector3f d = (lo - p).cwiseMax(p - lo - Eigen::Vector3f::Constant(cell_));
    return d.cwiseMax(0.0f).squaredNorm();
  }
  /// Edge of a cell.
  float cell_size() const { return 1.0f / inv_; }
  /// The indexed points.
  const std::vector<Eigen::Vector3f>& points() const { return *points_; }
  /// True when cells are looked up in the dense table (false: the hash table).
  bool dense() const { return dense_; }
  /// Dense-table budget: at most max(kDenseMinCells, kDenseCellsPerPoint * n) table entries, and
  /// never more than kDenseMaxCells (256 MiB of ids).
  static constexpr std::size_t kDenseCellsPerPoint = 64;
  static constexpr std::size_t kDenseMinCells = 1 << 16;
  static constexpr std::size_t kDenseMaxCells = 1 << 26;

 private:
  void neighbours_of_coord(const Eigen::Vector3i& c, std::vector<int>& out, int dz_max) const;
  /// Id of the occupied cell at integer coordinates c, or -1.
  int find(const Eigen::Vector3i& c) const {
    if (!dense_) return map_.find(voxel_key(c));
    // 64-bit offsets: a query cell may lie up to 2^31 cells from the table's corner.
    const Eigen::Array3<std::int64_t> r =
        c.cast<std::int64_t>().array() - lo_.cast<std::int64_t>().array();
    if ((r < 0).any() || (r >= dims_.cast<std::int64_t>().array()).any()) return -1;
    return table_[static_cast<std::size_t>((r.z() * dims_.y() + r.y()) * dims_.x() + r.x())];
  }
  bool use_dense(std::size_t n);
  /// The pruned search behind nearest, knearest and any_within: scan(cell) on p's own cell, then
  /// on each neighbour cell whose slab gap does not exceed `bound` (read anew for every cell, so
  /// it may tighten during the search); stops when scan returns true.
  template <typename Scan>
  void search(const Eigen::Vector3f& p, const float& bound, bool planar, Scan&& scan) const;
  const std::vector<Eigen::Vector3f>* points_ = nullptr;
  float inv_ = 1.0f;
  float cell_ = 1.0f;
  VoxelKeyMap map_;
  bool dense_ = false;
  Eigen::Vector3i lo_ = Eigen::Vector3i::Zero();    ///< dense table: coordinates of entry 0
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();  ///< dense table: entries per axis
  std::vector<int> table_;                          ///< dense table: cell id or -1
  std::vector<Eigen::Vector3i> coord_;              ///< build scratch: each point's cell
  std::vector<Eigen::Vector3i> cell_coord_;
  std::vector<Eigen::Vector3f> cell_lo_;  ///< cell_coord_ * cell_: each cell's lower corner
  std::vector<int> cell_begin_{0};
  std::vector<int> order_;
  std::vector<Eigen::Vector3f> sorted_;
  std::vector<int> point_cell_;
};

}  // namespace dynobs
