// Detection latency per obstacle: time from its first frame as a GT object (moving, >= K visible
// points) to the first frame it is matched to a track labelled dynamic.
#pragma once

#include <vector>

#include "dynobs/eval/clear_mot.hpp"

namespace dynobs::eval {

/// One object's latency; detected_frame = -1 and latency NaN if never detected.
struct ObjectLatency {
  int gt_id = 0;
  int first_frame = 0;
  double first_time = 0;
  int detected_frame = -1;
  double detected_time = 0;
  double latency = 0;  ///< s
  int latency_frames = 0;
};

/// Latencies of every object, their mean over the detected ones, and the never-detected count.
struct LatencyResult {
  std::vector<ObjectLatency> objects;  ///< sorted by GT id
  double mean = 0, max = 0;            ///< s, NaN if none detected
  long num_objects = 0, num_detected = 0, num_never_detected = 0;
};

/// Latencies from an accumulator's first-seen times and matched pairs.
LatencyResult detection_latency(const MotAccumulator& acc);

}  // namespace dynobs::eval
