// write_stage_clouds: --dump-stages keeps the raw point tests beside the object-level labels.
#include <gtest/gtest.h>

#include "dynobs/app/perceive.hpp"
#include "dynobs/io/pcd.hpp"
#include "temp_dir.hpp"

namespace {

using namespace dynobs;

TEST(AppStageDump, TheDynamicStageHoldsTheLabelsAndTheRawPointTests) {
  test::TempDir d;
  FrameResult r;
  r.index = 7;
  r.cloud = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  r.point_label = {PointLabel::Ground, PointLabel::Static, PointLabel::Dynamic,
                   PointLabel::Dynamic};
  r.cluster_id = {-1, 0, 1, 1};
  // A point of a reported object that no test judged, one that only Algorithm 2 judged static,
  // one free in a past depth image, and one that passed both tests.
  r.point_evidence = {0, kPlaneTested, kFreeTested | kFreeMoved,
                      kPlaneTested | kPlaneMoved | kFreeTested | kFreeMoved};
  app::write_stage_clouds(d.path().string(), r);
  const io::PcdCloud c = io::read_pcd_cloud(d.file("000007_dynamic.pcd"));
  ASSERT_EQ(c.points.size(), 4u);
  const io::PcdField* label = c.find("label");
  const io::PcdField* tests = c.find("tests");
  ASSERT_NE(label, nullptr);
  ASSERT_NE(tests, nullptr);
  EXPECT_EQ(label->values, (std::vector<double>{0, 1, 2, 2}));
  EXPECT_EQ(tests->values, (std::vector<double>{0, 1, 12, 15}));
}

}  // namespace
