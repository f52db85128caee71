#include "dynobs/perception/accumulation.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs {

Accumulator::Accumulator(AccumulationConfig config) : config_(config) {}

std::size_t Accumulator::add(const Scan& scan, const Trajectory& poses, double now) {
  const std::size_t n = scan.points.size();
  const bool has_label = scan.label.size() == n && n > 0;
  Chunk chunk;
  chunk.points.reserve(n);
  chunk.time.reserve(n);
  if (has_label) chunk.label.reserve(n);
  // Time span of the finite points.
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!scan.points[i].allFinite() || !std::isfinite(scan.time[i])) continue;
    const double t = scan.stamp + scan.time[i];
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
  }
  std::size_t dropped = 0;
  if (t0 > t1) {
    dropped = n;
  } else {
    // Pose look-up table on a regular grid over [t0, t1] (nearest grid pose per point).
    const double step = config_.pose_step;
    const std::size_t slots =
        step > 0.0 ? static_cast<std::size_t>(std::ceil((t1 - t0) / step)) + 1 : 0;
    std::vector<Eigen::Matrix3f> rot(slots);
    std::vector<Eigen::Vector3f> pos(slots);
    for (std::size_t k = 0; k < slots; ++k) {
      const Pose p = poses.at(std::min(t1, t0 + static_cast<double>(k) * step));
      rot[k] = p.q.toRotationMatrix().cast<float>();
      pos[k] = p.p.cast<float>();
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!scan.points[i].allFinite() || !std::isfinite(scan.time[i])) {
        ++dropped;
        continue;
      }
      const double t = scan.stamp + scan.time[i];
      Eigen::Vector3f w;
      if (slots > 0) {
        const std::size_t k =
            std::min(slots - 1, static_cast<std::size_t>(std::lround((t - t0) / step)));
        w = rot[k] * scan.points[i] + pos[k];
      } else {
        const Pose p = poses.at(t);
        w = (p.q * scan.points[i].cast<double>() + p.p).cast<float>();
      }
      chunk.points.push_back(w);
      chunk.time.push_back(t);
      if (has_label) chunk.label.push_back(scan.label[i]);
    }
    chunk.t_min = t0;
    chunk.t_max = t1;
    chunks_.push_back(std::move(chunk));
  }
  const double oldest = now - config_.window;
  while (!chunks_.empty() && chunks_.front().t_max <= oldest) chunks_.pop_front();
  return dropped;
}

void Accumulator::cloud(double now, std::vector<Eigen::Vector3f>& points,
                        std::vector<std::int32_t>& labels) const {
  points.clear();
  labels.clear();
  const double oldest = now - config_.window;
  bool all_labelled = !chunks_.empty();
  std::size_t total = 0;
  for (const Chunk& c : chunks_) {
    total += c.points.size();
    if (c.label.size() != c.points.size() || c.points.empty()) all_labelled = false;
  }
  points.reserve(total);
  if (all_labelled) labels.reserve(total);
  for (const Chunk& c : chunks_) {
    const bool whole = c.t_min > oldest && c.t_max <= now;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      if (!whole && !(c.time[i] > oldest && c.time[i] <= now)) continue;
      points.push_back(c.points[i]);
      if (all_labelled) labels.push_back(c.label[i]);
    }
  }
}

}  // namespace dynobs
