#include "dynobs/perception/split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs {
namespace {

/// max_j |q_j| / (size_j / 2 + margin) for q = p in the box frame: <= 1 inside the grown box.
double scaled_distance(const Obb& b, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector3d q = b.axes.transpose() * (p - b.center);
  double s = 0.0;
  for (int j = 0; j < 3; ++j) s = std::max(s, std::abs(q(j)) / (0.5 * b.size(j) + margin));
  return s;
}

/// split.movers_*: two moving tracks going different ways (their horizontal velocities
/// movers_speed apart, each at least movers_min_speed) are two objects.
bool movers_apart_enough(const SplitBox& a, const SplitBox& b, const SplitConfig& config) {
  if (!(config.movers_speed > 0.0) || !a.moving || !b.moving) return false;
  const Eigen::Vector2d va = a.velocity.head<2>(), vb = b.velocity.head<2>();
  return (va - vb).norm() >= config.movers_speed && va.norm() >= config.movers_min_speed &&
         vb.norm() >= config.movers_min_speed;
}

}  // namespace

int split_by_boxes(const std::vector<Eigen::Vector3f>& points,
                   const std::vector<SplitBox>& split_boxes, const SplitConfig& config,
                   std::vector<std::vector<int>>& clusters) {
  if (split_boxes.empty()) return 0;
  std::vector<Obb> boxes(split_boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b) boxes[b] = split_boxes[b].box;
  // Axis-aligned bounds of the grown boxes, to skip boxes far from a cluster.
  std::vector<Eigen::Vector3d> blo(boxes.size()), bhi(boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const Eigen::Vector3d half =
        boxes[b].axes.cwiseAbs() * (0.5 * boxes[b].size + Eigen::Vector3d::Constant(config.margin));
    blo[b] = boxes[b].center - half;
    bhi[b] = boxes[b].center + half;
  }
  const std::size_t original = clusters.size();
  int splits = 0;
  std::vector<int> owner;
  for (std::size_t c = 0; c < original; ++c) {
    const std::vector<int>& idx = clusters[c];
    if (static_cast<int>(idx.size()) < 2 * config.min_points) continue;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (int i : idx) {
      lo = lo.cwiseMin(points[i].cast<double>());
      hi = hi.cwiseMax(points[i].cast<double>());
    }
    std::vector<int> near;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if ((blo[b].array() <= hi.array()).all() && (lo.array() <= bhi[b].array()).all())
        near.push_back(static_cast<int>(b));
    }
    if (near.empty()) continue;
    // Owner of each point: the box containing it with the least scaled distance, or -1.
    owner.assign(idx.size(), -1);
    std::vector<int> count(near.size(), 0);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Vector3d p = points[idx[k]].cast<double>();
      double best = 1.0;
      for (std::size_t n = 0; n < near.size(); ++n) {
        const double s = scaled_distance(boxes[near[n]], p, config.margin);
        if (s <= best) {
          best = s;
          owner[k] = static_cast<int>(n);
        }
      }
      if (owner[k] >= 0) ++count[owner[k]];
    }
    bool moving_holds = false, static_holds = false, movers_apart = false;
    for (std::size_t n = 0; n < near.size(); ++n) {
      if (count[n] < config.min_points) continue;
      (split_boxes[near[n]].moving ? moving_holds : static_holds) = true;
      for (std::size_t o = 0; o < n; ++o)
        if (count[o] >= config.min_points &&
            movers_apart_enough(split_boxes[near[n]], split_boxes[near[o]], config))
          movers_apart = true;
    }
    if (!(moving_holds && static_holds) && !movers_apart) continue;
    // Small shares go to the nearest box that holds a large share; the outside points go to the
    // nearest moving one (they are its object's part ahead of its last box).
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (owner[k] >= 0 && count[owner[k]] >= config.min_points) continue;
      const Eigen::Vector3d p = points[idx[k]].cast<double>();
      double best = std::numeric_limits<double>::infinity();
      int to = -1;
      for (std::size_t n = 0; n < near.size(); ++n) {
        if (count[n] < config.min_points) continue;
        if (owner[k] < 0 && moving_holds && !split_boxes[near[n]].moving) continue;
        const double s = scaled_distance(boxes[near[n]], p, config.margin);
        if (s < best) {
          best = s;
          to = static_cast<int>(n);
        }
      }
      owner[k] = to;
    }
    std::vector<std::vector<int>> parts(near.size() + 1);
    for (std::size_t k = 0; k < idx.size(); ++k)
      parts[owner[k] >= 0 ? static_cast<std::size_t>(owner[k]) : near.size()].push_back(idx[k]);
    std::vector<std::vector<int>> kept;
    for (auto& p : parts)
      if (!p.empty()) kept.push_back(std::move(p));
    if (kept.size() < 2) continue;
    clusters[c] = std::move(kept[0]);
    for (std::size_t k = 1; k < kept.size(); ++k) clusters.push_back(std::move(kept[k]));
    ++splits;
  }
  return splits;
}

}  // namespace dynobs
