#include "dynobs/perception/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "dynobs/perception/association.hpp"
#include "dynobs/perception/dbscan.hpp"
#include "dynobs/perception/decision.hpp"
#include "dynobs/perception/gather.hpp"
#include "dynobs/perception/head_split.hpp"
#include "dynobs/perception/obb.hpp"
#include "dynobs/perception/shadow_merge.hpp"
#include "dynobs/perception/split.hpp"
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

PointLabel point_label_of(ObjectLabel l) {
  return l == ObjectLabel::Dynamic     ? PointLabel::Dynamic
         : l == ObjectLabel::Uncertain ? PointLabel::Uncertain
                                       : PointLabel::Static;
}

}  // namespace

Pipeline::Pipeline(PipelineConfig config)
    : config_((validate(config), config)),
      accumulator_(config.accumulation),
      ground_(config.ground),
      local_ground_(config.ground),
      history_(config.motion),
      free_space_(config.free_space),
      consistency_(config.motion),
      tracker_(config.tracker, model_of(config.method),
               config.method == Method::Dynobs ? &config.decision : nullptr) {}

void Pipeline::reset() {
  accumulator_.reset();
  ground_.reset();
  local_ground_.reset();
  history_.reset();
  free_space_.reset();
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
  const double t = check_input(scan, poses);
  started_ = true;
  last_stamp_ = scan.stamp;
  last_time_ = t;
  out.time = t;
  const Pose sensor = poses.at(t);

  accumulate(scan, poses, t, out);  // §2.1, Eq. 1
  out.timings.accumulate = ms_since(tick);
  filter_voxels(out);  // §2.2
  out.timings.voxel = ms_since(tick);
  segment_ground(out);  // §2.2 (dynobs: local ground model)
  out.timings.ground = ms_since(tick);
  frame_image_.reset();
  cluster(t, poses, out);  // §3.1, Algorithm 1
  tracker_.predict(t);
  if (dynobs() && config_.split.enabled) split_clusters(t, out);  // fused objects apart
  out.timings.cluster = ms_since(tick);
  fit_boxes(out);  // §3.3 OBBs, needed before the motion test to find each cluster's track
  const std::vector<int> track_of = associate(t, sensor.p, out);  // the one association step
  out.timings.obb = ms_since(tick);
  classify_motion(t, track_of, out);  // §3.2, Algorithm 2 (dynobs: + free-space evidence)
  decide(t, sensor, track_of, out);   // cluster labels: Is_consistent (paper) or evidence (dynobs)
  remember(t, sensor, poses, out);
  out.timings.motion = ms_since(tick);
  track(t, sensor, track_of, out);  // §3.3 Kalman tracks
  label_points(out);
  out.timings.track = ms_since(tick);
  out.timings.total = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

double Pipeline::check_input(const Scan& scan, const Trajectory& poses) const {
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
  return t;
}

void Pipeline::accumulate(const Scan& scan, const Trajectory& poses, double t, FrameResult& out) {
  out.dropped_points = accumulator_.add(scan, poses, t);
  accumulator_.cloud(t, acc_, acc_label_);
}

void Pipeline::filter_voxels(FrameResult& out) {
  const std::vector<std::size_t> kept = voxel_center_filter(acc_, config_.voxel);
  out.cloud.resize(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) out.cloud[k] = acc_[kept[k]];
  if (!acc_label_.empty()) {
    out.gt_label.resize(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) out.gt_label[k] = acc_label_[kept[k]];
  }
}

void Pipeline::segment_ground(FrameResult& out) {
  std::vector<std::uint8_t> is_ground;
  if (dynobs() && config_.ground.local && config_.ground.enabled) {
    const LocalGroundResult g = local_ground_.segment(out.cloud, is_ground);
    out.ground.found = g.ground_cells > 0;
    out.ground.inliers = g.inliers;
  } else {
    out.ground = ground_.segment(out.cloud, is_ground);
  }
  out.ground_found = out.ground.found;
  out.point_label.assign(out.cloud.size(), PointLabel::Noise);
  for (std::size_t i = 0; i < out.cloud.size(); ++i) {
    if (is_ground[i]) out.point_label[i] = PointLabel::Ground;
  }
}

void Pipeline::cluster(double t, const Trajectory& poses, FrameResult& out) {
  const std::size_t m = out.cloud.size();
  std::vector<int> obstacle;
  obstacle.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (out.point_label[i] != PointLabel::Ground) obstacle.push_back(static_cast<int>(i));
  }
  std::vector<Eigen::Vector3f> obstacle_points(obstacle.size());
  for (std::size_t k = 0; k < obstacle.size(); ++k) obstacle_points[k] = out.cloud[obstacle[k]];
  DbscanResult db = dbscan(obstacle_points, config_.dbscan);
  merge_fragments(obstacle_points, config_.dbscan, db);
  if (dynobs() && config_.free_space.enabled && config_.shadow_merge.max_gap > 0.0)
    merge_shadowed(obstacle_points, frame_image(t, poses),
                   tracker_.last_boxes(t, config_.split.max_age), config_.shadow_merge, db);
  out.cluster_id.assign(m, -1);
  out.clusters.resize(static_cast<std::size_t>(db.num_clusters));
  for (std::size_t k = 0; k < obstacle.size(); ++k) {
    const int c = db.cluster_id[k];
    if (c < 0) continue;
    out.cluster_id[obstacle[k]] = c;
    out.clusters[c].indices.push_back(obstacle[k]);
  }
}

void Pipeline::split_clusters(double t, FrameResult& out) {
  std::vector<std::vector<int>> parts(out.clusters.size());
  for (std::size_t c = 0; c < out.clusters.size(); ++c) parts[c] = out.clusters[c].indices;
  const int by_boxes = split_by_boxes(out.cloud, tracker_.last_boxes(t, config_.split.max_age),
                                      config_.split, parts);
  if (by_boxes + split_by_heads(out.cloud, config_.split, parts) == 0) return;
  out.clusters.resize(parts.size());
  for (std::size_t c = 0; c < parts.size(); ++c) {
    out.clusters[c].indices = std::move(parts[c]);
    for (int i : out.clusters[c].indices) out.cluster_id[i] = static_cast<int>(c);
  }
}

void Pipeline::fit_boxes(FrameResult& out) {
  const bool upright = dynobs() && config_.obb.upright;
  for (Cluster& c : out.clusters) {
    c.centroid = centroid(out.cloud, c.indices);
    if (upright) {
      double floor = std::numeric_limits<double>::quiet_NaN();
      if (config_.ground.local) {
        if (!local_ground_.height_at(c.centroid.x(), c.centroid.y(), floor))
          floor = std::numeric_limits<double>::quiet_NaN();
      } else if (out.ground.found && std::abs(out.ground.normal.z()) > 1e-6) {
        const Eigen::Vector3d& n = out.ground.normal;
        floor = -(n.x() * c.centroid.x() + n.y() * c.centroid.y() + out.ground.d) / n.z();
      }
      c.box = fit_upright_box(out.cloud, c.indices, floor, config_.obb);
    } else {
      c.box = fit_obb(out.cloud, c.indices, config_.obb);
    }
  }
}

std::vector<int> Pipeline::associate(double t, const Eigen::Vector3d& sensor, FrameResult& out) {
  if (dynobs()) {
    // The tracker's own assignment, used for the occlusion exception, the evidence and the update.
    std::vector<TrackMeasurement> meas(out.clusters.size());
    for (std::size_t c = 0; c < out.clusters.size(); ++c) {
      meas[c].box = out.clusters[c].box;
      meas[c].centroid = out.clusters[c].centroid;
    }
    std::vector<int> track_of = tracker_.associate(meas);
    if (config_.split.absorb_margin >= 0.0) absorb_fragments(t, sensor, out, track_of);
    if (config_.split.enabled && config_.split.gather_margin >= 0.0)
      gather_sparse(t, out, track_of);
    return track_of;
  }
  // The paper: each cluster's nearest predicted track within the gate (its "tracking cluster" for
  // the occlusion exception); the tracker associates again after the labels are known.
  const std::vector<KalmanTrack>& filters = tracker_.filters();
  Eigen::MatrixXd d(static_cast<Eigen::Index>(filters.size()),
                    static_cast<Eigen::Index>(out.clusters.size()));
  for (std::size_t f = 0; f < filters.size(); ++f)
    for (std::size_t c = 0; c < out.clusters.size(); ++c)
      d(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(c)) =
          (filters[f].p - out.clusters[c].box.center).norm();
  return nearest_within(d, config_.tracker.gate);
}

void Pipeline::gather_sparse(double t, FrameResult& out, std::vector<int>& track_of) {
  // A track reported dynamic that no cluster was assigned to: DBSCAN's noise points in its box.
  const std::vector<KalmanTrack>& filters = tracker_.filters();
  std::vector<bool> has_cluster(filters.size(), false);
  for (int f : track_of)
    if (f >= 0) has_cluster[static_cast<std::size_t>(f)] = true;
  std::vector<Obb> boxes;
  std::vector<int> filter_of_box;
  for (std::size_t f = 0; f < filters.size(); ++f) {
    const KalmanTrack& k = filters[f];
    if (!k.dynamic || has_cluster[f] || k.observed.empty() ||
        t - k.t_last_fitted > config_.split.gather_max_age + kFrameTimeSlack)
      continue;
    Obb b = k.observed.back().box;  // its last observed box, moved to now
    b.center += k.v * (t - k.observed.back().t);
    boxes.push_back(b);
    filter_of_box.push_back(static_cast<int>(f));
  }
  if (boxes.empty()) return;
  std::vector<int> noise;
  for (std::size_t i = 0; i < out.cloud.size(); ++i)
    if (out.cluster_id[i] < 0 && out.point_label[i] != PointLabel::Ground)
      noise.push_back(static_cast<int>(i));
  // The clusters' index lists are lent to the gathering, not copied.
  std::vector<std::vector<int>> existing(out.clusters.size()), gathered;
  for (std::size_t c = 0; c < out.clusters.size(); ++c)
    existing[c] = std::move(out.clusters[c].indices);
  std::vector<int> from;
  gather_by_boxes(out.cloud, noise, boxes, existing, config_.split, gathered, from);
  for (std::size_t c = 0; c < existing.size(); ++c)
    out.clusters[c].indices = std::move(existing[c]);
  for (std::size_t g = 0; g < gathered.size(); ++g) {
    const int id = static_cast<int>(out.clusters.size());
    Cluster cl;
    cl.indices = std::move(gathered[g]);
    cl.gathered = true;
    // The track's own box, moved to now, not one fitted to a few points; its centre stands for
    // the centroid.
    cl.box = boxes[static_cast<std::size_t>(from[g])];
    cl.centroid = cl.box.center;
    for (int i : cl.indices) out.cluster_id[static_cast<std::size_t>(i)] = id;
    out.clusters.push_back(std::move(cl));
    track_of.push_back(filter_of_box[static_cast<std::size_t>(from[g])]);
  }
}

void Pipeline::absorb_fragments(double t, const Eigen::Vector3d& sensor, FrameResult& out,
                                std::vector<int>& track_of) {
  // An unmatched cluster lying inside the box of a moving track that is matched to another cluster
  // is a fragment of that object (a leg, an arm, a second face): it joins that cluster instead of
  // starting a track of its own.
  const std::vector<KalmanTrack>& filters = tracker_.filters();
  std::vector<int> cluster_of_track(filters.size(), -1);
  for (std::size_t c = 0; c < track_of.size(); ++c)
    if (track_of[c] >= 0)
      cluster_of_track[static_cast<std::size_t>(track_of[c])] = static_cast<int>(c);
  std::vector<int> into(out.clusters.size(), -1);
  bool any = false;
  // Two whole walkers are two objects, not an object and its fragment (split.absorb_whole_*).
  const SplitConfig& sc = config_.split;
  auto whole = [&](const Cluster& c) {
    return sc.absorb_whole_height > 0.0 &&
           upright_body(c.box, sc.absorb_whole_height, config_.decision.kin_range_upright_footprint,
                        sc.absorb_whole_depth);
  };
  // Boxes of static tracks: nothing in one is absorbed from behind (an occluder the mover passes).
  std::vector<Obb> still;
  if (sc.absorb_behind > 0.0)
    for (const SplitBox& b : tracker_.last_boxes(t, sc.max_age))
      if (!b.moving) still.push_back(b.box);
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    // With split.absorb_behind, a cluster of a young track never reported dynamic too: a fragment
    // that started a track of its own a frame ago.
    if (track_of[c] >= 0) {
      const KalmanTrack& own = filters[static_cast<std::size_t>(track_of[c])];
      if (!(sc.absorb_behind > 0.0 && !own.dynamic &&
            own.evidence <= config_.decision.evidence_off &&
            t - own.t_birth <= sc.absorb_young + kFrameTimeSlack))
        continue;
    }
    const Cluster& cl = out.clusters[c];
    const bool cl_whole = whole(cl);
    bool in_still = false;
    for (const Obb& b : still) {
      std::size_t inside = 0;
      for (int i : cl.indices) inside += contains(b, out.cloud[i].cast<double>(), sc.absorb_margin);
      in_still = in_still || 2 * inside >= cl.indices.size();
    }
    for (std::size_t f = 0; f < filters.size(); ++f) {
      const KalmanTrack& k = filters[f];
      if (!k.dynamic || cluster_of_track[f] < 0 || k.observed.empty()) continue;
      if (cl_whole && whole(out.clusters[static_cast<std::size_t>(cluster_of_track[f])])) continue;
      Obb box = k.observed.back().box;  // its last observed box, moved to now
      box.center += k.v * (t - k.observed.back().t);
      // ... or behind it, seen from the sensor (split.absorb_behind): the far part of a box-like
      // mover, sampled sparsely at a grazing angle.
      const bool behind = sc.absorb_behind > 0.0 && !cl_whole && !in_still &&
                          (k.p - k.first_center).head<2>().norm() >= sc.absorb_min_travel &&
                          !upright_compact(box, config_.decision.kin_range_upright_height,
                                           config_.decision.kin_range_upright_footprint);
      Eigen::Vector3d back = box.center - sensor;
      back.z() = 0.0;
      if (behind) back = -sc.absorb_behind * back.normalized();
      int inside = 0;
      for (int i : cl.indices) {
        const Eigen::Vector3d p = out.cloud[i].cast<double>();
        inside += contains(box, p, sc.absorb_margin) ||
                  (behind && segment_meets(box, p, back, sc.absorb_margin));
      }
      if (inside >= sc.absorb_fraction * static_cast<double>(cl.indices.size())) {
        into[c] = cluster_of_track[f];
        any = true;
        break;
      }
    }
  }
  if (!any) return;
  std::vector<Cluster> kept;
  std::vector<int> kept_track, new_index(out.clusters.size(), -1);
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    if (into[c] >= 0) continue;
    new_index[c] = static_cast<int>(kept.size());
    kept.push_back(std::move(out.clusters[c]));
    kept_track.push_back(track_of[c]);
  }
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    if (into[c] < 0) continue;
    Cluster& dst = kept[static_cast<std::size_t>(new_index[static_cast<std::size_t>(into[c])])];
    dst.indices.insert(dst.indices.end(), out.clusters[c].indices.begin(),
                       out.clusters[c].indices.end());
  }
  out.clusters = std::move(kept);
  track_of = std::move(kept_track);
  for (std::size_t c = 0; c < out.clusters.size(); ++c)
    for (int i : out.clusters[c].indices) out.cluster_id[i] = static_cast<int>(c);
  fit_boxes(out);
}

void Pipeline::classify_motion(double t, const std::vector<int>& track_of, FrameResult& out) {
  const std::size_t m = out.cloud.size();
  std::shared_ptr<const ReferenceCloud> ref = history_.reference(t);
  // A run's first frames (decision.startup_age): walker-sized bodies against a younger cloud.
  const DecisionConfig& dc = config_.decision;
  const bool startup = !ref && dynobs() && dc.startup_age > 0.0 &&
                       (ref = history_.startup_reference(t, dc.startup_age)) != nullptr;
  out.has_reference = ref != nullptr;
  out.point_evidence.assign(m, 0);
  const std::vector<KalmanTrack>& filters = tracker_.filters();
  const bool use_free = dynobs() && config_.free_space.enabled;
  const std::vector<const DepthImage*> images =
      use_free ? free_space_.images(t) : std::vector<const DepthImage*>{};
  std::vector<PointMotion> state(m, PointMotion::Invalid);
  std::vector<std::uint8_t> free_state(use_free ? m : 0, 0);
  MotionConfig motion = config_.motion;
  if (dynobs()) {
    motion.max_range =
        std::max(motion.min_range + 1e-3, motion.max_range - config_.decision.range_margin);
    motion.line_distance = config_.decision.line_distance;
    motion.collinear_search_radius = config_.decision.collinear_search_radius;
    // The distance threshold of δ, l_NN δ, whatever the younger cloud's age δ'.
    if (startup) motion.l_nn *= config_.motion.delta / (t - ref->time());
  }
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    Cluster& cl = out.clusters[c];
    Obb own;
    const Obb* own_ptr = nullptr;
    if (track_of[c] >= 0) {
      const KalmanTrack& k = filters[static_cast<std::size_t>(track_of[c])];
      own = Tracker::box_of(k);
      // Grow the predicted box by the motion over δ so it also holds the object's old position.
      own.size = own.size.cwiseMax(cl.box.size) +
                 Eigen::Vector3d::Constant(2.0 * k.v.norm() * config_.motion.delta);
      own_ptr = &own;
    }
    // At startup: a walker-sized body, or any body of startup_min_points, startup_min_depth deep.
    const bool startup_body =
        upright_body(cl.box, dc.kin_range_upright_height, dc.kin_range_upright_footprint,
                     dc.startup_min_depth) ||
        (static_cast<int>(cl.indices.size()) >= dc.startup_min_points &&
         upright_body(cl.box, 0.0, std::numeric_limits<double>::infinity(), dc.startup_min_depth));
    if (ref && (!startup || startup_body)) {
      const ClusterMotion cm =
          classify_cluster(*ref, t, out.cloud, cl.indices, own_ptr, motion, config_.method, state);
      cl.dyn = cm.dyn;
      cl.total = cm.total;
    }
    if (use_free && !images.empty()) {
      const FreeSpaceCounts fc =
          FreeSpaceHistory::test(images, out.cloud, cl.indices, free_state, config_.free_space);
      cl.free = fc.free;
      cl.free_tested = fc.tested;
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    std::uint8_t e = 0;
    if (state[i] != PointMotion::Invalid) e |= kPlaneTested;
    if (state[i] == PointMotion::Dynamic) e |= kPlaneMoved;
    if (use_free && free_state[i] >= 1) e |= kFreeTested;
    if (use_free && free_state[i] == 2) e |= kFreeMoved;
    out.point_evidence[i] = e;
  }
}

void Pipeline::decide(double t, const Pose& sensor, const std::vector<int>& track_of,
                      FrameResult& out) {
  const std::size_t n = out.clusters.size();
  if (dynobs()) {
    // Frame score per cluster; the label is the object decision, made in track().
    const DecisionConfig& d = config_.decision;
    // While every depth image is younger than young_free_age, a walker has not yet left the
    // free-space test's margin: its silence does not contradict Algorithm 2.
    const std::vector<const DepthImage*> images = free_space_.images(t);
    const bool young =
        d.young_free_age > 0.0 &&
        (images.empty() || t - images.front()->time() < d.young_free_age - kFrameTimeSlack);
    for (std::size_t c = 0; c < n; ++c) {
      Cluster& cl = out.clusters[c];
      const TestCounts counts{static_cast<int>(cl.indices.size()), cl.total, cl.dyn, cl.free_tested,
                              cl.free};
      // ... nor does it at the range limit, where a walker's background is beyond range
      // (decision.range_silence).
      cl.range_limit = reaches_range_limit(out.cloud, cl.indices, sensor.p);
      const bool silent = young || (d.range_silence && cl.range_limit);
      const bool walker = silent && upright_compact(cl.box, d.kin_range_upright_height,
                                                    d.kin_range_upright_footprint);
      cl.score = frame_score(counts, config_.free_space.enabled, d, !walker);
      cl.evidence = cl.score >= d.spawn_score    ? Evidence::Moving
                    : cl.score <= -d.spawn_score ? Evidence::Static
                                                 : Evidence::Unknown;
      cl.label = cl.evidence == Evidence::Moving ? ObjectLabel::Uncertain : ObjectLabel::Static;
    }
    return;
  }
  // The paper: Algorithm 2 line 8, then Is_consistent over a short window.
  const std::vector<KalmanTrack>& filters = tracker_.filters();
  std::vector<int> raw(n, -1);
  std::vector<Eigen::Vector3d> hint(n, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> centroids(n);
  for (std::size_t c = 0; c < n; ++c) {
    const Cluster& cl = out.clusters[c];
    // Too few valid points: undecided (not recorded by the consistency check).
    if (out.has_reference && cl.total >= config_.motion.min_valid)
      raw[c] = is_dynamic_cluster(cl.dyn, cl.total, config_.motion) ? 1 : 0;
    if (track_of[c] >= 0) hint[c] = filters[static_cast<std::size_t>(track_of[c])].v;
    centroids[c] = cl.centroid;
  }
  const std::vector<bool> consistent = consistency_.update(t, centroids, raw, hint);
  for (std::size_t c = 0; c < n; ++c) {
    Cluster& cl = out.clusters[c];
    if (raw[c] == 1) {
      cl.label = consistent[c] ? ObjectLabel::Dynamic : ObjectLabel::Uncertain;
    } else {
      cl.label = ObjectLabel::Static;
    }
  }
}

bool Pipeline::reaches_range_limit(const std::vector<Eigen::Vector3f>& cloud,
                                   const std::vector<int>& indices,
                                   const Eigen::Vector3d& sensor) const {
  const double limit = config_.motion.max_range - config_.decision.free_only_band;
  if (limit <= 0.0) return !indices.empty();
  for (int i : indices) {
    if ((cloud[static_cast<std::size_t>(i)].cast<double>() - sensor).squaredNorm() >= limit * limit)
      return true;
  }
  return false;
}

void Pipeline::track(double t, const Pose& sensor, const std::vector<int>& track_of,
                     FrameResult& out) {
  std::vector<TrackMeasurement> meas(out.clusters.size());
  for (std::size_t c = 0; c < out.clusters.size(); ++c) {
    meas[c].box = out.clusters[c].box;
    meas[c].centroid = out.clusters[c].centroid;
    meas[c].label = out.clusters[c].label;
    meas[c].evidence = out.clusters[c].evidence;
    meas[c].score = out.clusters[c].score;
    meas[c].points = static_cast<int>(out.clusters[c].indices.size());
    meas[c].range_limit = out.clusters[c].range_limit;  // set by decide() (dynobs method)
    meas[c].gathered = out.clusters[c].gathered;
    meas[c].judged = out.clusters[c].indices.empty()
                         ? 0.0
                         : static_cast<double>(out.clusters[c].total) /
                               static_cast<double>(out.clusters[c].indices.size());
  }
  const std::vector<int> ids =
      dynobs() ? tracker_.update(t, meas, track_of, sensor.p) : tracker_.update(t, meas, sensor.p);
  for (std::size_t c = 0; c < out.clusters.size(); ++c) out.clusters[c].track_id = ids[c];
  out.tracks = tracker_.tracks(t);
  if (!dynobs()) return;
  // Object decisions: a cluster is what its track is reported as.
  for (Cluster& cl : out.clusters) {
    cl.label = ObjectLabel::Static;
    for (const Track& tr : out.tracks) {
      if (tr.id == cl.track_id) cl.label = tr.label;
    }
  }
}

void Pipeline::label_points(FrameResult& out) {
  const bool from_objects = !dynobs() || config_.decision.labels_from_objects;
  for (const Cluster& cl : out.clusters) {
    PointLabel pl = point_label_of(cl.label);
    if (!from_objects) {
      pl = cl.evidence == Evidence::Moving ? PointLabel::Dynamic : PointLabel::Static;
    }
    for (int i : cl.indices) out.point_label[i] = pl;
  }
}

void Pipeline::remember(double t, const Pose& sensor, const Trajectory& poses,
                        const FrameResult& out) {
  history_.add(t, sensor, out.cloud);
  if (dynobs() && config_.free_space.enabled) {
    frame_image(t, poses);
    free_space_.add(std::move(frame_image_));
  }
}

const DepthImage& Pipeline::frame_image(double t, const Trajectory& poses) {
  if (!frame_image_) {
    // The frame's rays left from poses over (t - Δt, t]: project from the middle of the window.
    const double mid =
        std::clamp(t - 0.5 * config_.accumulation.window, poses.begin(), poses.end());
    const Pose centre = poses.at(mid);
    const double t0 = std::clamp(t - config_.accumulation.window, poses.begin(), poses.end());
    const double parallax =
        std::max((poses.at(t0).p - centre.p).norm(), (poses.at(t).p - centre.p).norm());
    frame_image_ = std::make_shared<const DepthImage>(t, centre, acc_, config_.motion.fov_h_deg,
                                                      config_.motion.fov_v_deg, parallax,
                                                      config_.free_space, config_.motion.max_range);
  }
  return *frame_image_;
}

}  // namespace dynobs
