// Scoring a long run with flat memory (issue 13, item 9): without keep_history the accumulator
// keeps no pair and no frame beyond the last, and every total, error statistic and latency is
// the same double as with the whole history.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/eval/json.hpp"
#include "dynobs/eval/report.hpp"

using dynobs::GtObject;
using dynobs::ObjectLabel;
using dynobs::Track;
using dynobs::eval::MotAccumulator;
using dynobs::eval::MotOptions;

namespace {

// 500 frames of three walkers and a tracker that is late, noisy, swaps ids and reports ghosts.
MotAccumulator score(bool keep_history) {
  MotOptions o;
  o.min_visible_points = 5;
  o.keep_history = keep_history;
  MotAccumulator acc(o);
  for (int f = 0; f < 500; ++f) {
    const double t = 0.1 * f;
    std::vector<GtObject> gt;
    std::vector<Track> tracks;
    for (int id = 1; id <= 3; ++id) {
      GtObject g;
      g.id = id;
      g.moving = (f / 50 + id) % 4 != 0;
      g.visible_points = (f * 7 + id * 13) % 23;
      g.center = Eigen::Vector3d(std::sin(0.05 * f + id), id, 0);
      g.velocity = Eigen::Vector3d(0.05 * std::cos(0.05 * f + id) / 0.1, 0, 0);
      gt.push_back(g);
      if (f < 10 * id || (f + id) % 17 == 0) continue;  // late, and missed now and then
      Track k;
      k.id = id + 10 * ((f / 120 + id) % 3);  // id switches
      k.label = (f + id) % 9 == 0 ? ObjectLabel::Uncertain : ObjectLabel::Dynamic;
      k.box.center = g.center + Eigen::Vector3d(0.01 * ((f * id) % 11), 0.02, 0);
      k.velocity = (f % 5 == 0) ? Eigen::Vector3d(Eigen::Vector3d::Constant(NAN))
                                : Eigen::Vector3d(g.velocity * 1.1);
      tracks.push_back(k);
    }
    if (f % 13 == 0) {  // a ghost
      Track ghost;
      ghost.id = 99;
      ghost.label = ObjectLabel::Dynamic;
      ghost.box.center = Eigen::Vector3d(8, 8, 0);
      tracks.push_back(ghost);
    }
    acc.add_frame(f, t, gt, tracks);
  }
  return acc;
}

}  // namespace

TEST(EvalStreaming, WithoutHistoryEveryMetricIsTheSameDouble) {
  const MotAccumulator whole = score(true), streamed = score(false);
  EXPECT_EQ(whole.pairs().size() > 500, true);
  EXPECT_LE(streamed.pairs().size(), 3u);  // the last frame's only
  EXPECT_EQ(streamed.frames().size(), 1u);
  const auto a = dynobs::eval::make_report(whole), b = dynobs::eval::make_report(streamed);
  EXPECT_GT(a.mot.num_switches, 0);
  EXPECT_GT(a.mot.num_fp, 0);
  EXPECT_EQ(a.motion.series.size(), whole.pairs().size());
  EXPECT_TRUE(b.motion.series.empty());
  // The JSON holds every total, rate, error statistic (overall and per object) and latency.
  EXPECT_EQ(dynobs::eval::json_text(dynobs::eval::to_json(a)),
            dynobs::eval::json_text(dynobs::eval::to_json(b)));
  EXPECT_EQ(a.mot.mota, b.mot.mota);
  EXPECT_EQ(a.mot.motp, b.mot.motp);
  EXPECT_EQ(a.motion.overall.position.mean, b.motion.overall.position.mean);
  EXPECT_EQ(a.motion.overall.velocity.rmse, b.motion.overall.velocity.rmse);
  EXPECT_EQ(a.latency.mean, b.latency.mean);
  // And the old way, from the list of every pair, gives the very same statistics.
  const auto listed = dynobs::eval::motion_errors(whole.pairs());
  EXPECT_EQ(listed.overall.position.rmse, b.motion.overall.position.rmse);
  EXPECT_EQ(listed.per_object.at(2).velocity.mean, b.motion.per_object.at(2).velocity.mean);
}
