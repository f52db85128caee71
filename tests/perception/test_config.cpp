// set_param / list_params: parsing, range checks, error messages, round trip.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/pipeline.hpp"

namespace dynobs {
namespace {

std::string error_of(PipelineConfig& c, const std::string& key, const std::string& value) {
  try {
    set_param(c, key, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptionConfig, SetsValuesOfEveryKind) {
  PipelineConfig c;
  set_param(c, "dbscan.eps", "0.45");
  set_param(c, "dbscan.min_pts", "7");
  set_param(c, "motion.l_nn", "0.8");
  set_param(c, "ground.enabled", "false");
  set_param(c, "ground.seed", "4000000000");
  set_param(c, "method", "baseline-centroid-kf");
  EXPECT_DOUBLE_EQ(c.dbscan.eps, 0.45);
  EXPECT_EQ(c.dbscan.min_pts, 7);
  EXPECT_DOUBLE_EQ(c.motion.l_nn, 0.8);
  EXPECT_FALSE(c.ground.enabled);
  EXPECT_EQ(c.ground.seed, 4000000000u);
  EXPECT_EQ(c.method, Method::BaselineCentroidKf);
  set_param(c, "method", "baseline-nn");
  EXPECT_EQ(c.method, Method::BaselineNearestPoint);
}

TEST(PerceptionConfig, ErrorsNameKeyAndExpectation) {
  PipelineConfig c;
  std::string e = error_of(c, "dbscan.epsilon", "0.3");
  EXPECT_NE(e.find("dbscan.epsilon"), std::string::npos) << e;
  EXPECT_NE(e.find("dbscan.eps"), std::string::npos) << e;  // lists the valid keys
  e = error_of(c, "dbscan.eps", "abc");
  EXPECT_NE(e.find("dbscan.eps"), std::string::npos) << e;
  EXPECT_NE(e.find("real number"), std::string::npos) << e;
  e = error_of(c, "dbscan.eps", "-1");
  EXPECT_NE(e.find("["), std::string::npos) << e;
  EXPECT_FALSE(error_of(c, "dbscan.min_pts", "2.5").empty());
  EXPECT_FALSE(error_of(c, "dbscan.eps", "0.3x").empty());
  EXPECT_FALSE(error_of(c, "dbscan.eps", "").empty());
  EXPECT_FALSE(error_of(c, "dbscan.eps", "nan").empty());
  EXPECT_FALSE(error_of(c, "ground.enabled", "yes").empty());
  e = error_of(c, "method", "magic");
  EXPECT_NE(e.find("paper|baseline-nn|baseline-centroid-kf"), std::string::npos) << e;
  EXPECT_FALSE(error_of(c, "motion.l_rel_abs", "1.5").empty());
  // Failed sets leave the value unchanged.
  EXPECT_DOUBLE_EQ(c.dbscan.eps, PipelineConfig{}.dbscan.eps);
}

TEST(PerceptionConfig, ListParamsRoundTrips) {
  PipelineConfig c;
  set_param(c, "tracker.t_d", "2.5");
  set_param(c, "method", "baseline-nn");
  const auto params = list_params(c);
  EXPECT_GT(params.size(), 40u);
  PipelineConfig d;
  for (const auto& [k, v] : params) set_param(d, k, v);
  EXPECT_EQ(list_params(d), params);
  EXPECT_DOUBLE_EQ(d.tracker.t_d, 2.5);
  bool found_method = false;
  for (const auto& [k, v] : params) {
    if (k == "method") {
      found_method = true;
      EXPECT_EQ(v, "baseline-nn");
    }
  }
  EXPECT_TRUE(found_method);
}

TEST(PerceptionConfig, PipelineRejectsInvalidConfig) {
  PipelineConfig c;
  c.dbscan.eps = -1.0;
  EXPECT_THROW(Pipeline p(c), std::invalid_argument);
  PipelineConfig r;
  r.motion.min_range = 20.0;
  EXPECT_THROW(Pipeline p(r), std::invalid_argument);
  // A stopped walker's evidence floor at evidence_off would never let it go.
  PipelineConfig f;
  f.decision.stopped_floor = f.decision.evidence_off;
  try {
    Pipeline p(f);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("decision.stopped_floor"), std::string::npos) << e.what();
  }
  f.decision.stopped_floor = f.decision.evidence_min;  // off
  EXPECT_NO_THROW(Pipeline p(f));
  // Reported again below evidence_off, it would be let go in the same frame.
  PipelineConfig o;
  o.decision.stopped_on = 0.5 * o.decision.evidence_off;
  try {
    Pipeline p(o);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("decision.stopped_on"), std::string::npos) << e.what();
  }
  o.decision.stopped_on = o.decision.evidence_off;
  EXPECT_NO_THROW(Pipeline p(o));
}

}  // namespace
}  // namespace dynobs
