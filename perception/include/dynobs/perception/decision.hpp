// Object-level decisions of the dynobs method (not in the paper): each frame's point tests of a
// cluster become one motion score, which the cluster's track sums over time (DecisionConfig).
#pragma once

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// Log-likelihood ratio of "moving" against "static" for a point test that k of n points passed,
/// each passing with probability p_moving on a moving object and p_static on a static one.
double test_llr(int k, int n, double p_static, double p_moving);

/// One cluster's point-test counts in one frame.
struct TestCounts {
  int points = 0;        ///< cluster points
  int plane_tested = 0;  ///< valid for Algorithm 2
  int plane_moved = 0;   ///< of those, d / δ' > l_NN
  int free_tested = 0;   ///< judged by a past depth image
  int free_moved = 0;    ///< of those, in space a past ray saw empty
};

/// The frame score of a cluster: max(LLR of Algorithm 2, LLR of the free-space test) / correlation,
/// clamped to +-frame_clamp (free space only when use_free; the tracker weakens negative scores of
/// objects whose box moves, see DecisionConfig::negative_clamp); 0 when neither test
/// judged a point. Algorithm 2's static pass rate is plane_p_static + plane_p_static_n /
/// plane_tested. When only Algorithm 2 saw motion although the free-space test judged at least
/// plane_only_tested of the points, the score is clamped to plane_only_clamp, unless
/// `silence_contradicts` is false (the free-space test could not yet have seen the cluster move).
double frame_score(const TestCounts& counts, bool use_free, const DecisionConfig& config,
                   bool silence_contradicts = true);

/// Kinematic evidence: `now` is `before` moved rigidly — its centre moved horizontally by at least
/// kin_displacement, both of its ends along that direction moved by at least half of it, and its
/// length along the motion and its height changed by at most kin_size_tolerance. `trailing` sets
/// the trailing end's share instead of a half (a box growing at its leading end as it moves:
/// DecisionConfig::kin_entry_trailing).
bool rigid_translation(const Obb& before, const Obb& now, const DecisionConfig& config,
                       double trailing = 0.5);

/// Both ends of `now` along the horizontal displacement of its centre from `before` moved by at
/// least half of that displacement (the box moved, it did not just grow or shrink at one end).
/// False when the centre did not move.
bool ends_follow(const Obb& before, const Obb& now);

/// `before` extended down to `now`'s height when it is the upper part of the same upright object:
/// their tops (centre plus half the most vertical side) agree within top_tolerance and `now` is
/// taller. A drone flying above cuts an object coming into range at its bottom first, so the box
/// grows downwards. Otherwise, or with top_tolerance <= 0, `before` unchanged.
Obb with_bottom_of(const Obb& before, const Obb& now, double top_tolerance);

/// The boxes' extents along x and along y overlap or lie at most `margin` apart (their horizontal
/// shadows, as axis-aligned bounds, touch once grown by `margin`).
bool overlaps_xy(const Obb& a, const Obb& b, double margin);

/// The extents of `inner` along x and along y lie within those of `outer` grown by `margin` on
/// each side.
bool inside_xy(const Obb& inner, const Obb& outer, double margin);

/// The box stands upright and is walker-sized: at least min_height tall, and its sides other than
/// the most vertical one at most max_footprint long.
bool upright_compact(const Obb& box, double min_height, double max_footprint);

/// upright_compact, and its shorter side other than the most vertical one is at least min_depth
/// long: a body, whose visible surface curves, rather than the flat face of a box.
bool upright_body(const Obb& box, double min_height, double max_footprint, double min_depth);

/// Whether a box's horizontal displacement `moved` is farther than `tolerance` from every
/// displacement that the sensor's own horizontal displacement `sensor_moved` gives the visible part
/// of a static surface cut by the range limit (the circle with diameter [0, sensor_moved]).
bool beyond_sensor_drift(const Eigen::Vector3d& moved, const Eigen::Vector3d& sensor_moved,
                         double tolerance);

}  // namespace dynobs
