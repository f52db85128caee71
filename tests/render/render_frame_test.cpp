// Rendered frames of a known scene: overlay colours land where an independent pinhole model of
// MuJoCo's free camera says they must, occlusion, boxes, inset, HUD and image orientation.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dynobs/render/scene_renderer.hpp"
#include "test_scene.hpp"

namespace dynobs::render {
namespace {

constexpr int kW = 480;
constexpr int kH = 360;
constexpr double kDeg = M_PI / 180.0;
const char* kCamera = "fixed:3,0,0.8,6,0,-15";  // from (-2.8, 0, 2.35) looking along +x

// Independent reference: MuJoCo free camera (lookat, distance, azimuth, elevation) with the
// model's vertical field of view, as a pinhole with square pixels. Pixel (column, row from top).
Eigen::Vector2d reference_pixel(const mjModel* m, const CameraSpec& c, const Eigen::Vector3d& x) {
  const double a = c.azimuth * kDeg, e = c.elevation * kDeg;
  const Eigen::Vector3d f(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  const Eigen::Vector3d up(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e));
  const Eigen::Vector3d right = f.cross(up);
  const Eigen::Vector3d v = x - (c.lookat - c.distance * f);
  const double focal = 0.5 * kH / std::tan(0.5 * m->vis.global.fovy * kDeg);
  return {0.5 * kW + focal * v.dot(right) / v.dot(f), 0.5 * kH - focal * v.dot(up) / v.dot(f)};
}

struct Pixel {
  int r, g, b;
};

Pixel at(const std::vector<std::uint8_t>& rgb, const Eigen::Vector2d& px) {
  const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
  const size_t i = (static_cast<size_t>(y) * kW + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

bool is(const Pixel& p, Rgb c, int tol = 3) {
  return std::abs(p.r - c.r) <= tol && std::abs(p.g - c.g) <= tol && std::abs(p.b - c.b) <= tol;
}

// True if any pixel within `radius` of px has colour c.
bool any_near(const std::vector<std::uint8_t>& rgb, const Eigen::Vector2d& px, Rgb c,
              int radius = 1) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (is(at(rgb, px + Eigen::Vector2d(dx, dy)), c)) return true;
    }
  }
  return false;
}

// Dense points on the half of the person capsule's cylinder that faces the camera (-x side).
void add_person_points(Overlay* ov, Rgb color) {
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j < 200; ++j) {
      const double th = (-85.0 + 170.0 * j / 199.0) * kDeg;
      const double z = 0.35 + 1.1 * i / 119.0;
      ov->add_point(Eigen::Vector3f(3.0 - 0.25 * std::cos(th), 1.0 + 0.25 * std::sin(th), z),
                    color);
    }
  }
}

// A grid on the crate's face toward the camera (x = 2.5).
void add_crate_points(Overlay* ov, Rgb color, double x = 2.5, double half = 0.45) {
  for (int i = 0; i <= 45; ++i) {
    for (int j = 0; j <= 45; ++j) {
      ov->add_point(
          Eigen::Vector3f(x, -1.0 - half + 2 * half * j / 45.0, 0.5 - half + 2 * half * i / 45.0),
          color);
    }
  }
}

class RenderFrame : public ::testing::Test {
 protected:
  testing::TestWorld world;
  SceneRenderer renderer{world.m, kW, kH};
  CameraSpec camera = parse_camera(kCamera);
  std::vector<std::uint8_t> baseline, frame;

  void SetUp() override { renderer.render(world.d, camera, Overlay{}, baseline); }
};

TEST_F(RenderFrame, ImageIsTopDownRgbOfTheRequestedSize) {
  ASSERT_EQ(baseline.size(), static_cast<size_t>(kW) * kH * 3);
  // Sky (top row, centre) is MuJoCo's black clear colour; the floor fills the bottom row.
  const Pixel sky = at(baseline, {kW / 2.0, 1.0});
  const Pixel floor = at(baseline, {kW / 2.0, kH - 2.0});
  EXPECT_LT(sky.r + sky.g + sky.b, 30);
  EXPECT_GT(floor.r + floor.g + floor.b, 60);
  EXPECT_NE(std::string(renderer.gl_renderer()), "unknown");
}

TEST_F(RenderFrame, ProjectionMatchesAnIndependentPinholeModel) {
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(3, 1, 0.9), Eigen::Vector3d(2.5, -1, 0.5),
                                   Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(6, -3, 0)}) {
    Eigen::Vector2d px;
    ASSERT_TRUE(renderer.project(x, &px));
    const Eigen::Vector2d ref = reference_pixel(world.m, camera, x);
    EXPECT_NEAR(px.x(), ref.x(), 0.05) << x.transpose();
    EXPECT_NEAR(px.y(), ref.y(), 0.05) << x.transpose();
  }
  Eigen::Vector2d px;
  EXPECT_FALSE(renderer.project({-10, 0, 1}, &px));  // behind the camera
}

TEST_F(RenderFrame, DynamicPointsAreGreenOverTheActorAndStaticRedOverTheBox) {
  Overlay ov;
  add_person_points(&ov, colors::kDynamic);
  add_crate_points(&ov, colors::kStatic);
  renderer.render(world.d, camera, ov, frame);
  int green = 0, red = 0, checks = 0;
  for (double z : {0.5, 0.8, 1.1, 1.35}) {
    for (double th : {-40.0, 0.0, 40.0}) {
      const Eigen::Vector3d p(3.0 - 0.25 * std::cos(th * kDeg), 1.0 + 0.25 * std::sin(th * kDeg),
                              z);
      const Eigen::Vector2d px = reference_pixel(world.m, camera, p);
      ++checks;
      green += is(at(frame, px), colors::kDynamic);
      EXPECT_FALSE(is(at(baseline, px), colors::kDynamic)) << "actor itself is green?";
      const Eigen::Vector3d q(2.5, -1.0 + 0.6 * std::sin(th * kDeg), z * 0.7);
      const Eigen::Vector2d qx = reference_pixel(world.m, camera, q);
      red += is(at(frame, qx), colors::kStatic);
      EXPECT_FALSE(is(at(baseline, qx), colors::kStatic));
    }
  }
  EXPECT_EQ(green, checks);
  EXPECT_EQ(red, checks);
  // Between the two objects (floor, far from every point) nothing is red or green.
  const Eigen::Vector2d gap = reference_pixel(world.m, camera, {2.0, 0.0, 0.0});
  EXPECT_FALSE(is(at(frame, gap), colors::kDynamic));
  EXPECT_FALSE(is(at(frame, gap), colors::kStatic));
}

TEST_F(RenderFrame, PointsBehindGeometryAreHiddenUnlessDepthTestIsOff) {
  Overlay ov;
  add_crate_points(&ov, colors::kDynamic, /*x=*/3.6, /*half=*/0.2);  // behind the crate
  renderer.render(world.d, camera, ov, frame);
  const Eigen::Vector2d px = reference_pixel(world.m, camera, {3.6, -1.0, 0.5});
  EXPECT_FALSE(any_near(frame, px, colors::kDynamic, 2));
  renderer.config().depth_test = false;
  renderer.render(world.d, camera, ov, frame);
  EXPECT_TRUE(is(at(frame, px), colors::kDynamic));
}

TEST_F(RenderFrame, LayersCanBeSwitchedOff) {
  Overlay ov;
  add_person_points(&ov, colors::kDynamic);
  renderer.config().layers.points = false;
  renderer.render(world.d, camera, ov, frame);
  EXPECT_EQ(frame, baseline);
}

TEST_F(RenderFrame, BoxesAreWireframesAlongTheirEdges) {
  Overlay ov;
  Obb box;  // around the person, rotated 30 deg about z
  box.center = {3.0, 1.0, 0.9};
  box.size = {0.6, 0.6, 1.2};
  box.axes = Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ov.boxes.push_back({box, colors::kBox});
  Obb gt;
  gt.center = {3.0, -1.0, 0.5};
  gt.size = {1.1, 1.1, 1.1};
  ov.gt_boxes.push_back(gt);
  renderer.render(world.d, camera, ov, frame);
  // Middle of a vertical edge of the rotated box: corner (-,-) in box axes.
  const Eigen::Vector3d edge_mid = box.center + box.axes * Eigen::Vector3d(-0.3, -0.3, 0.0);
  EXPECT_TRUE(any_near(frame, reference_pixel(world.m, camera, edge_mid), colors::kBox));
  // Box interior (face centre) stays as MuJoCo drew it: wireframe, not filled.
  const Eigen::Vector2d centre = reference_pixel(world.m, camera, {2.75, 1.0, 0.9});
  EXPECT_FALSE(is(at(frame, centre), colors::kBox));
  // Ground-truth box top front edge, in the ground-truth colour.
  const Eigen::Vector3d gt_edge(2.45, -1.0, 1.05);
  EXPECT_TRUE(any_near(frame, reference_pixel(world.m, camera, gt_edge), colors::kGroundTruth));
  // Without the boxes layer the perception box is gone, the ground truth stays.
  renderer.config().layers.boxes = false;
  renderer.render(world.d, camera, ov, frame);
  EXPECT_FALSE(any_near(frame, reference_pixel(world.m, camera, edge_mid), colors::kBox));
  EXPECT_TRUE(any_near(frame, reference_pixel(world.m, camera, gt_edge), colors::kGroundTruth));
}

TEST_F(RenderFrame, InsetShowsThePointsFromTheSensorPose) {
  Overlay ov;
  add_person_points(&ov, colors::kDynamic);
  Pose sensor;  // at (0,0,1), identity: looking along world +x, z up
  sensor.p = {0.0, 0.0, 1.0};
  ov.sensor = sensor;
  renderer.render(world.d, camera, ov, frame);
  const Eigen::Vector4i r = renderer.inset_rect();
  ASSERT_GT(r[2], 16);
  ASSERT_GT(r[3], 16);
  EXPECT_EQ(r[0] + r[2] + std::max(4, kH / 60), kW);  // lower right corner
  EXPECT_EQ(r[1] + r[3] + std::max(4, kH / 60), kH);
  // Pinhole with the AVIA FOV: right = -y, up = +z.
  const Eigen::Vector3d p(2.75, 1.0, 0.9);
  const double tx = std::tan(0.5 * 70.4 * kDeg), tz = std::tan(0.5 * 77.2 * kDeg);
  const Eigen::Vector2d in(r[0] + 0.5 * r[2] * (1.0 + (-p.y() / p.x()) / tx),
                           r[1] + 0.5 * r[3] * (1.0 - ((p.z() - 1.0) / p.x()) / tz));
  EXPECT_TRUE(any_near(frame, in, colors::kDynamic)) << in.transpose();
  // Elsewhere the inset is its dark background, even where the main view shows the floor.
  const Pixel bg = at(frame, {r[0] + 0.5 * r[2], r[1] + 0.9 * r[3]});
  EXPECT_LT(bg.r + bg.g + bg.b, 3 * 40);
  EXPECT_GT(at(baseline, {r[0] + 0.5 * r[2], r[1] + 0.9 * r[3]}).r, 40);
}

int bright_pixels(const std::vector<std::uint8_t>& rgb, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const Pixel p = at(rgb, {x + 0.5, y + 0.5});
      n += p.r > 200 && p.g > 200 && p.b > 200;
    }
  }
  return n;
}

TEST_F(RenderFrame, HudAndLabelsDrawText) {
  Overlay ov;
  ov.hud = {"frame 12  t = 1.20 s", "tracks 3"};
  ov.labels.push_back({Eigen::Vector3f(3.0f, 1.0f, 1.9f), "id 7", {255, 255, 255}});
  renderer.render(world.d, camera, ov, frame);
  EXPECT_GT(bright_pixels(frame, 0, 0, kW / 2, 50), 50);
  EXPECT_EQ(bright_pixels(baseline, 0, 0, kW / 2, 50), 0);
  const Eigen::Vector2d lp = reference_pixel(world.m, camera, {3.0, 1.0, 1.9});
  const int lx = static_cast<int>(lp.x()), ly = static_cast<int>(lp.y());
  EXPECT_GT(bright_pixels(frame, lx, ly - 20, lx + 40, ly + 2), 10);
  EXPECT_EQ(bright_pixels(baseline, lx, ly - 20, lx + 40, ly + 2), 0);
}

TEST_F(RenderFrame, RenderingIsDeterministic) {
  Overlay ov;
  add_person_points(&ov, colors::kDynamic);
  ov.arrows.push_back({Eigen::Vector3f(3, 1, 1.6), Eigen::Vector3f(3, 2, 1.6), colors::kVelocity});
  std::vector<std::uint8_t> again;
  renderer.render(world.d, camera, ov, frame);
  renderer.render(world.d, camera, ov, again);
  EXPECT_EQ(frame, again);
  EXPECT_NE(frame, baseline);
}

TEST(RenderFrameStandalone, OffscreenBinaryDoesNotLinkGlvnd) {
  // A known pitfall: GLVND's libGL before OSMesa breaks glGetString. This binary links only
  // dynobs_render, so its GL must come from libOSMesa alone.
  char exe[4096] = {0};
  ASSERT_GT(readlink("/proc/self/exe", exe, sizeof exe - 1), 0);
  FILE* p = popen(("ldd '" + std::string(exe) + "' 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p) != nullptr) out += buf;
  pclose(p);
  EXPECT_NE(out.find("libOSMesa"), std::string::npos) << out;
  for (const char* lib : {"libGL.so", "libGLX", "libOpenGL", "libEGL", "libglfw"}) {
    EXPECT_EQ(out.find(lib), std::string::npos) << lib << " linked:\n" << out;
  }
}

}  // namespace
}  // namespace dynobs::render
