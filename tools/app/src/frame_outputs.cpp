#include "dynobs/app/frame_outputs.hpp"

#include <algorithm>
#include <cstdio>

#include "dynobs/io/pcd.hpp"

namespace dynobs::app {

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}
}  // namespace

void write_point_labels(const std::string& dir, const FrameResult& r) {
  std::vector<std::int32_t> label, cluster(r.cluster_id.begin(), r.cluster_id.end());
  label.reserve(r.point_label.size());
  for (PointLabel l : r.point_label) label.push_back(static_cast<std::int32_t>(l));
  std::vector<std::pair<std::string, std::vector<std::int32_t>>> fields = {{"label", label},
                                                                           {"cluster", cluster}};
  if (!r.gt_label.empty()) fields.emplace_back("gt_label", r.gt_label);
  char name[32];
  std::snprintf(name, sizeof name, "/%06d.pcd", r.index);
  io::write_pcd_labels(dir + name, r.cloud, fields);
}

TimingSummary summarize_timings(const std::vector<StageTimings>& frames) {
  TimingSummary s;
  auto field = [&](double StageTimings::*m, double q) {
    std::vector<double> v;
    v.reserve(frames.size());
    for (const auto& f : frames) v.push_back(f.*m);
    return quantile(v, q);
  };
  for (double StageTimings::*m :
       {&StageTimings::accumulate, &StageTimings::voxel, &StageTimings::ground,
        &StageTimings::cluster, &StageTimings::motion, &StageTimings::obb, &StageTimings::track,
        &StageTimings::total}) {
    s.median.*m = field(m, 0.5);
    s.p95.*m = field(m, 0.95);
    s.p99.*m = field(m, 0.99);
    s.max.*m = field(m, 1.0);
  }
  for (const auto& f : frames) s.mean_total += f.total / static_cast<double>(frames.size());
  return s;
}

}  // namespace dynobs::app
