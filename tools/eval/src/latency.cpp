#include "dynobs/eval/latency.hpp"

#include <algorithm>
#include <limits>

namespace dynobs::eval {

LatencyResult detection_latency(const MotAccumulator& acc) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::map<int, FirstSeen>& first_dynamic = acc.first_dynamic();
  LatencyResult r;
  double sum = 0;
  r.max = nan;
  for (const auto& [id, seen] : acc.first_seen()) {
    ObjectLatency o;
    o.gt_id = id;
    o.first_frame = seen.frame;
    o.first_time = seen.time;
    o.detected_time = nan;
    o.latency = nan;
    auto it = first_dynamic.find(id);
    if (it != first_dynamic.end()) {
      o.detected_frame = it->second.frame;
      o.detected_time = it->second.time;
      o.latency = o.detected_time - o.first_time;
      o.latency_frames = o.detected_frame - o.first_frame;
      sum += o.latency;
      r.max = r.num_detected == 0 ? o.latency : std::max(r.max, o.latency);
      ++r.num_detected;
    } else {
      ++r.num_never_detected;
    }
    r.objects.push_back(o);
  }
  r.num_objects = static_cast<long>(r.objects.size());
  r.mean = r.num_detected > 0 ? sum / static_cast<double>(r.num_detected) : nan;
  return r;
}

}  // namespace dynobs::eval
