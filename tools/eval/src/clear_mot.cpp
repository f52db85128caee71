#include "dynobs/eval/clear_mot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "dynobs/perception/hungarian.hpp"

namespace dynobs::eval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

bool is_hypothesis(const Track& track, const MotOptions& options) {
  return track.label == ObjectLabel::Dynamic ||
         (options.count_uncertain && track.label == ObjectLabel::Uncertain);
}

MotAccumulator::MotAccumulator(MotOptions options)
    : options_(options), motion_(options.keep_history) {
  if (!(options_.max_dist >= 0))
    throw std::invalid_argument("MotOptions.max_dist must be >= 0, got " +
                                std::to_string(options_.max_dist));
  if (options_.min_visible_points < 0)
    throw std::invalid_argument("MotOptions.min_visible_points must be >= 0");
}

void MotAccumulator::add_frame(int frame, double time, const std::vector<GtObject>& gt,
                               const std::vector<Track>& tracks) {
  const std::string where = "frame " + std::to_string(frame) + ": ";
  if (any_frame_ && frame <= last_frame_)
    throw std::invalid_argument(where + "frames must be added in increasing order (last was " +
                                std::to_string(last_frame_) + ")");
  {
    std::set<int> ids;
    for (const auto& g : gt)
      if (!ids.insert(g.id).second)
        throw std::invalid_argument(where + "duplicate ground-truth id " + std::to_string(g.id));
    ids.clear();
    for (const auto& t : tracks)
      if (!ids.insert(t.id).second)
        throw std::invalid_argument(where + "duplicate track id " + std::to_string(t.id));
  }
  any_frame_ = true;
  last_frame_ = frame;
  if (!options_.keep_history) {
    pairs_.clear();
    frames_.clear();
    misses_.clear();
  }

  // Objects and hypotheses of this frame, sorted by id so results never depend on input order.
  std::vector<const GtObject*> objs, occluded;
  for (const auto& g : gt) {
    if (!g.moving) continue;
    (g.visible_points >= options_.min_visible_points ? objs : occluded).push_back(&g);
  }
  std::vector<const Track*> hyps;
  for (const auto& t : tracks)
    if (is_hypothesis(t, options_)) hyps.push_back(&t);
  auto by_gt_id = [](const GtObject* a, const GtObject* b) { return a->id < b->id; };
  std::sort(objs.begin(), objs.end(), by_gt_id);
  std::sort(occluded.begin(), occluded.end(), by_gt_id);
  std::sort(hyps.begin(), hyps.end(), [](const Track* a, const Track* b) { return a->id < b->id; });

  const std::size_t no = objs.size(), nh = hyps.size();
  Eigen::MatrixXd dist(no, nh);
  for (std::size_t i = 0; i < no; ++i)
    for (std::size_t j = 0; j < nh; ++j)
      dist(i, j) = (objs[i]->center - hyps[j]->box.center).norm();
  auto within = [&](std::size_t i, std::size_t j) {
    return std::isfinite(dist(i, j)) && dist(i, j) <= options_.max_dist;
  };

  std::vector<int> obj_to_hyp(no, -1), hyp_to_obj(nh, -1);
  // 1. Keep last known correspondences still within T (closest first if two claim one track).
  std::vector<std::tuple<double, int, std::size_t, std::size_t>> keep;
  for (std::size_t i = 0; i < no; ++i) {
    auto it = last_match_.find(objs[i]->id);
    if (it == last_match_.end()) continue;
    for (std::size_t j = 0; j < nh; ++j)
      if (hyps[j]->id == it->second && within(i, j))
        keep.emplace_back(dist(i, j), objs[i]->id, i, j);
  }
  std::sort(keep.begin(), keep.end());
  for (const auto& [d, id, i, j] : keep) {
    (void)d;
    (void)id;
    if (obj_to_hyp[i] >= 0 || hyp_to_obj[j] >= 0) continue;
    obj_to_hyp[i] = static_cast<int>(j);
    hyp_to_obj[j] = static_cast<int>(i);
  }
  // 2. Hungarian assignment of the rest.
  std::vector<std::size_t> free_o, free_h;
  for (std::size_t i = 0; i < no; ++i)
    if (obj_to_hyp[i] < 0) free_o.push_back(i);
  for (std::size_t j = 0; j < nh; ++j)
    if (hyp_to_obj[j] < 0) free_h.push_back(j);
  Eigen::MatrixXd sub(free_o.size(), free_h.size());
  for (std::size_t a = 0; a < free_o.size(); ++a)
    for (std::size_t b = 0; b < free_h.size(); ++b) sub(a, b) = dist(free_o[a], free_h[b]);
  for (const auto& [a, b] : match_within(sub, options_.max_dist)) {
    obj_to_hyp[free_o[a]] = static_cast<int>(free_h[b]);
    hyp_to_obj[free_h[b]] = static_cast<int>(free_o[a]);
  }

  MotFrameStats st;
  st.frame = frame;
  st.time = time;
  st.num_gt = static_cast<long>(no);
  st.num_hypotheses = static_cast<long>(nh);
  for (std::size_t i = 0; i < no; ++i) {
    const GtObject& g = *objs[i];
    first_seen_.emplace(g.id, FirstSeen{frame, time});
    const auto last = last_gt_frame_.find(g.id);
    const int gap = last == last_gt_frame_.end() ? -1 : frame - last->second;
    last_gt_frame_[g.id] = frame;
    if (obj_to_hyp[i] < 0) {
      ++st.misses;
      MotMiss miss;
      miss.frame = frame;
      miss.time = time;
      miss.gt_id = g.id;
      miss.visible_points = g.visible_points;
      miss.gt_p = g.center;
      miss.gap = gap;
      miss.nearest = kNaN;
      for (std::size_t j = 0; j < nh; ++j)
        if (std::isfinite(dist(i, j)) && !(dist(i, j) >= miss.nearest)) miss.nearest = dist(i, j);
      misses_.push_back(miss);
      continue;
    }
    const Track& h = *hyps[static_cast<std::size_t>(obj_to_hyp[i])];
    auto it = last_match_.find(g.id);
    MotPair p;
    p.frame = frame;
    p.time = time;
    p.gt_id = g.id;
    p.track_id = h.id;
    p.label = h.label;
    p.dist = dist(i, static_cast<std::size_t>(obj_to_hyp[i]));
    p.is_switch = it != last_match_.end() && it->second != h.id;
    p.gt_p = g.center;
    p.gt_v = g.velocity;
    p.est_p = h.box.center;
    p.est_v = h.velocity;
    last_match_[g.id] = h.id;
    dist_sum_ += p.dist;
    (p.is_switch ? st.switches : st.matches) += 1;
    if (p.label == ObjectLabel::Dynamic) first_dynamic_.emplace(p.gt_id, FirstSeen{frame, time});
    motion_.add(p);
    pairs_.push_back(p);
  }
  // 3. Unmatched hypotheses: excused if they cover an occluded moving actor, else false positives.
  std::vector<std::size_t> left;
  for (std::size_t j = 0; j < nh; ++j)
    if (hyp_to_obj[j] < 0) left.push_back(j);
  if (options_.ignore_near_occluded && !occluded.empty() && !left.empty()) {
    Eigen::MatrixXd d(occluded.size(), left.size());
    for (std::size_t a = 0; a < occluded.size(); ++a)
      for (std::size_t b = 0; b < left.size(); ++b)
        d(a, b) = (occluded[a]->center - hyps[left[b]]->box.center).norm();
    st.ignored = static_cast<long>(match_within(d, options_.max_dist).size());
  }
  st.fp = static_cast<long>(left.size()) - st.ignored;
  totals_.num_gt += st.num_gt;
  totals_.matches += st.matches;
  totals_.switches += st.switches;
  totals_.misses += st.misses;
  totals_.fp += st.fp;
  totals_.num_hypotheses += st.num_hypotheses;
  totals_.ignored += st.ignored;
  ++num_frames_;
  frames_.push_back(st);
}

MotMetrics MotAccumulator::metrics() const {
  MotMetrics m;
  m.num_gt = totals_.num_gt;
  m.num_matches = totals_.matches;
  m.num_switches = totals_.switches;
  m.num_misses = totals_.misses;
  m.num_fp = totals_.fp;
  m.num_hypotheses = totals_.num_hypotheses;
  m.num_ignored = totals_.ignored;
  m.num_frames = num_frames_;
  m.num_detections = m.num_matches + m.num_switches;
  m.num_objects = static_cast<long>(first_seen_.size());
  if (m.num_gt > 0) {
    const double n = static_cast<double>(m.num_gt);
    m.miss_rate = m.num_misses / n;
    m.fp_rate = m.num_fp / n;
    m.mismatch_rate = m.num_switches / n;
    m.mota = 1.0 - (m.miss_rate + m.fp_rate + m.mismatch_rate);
  } else {
    m.miss_rate = m.fp_rate = m.mismatch_rate = m.mota = kNaN;
  }
  m.motp = m.num_detections > 0 ? dist_sum_ / static_cast<double>(m.num_detections) : kNaN;
  return m;
}

MotAccumulator accumulate_mot(const std::vector<io::GtRow>& gt,
                              const std::vector<io::TrackRow>& tracks, const MotOptions& options) {
  struct FrameRows {
    bool has_gt_time = false;
    double time = 0;
    std::vector<GtObject> gt;
    std::vector<Track> tracks;
  };
  std::map<int, FrameRows> frames;
  for (const auto& g : gt) {
    FrameRows& f = frames[g.frame];
    if (!f.has_gt_time) f.time = g.time;
    f.has_gt_time = true;
    f.gt.push_back(g.object);
  }
  for (const auto& t : tracks) {
    auto [it, fresh] = frames.try_emplace(t.frame);
    if (fresh) it->second.time = t.time;
    it->second.tracks.push_back(t.track);
  }
  MotAccumulator acc(options);
  for (const auto& [frame, f] : frames) acc.add_frame(frame, f.time, f.gt, f.tracks);
  return acc;
}

MotMetrics score_mot(const std::vector<io::GtRow>& gt, const std::vector<io::TrackRow>& tracks,
                     const MotOptions& options) {
  return accumulate_mot(gt, tracks, options).metrics();
}

}  // namespace dynobs::eval
