#include "dynobs/eval/motion_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs::eval {

ErrorStats error_stats(const std::vector<double>& errors) {
  ErrorStats s;
  s.count = static_cast<long>(errors.size());
  if (errors.empty()) {
    s.mean = s.rmse = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0, sq = 0, mx = 0;
  for (double e : errors) {
    sum += e;
    sq += e * e;
    mx = std::max(mx, e);
  }
  s.mean = sum / static_cast<double>(errors.size());
  s.rmse = std::sqrt(sq / static_cast<double>(errors.size()));
  s.max = mx;
  return s;
}

MotionErrors motion_errors(const std::vector<MotPair>& pairs) {
  struct Lists {
    std::vector<double> pos, vel;
  };
  Lists all;
  std::map<int, Lists> per;
  MotionErrors out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const MotPair& p : pairs) {
    SpeedSample s;
    s.frame = p.frame;
    s.time = p.time;
    s.gt_id = p.gt_id;
    s.track_id = p.track_id;
    s.position_error = (p.est_p - p.gt_p).norm();
    s.true_speed = p.gt_v.allFinite() ? p.gt_v.norm() : nan;
    s.est_speed = p.est_v.allFinite() ? p.est_v.norm() : nan;
    const bool have_v = p.gt_v.allFinite() && p.est_v.allFinite();
    s.velocity_error = have_v ? (p.est_v - p.gt_v).norm() : nan;
    all.pos.push_back(s.position_error);
    per[p.gt_id].pos.push_back(s.position_error);
    if (have_v) {
      all.vel.push_back(s.velocity_error);
      per[p.gt_id].vel.push_back(s.velocity_error);
    }
    out.series.push_back(s);
  }
  out.overall = {error_stats(all.pos), error_stats(all.vel)};
  for (const auto& [id, l] : per) out.per_object[id] = {error_stats(l.pos), error_stats(l.vel)};
  return out;
}

}  // namespace dynobs::eval
