#include "dynobs/perception/tracker.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dynobs/perception/association.hpp"
#include "dynobs/perception/decision.hpp"
#include "dynobs/perception/so3.hpp"

namespace dynobs {

using Mat12 = Eigen::Matrix<double, 12, 12>;

namespace {

/// The track's observed box kept moving over the last turn_window: at turn_speed or faster, every
/// step of the way along that direction, and both of its ends with it (decision.turn_window).
bool box_keeps_moving(const std::deque<Observation>& observed, const DecisionConfig& d) {
  if (!(d.turn_window > 0.0) || observed.size() < 2) return false;
  const Observation& now = observed.back();
  std::size_t i0 = 0;
  while (now.t - observed[i0].t > d.turn_window + kFrameTimeSlack) ++i0;
  const Observation& first = observed[i0];
  const double span = now.t - first.t;
  if (span < d.turn_window - kFrameTimeSlack) return false;
  const Eigen::Vector2d moved = (now.box.center - first.box.center).head<2>();
  if (!(moved.norm() >= d.turn_speed * span) || !ends_follow(first.box, now.box)) return false;
  const Eigen::Vector2d u = moved.normalized();
  for (std::size_t i = i0 + 1; i < observed.size(); ++i) {
    const Observation& a = observed[i - 1];
    const Observation& b = observed[i];
    if (u.dot((b.box.center - a.box.center).head<2>()) < d.turn_speed * (b.t - a.t)) return false;
  }
  return true;
}

/// The horizontal length of the box's last step (0 with fewer than two observations).
double last_step(const std::deque<Observation>& observed) {
  const std::size_t n = observed.size();
  return n < 2 ? 0.0 : (observed[n - 1].box.center - observed[n - 2].box.center).head<2>().norm();
}

/// decision.stop_by_box, over the last two stationary_windows: whether the box's horizontal speed
/// between the median centre of the older window's observations and that of the newer one's (they
/// share the observation between them) is below stop_by_box_speed; whether its last step was
/// shorter than stop_by_box_step; and whether the newer window's median point count holds
/// stop_by_box_points of the older one's. Medians, because a walker's legs swing its box by up to
/// 0.1 m in the frames around a stop (crossing_stop_go walker 3), which the every-box test of
/// `settled` never let pass.
struct BoxStop {
  bool still = false, step = false, points = false;
};

BoxStop box_stop_test(const std::deque<Observation>& observed, double t, const DecisionConfig& d) {
  BoxStop out;
  const double w = d.stationary_window;
  if (!(w > 0.0) || observed.size() < 2 || t - observed.front().t < 2.0 * w - kFrameTimeSlack)
    return out;
  std::vector<double> xs[2], ys[2], pts[2];
  for (const Observation& o : observed) {
    const double age = t - o.t;
    for (int g = 0; g < 2; ++g) {
      if (age >= g * w - kFrameTimeSlack && age <= (g + 1) * w + kFrameTimeSlack) {
        xs[g].push_back(o.box.center.x());
        ys[g].push_back(o.box.center.y());
        pts[g].push_back(o.points);
      }
    }
  }
  for (int g = 0; g < 2; ++g)
    if (xs[g].size() < 3) return out;  // a gap in the observations: no judgement
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const Eigen::Vector2d moved(median(xs[0]) - median(xs[1]), median(ys[0]) - median(ys[1]));
  out.still = moved.norm() < d.stop_by_box_speed * w;
  // A walker turning round at v has its two medians within v * 0.1 s of each other in the frames
  // around the turn, but steps at v.
  out.step = last_step(observed) < d.stop_by_box_step;
  out.points = median(pts[0]) >= d.stop_by_box_points * median(pts[1]);
  return out;
}

/// decision.kin_entry: the box now, walker-sized at the range limit, against each older box of
/// the window at least kin_early_span old, oldest first, allowing the trailing end to lag.
bool entry_translation(const std::deque<Observation>& observed, const TrackMeasurement& m,
                       const Eigen::Vector3d& sensor, double t, const DecisionConfig& d) {
  const double any = std::numeric_limits<double>::infinity();
  if (!d.kin_entry || !(d.kin_early_span > 0.0) || m.points < d.kin_entry_min_points ||
      upright_compact(m.box, d.kin_entry_max_height, any) ||
      !upright_body(m.box, 0.0, any, d.kin_entry_min_depth))
    return false;
  for (std::size_t i = 0; i + 1 < observed.size(); ++i) {
    const Observation& o = observed[i];
    const double span = t - o.t;
    if (span < d.kin_early_span - kFrameTimeSlack) break;
    if (!upright_compact(o.box, d.kin_range_upright_height, d.kin_range_upright_footprint) ||
        upright_compact(o.box, d.kin_entry_max_height, any) ||
        !beyond_sensor_drift(m.box.center - o.box.center, sensor - o.sensor,
                             d.kin_range_upright_tolerance))
      continue;
    DecisionConfig rate = d;
    rate.kin_displacement = d.kin_early_displacement * span / d.kin_early_span;
    if (rigid_translation(o.box, m.box, rate, d.kin_entry_trailing)) return true;
  }
  return false;
}

/// The centroid filter of decision.centroid_velocity: constant velocity per axis, state (c, v),
/// one 2x2 covariance for the three axes (isotropic noise keeps them alike and independent).
void predict_centroid(KalmanTrack& k, double dt, double accel_noise) {
  k.cp += k.cv * dt;
  Eigen::Matrix2d F;
  F << 1.0, dt, 0.0, 1.0;
  Eigen::Matrix2d Q;
  Q << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
  k.cP = F * k.cP * F.transpose() + accel_noise * Q;
}

/// z = centroid, H = [1 0] per axis, with the box filter's velocity initialisation and v_z clamp.
/// (Setting the centroid too at the second observation, a two-point initialisation, measured
/// worse: table3_wall_walker 0.102 -> 0.104 m/s, seeds 1-5.)
void correct_centroid(KalmanTrack& k, const Eigen::Vector3d& centroid, double t,
                      const TrackerConfig& config) {
  const double r = config.sigma_position * config.sigma_position;
  const double s = k.cP(0, 0) + r;
  const Eigen::Vector2d K(k.cP(0, 0) / s, k.cP(1, 0) / s);
  const Eigen::Vector3d residual = centroid - k.cp;
  k.cp += K(0) * residual;
  k.cv += K(1) * residual;
  Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity();
  IKH.col(0) -= K;
  k.cP = IKH * k.cP * IKH.transpose() + K * r * K.transpose();
  if (config.init_velocity_from_two && k.hits == 1 && t > k.t_birth)
    k.cv = (centroid - k.first_centroid) / (t - k.t_birth);
  if (config.max_vertical_speed >= 0.0)
    k.cv.z() = std::clamp(k.cv.z(), -config.max_vertical_speed, config.max_vertical_speed);
}

}  // namespace

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) = -u.col(2);
    r = u * svd.matrixV().transpose();
  }
  return r;
}

Obb align_box(const Obb& box, const Eigen::Matrix3d& reference) {
  static const std::array<std::array<int, 3>, 6> perms = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  Obb best = box;
  double best_score = -1e300;
  for (const auto& perm : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d a;
      Eigen::Vector3d s;
      for (int j = 0; j < 3; ++j) {
        const double sign = (signs >> j) & 1 ? -1.0 : 1.0;
        a.col(j) = sign * box.axes.col(perm[j]);
        s(j) = box.size(perm[j]);
      }
      if (a.determinant() < 0) continue;
      const double score = (reference.transpose() * a).trace();  // 1 + 2 cos(angle)
      if (score > best_score + 1e-12) {
        best_score = score;
        best.axes = a;
        best.size = s;
      }
    }
  }
  return best;
}

Eigen::Vector3d corrected_center(const Obb& observed, const Eigen::Vector3d& filtered_size,
                                 const Eigen::Vector3d& sensor, double tolerance) {
  Eigen::Vector3d c = observed.center;
  const Eigen::Vector3d away = observed.center - sensor;
  for (int j = 0; j < 3; ++j) {
    const double deficit = filtered_size(j) - observed.size(j);
    if (!(deficit > tolerance)) continue;
    const Eigen::Vector3d a = observed.axes.col(j);
    const double side = a.dot(away) >= 0.0 ? 1.0 : -1.0;
    c += side * 0.5 * deficit * a;
  }
  return c;
}

Tracker::Tracker(TrackerConfig config, Model model, const DecisionConfig* decisions)
    : config_(config), model_(model), decide_(decisions != nullptr) {
  if (decisions) decision_ = *decisions;
}

void Tracker::reset() {
  ghosts_.clear();
  filters_.clear();
  next_id_ = 1;
}

bool Tracker::settled(const KalmanTrack& k, double t) {
  return !k.dynamic && !(k.evidence > 0.0) && t - k.t_birth >= 0.5;
}

std::vector<SplitBox> Tracker::last_boxes(double t, double max_age) const {
  std::vector<SplitBox> out;
  for (const KalmanTrack& k : filters_) {
    if (k.observed.empty() || t - k.t_last_update > max_age) continue;
    // Moving: reported dynamic. Static: never showed motion, for long enough to be sure. Tracks in
    // between do not take part.
    if (!k.dynamic && !settled(k, t)) continue;
    SplitBox b{k.observed.back().box, k.dynamic, k.v};
    b.box.center += k.v * (t - k.observed.back().t);
    out.push_back(b);
  }
  return out;
}

Obb Tracker::box_of(const KalmanTrack& k) {
  Obb b;
  b.center = k.p;
  b.axes = k.R;
  b.size = k.size;
  return b;
}

void Tracker::predict(double t) {
  for (KalmanTrack& k : filters_) {
    const double dt = t - k.t_state;
    if (!(dt > 0.0)) continue;
    k.p += k.v * dt;
    k.R = orthonormalize(so3_exp(k.w * dt) * k.R);
    Mat12 F = Mat12::Identity();
    F.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity() * dt;
    F.block<3, 3>(3, 9) = Eigen::Matrix3d::Identity() * dt;
    Mat12 Q = Mat12::Zero();
    const double q3 = dt * dt * dt / 3.0, q2 = dt * dt / 2.0;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const double qa = config_.accel_noise, qw = config_.angular_accel_noise;
    Q.block<3, 3>(0, 0) = I * qa * q3;
    Q.block<3, 3>(0, 6) = I * qa * q2;
    Q.block<3, 3>(6, 0) = I * qa * q2;
    Q.block<3, 3>(6, 6) = I * qa * dt;
    Q.block<3, 3>(3, 3) = I * qw * q3;
    Q.block<3, 3>(3, 9) = I * qw * q2;
    Q.block<3, 3>(9, 3) = I * qw * q2;
    Q.block<3, 3>(9, 9) = I * qw * dt;
    k.P = F * k.P * F.transpose() + Q;
    if (decide_) predict_centroid(k, dt, qa);
    k.t_state = t;
  }
}

double Tracker::free_only_floor(const TrackMeasurement& m, double age, bool drifts,
                                double score) const {
  // A track at the range limit judged by the free-space test alone, young or moving in a way the
  // drone's own motion does not explain: its silence is weak evidence of rest
  // (decision.free_only_clamp, free_only_moving).
  if (m.judged <= 0.0 && m.range_limit &&
      (age <= decision_.free_only_age + 1e-6 || (decision_.free_only_moving && drifts)))
    return std::max(score, -decision_.free_only_clamp);
  return score;
}

bool Tracker::take_ghost(const TrackMeasurement& m, double t, Eigen::Vector3d& velocity) {
  for (std::size_t g = 0; g < ghosts_.size(); ++g) {
    const Ghost& ghost = ghosts_[g];
    // Lost since t_d before its deletion: the gate grows over all of that time.
    const double unseen = t - ghost.t + config_.t_d;
    const Eigen::Vector3d predicted = ghost.p + ghost.v * (t - ghost.t);
    if ((m.box.center - predicted).head<2>().norm() >
        config_.gate + decision_.ghost_gate_growth * unseen)
      continue;
    velocity = ghost.v;
    ghosts_.erase(ghosts_.begin() + static_cast<std::ptrdiff_t>(g));
    return true;
  }
  return false;
}

KalmanTrack Tracker::spawn(const TrackMeasurement& m, double t, const Eigen::Vector3d& sensor) {
  KalmanTrack k;
  k.id = next_id_++;
  k.p = model_ == Model::CentroidCv ? m.centroid : m.box.center;
  k.R = m.box.axes;
  k.size = m.box.size;
  k.label = m.label;
  k.t_state = k.t_birth = k.t_last_update = k.t_last_fitted = k.t_last_moving = t;
  k.t_dynamic_since = t;
  k.dynamic_from = k.p;
  k.hits = 1;
  if (m.label == ObjectLabel::Dynamic) k.t_last_dynamic = t;
  if (decide_) {
    const double score =
        free_only_floor(m, 0.0, false, std::max(m.score, -decision_.negative_clamp));
    k.evidence = std::clamp(score, decision_.evidence_min, decision_.evidence_max);
    k.last_score = k.evidence;
    k.dynamic = k.evidence >= decision_.evidence_on;
    k.last_range_limit = m.range_limit;
    if (m.range_limit) take_ghost(m, t, k.ghost_v);
    k.observed.push_back({t, m.box, sensor, m.points});
    k.cp = k.first_centroid = m.centroid;
    k.cv.setZero();
    const double sp = config_.sigma_position, sv = config_.init_sigma_velocity;
    k.cP << sp * sp, 0.0, 0.0, sv * sv;
  }
  k.first_center = k.p;
  k.P.setZero();
  const double sp = config_.sigma_position, sr = config_.sigma_rotation;
  const double sv = config_.init_sigma_velocity, sw = config_.init_sigma_angular;
  k.P.diagonal() << Eigen::Vector3d::Constant(sp * sp), Eigen::Vector3d::Constant(sr * sr),
      Eigen::Vector3d::Constant(sv * sv), Eigen::Vector3d::Constant(sw * sw);
  if (model_ == Model::CentroidCv) k.P.block<3, 3>(9, 9).setZero();  // no rotation state
  return k;
}

std::vector<bool> Tracker::beside_movers(const std::vector<TrackMeasurement>& measurements,
                                         const std::vector<int>& filter_of) const {
  const std::size_t n = measurements.size();
  std::vector<bool> out(n, false);
  if (!decide_ || decision_.beside_mover_margin < 0.0) return out;
  auto dynamic_track = [&](std::size_t m) {
    const int f = m < filter_of.size() ? filter_of[m] : -1;
    return f >= 0 && filters_[static_cast<std::size_t>(f)].dynamic ? f : -1;
  };
  for (std::size_t m = 0; m < n; ++m) {
    const int f = dynamic_track(m);
    if (f < 0 || !(measurements[m].score <= -decision_.frame_clamp)) continue;
    const Obb own = box_of(filters_[static_cast<std::size_t>(f)]);
    for (std::size_t o = 0; o < n && !out[m]; ++o) {
      out[m] = o != m && dynamic_track(o) >= 0 && measurements[o].score > 0.0 &&
               overlaps_xy(own, measurements[o].box, decision_.beside_mover_margin);
    }
  }
  return out;
}

std::vector<bool> Tracker::inside_statics(const std::vector<TrackMeasurement>& measurements,
                                          const std::vector<int>& filter_of, double t) const {
  const std::size_t n = measurements.size();
  std::vector<bool> out(n, false);
  if (!decide_ || decision_.inside_static_margin < 0.0) return out;
  std::vector<Obb> statics;
  for (const KalmanTrack& g : filters_)
    if (settled(g, t) && t - g.t_last_update <= 0.2 + kFrameTimeSlack) statics.push_back(box_of(g));
  if (statics.empty()) return out;
  for (std::size_t m = 0; m < n; ++m) {
    const int f = m < filter_of.size() ? filter_of[m] : -1;
    if (f < 0 || !filters_[static_cast<std::size_t>(f)].dynamic) continue;
    for (const Obb& b : statics) {
      if (inside_xy(measurements[m].box, b, decision_.inside_static_margin)) {
        out[m] = true;
        break;
      }
    }
  }
  return out;
}

void Tracker::correct(KalmanTrack& k, const TrackMeasurement& m, const Eigen::Vector3d& sensor,
                      double t, bool beside_mover, bool inside_static) {
  // What the track was last reported as, before this measurement changes its state.
  const bool was_dynamic = decide_ && decided_label(k, k.t_last_update) == ObjectLabel::Dynamic;
  Eigen::Vector3d measured = m.centroid;  // the centre fed to the filter (for velocity init)
  if (model_ == Model::CentroidCv) {
    // Constant-velocity KF on the centroid: z = p, H = [I 0 0 0].
    const Eigen::Matrix3d S = k.P.block<3, 3>(0, 0) + Eigen::Matrix3d::Identity() *
                                                          config_.sigma_position *
                                                          config_.sigma_position;
    const Eigen::Matrix<double, 12, 3> K = k.P.block<12, 3>(0, 0) * S.inverse();
    const Eigen::Matrix<double, 12, 1> dx = K * (m.centroid - k.p);
    k.p += dx.segment<3>(0);
    k.v += dx.segment<3>(6);
    Eigen::Matrix<double, 3, 12> H = Eigen::Matrix<double, 3, 12>::Zero();
    H.block<3, 3>(0, 0).setIdentity();
    const Mat12 IKH = Mat12::Identity() - K * H;
    k.P = IKH * k.P * IKH.transpose() +
          K * (config_.sigma_position * config_.sigma_position) * K.transpose();
    k.R = m.box.axes;
    k.size = m.box.size;
    k.w.setZero();
  } else {
    const Obb box = align_box(m.box, k.R);
    const bool correct_center = decide_ ? decision_.center_correction : config_.center_correction;
    const Eigen::Vector3d c =
        correct_center ? corrected_center(box, k.size, sensor, config_.size_tolerance) : box.center;
    measured = c;
    const Eigen::Vector3d r_rot = so3_log(box.axes * k.R.transpose());
    const bool use_rot = r_rot.norm() <= config_.max_rotation_innovation;
    const int dim = use_rot ? 6 : 3;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dim, 12);
    H.block(0, 0, dim, dim).setIdentity();
    Eigen::VectorXd r(dim);
    r.head<3>() = c - k.p;
    Eigen::MatrixXd Rm = Eigen::MatrixXd::Identity(dim, dim);
    Rm.topLeftCorner(3, 3) *= config_.sigma_position * config_.sigma_position;
    if (use_rot) {
      r.tail<3>() = r_rot;
      Rm.bottomRightCorner(3, 3) *= config_.sigma_rotation * config_.sigma_rotation;
    }
    const Eigen::MatrixXd S = H * k.P * H.transpose() + Rm;
    const Eigen::MatrixXd K =
        k.P * H.transpose() * S.ldlt().solve(Eigen::MatrixXd::Identity(dim, dim));
    const Eigen::VectorXd dx = K * r;
    k.p += dx.segment<3>(0);
    k.R = orthonormalize(so3_exp(dx.segment<3>(3)) * k.R);
    k.v += dx.segment<3>(6);
    k.w += dx.segment<3>(9);
    const Mat12 IKH = Mat12::Identity() - K * H;
    k.P = IKH * k.P * IKH.transpose() + K * Rm * K.transpose();
    // Filtered size: grows quickly, shrinks slowly (partial views make boxes look smaller).
    for (int j = 0; j < 3; ++j) {
      const double rate =
          box.size(j) > k.size(j) ? config_.size_grow_rate : config_.size_shrink_rate;
      k.size(j) += rate * (box.size(j) - k.size(j));
    }
  }
  // Not in the paper (§3.3 gives no initial velocity): at the second observation the velocity is
  // the finite difference of the two observed centres instead of a partial KF step from v = 0.
  if (config_.init_velocity_from_two && k.hits == 1 && t > k.t_birth) {
    k.v = (measured - k.first_center) / (t - k.t_birth);
  }
  // Implausible states: ground-bound obstacles do not move vertically; clamp v_z (fragments
  // that change from torso to legs would otherwise drive p_z metres below the ground).
  if (config_.max_vertical_speed >= 0.0) {
    k.v.z() = std::clamp(k.v.z(), -config_.max_vertical_speed, config_.max_vertical_speed);
  }
  k.label = m.label;
  if (decide_) correct_centroid(k, m.centroid, t, config_);
  k.t_last_update = t;
  if (decide_ && m.gathered) {
    // A moving track's sparse points (split.gather_*): the box is the track's own, moved to now.
    // It joins no kinematic window, gives no kinematic evidence and cannot drain the evidence
    // faster than negative_clamp a frame; its points' own tests count, but the last frame score
    // (the stop rule's) stays the last fitted box's.
    add_evidence(k, std::max(m.score, -decision_.negative_clamp), t);
    if (m.evidence == Evidence::Moving) {
      k.t_last_moving = t;
      ++k.hits;
    }
    k.lost = false;
    k.last_range_limit = m.range_limit;
    return;
  }
  if (decide_) k.t_last_fitted = t;
  if (decide_) {
    // Kinematic evidence against the oldest observation within the window.
    k.observed.push_back({t, m.box, sensor, m.points});
    // The window's old end keeps no kFrameTimeSlack on purpose: with it the window held 0.5 s
    // instead of 0.4-0.5 s and cost terrain and crossing_stop_go (README, "Tried on 2026-12-23").
    while (k.observed.size() > 1 && t - k.observed.front().t > decision_.kin_window + 1e-6)
      k.observed.pop_front();
    const Observation& first = k.observed.front();
    double score = m.score;
    const double span = t - first.t;
    // Frame times jitter (kFrameTimeSlack): without the slack a frame 0.3 s after birth stamped
    // 0.1 ms early opened the window one frame late (table2_cuboid: one more miss per seed).
    const bool window = span >= 0.6 * decision_.kin_window - kFrameTimeSlack;
    const Eigen::Vector3d moved = m.box.center - first.box.center;
    // Stillness over the kinematic window, or over the shorter decision.stationary_window.
    const Observation* still_from = &first;
    if (decision_.stationary_window > 0.0) {
      for (const Observation& o : k.observed) {
        if (t - o.t <= decision_.stationary_window + kFrameTimeSlack) {
          still_from = &o;
          break;
        }
      }
    }
    const double still_span = t - still_from->t;
    const bool stationary = still_span >= 0.2 - kFrameTimeSlack &&
                            (m.box.center - still_from->box.center).head<2>().norm() <
                                decision_.stationary_speed * still_span;
    // ... and for the stop rule (decision.stop_by_box), not shrinking: a walker going behind an
    // occluder leaves a box pinned at the occluder's edge.
    // Every box of the window, not only its first, lies that close to this one: a walker turning
    // round goes out and comes back.
    bool settled = stationary && m.points >= decision_.stop_by_box_points * still_from->points;
    for (const Observation& o : k.observed)
      if (settled && o.t >= still_from->t)
        settled = (m.box.center - o.box.center).head<2>().norm() <
                  decision_.stationary_speed * still_span;
    k.still = settled;
    // decision.stop_by_box: stopped once all three hold, and while the medians stay put (the
    // points of a walker who stopped behind a passing walker fall and come back).
    if (decision_.stop_by_box) {
      const BoxStop stop = box_stop_test(k.observed, t, decision_);
      k.box_stopped = stop.still && (k.box_stopped || (stop.step && stop.points));
    }
    // A part of a settled static object (decision.inside_static_margin) that shows no motion.
    if (inside_static && score < 0.0) score = -decision_.frame_clamp;
    if (!stationary && !beside_mover && !inside_static)
      score = std::max(score, -decision_.negative_clamp);
    // At the range limit Algorithm 2 judges nothing (the old position was out of range), and the
    // kinematic evidence must not mistake the range sphere's cut sliding with the drone for motion:
    // drifts_apart is a displacement the drone's own motion does not explain.
    const bool drifts_apart =
        m.range_limit && decision_.kin_range_tolerance > 0.0 &&
        beyond_sensor_drift(moved, sensor - first.sensor, decision_.kin_range_tolerance);
    score = free_only_floor(m, t - k.t_birth, window && !stationary && drifts_apart, score);
    const bool judged = m.judged >= decision_.kin_judged && m.points >= decision_.kin_min_points;
    // There kinematic evidence needs kin_range_min_points, or fewer for a walker-sized upright
    // box: the thin terrace faces whose cut outruns the drift model are low and long.
    const int upright_min = decision_.kin_range_upright_min_points;
    const bool upright = upright_min > 0 && m.points >= upright_min &&
                         upright_compact(first.box, decision_.kin_range_upright_height,
                                         decision_.kin_range_upright_footprint) &&
                         upright_compact(m.box, decision_.kin_range_upright_height,
                                         decision_.kin_range_upright_footprint);
    // A walker-sized box's displacement needs to stand out from the drift by less
    // (decision.kin_range_upright_tolerance): a walker coming into range grows as well as moves.
    // Away from the range limit, with kin_walker_min_points: a walker going the drone's way.
    const int walker_min = decision_.kin_walker_min_points;
    // Away from the range limit there is no cut to drift with the drone unless
    // decision.kin_walker_drift asks for the drift test there too (a walker going at the drone's
    // speed moves exactly as the drift would).
    const bool walker_drifts_apart =
        upright && (m.range_limit || (walker_min > 0 && m.points >= walker_min)) &&
        decision_.kin_range_tolerance > 0.0 &&
        ((!m.range_limit && !decision_.kin_walker_drift) ||
         beyond_sensor_drift(moved, sensor - first.sensor, decision_.kin_range_upright_tolerance));
    const bool range_cut =
        (drifts_apart && m.points >= decision_.kin_range_min_points) || walker_drifts_apart;
    // A tall box of kin_range_min_points whose displacement the drift does not explain
    // (decision.kin_range_tall_height).
    const double h = decision_.kin_range_tall_height, any = std::numeric_limits<double>::infinity();
    // Such a box's first one may be its top only, the rest still beyond range (decision.
    // kin_range_top_tolerance): compared as if it reached down as far as the box now does.
    const bool tall_now = h > 0.0 && m.range_limit && upright_compact(m.box, h, any);
    const Obb before =
        tall_now ? with_bottom_of(first.box, m.box, decision_.kin_range_top_tolerance) : first.box;
    const bool tall = tall_now && drifts_apart && m.points >= decision_.kin_range_min_points &&
                      upright_compact(before, h, any);
    if (decision_.kin_score > 0.0 && window && (judged || range_cut) &&
        rigid_translation(tall ? before : first.box, m.box, decision_)) {
      // A walker-sized box, or a tall one, that Algorithm 2 cannot judge and that keeps moving
      // frame by frame needs one such frame, not three (decision.kin_range_upright_score).
      const bool one_frame = (walker_drifts_apart || tall) && !judged &&
                             decision_.kin_range_upright_score > 0.0 &&
                             box_keeps_moving(k.observed, decision_);
      score = std::max(score, one_frame ? decision_.kin_range_upright_score : decision_.kin_score);
    } else if (!window && tall && m.judged < decision_.kin_judged &&
               decision_.kin_early_span > 0.0 && decision_.kin_range_upright_score > 0.0 &&
               span >= decision_.kin_early_span - kFrameTimeSlack) {
      // ... and before the window opens, a tall box that Algorithm 2 could not judge for the most
      // part may show its rigid translation over kin_early_span, by kin_early_displacement.
      DecisionConfig early = decision_;
      early.kin_displacement = decision_.kin_early_displacement;
      if (rigid_translation(before, m.box, early))
        score = std::max(score, decision_.kin_range_upright_score);
    }
    // A walker coming into range grows at its leading end as it moves (decision.kin_entry).
    if (walker_drifts_apart && m.range_limit && !judged &&
        decision_.kin_range_upright_score > 0.0 && score < decision_.kin_range_upright_score &&
        entry_translation(k.observed, m, sensor, t, decision_))
      score = decision_.kin_range_upright_score;
    // A track that took a ghost at its start: one look, after ghost_span, at whether its box
    // follows the ghost's velocity (decision.ghost_life).
    if (k.ghost_v.head<2>().norm() > 0.0 && span >= decision_.ghost_span - kFrameTimeSlack) {
      const Eigen::Vector2d gv = k.ghost_v.head<2>();
      if (moved.head<2>().dot(gv.normalized()) >= decision_.ghost_follow * gv.norm() * span)
        score = std::max(score, decision_.evidence_on);
      k.ghost_v.setZero();
    }
    add_evidence(k, score, t);
    k.last_score = score;
    k.turning = was_dynamic && box_keeps_moving(k.observed, decision_);
    if (k.v.head<2>().norm() >= decision_.turn_recent_speed) k.t_fast = t;
    if (m.evidence == Evidence::Moving) {
      k.t_last_moving = t;
      ++k.hits;
    }
  } else {
    if (m.label != ObjectLabel::Static) {
      k.t_last_moving = t;
      ++k.hits;
    }
    if (m.label == ObjectLabel::Dynamic) k.t_last_dynamic = t;
  }
  k.lost = false;
  k.last_range_limit = m.range_limit;
}

void Tracker::add_evidence(KalmanTrack& k, double score, double t) const {
  // A mover that stopped keeps a higher floor for a while (decision.stopped_floor): it will
  // likely walk on, and its evidence should not have to climb back from evidence_min.
  const bool stopped = t - k.t_stopped <= decision_.stopped_life + kFrameTimeSlack;
  const double floor =
      stopped ? std::max(decision_.evidence_min, decision_.stopped_floor) : decision_.evidence_min;
  k.evidence = std::clamp(k.evidence + score, floor, decision_.evidence_max);
  const bool was = k.dynamic;
  // ... and is reported again from stopped_on, as its first frame of motion scores +1 at most,
  // when its box stepped too (a walker about to walk on swings its legs before it moves).
  const bool stepped =
      k.observed.size() >= 2 && last_step(k.observed) >= decision_.stop_by_box_step;
  const double on = stopped && score > 0.0 && stepped
                        ? std::min(decision_.evidence_on, decision_.stopped_on)
                        : decision_.evidence_on;
  if (k.evidence >= on) k.dynamic = true;
  if (k.evidence < decision_.evidence_off) k.dynamic = false;
  if (k.dynamic && !was) {
    k.t_dynamic_since = t;
    k.dynamic_from = k.p;
  }
  // Stopped: let go while its walker-sized box stands still, after a while reported dynamic.
  if (was && !k.dynamic && k.still &&
      t - k.t_dynamic_since >= decision_.stopped_min_dynamic - kFrameTimeSlack &&
      (k.p - k.dynamic_from).head<2>().norm() >= decision_.stopped_min_travel &&
      upright_compact(box_of(k), decision_.kin_range_upright_height,
                      decision_.kin_range_upright_footprint))
    k.t_stopped = t;
}

std::vector<int> Tracker::associate(const std::vector<TrackMeasurement>& measurements) const {
  const auto rows = static_cast<Eigen::Index>(filters_.size());
  const auto cols = static_cast<Eigen::Index>(measurements.size());
  auto centre = [&](const TrackMeasurement& m) {
    return model_ == Model::CentroidCv ? m.centroid : m.box.center;
  };
  if (decide_ && config_.hungarian) {
    Eigen::MatrixXd d(rows, cols);
    for (Eigen::Index f = 0; f < rows; ++f)
      for (Eigen::Index m = 0; m < cols; ++m)
        d(f, m) = (centre(measurements[static_cast<std::size_t>(m)]) -
                   filters_[static_cast<std::size_t>(f)].p)
                      .norm();
    std::vector<int> filter_of = dynobs::associate(d, config_.gate, AssociationPolicy::Hungarian);
    if (decision_.lost_gate_growth > 0.0) reach_lost_walkers(d, filter_of);
    return filter_of;
  }
  // Squared centre distances; moving (dynamic/uncertain) boxes are served first, then static
  // ones, each closest pair first.
  Eigen::MatrixXd d2(rows, cols);
  std::vector<int> tier(measurements.size());
  for (Eigen::Index m = 0; m < cols; ++m) {
    const TrackMeasurement& mm = measurements[static_cast<std::size_t>(m)];
    tier[static_cast<std::size_t>(m)] = mm.label == ObjectLabel::Static ? 1 : 0;
    for (Eigen::Index f = 0; f < rows; ++f)
      d2(f, m) = (centre(mm) - filters_[static_cast<std::size_t>(f)].p).squaredNorm();
  }
  return dynobs::associate(d2, config_.gate * config_.gate, AssociationPolicy::Greedy, tier);
}

void Tracker::reach_lost_walkers(const Eigen::MatrixXd& d, std::vector<int>& filter_of) const {
  // Leftovers only (decision.lost_gate_growth): unmatched clusters against unmatched, lost,
  // reported dynamic walker-sized tracks, each within its own grown gate. A track and a cluster
  // both left unmatched within tracker.gate cannot exist (the assignment would have added that
  // pair), so only tracks lost beyond report_lost take part, over the clusters they can reach.
  const Eigen::Index rows = d.rows(), cols = d.cols();
  std::vector<bool> taken(filters_.size(), false);
  for (int f : filter_of)
    if (f >= 0) taken[static_cast<std::size_t>(f)] = true;
  std::vector<Eigen::Index> tracks;
  std::vector<double> gates;
  for (Eigen::Index f = 0; f < rows; ++f) {
    const KalmanTrack& k = filters_[static_cast<std::size_t>(f)];
    if (taken[static_cast<std::size_t>(f)] || !k.dynamic) continue;
    const double lost = k.t_state - k.t_last_update - decision_.report_lost - 1e-6;
    if (!(lost > 0.0) || !upright_compact(box_of(k), decision_.kin_range_upright_height,
                                          decision_.kin_range_upright_footprint))
      continue;
    tracks.push_back(f);
    // ... growing until t_d only (decision.walker_lost_life).
    gates.push_back(config_.gate + decision_.lost_gate_growth *
                                       std::min(lost, config_.t_d - decision_.report_lost));
  }
  if (tracks.empty()) return;
  std::vector<Eigen::Index> clusters;
  for (Eigen::Index m = 0; m < cols; ++m) {
    if (filter_of[static_cast<std::size_t>(m)] >= 0) continue;
    for (std::size_t r = 0; r < tracks.size(); ++r) {
      if (d(tracks[r], m) <= gates[r]) {
        clusters.push_back(m);
        break;
      }
    }
  }
  if (clusters.empty()) return;
  const auto nr = static_cast<Eigen::Index>(tracks.size());
  const auto nc = static_cast<Eigen::Index>(clusters.size());
  Eigen::MatrixXd wide(nr, nc);
  double widest = 0.0;
  for (Eigen::Index r = 0; r < nr; ++r) {
    const double gate = gates[static_cast<std::size_t>(r)];
    widest = std::max(widest, gate);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const double dist =
          d(tracks[static_cast<std::size_t>(r)], clusters[static_cast<std::size_t>(c)]);
      wide(r, c) = dist <= gate ? dist : std::numeric_limits<double>::infinity();
    }
  }
  const std::vector<int> second = dynobs::associate(wide, widest, AssociationPolicy::Hungarian);
  for (Eigen::Index c = 0; c < nc; ++c)
    if (second[static_cast<std::size_t>(c)] >= 0)
      filter_of[static_cast<std::size_t>(clusters[static_cast<std::size_t>(c)])] =
          static_cast<int>(tracks[static_cast<std::size_t>(second[static_cast<std::size_t>(c)])]);
}

std::vector<int> Tracker::update(double t, const std::vector<TrackMeasurement>& measurements,
                                 const Eigen::Vector3d& sensor) {
  return update(t, measurements, associate(measurements), sensor);
}

std::vector<int> Tracker::update(double t, const std::vector<TrackMeasurement>& measurements,
                                 const std::vector<int>& filter_of, const Eigen::Vector3d& sensor) {
  const std::size_t n = measurements.size();
  std::vector<int> result(n, -1);
  std::vector<bool> used(filters_.size(), false);
  // Before any correction: which tracks were dynamic, where they were predicted.
  const std::vector<bool> beside = beside_movers(measurements, filter_of);
  const std::vector<bool> inside = inside_statics(measurements, filter_of, t);
  for (std::size_t m = 0; m < n; ++m) {
    const int f = m < filter_of.size() ? filter_of[m] : -1;
    if (f < 0 || used[static_cast<std::size_t>(f)]) continue;
    used[static_cast<std::size_t>(f)] = true;
    correct(filters_[static_cast<std::size_t>(f)], measurements[m], sensor, t, beside[m],
            inside[m]);
    result[m] = filters_[static_cast<std::size_t>(f)].id;
  }
  for (std::size_t f = 0; f < filters_.size(); ++f) {
    if (!used[f]) filters_[f].lost = true;
  }
  for (std::size_t m = 0; m < n; ++m) {
    if (result[m] >= 0) continue;
    const bool starts = decide_
                            ? decision_.track_all || measurements[m].evidence == Evidence::Moving
                            : measurements[m].label != ObjectLabel::Static;
    if (!starts) continue;
    filters_.push_back(spawn(measurements[m], t, sensor));
    result[m] = filters_.back().id;
  }
  const double static_life = !decide_              ? config_.t_d
                             : decision_.track_all ? std::numeric_limits<double>::infinity()
                                                   : decision_.static_lifetime;
  if (decide_ && decision_.ghost_life > 0.0) {
    for (const KalmanTrack& k : filters_)
      if (t - k.t_last_update > lost_life(k) && k.dynamic && k.last_range_limit)
        ghosts_.push_back({k.p, k.v, t});
    ghosts_.erase(std::remove_if(ghosts_.begin(), ghosts_.end(),
                                 [&](const Ghost& g) { return t - g.t > decision_.ghost_life; }),
                  ghosts_.end());
  }
  filters_.erase(std::remove_if(filters_.begin(), filters_.end(),
                                [&](const KalmanTrack& k) {
                                  return t - k.t_last_update > lost_life(k) ||
                                         t - k.t_last_moving > static_life;
                                }),
                 filters_.end());
  return result;
}

double Tracker::lost_life(const KalmanTrack& k) const {
  if (!decide_ || !(decision_.walker_lost_life > config_.t_d) || !k.dynamic ||
      !upright_compact(box_of(k), decision_.kin_range_upright_height,
                       decision_.kin_range_upright_footprint))
    return config_.t_d;
  return decision_.walker_lost_life;
}

ObjectLabel Tracker::decided_label(const KalmanTrack& k, double t) const {
  if (!k.dynamic) return k.evidence > 0.0 ? ObjectLabel::Uncertain : ObjectLabel::Static;
  // A track that has lived long enough for its velocity to settle and now stands still stopped —
  // unless its points still show motion or its box still moves (a walker turning round passes
  // through v = 0: the filter lags the box).
  // A walker that was moving fast a moment ago and whose points still move is turning round
  // (decision.turn_recent_window).
  const bool walker_turning = decision_.turn_recent_window > 0.0 && k.last_score > 0.0 &&
                              t - k.t_fast <= decision_.turn_recent_window + kFrameTimeSlack &&
                              upright_compact(box_of(k), decision_.kin_range_upright_height,
                                              decision_.kin_range_upright_footprint);
  // A mover that stopped a moment ago (decision.stopped_floor) and whose points move again walks
  // on: its filter's velocity lags the restart.
  const bool restarting = decision_.stopped_floor > decision_.evidence_min && k.last_score > 0.0 &&
                          t - k.t_stopped <= decision_.stopped_life + kFrameTimeSlack;
  // decision.stop_by_box: a walker-sized box whose median centre stopped, whatever the lagging
  // filter's velocity and the settling legs' points say. walker_turning does not hold it back: the
  // box's last step already tells a walker turning round (box_stop_test).
  const bool box_stop =
      k.box_stopped && upright_compact(box_of(k), decision_.kin_range_upright_height,
                                       decision_.kin_range_upright_footprint);
  const bool slow = k.v.head<2>().norm() < decision_.stop_speed && !walker_turning;
  if (t - k.t_birth >= decision_.stop_age && (slow || box_stop) &&
      k.last_score < decision_.evidence_on && !k.turning && !restarting)
    return ObjectLabel::Uncertain;
  return ObjectLabel::Dynamic;
}

std::vector<Track> Tracker::tracks(double t) const {
  std::vector<Track> out;
  out.reserve(filters_.size());
  for (const KalmanTrack& k : filters_) {
    const double report_lost = decide_ ? decision_.report_lost : config_.report_lost;
    if (k.lost && t - k.t_last_update > report_lost) continue;
    if (decide_ && !k.dynamic && !(k.evidence > 0.0)) continue;  // never showed motion
    Track tr;
    tr.id = k.id;
    tr.label = k.label;
    const bool confirmed = k.hits >= config_.confirm_hits;
    if (decide_) {
      tr.label = decided_label(k, t);
    } else if (tr.label == ObjectLabel::Dynamic && !confirmed) {
      tr.label = ObjectLabel::Uncertain;  // unconfirmed
    } else if (tr.label != ObjectLabel::Dynamic && confirmed && config_.hold_time > 0.0 &&
               t - k.t_last_dynamic <= config_.hold_time &&
               k.v.head<2>().norm() >= config_.hold_min_speed) {
      tr.label = ObjectLabel::Dynamic;  // track-level hold
    }
    if (tr.label == ObjectLabel::Dynamic && config_.max_object_size > 0.0 &&
        k.size.maxCoeff() > config_.max_object_size) {
      tr.label = ObjectLabel::Uncertain;  // implausible size for a moving obstacle
    }
    tr.box = box_of(k);
    tr.box.center += k.v * config_.report_lead;
    // A walker-sized track reports its centroid filter's velocity (decision.centroid_velocity).
    const bool walker = decide_ && decision_.centroid_velocity &&
                        upright_compact(tr.box, decision_.kin_range_upright_height,
                                        decision_.kin_range_upright_footprint);
    tr.velocity = walker ? k.cv : k.v;
    if (decide_ && decision_.horizontal_velocity) tr.velocity.z() = 0.0;  // ground-bound output
    tr.angular_velocity = k.w;
    tr.age = t - k.t_birth;
    tr.lost = k.lost;
    out.push_back(tr);
  }
  return out;
}

}  // namespace dynobs
