// Camera strings, image sizes and the MuJoCo camera they produce.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "dynobs/render/camera.hpp"
#include "test_scene.hpp"

namespace dynobs::render {
namespace {

std::string error_of(const std::string& camera) {
  try {
    parse_camera(camera);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RenderCamera, ParsesTheThreeModes) {
  const CameraSpec chase = parse_camera("chase");
  EXPECT_EQ(chase.mode, CameraMode::Chase);
  EXPECT_EQ(chase.body, "drone");
  const CameraSpec chase2 = parse_camera("chase:quad,6.5,-30");
  EXPECT_EQ(chase2.body, "quad");
  EXPECT_DOUBLE_EQ(chase2.distance, 6.5);
  EXPECT_DOUBLE_EQ(chase2.elevation, -30.0);
  const CameraSpec top = parse_camera("top");
  EXPECT_EQ(top.mode, CameraMode::Top);
  EXPECT_TRUE(top.body.empty());
  EXPECT_DOUBLE_EQ(top.elevation, -90.0);
  EXPECT_EQ(parse_camera("top:drone,20").body, "drone");
  EXPECT_DOUBLE_EQ(parse_camera("top:-,20").distance, 20.0);
  EXPECT_TRUE(parse_camera("top:-,20").body.empty());
  const CameraSpec fixed = parse_camera("fixed:1,2,3,10,45,-30");
  EXPECT_EQ(fixed.mode, CameraMode::Fixed);
  EXPECT_EQ(fixed.lookat, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(fixed.distance, 10.0);
  EXPECT_DOUBLE_EQ(fixed.azimuth, 45.0);
  EXPECT_DOUBLE_EQ(fixed.elevation, -30.0);
}

TEST(RenderCamera, RejectsBadStringsWithClearMessages) {
  EXPECT_NE(error_of("orbit").find("unknown mode \"orbit\""), std::string::npos)
      << error_of("orbit");
  EXPECT_NE(error_of("orbit").find("expected chase"), std::string::npos);
  EXPECT_NE(error_of("fixed:1,2,3").find("exactly 6 numbers"), std::string::npos);
  EXPECT_NE(error_of("fixed:1,2,x,4,5,6").find("z \"x\" is not a number"), std::string::npos)
      << error_of("fixed:1,2,x,4,5,6");
  EXPECT_NE(error_of("chase:drone,5").find("chase takes"), std::string::npos);
  EXPECT_NE(error_of("chase:").find("empty body name"), std::string::npos);
  EXPECT_NE(error_of("fixed:0,0,0,-1,0,0").find("distance must be > 0"), std::string::npos);
  EXPECT_NE(error_of("fixed:0,0,0,1,0,-95").find("elevation"), std::string::npos);
  EXPECT_NE(error_of("").find("unknown mode"), std::string::npos);
}

TEST(RenderCamera, ParsesSizes) {
  const ImageSize s = parse_size("1280x720");
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  EXPECT_EQ(parse_size("16x16").width, 16);
  for (const char* bad : {"1280", "1280x", "x720", "12a0x720", "-640x480", "8x8", "99999x10",
                          "640x480x3", " 640x480", "640X480"}) {
    EXPECT_THROW(parse_size(bad), std::invalid_argument) << bad;
  }
  try {
    parse_size("640by480");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"640by480\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("WIDTHxHEIGHT"), std::string::npos) << e.what();
  }
}

TEST(RenderCamera, ChaseFollowsTheBodyHeading) {
  testing::TestWorld w;
  const int drone = mj_name2id(w.m, mjOBJ_BODY, "drone");
  const int qadr = w.m->jnt_qposadr[w.m->body_jntadr[drone]];
  // Yaw the drone by 90 deg about z and move it to (1, 2, 3).
  w.d->qpos[qadr + 0] = 1.0;
  w.d->qpos[qadr + 1] = 2.0;
  w.d->qpos[qadr + 2] = 3.0;
  w.d->qpos[qadr + 3] = std::cos(M_PI / 4);
  w.d->qpos[qadr + 4] = 0.0;
  w.d->qpos[qadr + 5] = 0.0;
  w.d->qpos[qadr + 6] = std::sin(M_PI / 4);
  mj_forward(w.m, w.d);
  mjvCamera cam;
  apply_camera(parse_camera("chase:drone,4,-25"), w.m, w.d, &cam);
  EXPECT_NEAR(cam.azimuth, 90.0, 1e-9);
  EXPECT_NEAR(cam.elevation, -25.0, 1e-12);
  EXPECT_NEAR(cam.distance, 4.0, 1e-12);
  EXPECT_NEAR(cam.lookat[0], 1.0, 1e-12);
  EXPECT_NEAR(cam.lookat[1], 2.0, 1e-12);
  EXPECT_NEAR(cam.lookat[2], 3.0, 1e-12);

  apply_camera(parse_camera("top"), w.m, w.d, &cam);  // whole scene: model centre
  EXPECT_NEAR(cam.lookat[0], w.m->stat.center[0], 1e-12);
  EXPECT_NEAR(cam.elevation, -90.0, 1e-12);
  EXPECT_GT(cam.distance, 0.0);
}

TEST(RenderCamera, UnknownBodyIsAnError) {
  testing::TestWorld w;
  mjvCamera cam;
  try {
    apply_camera(parse_camera("chase:helicopter"), w.m, w.d, &cam);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"helicopter\" is not in the model"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dynobs::render
