#include "dynobs/perception/gather.hpp"

#include "dynobs/perception/obb.hpp"

namespace dynobs {

int gather_by_boxes(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& noise,
                    const std::vector<Obb>& boxes, const std::vector<std::vector<int>>& clusters,
                    const SplitConfig& config, std::vector<std::vector<int>>& gathered,
                    std::vector<int>& from) {
  gathered.clear();
  from.clear();
  if (!(config.gather_margin >= 0.0) || noise.empty()) return 0;
  auto inside = [&](const Obb& box, int i) {
    return contains(box, points[static_cast<std::size_t>(i)].cast<double>(), config.gather_margin);
  };
  std::vector<bool> taken(noise.size(), false);
  for (std::size_t j = 0; j < boxes.size(); ++j) {
    bool occupied = false;
    for (std::size_t c = 0; c < clusters.size() && !occupied; ++c)
      for (int i : clusters[c])
        if ((occupied = inside(boxes[j], i))) break;
    if (occupied) continue;
    std::vector<int> in;
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < noise.size(); ++k) {
      if (taken[k] || !inside(boxes[j], noise[k])) continue;
      in.push_back(noise[k]);
      at.push_back(k);
    }
    if (static_cast<int>(in.size()) < config.gather_min_points) continue;
    for (std::size_t k : at) taken[k] = true;
    gathered.push_back(std::move(in));
    from.push_back(static_cast<int>(j));
  }
  return static_cast<int>(gathered.size());
}

}  // namespace dynobs
