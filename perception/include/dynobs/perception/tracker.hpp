// §3.3: Kalman tracking of oriented bounding boxes with the rigid-body state x = (p, R, v, ω).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// One observed cluster offered to the tracker.
struct TrackMeasurement {
  Obb box;                                             ///< OBB of the cluster (fit_obb)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< used by the centroid baseline
  ObjectLabel label = ObjectLabel::Dynamic;            ///< only Dynamic/Uncertain start tracks
};

/// Internal state of one filter. The orientation error is a world-frame rotation vector δθ with
/// R = Exp(δθ) R̂, so the 12-D error state is (δp, δθ, δv, δω).
struct KalmanTrack {
  int id = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 12, 12> P = Eigen::Matrix<double, 12, 12>::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< filtered size along the columns of R
  ObjectLabel label = ObjectLabel::Dynamic;
  double t_state = 0.0;  ///< time of the state
  double t_birth = 0.0;
  double t_last_update = 0.0;
  double t_last_moving = 0.0;  ///< last time it was matched to a dynamic/uncertain cluster
  bool lost = false;
  double t_last_dynamic = -1e300;  ///< last time it was matched to a Dynamic cluster
  int hits = 0;  ///< frames matched to a moving cluster (birth counts); confirm_hits -> reported
  Eigen::Vector3d first_center = Eigen::Vector3d::Zero();  ///< centre at birth (velocity init)
};

/// Multi-object tracker: predict all filters, associate box centres to predicted centres greedily
/// (closest pair first) within `gate` metres, update matched filters, start filters for unmatched
/// dynamic/uncertain boxes, mark unmatched filters lost (they keep predicting) and delete filters
/// lost for more than t_d (or only matched to static clusters for more than t_d).
class Tracker {
 public:
  /// Motion model: the paper's rigid body on SO(3), or the constant-velocity centroid baseline.
  enum class Model { RigidBody, CentroidCv };
  /// Empty tracker.
  explicit Tracker(TrackerConfig config = {}, Model model = Model::RigidBody);
  /// Propagates every filter to time t: x_{i+1} = x_i + Δt f(x_i), f = (v, ω, 0, 0)
  /// (p += v Δt, R = Exp(ω Δt) R), P = F P F^T + Q (white acceleration / angular acceleration).
  void predict(double t);
  /// Associates, updates, creates and deletes at time t (after predict(t)); `sensor` is the sensor
  /// position (for the centre correction). Returns the track id per measurement (-1: none).
  std::vector<int> update(double t, const std::vector<TrackMeasurement>& measurements,
                          const Eigen::Vector3d& sensor);
  /// The tracks as reported (types.hpp Track), including lost ones (lost = true) lost for at most
  /// report_lost. A track matched to moving clusters in fewer than confirm_hits frames is reported
  /// Uncertain (unconfirmed). The box centre is p + v * report_lead: the state is fitted to a
  /// cloud spanning (t - Δt, t], i.e. describes ~t - Δt/2, and is reported at t.
  std::vector<Track> tracks(double t) const;
  /// The filters (predicted state after predict()).
  const std::vector<KalmanTrack>& filters() const { return filters_; }
  /// Predicted box of a filter (centre p, axes R, filtered size).
  static Obb box_of(const KalmanTrack& k);
  /// Drops every track; ids restart at 1.
  void reset();

 private:
  void correct(KalmanTrack& k, const TrackMeasurement& m, const Eigen::Vector3d& sensor, double t);
  KalmanTrack spawn(const TrackMeasurement& m, double t);
  TrackerConfig config_;
  Model model_;
  std::vector<KalmanTrack> filters_;
  int next_id_ = 1;
};

/// Signed permutation of the box axes (proper rotation, 24 choices) closest to `reference`;
/// returns the re-ordered box (axes and size permuted together).
Obb align_box(const Obb& box, const Eigen::Matrix3d& reference);

/// Centre correction c~ = c - (s_k - s_c)/2 read per box axis a_j: where the observed size s_c,j is
/// smaller than the filtered size s_k,j by more than `tolerance`, the centre moves by half the
/// deficit along ±a_j, with the sign that moves it AWAY from the sensor (the unseen part of a
/// partially observed object lies behind its visible face).
Eigen::Vector3d corrected_center(const Obb& observed, const Eigen::Vector3d& filtered_size,
                                 const Eigen::Vector3d& sensor, double tolerance);

}  // namespace dynobs
