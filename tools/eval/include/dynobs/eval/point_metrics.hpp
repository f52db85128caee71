// Per-point dynamic/static classification quality, as M-detector and Dynablox report it.
// GT dynamic: the point's ground-truth actor (label >= 1) was moving in that frame.
// Predicted dynamic: PointLabel::Dynamic (and Uncertain if counted); everything else is static.
#pragma once

#include <cstdint>
#include <vector>

#include "dynobs/perception/types.hpp"

namespace dynobs::eval {

/// Counting options.
struct PointMetricsOptions {
  bool uncertain_as_dynamic = false;  ///< count PointLabel::Uncertain as predicted dynamic
};

/// Confusion counts (dynamic is the positive class) and the derived ratios (NaN if 0/0).
struct PointMetrics {
  long tp = 0, fp = 0, fn = 0, tn = 0;
  double dynamic_precision = 0, dynamic_recall = 0, dynamic_iou = 0;
  double static_precision = 0, static_recall = 0, static_iou = 0;
  double accuracy = 0;
  double dynamic_fraction = 0;  ///< points predicted dynamic / all points (NaN if none)
  long num_points = 0;
};

/// Ids of the objects marked moving, sorted.
std::vector<int> moving_ids(const std::vector<GtObject>& objects);

/// Accumulates point labels over frames.
class PointMetricsAccumulator {
 public:
  explicit PointMetricsAccumulator(PointMetricsOptions options = {}) : options_(options) {}
  /// Adds one frame: per-point GT labels (GtLabel or actor id), predicted labels, and the ids of
  /// the actors moving in this frame. Throws std::invalid_argument if the sizes differ.
  void add_frame(const std::vector<std::int32_t>& gt_labels,
                 const std::vector<PointLabel>& predicted, const std::vector<int>& moving);
  /// Totals so far.
  PointMetrics metrics() const;

 private:
  PointMetricsOptions options_;
  long tp_ = 0, fp_ = 0, fn_ = 0, tn_ = 0;
};

/// The ratios of the given confusion counts.
PointMetrics point_metrics_from_counts(long tp, long fp, long fn, long tn);

}  // namespace dynobs::eval
