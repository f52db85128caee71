// Kalman tracking: crossing objects, occlusion, deletion after t_d, centre correction, baseline.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "dynobs/perception/tracker.hpp"

namespace dynobs {
namespace {

/// A person-like box heading along `heading` (yaw), measured with optional noise.
TrackMeasurement person_box(const Eigen::Vector3d& c, double yaw, std::mt19937* rng = nullptr,
                            double noise = 0.0) {
  TrackMeasurement m;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // fit_obb order: long (vertical) -> short.
  m.box.axes.col(0) = Eigen::Vector3d::UnitZ();
  m.box.axes.col(1) = r.col(0);
  m.box.axes.col(2) = m.box.axes.col(0).cross(m.box.axes.col(1));
  m.box.size = Eigen::Vector3d(1.7, 0.5, 0.4);
  m.box.center = c;
  if (rng != nullptr) {
    std::normal_distribution<double> g(0.0, noise);
    m.box.center += Eigen::Vector3d(g(*rng), g(*rng), g(*rng));
  }
  m.centroid = m.box.center;
  m.label = ObjectLabel::Dynamic;
  return m;
}

TEST(PerceptionTracker, CrossingObjectsKeepTheirIdentities) {
  Tracker tr;
  std::mt19937 rng(4);
  std::map<int, int> id_of;  // object -> track id
  const Eigen::Vector3d sensor(-6, -6, 1);
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d a(0.0, -3.0 + 1.5 * t, 0.85), b(-3.3 + 1.5 * t, 0.0, 0.85);
    tr.predict(t);
    const auto ids =
        tr.update(t, {person_box(a, M_PI / 2, &rng, 0.03), person_box(b, 0.0, &rng, 0.03)}, sensor);
    ASSERT_GE(ids[0], 1);
    ASSERT_GE(ids[1], 1);
    if (k == 0) {
      id_of[0] = ids[0];
      id_of[1] = ids[1];
    }
    EXPECT_EQ(ids[0], id_of[0]) << "swap at t=" << t;
    EXPECT_EQ(ids[1], id_of[1]) << "swap at t=" << t;
  }
  const auto tracks = tr.tracks(4.0);
  ASSERT_EQ(tracks.size(), 2u);
  for (const Track& t : tracks) {
    const Eigen::Vector3d truth =
        t.id == id_of[0] ? Eigen::Vector3d(0, 1.5, 0) : Eigen::Vector3d(1.5, 0, 0);
    EXPECT_LT((t.velocity - truth).norm(), 0.2) << t.velocity.transpose();
    EXPECT_LT(t.angular_velocity.norm(), 0.2);
    EXPECT_FALSE(t.lost);
  }
}

TEST(PerceptionTracker, SurvivesHalfSecondOcclusionAndIsDeletedAfterTd) {
  TrackerConfig cfg;      // t_d = 1 s
  cfg.report_lost = 1e3;  // report lost tracks until they are deleted (default stops at 0.3 s)
  cfg.report_lead = 0.0;  // these synthetic boxes describe time t, not t - Δt/2
  Tracker tr(cfg);
  const Eigen::Vector3d sensor(0, 0, 1);
  int id = -1;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d c(5.0, -2.0 + 1.2 * t, 0.85);
    tr.predict(t);
    const bool occluded = t > 1.45 && t < 2.05;  // 1.5 .. 2.0: 0.5 s without a box
    std::vector<TrackMeasurement> m;
    if (!occluded) m.push_back(person_box(c, M_PI / 2));
    const auto ids = tr.update(t, m, sensor);
    const auto tracks = tr.tracks(t);
    ASSERT_EQ(tracks.size(), 1u) << "t=" << t;
    EXPECT_EQ(tracks[0].lost, occluded);
    if (id < 0) id = ids[0];
    EXPECT_EQ(tracks[0].id, id);
    if (occluded) {
      // Keeps predicting along its velocity.
      EXPECT_LT((tracks[0].box.center - c).norm(), 0.1) << "t=" << t;
    }
  }
  // No more boxes after t = 4.0: lost, then deleted once lost for more than t_d.
  for (int k = 41; k <= 55; ++k) {
    const double t = 0.1 * k;
    tr.predict(t);
    tr.update(t, {}, sensor);
    if (std::abs(t - 4.0 - cfg.t_d) < 0.05) continue;  // the boundary itself is not asserted
    const bool alive = t - 4.0 < cfg.t_d;
    EXPECT_EQ(tr.tracks(t).size(), alive ? 1u : 0u) << "t=" << t;
  }
}

TEST(PerceptionTracker, StaticBoxesDoNotStartTracks) {
  Tracker tr;
  tr.predict(0.0);
  TrackMeasurement m = person_box({3, 0, 0.85}, 0.0);
  m.label = ObjectLabel::Static;
  EXPECT_EQ(tr.update(0.0, {m}, Eigen::Vector3d::Zero())[0], -1);
  EXPECT_TRUE(tr.tracks(0.0).empty());
  m.label = ObjectLabel::Uncertain;
  EXPECT_EQ(tr.update(0.0, {m}, Eigen::Vector3d::Zero())[0], 1);
  // A static box may continue the track; its label is reported.
  m.label = ObjectLabel::Static;
  tr.predict(0.1);
  EXPECT_EQ(tr.update(0.1, {m}, Eigen::Vector3d::Zero())[0], 1);
  EXPECT_EQ(tr.tracks(0.1)[0].label, ObjectLabel::Static);
}

TEST(PerceptionTracker, CentreCorrectionMovesHalfVisibleBoxAwayFromSensor) {
  Obb observed;  // near half of a 1.0-deep box whose true centre is at x = 5
  observed.center = Eigen::Vector3d(4.75, 0, 0.85);
  observed.size = Eigen::Vector3d(0.5, 0.6, 1.7);
  const Eigen::Vector3d c =
      corrected_center(observed, Eigen::Vector3d(1.0, 0.6, 1.7), Eigen::Vector3d(0, 0, 1), 0.15);
  EXPECT_NEAR(c.x(), 5.0, 1e-9);
  EXPECT_NEAR(c.y(), 0.0, 1e-9);
  // Axis sign does not matter; small deficits are ignored.
  observed.axes.col(0) *= -1;
  observed.axes.col(1) *= -1;
  EXPECT_NEAR(
      corrected_center(observed, Eigen::Vector3d(1.0, 0.6, 1.7), Eigen::Vector3d(0, 0, 1), 0.15)
          .x(),
      5.0, 1e-9);
  EXPECT_NEAR(
      corrected_center(observed, Eigen::Vector3d(0.6, 0.6, 1.7), Eigen::Vector3d(0, 0, 1), 0.15)
          .x(),
      4.75, 1e-9);
}

double half_visible_centre_error(bool correction, const DecisionConfig* decisions = nullptr) {
  TrackerConfig cfg;
  cfg.center_correction = correction;
  Tracker tr(cfg, Tracker::Model::RigidBody, decisions);
  const Eigen::Vector3d sensor(0, 0, 1);
  double err = 0.0;
  int count = 0;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d truth(5.0, -1.5 + 1.0 * t, 0.85);
    TrackMeasurement m;
    m.box.axes.col(0) = Eigen::Vector3d::UnitZ();
    m.box.axes.col(1) = Eigen::Vector3d::UnitX();
    m.box.axes.col(2) = Eigen::Vector3d::UnitY();
    m.box.size = Eigen::Vector3d(1.7, 1.0, 0.6);
    m.box.center = truth;
    if (t > 1.05) {  // only the half facing the sensor is seen
      m.box.size.y() = 0.5;
      m.box.center.x() -= 0.25;
    }
    m.centroid = m.box.center;
    m.evidence = Evidence::Moving;  // object-decision mode: a moving object, reported
    m.score = 2.0;
    tr.predict(t);
    tr.update(t, {m}, sensor);
    if (t > 1.05) {
      err += (tr.tracks(t)[0].box.center - truth).norm();
      ++count;
    }
  }
  return err / count;
}

TEST(PerceptionTracker, CentreCorrectionReducesCentreErrorOfHalfVisibleBox) {
  const double with = half_visible_centre_error(true);
  const double without = half_visible_centre_error(false);
  EXPECT_LT(with, 0.6 * without) << with << " vs " << without;
  EXPECT_GT(without, 0.15);
}

TEST(PerceptionTracker, ObjectDecisionModeUsesItsOwnCentreCorrectionSwitch) {
  // The dynobs method (object decisions) reads decision.center_correction, not
  // tracker.center_correction: off by default, so the observed upright box's centre is used.
  DecisionConfig off;
  ASSERT_FALSE(off.center_correction);
  DecisionConfig on;
  on.center_correction = true;
  const double paper_on = half_visible_centre_error(true);
  const double dynobs_off = half_visible_centre_error(true, &off);
  const double dynobs_on = half_visible_centre_error(false, &on);
  EXPECT_GT(dynobs_off, 0.15) << "the correction must not run when decision.center_correction "
                                 "is off, whatever tracker.center_correction says";
  EXPECT_LT(dynobs_on, 0.6 * dynobs_off) << dynobs_on << " vs " << dynobs_off;
  EXPECT_NEAR(dynobs_on, paper_on, 0.05);
}

TEST(PerceptionTracker, CentroidBaselineEstimatesVelocityWithoutRotation) {
  Tracker tr(TrackerConfig{}, Tracker::Model::CentroidCv);
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    tr.predict(t);
    tr.update(t, {person_box({1.0 * t, 2.0 - 0.5 * t, 0.85}, 0.3 * t)}, Eigen::Vector3d::Zero());
  }
  const auto tracks = tr.tracks(3.0);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].velocity - Eigen::Vector3d(1.0, -0.5, 0)).norm(), 0.1);
  EXPECT_EQ(tracks[0].angular_velocity.norm(), 0.0);
}

TEST(PerceptionTracker, TracksAreReportedDynamicOnlyAfterConfirmHits) {
  TrackerConfig cfg;
  cfg.confirm_hits = 3;
  Tracker tr(cfg);
  const Eigen::Vector3d sensor(-6, 0, 1);
  for (int k = 0; k < 4; ++k) {
    const double t = 0.1 * k;
    tr.predict(t);
    tr.update(t, {person_box(Eigen::Vector3d(1.0 * t, 0, 0.85), 0.0)}, sensor);
    const auto tracks = tr.tracks(t);
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].label, k + 1 < 3 ? ObjectLabel::Uncertain : ObjectLabel::Dynamic)
        << "frame " << k;
  }
}

TEST(PerceptionTracker, VelocityStartsFromTwoObservationsAndVerticalSpeedIsClamped) {
  TrackerConfig cfg;
  cfg.max_vertical_speed = 0.3;
  Tracker tr(cfg);
  const Eigen::Vector3d sensor(-6, 0, 1);
  tr.predict(0.0);
  tr.update(0.0, {person_box(Eigen::Vector3d(0, 0, 0.85), 0.0)}, sensor);
  tr.predict(0.1);
  // The box moved 0.15 m along x and (a fragment change) 0.4 m down.
  tr.update(0.1, {person_box(Eigen::Vector3d(0.15, 0, 0.45), 0.0)}, sensor);
  const KalmanTrack& k = tr.filters().at(0);
  EXPECT_NEAR(k.v.x(), 1.5, 1e-9);
  EXPECT_NEAR(k.v.y(), 0.0, 1e-9);
  EXPECT_NEAR(k.v.z(), -0.3, 1e-9);
}

TEST(PerceptionTracker, ReportedCentreIsPredictedByTheLeadAndLongLostTracksAreNotReported) {
  TrackerConfig cfg;
  cfg.report_lead = 0.05;
  cfg.report_lost = 0.3;
  Tracker tr(cfg);
  const Eigen::Vector3d sensor(-6, 0, 1);
  for (int k = 0; k < 5; ++k) {
    const double t = 0.1 * k;
    tr.predict(t);
    tr.update(t, {person_box(Eigen::Vector3d(1.0 * t, 0, 0.85), 0.0)}, sensor);
  }
  const KalmanTrack& f = tr.filters().at(0);
  const auto tracks = tr.tracks(0.4);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].box.center - (f.p + 0.05 * f.v)).norm(), 1e-12);
  tr.predict(0.6);
  tr.update(0.6, {}, sensor);
  EXPECT_EQ(tr.tracks(0.6).size(), 1u);  // lost for 0.2 s: still reported
  tr.predict(0.8);
  tr.update(0.8, {}, sensor);
  EXPECT_EQ(tr.filters().size(), 1u);  // kept for association until t_d
  EXPECT_TRUE(tr.tracks(0.8).empty());
}

TEST(PerceptionTracker, ConfirmedMovingTrackIsHeldDynamicAndHugeBoxesAreNeverDynamic) {
  TrackerConfig cfg;
  cfg.confirm_hits = 3;
  cfg.hold_time = 0.5;
  cfg.hold_min_speed = 0.6;
  Tracker tr(cfg);
  const Eigen::Vector3d sensor(-6, 0, 1);
  double t = 0.0;
  for (int k = 0; k < 5; ++k, t += 0.1) {
    tr.predict(t);
    tr.update(t, {person_box(Eigen::Vector3d(1.2 * t, 0, 0.85), 0.0)}, sensor);
  }
  // Clusters now labelled static (a face moving along itself): held for hold_time, then static.
  for (int k = 0; k < 8; ++k, t += 0.1) {
    TrackMeasurement m = person_box(Eigen::Vector3d(1.2 * t, 0, 0.85), 0.0);
    m.label = ObjectLabel::Static;
    tr.predict(t);
    tr.update(t, {m}, sensor);
    const auto tracks = tr.tracks(t);
    ASSERT_EQ(tracks.size(), 1u);
    if (std::abs(t - 0.4 - cfg.hold_time) < 0.05) continue;  // the boundary is not asserted
    const bool held = t - 0.4 < cfg.hold_time;
    EXPECT_EQ(tracks[0].label, held ? ObjectLabel::Dynamic : ObjectLabel::Static) << "t=" << t;
  }
  // A 6 m box (a wall segment) is reported uncertain however often it is matched as dynamic.
  TrackerConfig wall_cfg;
  Tracker wall(wall_cfg);
  for (int k = 0; k < 5; ++k) {
    TrackMeasurement m = person_box(Eigen::Vector3d(0, 5, 1), 0.0);
    m.box.size = Eigen::Vector3d(6.0, 2.5, 0.15);
    wall.predict(0.1 * k);
    wall.update(0.1 * k, {m}, sensor);
  }
  ASSERT_EQ(wall.tracks(0.4).size(), 1u);
  EXPECT_EQ(wall.tracks(0.4)[0].label, ObjectLabel::Uncertain);
}

}  // namespace
}  // namespace dynobs
