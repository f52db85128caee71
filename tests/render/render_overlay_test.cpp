// Overlay builders: sensor->world transform, label colours, tracks as boxes + arrows + ids.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dynobs/render/overlay.hpp"

namespace dynobs::render {
namespace {

bool same(Rgb a, Rgb b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

TEST(RenderOverlay, PaperColourScheme) {
  EXPECT_TRUE(same(color_for(PointLabel::Static), Rgb{230, 40, 40}));
  EXPECT_TRUE(same(color_for(PointLabel::Dynamic), Rgb{40, 220, 40}));
  EXPECT_TRUE(same(color_for(PointLabel::Uncertain), Rgb{240, 220, 30}));
  EXPECT_TRUE(same(color_for(ObjectLabel::Dynamic), color_for(PointLabel::Dynamic)));
  EXPECT_TRUE(same(color_for(ObjectLabel::Static), color_for(PointLabel::Static)));
  EXPECT_TRUE(same(color_for_gt(kGtGround), colors::kGround));
  EXPECT_TRUE(same(color_for_gt(kGtStatic), colors::kStatic));
  EXPECT_TRUE(same(color_for_gt(3), colors::kDynamic));
  // Red is red-dominant, green green-dominant, yellow red+green: distinguishable at a glance.
  EXPECT_GT(colors::kStatic.r, 2 * colors::kStatic.g);
  EXPECT_GT(colors::kDynamic.g, 2 * colors::kDynamic.r);
  EXPECT_GT(colors::kUncertain.g, 2 * colors::kUncertain.b);
}

TEST(RenderOverlay, SensorPointsAreTransformedToTheWorld) {
  Pose sensor;  // yaw 90 deg, at (1, 2, 3): sensor +x is world +y
  sensor.q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  sensor.p = {1.0, 2.0, 3.0};
  Overlay ov;
  add_sensor_points(&ov, {{2.0f, 0.0f, 0.0f}, {0.0f, 1.0f, -1.0f}}, sensor,
                    {PointLabel::Dynamic, PointLabel::Ground});
  ASSERT_EQ(ov.points.size(), 2u);
  ASSERT_EQ(ov.point_colors.size(), 2u);
  EXPECT_TRUE(ov.points[0].isApprox(Eigen::Vector3f(1.0f, 4.0f, 3.0f), 1e-6f));
  EXPECT_TRUE(ov.points[1].isApprox(Eigen::Vector3f(0.0f, 2.0f, 2.0f), 1e-6f));
  EXPECT_TRUE(same(ov.point_colors[0], colors::kDynamic));
  EXPECT_TRUE(same(ov.point_colors[1], colors::kGround));
  add_world_points(&ov, {{5.0f, 5.0f, 5.0f}});
  EXPECT_EQ(ov.points.size(), 3u);
  EXPECT_TRUE(same(ov.point_colors[2], Rgb{255, 255, 255}));
  EXPECT_THROW(add_world_points(&ov, {{0, 0, 0}, {1, 1, 1}}, {PointLabel::Static}),
               std::invalid_argument);
}

TEST(RenderOverlay, TracksAreDrawnAsVideosShowThem) {
  Track moving;
  moving.id = 4;
  moving.label = ObjectLabel::Dynamic;
  moving.box.center = {2.0, 0.0, 0.9};
  moving.box.size = {0.5, 0.5, 1.8};
  moving.velocity = {1.5, 0.0, 0.0};
  Track unsure = moving;
  unsure.id = 5;
  unsure.label = ObjectLabel::Uncertain;
  Track still = moving;
  still.id = 6;
  still.label = ObjectLabel::Static;
  Track lost = moving;
  lost.id = 7;
  lost.lost = true;
  Overlay ov;
  add_tracks(&ov, {moving, unsure, still, lost});
  ASSERT_EQ(ov.boxes.size(), 3u);  // static tracks are not drawn
  EXPECT_TRUE(same(ov.boxes[0].color, colors::kBox));
  EXPECT_TRUE(same(ov.boxes[1].color, colors::kUncertain));
  EXPECT_TRUE(same(ov.boxes[2].color, Rgb{150, 150, 150}));  // lost: grey
  ASSERT_EQ(ov.arrows.size(), 3u);
  EXPECT_TRUE(ov.arrows[0].from.isApprox(Eigen::Vector3f(2.0f, 0.0f, 0.9f), 1e-6f));
  EXPECT_TRUE(ov.arrows[0].to.isApprox(Eigen::Vector3f(3.5f, 0.0f, 0.9f), 1e-6f));  // 1 s ahead
  EXPECT_TRUE(same(ov.arrows[0].color, colors::kVelocity));
  ASSERT_EQ(ov.labels.size(), 3u);
  EXPECT_EQ(ov.labels[0].text, "#4 1.5 m/s");
  EXPECT_EQ(ov.labels[2].text, "#7 1.5 m/s (lost)");
  EXPECT_GT(ov.labels[0].position.z(), 1.8f);  // above the box top
}

TEST(RenderOverlay, MovingGroundTruthBecomesBoxes) {
  dynobs::GtObject walker;
  walker.moving = true;
  walker.center = {1, 2, 0.9};
  walker.size = {0.5, 0.4, 1.8};
  dynobs::GtObject standing = walker;
  standing.moving = false;
  Overlay ov;
  add_ground_truth(&ov, {walker, standing});
  ASSERT_EQ(ov.gt_boxes.size(), 1u);
  EXPECT_EQ(ov.gt_boxes[0].center, walker.center);
  EXPECT_EQ(ov.gt_boxes[0].size, walker.size);
}

}  // namespace
}  // namespace dynobs::render
