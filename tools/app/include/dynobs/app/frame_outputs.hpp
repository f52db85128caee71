// What perceived frames leave behind, in a run or on a recording: per-point label clouds and the
// summary of the per-frame stage timings.
#pragma once

#include <string>
#include <vector>

#include "dynobs/perception/pipeline.hpp"

namespace dynobs::app {

/// Median and 95th percentile of the per-frame stage timings (ms).
struct TimingSummary {
  StageTimings median, p95;
  double mean_total = 0;
};

/// Writes DIR/NNNNNN.pcd: the frame's filtered world cloud with per-point `label` (PointLabel:
/// 0 ground, 1 static, 2 dynamic, 3 uncertain, 4 noise), `cluster` and, if known, `gt_label`.
void write_point_labels(const std::string& dir, const FrameResult& result);

/// Summary of per-frame timings.
TimingSummary summarize_timings(const std::vector<StageTimings>& frames);

}  // namespace dynobs::app
