#include "dynobs/perception/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "dynobs/perception/dbscan.hpp"
#include "dynobs/perception/obb.hpp"
#include "dynobs/perception/voxel_filter.hpp"

namespace dynobs {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point& t0) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t0).count();
  t0 = now;
  return ms;
}

Tracker::Model model_of(Method m) {
  return m == Method::BaselineCentroidKf ? Tracker::Model::CentroidCv : Tracker::Model::RigidBody;
}

}  // namespace

Pipeline::Pipeline(PipelineConfig config)
    : config_((validate(config), config)),
      accumulator_(config.accumulation),
      ground_(config.ground),
      history_(config.motion),
      consistency_(config.motion),
      tracker_(config.tracker, model_of(config.method)) {}

void Pipeline::reset() {
  accumulator_.reset();
  ground_.reset();
  history_.reset();
  consistency_.reset();
  tracker_.reset();
  started_ = false;
  last_stamp_ = last_time_ = 0.0;
}

FrameResult Pipeline::process(const Scan& scan, const Trajectory& poses) {
  const Clock::time_point start = Clock::now();
  Clock::time_point tick = start;
  FrameResult out;
  out.index = scan.index;
  // ---- input checks
  if (!std::isfinite(scan.stamp)) {
    std::ostringstream msg;
    msg << "Pipeline::process: frame " << scan.index << " has a non-finite stamp";
    throw std::invalid_argument(msg.str());
  }
  if (started_ && scan.stamp < last_stamp_) {
    std::ostringstream msg;
    msg.precision(9);
    msg << "Pipeline::process: frame " << scan.index << " stamp " << scan.stamp
        << " is before the previous stamp " << last_stamp_ << " (expected non-decreasing stamps)";
    throw std::invalid_argument(msg.str());
  }
  const std::size_t n = scan.points.size();
  if (scan.time.size() != n || (!scan.label.empty() && scan.label.size() != n) ||
      (!scan.line.empty() && scan.line.size() != n)) {
    std::ostringstream msg;
    msg << "Pipeline::process: frame " << scan.index << " has " << n << " points but "
        << scan.time.size() << " times, " << scan.label.size() << " labels and " << scan.line.size()
        << " lines (expected equal lengths; labels/lines may be empty)";
    throw std::invalid_argument(msg.str());
  }
  double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
  for (std::size_t i = 0; i < n; ++i) {
    if (!scan.points[i].allFinite() || !std::isfinite(scan.time[i])) continue;
    t_lo = std::min(t_lo, scan.stamp + scan.time[i]);
    t_hi = std::max(t_hi, scan.stamp + scan.time[i]);
  }
  if (t_lo > t_hi) t_lo = t_hi = scan.stamp;
  const double t = std::max(t_hi, started_ ? last_time_ : t_hi);
  if (!poses.covers(t_lo, t)) {
    std::ostringstream msg;
    msg.precision(9);
    msg << "Pipeline::process: frame " << scan.index << " spans [" << t_lo << ", " << t
        << "] s but the sensor poses cover ";
    if (poses.empty()) {
      msg << "nothing (no poses)";
    } else {
      msg << "[" << poses.begin() << ", " << poses.end() << "] s";
    }
    throw std::out_of_range(msg.str());
  }
  started_ = true;
  last_stamp_ = scan.stamp;
  last_time_ = t;
  out.time = t;
  const Pose sensor = poses.at(t);

  // ---- 1. accumulation (Eq. 1)
  std::vector<Eigen::Vector3f> acc;
  std::vector<std::int32_t> acc_label;
  out.dropped_points = accumulator_.add(scan, poses, t);
  accumulator_.cloud(t, acc, acc_label);
  out.timings.accumulate = ms_since(tick);

  // ---- 2. voxel-centre filter
  const std::vector<std::size_t> kept = voxel_center_filter(acc, config_.voxel);
  out.cloud.resize(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) out.cloud[k] = acc[kept[k]];
  if (!acc_label.empty()) {
    out.gt_label.resize(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) out.gt_label[k] = acc_label[kept[k]];
  }
  const std::size_t m = out.cloud.size();
  out.timings.voxel = ms_since(tick);

  // ---- 3. ground
  std::vector<std::uint8_t> is_ground;
  out.ground = ground_.segment(out.cloud, is_ground);
  out.ground_found = out.ground.found;
  out.timings.ground = ms_since(tick);

  // ---- 4. DBSCAN on the non-ground points
  std::vector<int> obstacle;
  obstacle.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (!is_ground[i]) obstacle.push_back(static_cast<int>(i));
  }
  std::vector<Eigen::Vector3f> obstacle_points(obstacle.size());
  for (std::size_t k = 0; k < obstacle.size(); ++k) obstacle_points[k] = out.cloud[obstacle[k]];
  DbscanResult db = dbscan(obstacle_points, config_.dbscan);
  merge_fragments(obstacle_points, config_.dbscan, db);
  out.cluster_id.assign(m, -1);
  out.clusters.resize(static_cast<std::size_t>(db.num_clusters));
  out.point_label.assign(m, PointLabel::Noise);
  for (std::size_t i = 0; i < m; ++i) {
    if (is_ground[i]) out.point_label[i] = PointLabel::Ground;
  }
  for (std::size_t k = 0; k < obstacle.size(); ++k) {
    const int c = db.cluster_id[k];
    if (c < 0) continue;
    out.cluster_id[obstacle[k]] = c;
    out.clusters[c].indices.push_back(obstacle[k]);
  }
  out.timings.cluster = ms_since(tick);

  // ---- 6a. OBBs (needed to find each cluster's track before the motion test)
  tracker_.predict(t);
  for (Cluster& c : out.clusters) {
    c.box = fit_obb(out.cloud, c.indices, config_.obb);
    c.centroid = centroid(out.cloud, c.indices);
  }
  // Each cluster's nearest predicted track within the gate (occlusion exception, velocity hint).
  const std::vector<KalmanTrack>& filters = tracker_.filters();
  std::vector<int> near_track(out.clusters.size(), -1);
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    double best = config_.tracker.gate;
    for (std::size_t f = 0; f < filters.size(); ++f) {
      const double d = (filters[f].p - out.clusters[c].box.center).norm();
      if (d <= best) {
        best = d;
        near_track[c] = static_cast<int>(f);
      }
    }
  }
  out.timings.obb = ms_since(tick);

  // ---- 5. point-motion classification (Algorithm 2) + consistency
  const std::shared_ptr<const ReferenceCloud> ref = history_.reference(t);
  out.has_reference = ref != nullptr;
  std::vector<PointMotion> state(m, PointMotion::Invalid);
  std::vector<int> raw(out.clusters.size(), -1);
  std::vector<Eigen::Vector3d> hint(out.clusters.size(), Eigen::Vector3d::Zero());
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    Cluster& cl = out.clusters[c];
    Obb own;
    const Obb* own_ptr = nullptr;
    if (near_track[c] >= 0) {
      const KalmanTrack& k = filters[near_track[c]];
      own = Tracker::box_of(k);
      // Grow the predicted box by the motion over δ so it also holds the object's old position.
      own.size = own.size.cwiseMax(cl.box.size) +
                 Eigen::Vector3d::Constant(2.0 * k.v.norm() * config_.motion.delta);
      own_ptr = &own;
      hint[c] = k.v;
    }
    if (ref) {
      const ClusterMotion cm = classify_cluster(*ref, t, out.cloud, cl.indices, own_ptr,
                                                config_.motion, config_.method, state);
      cl.dyn = cm.dyn;
      cl.total = cm.total;
      // Too few valid points: undecided (not recorded by the consistency check).
      if (cm.total >= config_.motion.min_valid) raw[c] = cm.dynamic ? 1 : 0;
    }
  }
  std::vector<Eigen::Vector3d> centroids(out.clusters.size());
  for (std::size_t c = 0; c < out.clusters.size(); ++c) centroids[c] = out.clusters[c].centroid;
  const std::vector<bool> consistent = consistency_.update(t, centroids, raw, hint);
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    Cluster& cl = out.clusters[c];
    if (raw[c] == 1) {
      cl.label = consistent[c] ? ObjectLabel::Dynamic : ObjectLabel::Uncertain;
    } else {
      cl.label = ObjectLabel::Static;
    }
    const PointLabel pl = cl.label == ObjectLabel::Dynamic     ? PointLabel::Dynamic
                          : cl.label == ObjectLabel::Uncertain ? PointLabel::Uncertain
                                                               : PointLabel::Static;
    for (int i : cl.indices) out.point_label[i] = pl;
  }
  history_.add(t, sensor, out.cloud);
  out.timings.motion = ms_since(tick);

  // ---- 7. tracking
  std::vector<TrackMeasurement> meas(out.clusters.size());
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    meas[c].box = out.clusters[c].box;
    meas[c].centroid = out.clusters[c].centroid;
    meas[c].label = out.clusters[c].label;
  }
  const std::vector<int> ids = tracker_.update(t, meas, sensor.p);
  for (std::size_t c = 0; c < out.clusters.size(); ++c) out.clusters[c].track_id = ids[c];
  out.tracks = tracker_.tracks(t);
  out.timings.track = ms_since(tick);
  out.timings.total = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

}  // namespace dynobs
