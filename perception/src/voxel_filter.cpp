#include "dynobs/perception/voxel_filter.hpp"

#include "dynobs/perception/voxel_key.hpp"

namespace dynobs {

std::vector<std::size_t> voxel_center_filter(const std::vector<Eigen::Vector3f>& points,
                                             const VoxelFilterConfig& config) {
  const float size = static_cast<float>(config.voxel_size);
  const float inv = 1.0f / size;
  // Reused across calls: a fresh table of 2n slots was mapped and faulted in every frame (perf:
  // the voxel stage took 0.82 ms at 24k points with it, 0.58 ms with glibc never trimming).
  thread_local VoxelKeyMap map;
  map.reset(points.size());
  std::vector<std::size_t> best;
  std::vector<float> best_d2;
  best.reserve(points.size() / 2 + 1);
  best_d2.reserve(points.size() / 2 + 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3i c = voxel_coord(p, inv);
    const Eigen::Vector3f centre = (c.cast<float>() + Eigen::Vector3f::Constant(0.5f)) * size;
    const float d2 = (p - centre).squaredNorm();
    bool inserted = false;
    const int id = map.insert(voxel_key(c), static_cast<int>(best.size()), inserted);
    if (inserted) {
      best.push_back(i);
      best_d2.push_back(d2);
    } else if (d2 < best_d2[id]) {
      best[id] = i;
      best_d2[id] = d2;
    }
  }
  return best;
}

}  // namespace dynobs
