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

void MotionErrorAccumulator::add(const MotPair& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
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
  auto add = [](Sums& t, double e) {
    ++t.count;
    t.sum += e;
    t.sq += e * e;
    t.max = std::max(t.max, e);
  };
  ObjectSums& obj = per_[p.gt_id];
  add(all_.pos, s.position_error);
  add(obj.pos, s.position_error);
  if (have_v) {
    add(all_.vel, s.velocity_error);
    add(obj.vel, s.velocity_error);
  }
  if (keep_series_) series_.push_back(s);
}

ErrorStats MotionErrorAccumulator::stats(const Sums& t) {
  ErrorStats s;
  s.count = t.count;
  if (t.count == 0) {
    s.mean = s.rmse = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.mean = t.sum / static_cast<double>(t.count);
  s.rmse = std::sqrt(t.sq / static_cast<double>(t.count));
  s.max = t.max;
  return s;
}

MotionErrors MotionErrorAccumulator::result() const {
  MotionErrors out;
  out.overall = {stats(all_.pos), stats(all_.vel)};
  for (const auto& [id, o] : per_) out.per_object[id] = {stats(o.pos), stats(o.vel)};
  out.series = series_;
  return out;
}

MotionErrors motion_errors(const std::vector<MotPair>& pairs) {
  MotionErrorAccumulator acc;
  for (const MotPair& p : pairs) acc.add(p);
  return acc.result();
}

}  // namespace dynobs::eval
