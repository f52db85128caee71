#include "dynobs/perception/consistency.hpp"

#include <algorithm>

#include "dynobs/perception/association.hpp"

namespace dynobs {

ConsistencyFilter::ConsistencyFilter(MotionConfig config) : config_(config) {}

std::vector<bool> ConsistencyFilter::update(double t, const std::vector<Eigen::Vector3d>& centroids,
                                            const std::vector<int>& raw_dynamic,
                                            const std::vector<Eigen::Vector3d>& velocity_hint) {
  const std::size_t m = centroids.size();
  const double gate2 = config_.consistency_gate * config_.consistency_gate;
  // Squared distances to the advanced previous centroids; closest pairs first (the one association
  // step, greedy policy; ties by index: deterministic).
  Eigen::MatrixXd d2(static_cast<Eigen::Index>(entries_.size()), static_cast<Eigen::Index>(m));
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    const Entry& en = entries_[e];
    const Eigen::Vector3d predicted = en.centroid + en.velocity * (t - en.time);
    for (std::size_t c = 0; c < m; ++c)
      d2(static_cast<Eigen::Index>(e), static_cast<Eigen::Index>(c)) =
          (centroids[c] - predicted).squaredNorm();
  }
  const std::vector<int> match = associate(d2, gate2, AssociationPolicy::Greedy);
  std::vector<bool> used(entries_.size(), false);
  for (int e : match)
    if (e >= 0) used[static_cast<std::size_t>(e)] = true;
  std::vector<Entry> next;
  next.reserve(m + entries_.size());
  std::vector<bool> consistent(m, true);
  for (std::size_t c = 0; c < m; ++c) {
    Entry en;
    if (match[c] >= 0) en.history = std::move(entries_[match[c]].history);
    en.time = t;
    en.centroid = centroids[c];
    en.velocity = c < velocity_hint.size() ? velocity_hint[c] : Eigen::Vector3d::Zero();
    if (raw_dynamic[c] >= 0) en.history.emplace_back(t, raw_dynamic[c] == 1);
    while (!en.history.empty() && en.history.front().first < t - config_.consistency_window) {
      en.history.pop_front();
    }
    if (raw_dynamic[c] == 1) {
      for (const auto& h : en.history) {
        if (!h.second) consistent[c] = false;
      }
    }
    next.push_back(std::move(en));
  }
  // Unmatched previous clusters are remembered for one window (short occlusions).
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    if (!used[e] && t - entries_[e].time <= config_.consistency_window) {
      next.push_back(std::move(entries_[e]));
    }
  }
  entries_ = std::move(next);
  return consistent;
}

}  // namespace dynobs
