// §3.3: Kalman tracking of oriented bounding boxes with the rigid-body state x = (p, R, v, ω).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/split.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// What one frame of a cluster says about its motion (the dynobs method's object decisions).
enum class Evidence : std::uint8_t {
  Unknown = 0,  ///< too few points could be tested
  Static = 1,   ///< tested, and no test showed motion
  Moving = 2,   ///< Algorithm 2's decision or free-space evidence
};

/// One observed cluster offered to the tracker.
struct TrackMeasurement {
  Obb box;                                             ///< OBB of the cluster (fit_obb)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< used by the centroid baseline
  ObjectLabel label = ObjectLabel::Dynamic;            ///< only Dynamic/Uncertain start tracks
  Evidence evidence = Evidence::Unknown;  ///< object-decision mode: only Moving starts tracks
  double score = 0.0;  ///< object-decision mode: the frame's motion score (decision.hpp)
  /// Object-decision mode: the fraction of the cluster's points Algorithm 2 could judge (in the
  /// field of view and unoccluded at t - δ). Kinematic evidence needs most of them: a box whose
  /// ends are the edge of the field of view (the visible part of a long kerb) slides with the
  /// drone.
  double judged = 1.0;
  int points = 0;  ///< object-decision mode: the cluster's point count
  /// Object-decision mode: the cluster reaches within decision.free_only_band of the maximum range.
  bool range_limit = false;
  /// Object-decision mode: sparse points gathered by the track's own box (split.gather_*); the box
  /// is that track's, moved to now.
  bool gathered = false;
};

/// Object-decision mode: a track's observed box at time t, seen from the sensor position `sensor`.
struct Observation {
  double t = 0.0;
  Obb box;
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();
  int points = 0;  ///< the cluster's point count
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
  double t_last_fitted = 0.0;  ///< object-decision mode: last update by a fitted (not gathered) box
  double t_last_moving = 0.0;  ///< last time it was matched to a dynamic/uncertain cluster
  bool lost = false;
  double t_last_dynamic = -1e300;  ///< last time it was matched to a Dynamic cluster
  int hits = 0;  ///< frames matched to a moving cluster (birth counts); confirm_hits -> reported
  Eigen::Vector3d first_center = Eigen::Vector3d::Zero();  ///< centre at birth (velocity init)
  double evidence = 0.0;    ///< object-decision mode: the motion evidence score
  bool dynamic = false;     ///< object-decision mode: the decision (hysteresis on the score)
  double last_score = 0.0;  ///< object-decision mode: the last frame's score
  bool turning = false;     ///< object-decision mode: reported dynamic, and its box still moves
  /// object-decision mode: when it last turned dynamic, and when it last turned static after being
  /// dynamic for decision.stopped_min_dynamic (decision.stopped_floor)
  double t_dynamic_since = 0.0;
  Eigen::Vector3d dynamic_from = Eigen::Vector3d::Zero();  ///< its position then
  bool still = false;  ///< object-decision mode: its box stood still (decision.stationary_window)
  bool box_stopped =
      false;  ///< object-decision mode: its median box stopped (decision.stop_by_box)
  double t_stopped = -std::numeric_limits<double>::infinity();
  /// object-decision mode: last time its filtered horizontal speed reached
  /// decision.turn_recent_speed
  double t_fast = -std::numeric_limits<double>::infinity();
  /// object-decision mode: its last cluster reached the range limit
  bool last_range_limit = false;
  /// object-decision mode: velocity of the ghost (decision.ghost_life) this track took at its
  /// start, until its motion along it is checked; zero otherwise
  Eigen::Vector3d ghost_v = Eigen::Vector3d::Zero();
  std::deque<Observation> observed;  ///< object-decision mode: recent observed boxes
  /// object-decision mode: the constant-velocity filter on the cluster centroid whose velocity a
  /// walker-sized track reports (DecisionConfig::centroid_velocity): centroid, velocity, their
  /// per-axis covariance (the same for every axis), and the centroid at birth.
  Eigen::Vector3d cp = Eigen::Vector3d::Zero();
  Eigen::Vector3d cv = Eigen::Vector3d::Zero();
  Eigen::Matrix2d cP = Eigen::Matrix2d::Zero();
  Eigen::Vector3d first_centroid = Eigen::Vector3d::Zero();
};

/// Multi-object tracker: predict all filters, associate box centres to predicted centres greedily
/// (closest pair first) within `gate` metres, update matched filters, start filters for unmatched
/// dynamic/uncertain boxes, mark unmatched filters lost (they keep predicting) and delete filters
/// lost for more than t_d (or only matched to static clusters for more than t_d).
///
/// Object-decision mode (the dynobs method; constructed with a DecisionConfig): association is the
/// Hungarian assignment when TrackerConfig::hungarian is set; tracks start from boxes with Moving
/// evidence; each track's evidence score decides its label (DecisionConfig), replacing the
/// confirmation count and the hold.
class Tracker {
 public:
  /// Motion model: the paper's rigid body on SO(3), or the constant-velocity centroid baseline.
  enum class Model { RigidBody, CentroidCv };
  /// Empty tracker; `decisions` (copied; may be null) turns on the object-decision mode.
  explicit Tracker(TrackerConfig config = {}, Model model = Model::RigidBody,
                   const DecisionConfig* decisions = nullptr);
  /// Propagates every filter to time t: x_{i+1} = x_i + Δt f(x_i), f = (v, ω, 0, 0)
  /// (p += v Δt, R = Exp(ω Δt) R), P = F P F^T + Q (white acceleration / angular acceleration).
  void predict(double t);
  /// The association step: per measurement, the index into filters() of its track or -1. Greedy
  /// on the squared centre distance within `gate`, moving (dynamic/uncertain) boxes first; in
  /// object-decision mode with `hungarian`, the global assignment on the centre distance.
  std::vector<int> associate(const std::vector<TrackMeasurement>& measurements) const;
  /// Associates, updates, creates and deletes at time t (after predict(t)); `sensor` is the sensor
  /// position (for the centre correction). Returns the track id per measurement (-1: none).
  std::vector<int> update(double t, const std::vector<TrackMeasurement>& measurements,
                          const Eigen::Vector3d& sensor);
  /// The same with a given association (`filter_of`, from associate()).
  std::vector<int> update(double t, const std::vector<TrackMeasurement>& measurements,
                          const std::vector<int>& filter_of, const Eigen::Vector3d& sensor);
  /// True in object-decision mode.
  bool object_decisions() const { return decide_; }
  /// The tracks as reported (types.hpp Track), including lost ones (lost = true) lost for at most
  /// report_lost. A track matched to moving clusters in fewer than confirm_hits frames is reported
  /// Uncertain (unconfirmed). The box centre is p + v * report_lead: the state is fitted to a
  /// cloud spanning (t - Δt, t], i.e. describes ~t - Δt/2, and is reported at t.
  std::vector<Track> tracks(double t) const;
  /// The filters (predicted state after predict()).
  const std::vector<KalmanTrack>& filters() const { return filters_; }
  /// Object-decision mode: the last observed box of every track observed at most max_age ago,
  /// moved by its velocity to time t (for splitting fused clusters).
  std::vector<SplitBox> last_boxes(double t, double max_age) const;
  /// Predicted box of a filter (centre p, axes R, filtered size).
  static Obb box_of(const KalmanTrack& k);
  /// Drops every track; ids restart at 1.
  void reset();

 private:
  void correct(KalmanTrack& k, const TrackMeasurement& m, const Eigen::Vector3d& sensor, double t,
               bool beside_mover = false, bool inside_static = false);
  /// Object-decision mode, per measurement: matched to a dynamic track, and inside the box of a
  /// settled static track (decision.inside_static_margin).
  /// A static track sure to be static: never dynamic, no positive evidence, at least 0.5 s old
  /// (the static boxes of the split, and decision.inside_static_margin).
  static bool settled(const KalmanTrack& k, double t);
  std::vector<bool> inside_statics(const std::vector<TrackMeasurement>& measurements,
                                   const std::vector<int>& filter_of, double t) const;
  /// Object-decision mode, per measurement: matched to a dynamic track and scoring -frame_clamp
  /// beside a measurement of another dynamic track that scores above 0
  /// (decision.beside_mover_margin).
  std::vector<bool> beside_movers(const std::vector<TrackMeasurement>& measurements,
                                  const std::vector<int>& filter_of) const;
  /// decision.free_only_clamp: the floor of a frame score for a track of this age.
  double free_only_floor(const TrackMeasurement& m, double age, bool drifts, double score) const;
  KalmanTrack spawn(const TrackMeasurement& m, double t, const Eigen::Vector3d& sensor);
  /// decision.lost_gate_growth: unmatched measurements (filter_of -1) to lost walker-sized dynamic
  /// tracks within their grown gates; d holds the centre distances (filters x measurements).
  void reach_lost_walkers(const Eigen::MatrixXd& d, std::vector<int>& filter_of) const;
  /// Adds a frame's score to k's evidence and updates its decision (decision.stopped_*).
  void add_evidence(KalmanTrack& k, double score, double t) const;
  ObjectLabel decided_label(const KalmanTrack& k, double t) const;
  /// How long the track may stay lost before deletion: tracker.t_d, or for a dynamic
  /// walker-sized track decision.walker_lost_life.
  double lost_life(const KalmanTrack& k) const;
  TrackerConfig config_;
  Model model_;
  bool decide_ = false;
  DecisionConfig decision_;
  std::vector<KalmanTrack> filters_;
  int next_id_ = 1;
  /// A dynamic track deleted after its last cluster reached the range limit (decision.ghost_life).
  struct Ghost {
    Eigen::Vector3d p, v;  ///< predicted position at time t, velocity
    double t = 0.0;        ///< time of its deletion
  };
  std::vector<Ghost> ghosts_;
  /// The ghost a track starting at time t on measurement m takes (removed from ghosts_), if any.
  bool take_ghost(const TrackMeasurement& m, double t, Eigen::Vector3d& velocity);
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
