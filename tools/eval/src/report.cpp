#include "dynobs/eval/report.hpp"

#include <cmath>
#include <cstdio>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::eval {

namespace {

Json stats_json(const ErrorStats& s) {
  Json j = Json::object();
  j["mean"] = rounded(s.mean);
  j["rmse"] = rounded(s.rmse);
  j["max"] = rounded(s.max);
  j["count"] = s.count;
  return j;
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.insert(0, w - s.size(), ' ');
  return s;
}

}  // namespace

EvalReport make_report(const MotAccumulator& acc) {
  EvalReport r;
  r.options = acc.options();
  r.mot = acc.metrics();
  r.motion = acc.motion_errors();
  r.latency = detection_latency(acc);
  r.misses = acc.misses();
  return r;
}

EvalReport evaluate(const std::vector<io::GtRow>& gt, const std::vector<io::TrackRow>& tracks,
                    const MotOptions& options) {
  return make_report(accumulate_mot(gt, tracks, options));
}

Json to_json(const EvalReport& r) {
  const MotMetrics& m = r.mot;
  Json j = Json::object();
  j["mota"] = rounded(m.mota);
  j["motp"] = rounded(m.motp);
  j["miss_rate"] = rounded(m.miss_rate);
  j["fp_rate"] = rounded(m.fp_rate);
  j["mismatch_rate"] = rounded(m.mismatch_rate);
  j["num_gt"] = m.num_gt;
  j["num_matches"] = m.num_matches;
  j["num_detections"] = m.num_detections;
  j["num_misses"] = m.num_misses;
  j["num_fp"] = m.num_fp;
  j["num_switches"] = m.num_switches;
  j["num_frames"] = m.num_frames;
  j["num_hypotheses"] = m.num_hypotheses;
  j["num_ignored"] = m.num_ignored;
  j["num_objects"] = m.num_objects;
  const MotionErrorSummary& e = r.motion.overall;
  j["position_error_mean"] = rounded(e.position.mean);
  j["position_error_rmse"] = rounded(e.position.rmse);
  j["position_error_max"] = rounded(e.position.max);
  j["velocity_error_mean"] = rounded(e.velocity.mean);
  j["velocity_error_rmse"] = rounded(e.velocity.rmse);
  j["velocity_error_max"] = rounded(e.velocity.max);
  j["num_velocity_pairs"] = e.velocity.count;
  j["latency_mean"] = rounded(r.latency.mean);
  j["latency_max"] = rounded(r.latency.max);
  j["num_detected_objects"] = r.latency.num_detected;
  j["num_never_detected"] = r.latency.num_never_detected;

  Json opt = Json::object();
  opt["max_dist"] = rounded(r.options.max_dist);
  opt["min_visible_points"] = r.options.min_visible_points;
  opt["count_uncertain"] = r.options.count_uncertain;
  opt["ignore_near_occluded"] = r.options.ignore_near_occluded;
  j["options"] = std::move(opt);

  Json per = Json::array();
  for (const ObjectLatency& o : r.latency.objects) {
    Json x = Json::object();
    x["id"] = o.gt_id;
    x["first_frame"] = o.first_frame;
    x["first_time"] = rounded(o.first_time);
    x["detected_frame"] = o.detected_frame >= 0 ? Json(o.detected_frame) : Json();
    x["latency"] = rounded(o.latency);
    auto it = r.motion.per_object.find(o.gt_id);
    if (it != r.motion.per_object.end()) {
      x["position_error"] = stats_json(it->second.position);
      x["velocity_error"] = stats_json(it->second.velocity);
    }
    per.push_back(std::move(x));
  }
  j["per_object"] = std::move(per);

  if (r.points) {
    const PointMetrics& p = *r.points;
    Json pj = Json::object();
    pj["tp"] = p.tp;
    pj["fp"] = p.fp;
    pj["fn"] = p.fn;
    pj["tn"] = p.tn;
    pj["dynamic_precision"] = rounded(p.dynamic_precision);
    pj["dynamic_recall"] = rounded(p.dynamic_recall);
    pj["dynamic_iou"] = rounded(p.dynamic_iou);
    pj["static_precision"] = rounded(p.static_precision);
    pj["static_recall"] = rounded(p.static_recall);
    pj["static_iou"] = rounded(p.static_iou);
    pj["accuracy"] = rounded(p.accuracy);
    pj["num_points"] = p.num_points;
    pj["dynamic_fraction"] = rounded(p.dynamic_fraction);
    j["point_metrics"] = std::move(pj);
  }
  return j;
}

void write_metrics_json(const std::string& path, const EvalReport& report) {
  write_json(path, to_json(report));
}

std::string format_report(const EvalReport& r) {
  const MotMetrics& m = r.mot;
  auto pct = [](double v) { return fmt("%.2f %%", 100.0 * v); };
  auto count = [](long v) { return pad(std::to_string(v), 8); };
  std::string s;
  s += "CLEAR MOT  (T = " + fmt("%.2f", r.options.max_dist) +
       " m, K = " + std::to_string(r.options.min_visible_points) + " points, hypotheses: dynamic" +
       (r.options.count_uncertain ? " + uncertain" : "") + ")\n";
  s += "  frames            " + count(m.num_frames) + "\n";
  s += "  GT objects        " + count(m.num_gt) + "   (" + std::to_string(m.num_objects) +
       " distinct)\n";
  s += "  hypotheses        " + count(m.num_hypotheses) + "   (" + std::to_string(m.num_ignored) +
       " excused near occluded obstacles)\n";
  s += "  matches           " + count(m.num_detections) + "   (" + std::to_string(m.num_switches) +
       " with an identity switch)\n";
  s += "  misses            " + count(m.num_misses) + "   miss rate       " +
       pad(pct(m.miss_rate), 9) + "\n";
  s += "  false positives   " + count(m.num_fp) + "   FP rate         " + pad(pct(m.fp_rate), 9) +
       "\n";
  s += "  mismatches        " + count(m.num_switches) + "   mismatch rate   " +
       pad(pct(m.mismatch_rate), 9) + "\n";
  s += "  MOTA                                 " + pad(pct(m.mota), 9) + "\n";
  s += "  MOTP                                 " + pad(fmt("%.3f m", m.motp), 9) + "\n";
  const MotionErrorSummary& e = r.motion.overall;
  s += "Motion error over matches       mean      RMSE       max      n\n";
  auto row = [&](const char* name, const ErrorStats& st) {
    return std::string(name) + pad(fmt("%.3f", st.mean), 10) + pad(fmt("%.3f", st.rmse), 10) +
           pad(fmt("%.3f", st.max), 10) + pad(std::to_string(st.count), 7) + "\n";
  };
  s += row("  position (m)            ", e.position);
  s += row("  velocity (m/s)          ", e.velocity);
  s += "Detection latency: mean " + fmt("%.3f s", r.latency.mean) + ", max " +
       fmt("%.3f s", r.latency.max) + ", detected " + std::to_string(r.latency.num_detected) +
       " of " + std::to_string(r.latency.num_objects) + " objects (" +
       std::to_string(r.latency.num_never_detected) + " never)\n";
  if (!r.latency.objects.empty()) {
    s += "Per object    id   pos mean (m)   vel mean (m/s)   latency (s)\n";
    for (const ObjectLatency& o : r.latency.objects) {
      double pm = NAN, vm = NAN;
      auto it = r.motion.per_object.find(o.gt_id);
      if (it != r.motion.per_object.end()) {
        pm = it->second.position.mean;
        vm = it->second.velocity.mean;
      }
      s += "          " + pad(std::to_string(o.gt_id), 6) + pad(fmt("%.3f", pm), 15) +
           pad(fmt("%.3f", vm), 17) + pad(fmt("%.3f", o.latency), 14) + "\n";
    }
  }
  if (r.points) {
    const PointMetrics& p = *r.points;
    s += "Points (dynamic class): precision " + pct(p.dynamic_precision) + ", recall " +
         pct(p.dynamic_recall) + ", IoU " + pct(p.dynamic_iou) + " over " +
         std::to_string(p.num_points) + " points\n";
  }
  return s;
}

void write_speed_series_csv(const std::string& path, const std::vector<SpeedSample>& series) {
  std::string out =
      "frame,time,gt_id,track_id,true_speed,est_speed,position_error,velocity_error\n";
  for (const SpeedSample& x : series)
    out += std::to_string(x.frame) + "," + io::format_fixed(x.time, 9) + "," +
           std::to_string(x.gt_id) + "," + std::to_string(x.track_id) + "," +
           io::format_fixed(x.true_speed, 6) + "," + io::format_fixed(x.est_speed, 6) + "," +
           io::format_fixed(x.position_error, 6) + "," + io::format_fixed(x.velocity_error, 6) +
           "\n";
  util::write_file_atomic(path, out);
}

void write_misses_csv(const std::string& path, const std::vector<MotMiss>& misses) {
  std::string out = "frame,time,gt_id,visible_points,x,y,z,gap,nearest\n";
  for (const MotMiss& x : misses)
    out += std::to_string(x.frame) + "," + io::format_fixed(x.time, 9) + "," +
           std::to_string(x.gt_id) + "," + std::to_string(x.visible_points) + "," +
           io::format_fixed(x.gt_p.x(), 6) + "," + io::format_fixed(x.gt_p.y(), 6) + "," +
           io::format_fixed(x.gt_p.z(), 6) + "," + std::to_string(x.gap) + "," +
           io::format_fixed(x.nearest, 6) + "\n";
  util::write_file_atomic(path, out);
}

}  // namespace dynobs::eval
