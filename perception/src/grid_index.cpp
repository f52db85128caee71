#include "dynobs/perception/grid_index.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs {

bool GridIndex::use_dense(std::size_t n) {
  if (n == 0) return false;
  Eigen::Vector3i lo = coord_[0], hi = coord_[0];
  for (const Eigen::Vector3i& c : coord_) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  // The hash key keeps 21 bits per axis (coordinates that far apart share a key): such extents
  // stay with the hash table, so both tables give the same cells.
  const Eigen::Array3d extent = (hi - lo).cast<double>().array() + 1.0;
  if ((extent > double(1 << 20)).any()) return false;
  const double budget = static_cast<double>(
      std::min(kDenseMaxCells, std::max(kDenseMinCells, kDenseCellsPerPoint * n)));
  if (extent.prod() > budget) return false;
  lo_ = lo;
  dims_ = extent.cast<int>().matrix();
  table_.assign(static_cast<std::size_t>(dims_.prod()), -1);
  return true;
}

void GridIndex::build(const std::vector<Eigen::Vector3f>& points, float cell) {
  points_ = &points;
  inv_ = 1.0f / cell;
  cell_ = cell;
  const std::size_t n = points.size();
  coord_.resize(n);
  for (std::size_t i = 0; i < n; ++i) coord_[i] = voxel_coord(points[i], inv_);
  dense_ = use_dense(n);
  if (!dense_) map_.reset(n);
  cell_coord_.clear();
  point_cell_.resize(n);
  std::vector<int> count;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3i& c = coord_[i];
    int id = -1;
    if (dense_) {
      const Eigen::Vector3i r = c - lo_;
      int& slot = table_[static_cast<std::size_t>((r.z() * dims_.y() + r.y()) * dims_.x() + r.x())];
      if (slot < 0) {
        slot = static_cast<int>(cell_coord_.size());
        cell_coord_.push_back(c);
        count.push_back(0);
      }
      id = slot;
    } else {
      bool inserted = false;
      id = map_.insert(voxel_key(c), static_cast<int>(cell_coord_.size()), inserted);
      if (inserted) {
        cell_coord_.push_back(c);
        count.push_back(0);
      }
    }
    ++count[static_cast<std::size_t>(id)];
    point_cell_[i] = id;
  }
  // Counting sort of the point indices by cell.
  const std::size_t cells = cell_coord_.size();
  cell_lo_.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) cell_lo_[c] = cell_coord_[c].cast<float>() * cell_;
  cell_begin_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) cell_begin_[c + 1] = cell_begin_[c] + count[c];
  std::vector<int> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[fill[point_cell_[i]]++] = static_cast<int>(i);
  sorted_.resize(n);
  for (std::size_t j = 0; j < n; ++j) sorted_[j] = points[order_[j]];
}

void GridIndex::neighbours_of_coord(const Eigen::Vector3i& c, std::vector<int>& out,
                                    int dz_max) const {
  out.clear();
  if (dense_) {
    const Eigen::Array3<std::int64_t> d =
        c.cast<std::int64_t>().array() - lo_.cast<std::int64_t>().array();
    const bool inside = d.x() >= 1 && d.y() >= 1 && d.z() >= dz_max && d.x() + 1 < dims_.x() &&
                        d.y() + 1 < dims_.y() && d.z() + dz_max < dims_.z();
    if (inside) {
      const Eigen::Vector3i r = d.cast<int>().matrix();  // inside the table: fits
      // Same visiting order as below (dx, then dy, then dz), without bounds checks.
      const int sx = 1, sy = dims_.x(), sz = dims_.x() * dims_.y();
      const int* base = table_.data() + (r.z() * dims_.y() + r.y()) * dims_.x() + r.x();
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -dz_max; dz <= dz_max; ++dz) {
            const int id = base[dx * sx + dy * sy + dz * sz];
            if (id >= 0) out.push_back(id);
          }
        }
      }
      return;
    }
  }
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -dz_max; dz <= dz_max; ++dz) {
        const int id = find(c + Eigen::Vector3i(dx, dy, dz));
        if (id >= 0) out.push_back(id);
      }
    }
  }
}

namespace {

/// Squared gap from p to the slab below / above its cell c, per axis (index 0 / 2; 1 is p's own
/// slab): a lower bound on the squared distance to any point of a neighbour cell. Shrunk by a
/// relative 1e-5 of the cell and about six float ulps of |p|, so that rounding (a point on a cell
/// face may be filed in either cell) can only make the bound smaller, never prune wrongly.
void slab_gaps(const Eigen::Vector3f& p, const Eigen::Vector3i& c, float cell, float gap[3][3]) {
  for (int a = 0; a < 3; ++a) {
    const float lo = static_cast<float>(c(a)) * cell;
    const float slack = 1e-5f * cell + 4e-7f * std::abs(p(a));
    const float below = std::max(0.0f, p(a) - lo - slack);
    const float above = std::max(0.0f, lo + cell - p(a) - slack);
    gap[a][0] = below * below;
    gap[a][1] = 0.0f;
    gap[a][2] = above * above;
  }
}

}  // namespace

// Forced inline: as a call the motion stage of bench_perception (dynobs, 24k) took 1.5 % longer
// than with the three hand-written loops this replaced; inlined it measured the same.
template <typename Scan>
[[gnu::always_inline]] inline void GridIndex::search(const Eigen::Vector3f& p, const float& bound,
                                                     bool planar, Scan&& scan) const {
  const Eigen::Vector3i c = voxel_coord(p, inv_);
  const int own = find(c);
  if (own >= 0 && scan(own)) return;
  float gap[3][3];
  slab_gaps(p, c, cell_, gap);
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = planar ? 0 : -1; dz <= (planar ? 0 : 1); ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        if (gap[0][dx + 1] + gap[1][dy + 1] + gap[2][dz + 1] > bound) continue;
        const int id = find(c + Eigen::Vector3i(dx, dy, dz));
        if (id >= 0 && scan(id)) return;
      }
    }
  }
}

std::pair<float, int> GridIndex::nearest(const Eigen::Vector3f& p, float r2, bool planar) const {
  std::pair<float, int> best(r2, -1);
  search(p, best.first, planar, [&](int cell) {
    for (int j = cell_begin_[cell]; j < cell_begin_[cell + 1]; ++j) {
      const std::pair<float, int> e((sorted_[j] - p).squaredNorm(), order_[j]);
      if (e.first < best.first || (e.first == best.first && (best.second < 0 || e < best)))
        best = e;
    }
    return false;
  });
  return best;
}

bool GridIndex::any_within(const Eigen::Vector3f& p, float r2) const {
  bool found = false;
  search(p, r2, false, [&](int cell) {
    for (int j = cell_begin_[cell]; j < cell_begin_[cell + 1]; ++j) {
      if ((sorted_[j] - p).squaredNorm() <= r2) return found = true;
    }
    return false;
  });
  return found;
}

void GridIndex::knearest(const Eigen::Vector3f& p, float r2, int k,
                         std::vector<std::pair<float, int>>& out) const {
  out.clear();
  if (k <= 0) return;
  // The k best so far, sorted, in out's first `held` slots, shifted by hand (the vector's insert
  // and pop_back cost more than the search); trimmed to `held` at the end.
  out.resize(static_cast<std::size_t>(k));
  std::pair<float, int>* best = out.data();
  int held = 0;
  // Pruning bound: r2 until k points are held, then the k-th best distance.
  float bound = r2;
  search(p, bound, false, [&](int cell) {
    for (int j = cell_begin_[cell]; j < cell_begin_[cell + 1]; ++j) {
      const std::pair<float, int> e((sorted_[j] - p).squaredNorm(), order_[j]);
      if (!(e.first <= bound)) continue;  // also drops NaN distances
      if (held == k && !(e < best[k - 1])) continue;
      // Insertion: shift the larger entries up one slot (the last falls off when full).
      int i = held < k ? held++ : k - 1;
      while (i > 0 && e < best[i - 1]) {
        best[i] = best[i - 1];
        --i;
      }
      best[i] = e;
      if (held == k) bound = best[k - 1].first;
    }
    return false;
  });
  out.resize(static_cast<std::size_t>(held));
}

void GridIndex::neighbour_cells(int cell, std::vector<int>& out) const {
  neighbours_of_coord(cell_coord_[cell], out, 1);
}

void GridIndex::neighbour_cells(const Eigen::Vector3f& p, std::vector<int>& out,
                                bool planar) const {
  neighbours_of_coord(voxel_coord(p, inv_), out, planar ? 0 : 1);
}

}  // namespace dynobs
