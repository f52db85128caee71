#include "dynobs/eval/point_metrics.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace dynobs::eval {

namespace {
double ratio(long num, long den) {
  return den > 0 ? static_cast<double>(num) / static_cast<double>(den)
                 : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

std::vector<int> moving_ids(const std::vector<GtObject>& objects) {
  std::vector<int> ids;
  for (const auto& g : objects)
    if (g.moving) ids.push_back(g.id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

void PointMetricsAccumulator::add_frame(const std::vector<std::int32_t>& gt_labels,
                                        const std::vector<PointLabel>& predicted,
                                        const std::vector<int>& moving) {
  if (gt_labels.size() != predicted.size())
    throw std::invalid_argument("point metrics: " + std::to_string(gt_labels.size()) +
                                " ground-truth labels but " + std::to_string(predicted.size()) +
                                " predicted labels");
  std::vector<int> ids = moving;
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < gt_labels.size(); ++i) {
    const bool gt_dyn =
        gt_labels[i] >= 1 && std::binary_search(ids.begin(), ids.end(), gt_labels[i]);
    const bool pred_dyn = predicted[i] == PointLabel::Dynamic ||
                          (options_.uncertain_as_dynamic && predicted[i] == PointLabel::Uncertain);
    if (gt_dyn && pred_dyn)
      ++tp_;
    else if (!gt_dyn && pred_dyn)
      ++fp_;
    else if (gt_dyn)
      ++fn_;
    else
      ++tn_;
  }
}

PointMetrics point_metrics_from_counts(long tp, long fp, long fn, long tn) {
  PointMetrics m;
  m.tp = tp;
  m.fp = fp;
  m.fn = fn;
  m.tn = tn;
  m.num_points = tp + fp + fn + tn;
  m.dynamic_precision = ratio(tp, tp + fp);
  m.dynamic_recall = ratio(tp, tp + fn);
  m.dynamic_iou = ratio(tp, tp + fp + fn);
  // Static is the negative class: its "true positives" are tn, its false positives fn.
  m.static_precision = ratio(tn, tn + fn);
  m.static_recall = ratio(tn, tn + fp);
  m.static_iou = ratio(tn, tn + fn + fp);
  m.accuracy = ratio(tp + tn, m.num_points);
  m.dynamic_fraction = ratio(tp + fp, m.num_points);
  return m;
}

PointMetrics PointMetricsAccumulator::metrics() const {
  return point_metrics_from_counts(tp_, fp_, fn_, tn_);
}

}  // namespace dynobs::eval
