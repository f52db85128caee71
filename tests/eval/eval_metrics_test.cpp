// Motion errors, detection latency and point metrics on hand-worked cases; JSON output.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/eval/json.hpp"
#include "dynobs/eval/latency.hpp"
#include "dynobs/eval/motion_error.hpp"
#include "dynobs/eval/point_metrics.hpp"
#include "dynobs/eval/report.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "temp_dir.hpp"

using dynobs::GtObject;
using dynobs::ObjectLabel;
using dynobs::PointLabel;
using dynobs::Track;
using dynobs::eval::MotAccumulator;
using dynobs::eval::MotOptions;

namespace {

GtObject obj(int id, Eigen::Vector3d p, Eigen::Vector3d v, bool moving = true, int visible = 10) {
  GtObject g;
  g.id = id;
  g.moving = moving;
  g.visible_points = visible;
  g.center = p;
  g.velocity = v;
  return g;
}

Track trk(int id, Eigen::Vector3d p, Eigen::Vector3d v, ObjectLabel label = ObjectLabel::Dynamic) {
  Track t;
  t.id = id;
  t.label = label;
  t.box.center = p;
  t.velocity = v;
  return t;
}

// Object 1 tracked by track 1 in frames 0-2, object 2 by track 2 in frame 0 (T = 10 m):
//   frame 0: o1 p (0,0,0) v (1,0,0); est p (3,4,0) v (1,1,0)  -> pos 5, vel 1
//            o2 p (20,0,0) v 0;      est exact               -> pos 0, vel 0
//   frame 1: o1 p (1,0,0) v (1,0,0); est p (1,1,0) v (4,4,0)  -> pos 1, vel |(3,4,0)| = 5
//   frame 2: o1 p (2,0,0) v (1,0,0); est p (2,0,2) v unknown -> pos 2, no velocity error
MotAccumulator motion_case() {
  MotOptions opt;
  opt.max_dist = 10.0;
  MotAccumulator acc(opt);
  const Eigen::Vector3d vx(1, 0, 0), zero = Eigen::Vector3d::Zero(),
                                     nan = Eigen::Vector3d::Constant(NAN);
  acc.add_frame(0, 0.0, {obj(1, zero, vx), obj(2, {20, 0, 0}, zero)},
                {trk(1, {3, 4, 0}, {1, 1, 0}), trk(2, {20, 0, 0}, zero)});
  acc.add_frame(1, 0.1, {obj(1, {1, 0, 0}, vx)}, {trk(1, {1, 1, 0}, {4, 4, 0})});
  acc.add_frame(2, 0.2, {obj(1, {2, 0, 0}, vx)}, {trk(1, {2, 0, 2}, nan)});
  return acc;
}

}  // namespace

TEST(EvalMotion, HandCase) {
  const MotAccumulator acc = motion_case();
  const auto e = dynobs::eval::motion_errors(acc.pairs());
  EXPECT_EQ(e.overall.position.count, 4);
  EXPECT_NEAR(e.overall.position.mean, (5 + 0 + 1 + 2) / 4.0, 1e-12);
  EXPECT_NEAR(e.overall.position.rmse, std::sqrt((25 + 0 + 1 + 4) / 4.0), 1e-12);
  EXPECT_NEAR(e.overall.position.max, 5.0, 1e-12);
  EXPECT_EQ(e.overall.velocity.count, 3);
  EXPECT_NEAR(e.overall.velocity.mean, (1 + 0 + 5) / 3.0, 1e-12);
  EXPECT_NEAR(e.overall.velocity.rmse, std::sqrt(26 / 3.0), 1e-12);
  ASSERT_EQ(e.per_object.size(), 2u);
  EXPECT_NEAR(e.per_object.at(1).position.mean, 8 / 3.0, 1e-12);
  EXPECT_NEAR(e.per_object.at(1).velocity.mean, 3.0, 1e-12);
  EXPECT_NEAR(e.per_object.at(2).position.mean, 0.0, 1e-12);
  ASSERT_EQ(e.series.size(), 4u);
  EXPECT_EQ(e.series[2].frame, 1);
  EXPECT_NEAR(e.series[2].true_speed, 1.0, 1e-12);
  EXPECT_NEAR(e.series[2].est_speed, std::sqrt(32.0), 1e-12);
  EXPECT_TRUE(std::isnan(e.series[3].est_speed));
  EXPECT_NEAR(acc.metrics().motp, 2.0, 1e-12);  // MOTP is the mean centre error
}

TEST(EvalLatency, HandCase) {
  // o1 moves from frame 0 but is occluded (0 points) until frame 2; matched by an uncertain
  // track in frames 2-3, by a dynamic one from frame 4: latency 0.4 - 0.2 = 0.2 s, 2 frames.
  // o2 is visible from frame 1 and never matched; o3 is static (never a GT object).
  MotOptions opt;
  opt.count_uncertain = true;
  MotAccumulator acc(opt);
  const Eigen::Vector3d z = Eigen::Vector3d::Zero(), far(50, 0, 0), st(-30, 0, 0);
  for (int f = 0; f <= 5; ++f) {
    std::vector<GtObject> gt = {obj(1, z, z, true, f < 2 ? 0 : 20), obj(3, st, z, false)};
    if (f >= 1) gt.push_back(obj(2, far, z));
    std::vector<Track> tr;
    if (f >= 2) tr.push_back(trk(7, z, z, f < 4 ? ObjectLabel::Uncertain : ObjectLabel::Dynamic));
    acc.add_frame(f, 0.1 * f, gt, tr);
  }
  const auto l = dynobs::eval::detection_latency(acc);
  EXPECT_EQ(l.num_objects, 2);
  EXPECT_EQ(l.num_detected, 1);
  EXPECT_EQ(l.num_never_detected, 1);
  ASSERT_EQ(l.objects.size(), 2u);
  EXPECT_EQ(l.objects[0].gt_id, 1);
  EXPECT_EQ(l.objects[0].first_frame, 2);
  EXPECT_EQ(l.objects[0].detected_frame, 4);
  EXPECT_EQ(l.objects[0].latency_frames, 2);
  EXPECT_NEAR(l.objects[0].latency, 0.2, 1e-12);
  EXPECT_EQ(l.objects[1].gt_id, 2);
  EXPECT_EQ(l.objects[1].detected_frame, -1);
  EXPECT_TRUE(std::isnan(l.objects[1].latency));
  EXPECT_NEAR(l.mean, 0.2, 1e-12);
}

TEST(EvalPoints, HandCase) {
  // GT labels: ground, static, actor 1 x2, actor 2 x2, actor 3; actors 1 and 3 move, 2 does not.
  // GT dynamic = points 2, 3, 6. Predicted dynamic = points 1, 2, 4 (uncertain 5 not counted).
  // TP {2}, FP {1, 4}, FN {3, 6}, TN {0, 5}.
  const std::vector<std::int32_t> gt = {-1, 0, 1, 1, 2, 2, 3};
  const std::vector<PointLabel> pred = {
      PointLabel::Ground,  PointLabel::Dynamic,   PointLabel::Dynamic, PointLabel::Static,
      PointLabel::Dynamic, PointLabel::Uncertain, PointLabel::Noise};
  dynobs::eval::PointMetricsAccumulator acc;
  acc.add_frame(gt, pred, {3, 1});
  const auto m = acc.metrics();
  EXPECT_EQ(m.tp, 1);
  EXPECT_EQ(m.fp, 2);
  EXPECT_EQ(m.fn, 2);
  EXPECT_EQ(m.tn, 2);
  EXPECT_NEAR(m.dynamic_precision, 1 / 3.0, 1e-12);
  EXPECT_NEAR(m.dynamic_recall, 1 / 3.0, 1e-12);
  EXPECT_NEAR(m.dynamic_iou, 1 / 5.0, 1e-12);
  EXPECT_NEAR(m.static_precision, 2 / 4.0, 1e-12);
  EXPECT_NEAR(m.static_recall, 2 / 4.0, 1e-12);
  EXPECT_NEAR(m.static_iou, 2 / 6.0, 1e-12);
  EXPECT_NEAR(m.accuracy, 3 / 7.0, 1e-12);
  dynobs::eval::PointMetricsAccumulator unc({true});
  unc.add_frame(gt, pred, {1, 3});
  EXPECT_EQ(unc.metrics().fp, 3);
  EXPECT_EQ(unc.metrics().tn, 1);
  EXPECT_THROW(acc.add_frame({1}, {}, {}), std::invalid_argument);
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const GtObject a = obj(5, z, z), b = obj(6, z, z, false), c = obj(2, z, z);
  EXPECT_EQ(dynobs::eval::moving_ids({a, b, c}), (std::vector<int>{2, 5}));
}

TEST(EvalJson, DeterministicOrderedRounded) {
  using dynobs::eval::Json;
  using dynobs::eval::rounded;
  Json j = Json::object();
  j["b"] = rounded(1.0 / 3.0);
  j["a"] = rounded(2.0049, 2);
  j["n"] = rounded(NAN);
  j["i"] = 42L;
  j["s"] = "q\"\\\n\x01";
  j["t"] = true;
  j["l"] = Json::array({1});
  j["z"] = rounded(-1e-9);  // rounds to zero: never "-0.0"
  j["b"] = rounded(0.5);    // replacing keeps the first position
  EXPECT_EQ(j.dump(),
            "{\"b\":0.5,\"a\":2.0,\"n\":null,\"i\":42,\"s\":\"q\\\"\\\\\\n\\u0001\","
            "\"t\":true,\"l\":[1],\"z\":0.0}");
  EXPECT_EQ(rounded(1.0 / 3.0).dump(), "0.333333");  // the decimals it is reported with
  EXPECT_EQ(rounded(0.1 + 0.2, 4).dump(), "0.3");
  EXPECT_EQ(dynobs::eval::json_text(Json::object()), "{}\n");
  EXPECT_EQ(dynobs::eval::json_text(Json::array({1})), "[\n  1\n]\n");
}

TEST(EvalJson, MetricsFileHasRequiredKeys) {
  dynobs::test::TempDir d;
  const auto report = dynobs::eval::make_report(motion_case());
  dynobs::eval::write_metrics_json(d.file("m.json"), report);
  const std::string text = dynobs::util::read_file(d.file("m.json"));
  for (const char* key : {"mota", "motp", "miss_rate", "fp_rate", "mismatch_rate", "num_gt",
                          "num_matches", "num_misses", "num_fp", "num_switches",
                          "position_error_mean", "velocity_error_mean", "latency_mean"})
    EXPECT_NE(text.find("\"" + std::string(key) + "\": "), std::string::npos) << key;
  EXPECT_NE(text.find("\"mota\": 1.0,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"position_error_mean\": 2.0,"), std::string::npos) << text;
  EXPECT_EQ(dynobs::eval::Json::parse(text).at("num_gt"), report.mot.num_gt) << text;
  dynobs::eval::write_metrics_json(d.file("m2.json"), report);
  EXPECT_EQ(text, dynobs::util::read_file(d.file("m2.json")));
  const std::string table = dynobs::eval::format_report(report);
  EXPECT_NE(table.find("MOTA"), std::string::npos);
  EXPECT_NE(table.find("100.00 %"), std::string::npos) << table;
}
