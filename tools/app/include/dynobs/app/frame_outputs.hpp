// What perceived frames leave behind, in a run or on a recording: per-point label clouds and the
// summary of the per-frame stage timings.
#pragma once

#include <string>
#include <vector>

#include "dynobs/perception/pipeline.hpp"

namespace dynobs::app {

/// Median, 95th and 99th percentile and maximum of the per-frame stage timings (ms): a drone's
/// perception must answer every frame, so the tail is reported beside the median.
struct TimingSummary {
  StageTimings median, p95, p99, max;
  double mean_total = 0;
};

/// Writes DIR/NNNNNN.pcd: the frame's filtered world cloud with per-point `label` (PointLabel:
/// 0 ground, 1 static, 2 dynamic, 3 uncertain, 4 noise), `cluster` and, if known, `gt_label`.
void write_point_labels(const std::string& dir, const FrameResult& result);

/// Summary of per-frame timings.
TimingSummary summarize_timings(const std::vector<StageTimings>& frames);

}  // namespace dynobs::app
