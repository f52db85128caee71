#include "dynobs/perception/grid_index.hpp"

namespace dynobs {

void GridIndex::build(const std::vector<Eigen::Vector3f>& points, float cell) {
  points_ = &points;
  inv_ = 1.0f / cell;
  cell_ = cell;
  const std::size_t n = points.size();
  map_.reset(n);
  cell_coord_.clear();
  point_cell_.resize(n);
  std::vector<int> count;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3i c = voxel_coord(points[i], inv_);
    bool inserted = false;
    const int id = map_.insert(voxel_key(c), static_cast<int>(cell_coord_.size()), inserted);
    if (inserted) {
      cell_coord_.push_back(c);
      count.push_back(0);
    }
    ++count[id];
    point_cell_[i] = id;
  }
  // Counting sort of the point indices by cell.
  const std::size_t cells = cell_coord_.size();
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
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -dz_max; dz <= dz_max; ++dz) {
        const int id = map_.find(voxel_key(c + Eigen::Vector3i(dx, dy, dz)));
        if (id >= 0) out.push_back(id);
      }
    }
  }
}

void GridIndex::neighbour_cells(int cell, std::vector<int>& out) const {
  neighbours_of_coord(cell_coord_[cell], out, 1);
}

void GridIndex::neighbour_cells(const Eigen::Vector3f& p, std::vector<int>& out,
                                bool planar) const {
  neighbours_of_coord(voxel_coord(p, inv_), out, planar ? 0 : 1);
}

}  // namespace dynobs
