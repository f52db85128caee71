// Object-level decisions of the dynobs method (not in the paper): each frame's point tests of a
// cluster become one motion score, which the cluster's track sums over time (DecisionConfig).
#pragma once

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// Log-likelihood ratio of "moving" against "static" for a point test that k of n points passed,
/// each passing with probability p_moving on a moving object and p_static on a static one.
double test_llr(int k, int n, double p_static, double p_moving);

/// The frame score of a cluster: max(LLR of Algorithm 2, LLR of the free-space test) / correlation,
/// clamped to +-frame_clamp (free space only when use_free); 0 when neither test judged a point.
/// Algorithm 2's static pass rate is plane_p_static + plane_p_static_n / plane_tested.
double frame_score(int plane_moved, int plane_tested, int free_moved, int free_tested,
                   bool use_free, const DecisionConfig& config);

/// Kinematic evidence: `now` is `before` moved rigidly — its centre moved horizontally by at least
/// kin_displacement, both of its ends along that direction moved by at least half of it, and its
/// length along the motion and its height changed by at most kin_size_tolerance.
bool rigid_translation(const Obb& before, const Obb& now, const DecisionConfig& config);

}  // namespace dynobs
