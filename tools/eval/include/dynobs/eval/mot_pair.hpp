// One matched object-hypothesis pair of CLEAR MOT scoring (clear_mot.hpp), the unit the motion
// errors and the detection latency are computed from.
#pragma once

#include <Eigen/Core>

#include "dynobs/perception/types.hpp"

namespace dynobs::eval {

/// One matched object-hypothesis pair.
struct MotPair {
  int frame = 0;
  double time = 0;
  int gt_id = 0, track_id = 0;
  ObjectLabel label = ObjectLabel::Dynamic;  ///< the track's label
  double dist = 0;                           ///< centre distance (m)
  bool is_switch = false;
  Eigen::Vector3d gt_p, gt_v, est_p, est_v;  ///< centres and velocities (v may be NaN)
};

}  // namespace dynobs::eval
