#include "dynobs/eval/report.hpp"

#include <cmath>
#include <cstdio>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::eval {

namespace {

Json stats_json(const ErrorStats& s) {
  Json j = Json::object();
  j.set("mean", Json(s.mean)).set("rmse", Json(s.rmse)).set("max", Json(s.max));
  j.set("count", Json(s.count));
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
  r.motion = motion_errors(acc.pairs());
  r.latency = detection_latency(acc);
  return r;
}

EvalReport evaluate(const std::vector<io::GtRow>& gt, const std::vector<io::TrackRow>& tracks,
                    const MotOptions& options) {
  return make_report(accumulate_mot(gt, tracks, options));
}

Json to_json(const EvalReport& r) {
  const MotMetrics& m = r.mot;
  Json j = Json::object();
  j.set("mota", Json(m.mota)).set("motp", Json(m.motp));
  j.set("miss_rate", Json(m.miss_rate)).set("fp_rate", Json(m.fp_rate));
  j.set("mismatch_rate", Json(m.mismatch_rate));
  j.set("num_gt", Json(m.num_gt)).set("num_matches", Json(m.num_matches));
  j.set("num_detections", Json(m.num_detections)).set("num_misses", Json(m.num_misses));
  j.set("num_fp", Json(m.num_fp)).set("num_switches", Json(m.num_switches));
  j.set("num_frames", Json(m.num_frames)).set("num_hypotheses", Json(m.num_hypotheses));
  j.set("num_ignored", Json(m.num_ignored)).set("num_objects", Json(m.num_objects));
  const MotionErrorSummary& e = r.motion.overall;
  j.set("position_error_mean", Json(e.position.mean));
  j.set("position_error_rmse", Json(e.position.rmse));
  j.set("position_error_max", Json(e.position.max));
  j.set("velocity_error_mean", Json(e.velocity.mean));
  j.set("velocity_error_rmse", Json(e.velocity.rmse));
  j.set("velocity_error_max", Json(e.velocity.max));
  j.set("num_velocity_pairs", Json(e.velocity.count));
  j.set("latency_mean", Json(r.latency.mean)).set("latency_max", Json(r.latency.max));
  j.set("num_detected_objects", Json(r.latency.num_detected));
  j.set("num_never_detected", Json(r.latency.num_never_detected));

  Json opt = Json::object();
  opt.set("max_dist", Json(r.options.max_dist))
      .set("min_visible_points", Json(r.options.min_visible_points));
  opt.set("count_uncertain", Json(r.options.count_uncertain));
  opt.set("ignore_near_occluded", Json(r.options.ignore_near_occluded));
  j.set("options", std::move(opt));

  Json per = Json::array();
  for (const ObjectLatency& o : r.latency.objects) {
    Json x = Json::object();
    x.set("id", Json(o.gt_id)).set("first_frame", Json(o.first_frame));
    x.set("first_time", Json(o.first_time));
    x.set("detected_frame", o.detected_frame >= 0 ? Json(o.detected_frame) : Json());
    x.set("latency", Json(o.latency));
    auto it = r.motion.per_object.find(o.gt_id);
    if (it != r.motion.per_object.end()) {
      x.set("position_error", stats_json(it->second.position));
      x.set("velocity_error", stats_json(it->second.velocity));
    }
    per.push(std::move(x));
  }
  j.set("per_object", std::move(per));

  if (r.points) {
    const PointMetrics& p = *r.points;
    Json pj = Json::object();
    pj.set("tp", Json(p.tp)).set("fp", Json(p.fp)).set("fn", Json(p.fn)).set("tn", Json(p.tn));
    pj.set("dynamic_precision", Json(p.dynamic_precision));
    pj.set("dynamic_recall", Json(p.dynamic_recall)).set("dynamic_iou", Json(p.dynamic_iou));
    pj.set("static_precision", Json(p.static_precision));
    pj.set("static_recall", Json(p.static_recall)).set("static_iou", Json(p.static_iou));
    pj.set("accuracy", Json(p.accuracy)).set("num_points", Json(p.num_points));
    j.set("point_metrics", std::move(pj));
  }
  return j;
}

void write_metrics_json(const std::string& path, const EvalReport& report) {
  util::write_file_atomic(path, to_json(report).dump(2) + "\n");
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

}  // namespace dynobs::eval
