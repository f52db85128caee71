#include "dynobs/perception/gather.hpp"

#include "dynobs/perception/obb.hpp"

namespace dynobs {

int gather_by_boxes(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& noise,
                    const std::vector<SplitBox>& boxes, const SplitConfig& config,
                    std::vector<std::vector<int>>& clusters, std::vector<int>& from) {
  from.clear();
  if (!(config.gather_margin >= 0.0) || noise.empty()) return 0;
  std::vector<bool> taken(noise.size(), false);
  const std::size_t original = clusters.size();
  int added = 0;
  for (std::size_t j = 0; j < boxes.size(); ++j) {
    const SplitBox& b = boxes[j];
    if (!b.moving) continue;
    bool occupied = false;
    for (std::size_t c = 0; c < original && !occupied; ++c)
      for (int i : clusters[c])
        if (contains(b.box, points[static_cast<std::size_t>(i)].cast<double>(),
                     config.gather_margin)) {
          occupied = true;
          break;
        }
    if (occupied) continue;
    std::vector<int> inside;
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < noise.size(); ++k) {
      if (taken[k]) continue;
      const int i = noise[k];
      if (!contains(b.box, points[static_cast<std::size_t>(i)].cast<double>(),
                    config.gather_margin))
        continue;
      inside.push_back(i);
      at.push_back(k);
    }
    if (static_cast<int>(inside.size()) < config.gather_min_points) continue;
    for (std::size_t k : at) taken[k] = true;
    clusters.push_back(std::move(inside));
    from.push_back(static_cast<int>(j));
    ++added;
  }
  return added;
}

}  // namespace dynobs
