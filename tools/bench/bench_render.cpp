// Off-screen rendering throughput: MuJoCo frame + 24k-point overlay + readback (frames/s), the
// H.264 encode cost per frame, and both together as dynobs render runs them. Target (brief): >= 30
// fps at 1280x720.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynobs/render/png.hpp"
#include "dynobs/render/scene_renderer.hpp"
#include "dynobs/render/video_writer.hpp"

namespace {

using namespace dynobs::render;

// A street-like test world: floor, 10 static boxes, 4 pedestrians (capsules), the drone.
std::string bench_scene() {
  std::string xml = R"(<mujoco model="bench_render"><asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.3 0.35" rgb2="0.25 0.25 0.3"
             width="64" height="64"/><material name="grid" texture="grid" texrepeat="16 16"/>
    </asset><worldbody><light pos="0 0 8" dir="0 0 -1" directional="true"/>
    <geom type="plane" size="30 30 0.1" material="grid"/>)";
  for (int i = 0; i < 10; ++i) {
    xml += "<geom type=\"box\" pos=\"" + std::to_string(4 + 2 * (i % 5)) + " " +
           std::to_string(i < 5 ? -3 : 3) + " 0.6\" size=\"0.5 0.5 0.6\" rgba=\"0.4 0.4 0.6 1\"/>";
  }
  for (int i = 0; i < 4; ++i) {
    xml += "<body name=\"person" + std::to_string(i) + "\" pos=\"" + std::to_string(5 + 2 * i) +
           " " + std::to_string(i % 2 ? 1 : -1) +
           " 0\"><geom type=\"capsule\" fromto=\"0 0 0.3 0 0 1.5\" size=\"0.25\" "
           "rgba=\"0.55 0.45 0.4 1\"/></body>";
  }
  xml += R"(<body name="drone" pos="0 0 1.5"><freejoint/>
    <geom type="box" size="0.15 0.15 0.04" rgba="0.2 0.2 0.2 1"/></body></worldbody></mujoco>)";
  return xml;
}

struct World {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  World() {
    const std::string xml = bench_scene();
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "bench.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "bench.xml")], xml.data(), xml.size());
    char err[1000] = "";
    m = mj_loadXML("bench.xml", vfs.get(), err, sizeof err);
    mj_deleteVFS(vfs.get());
    if (m == nullptr) throw std::runtime_error(err);
    d = mj_makeData(m);
    mj_forward(m, d);
  }
  ~World() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

// A full AVIA-like frame overlay: 24k points (12 m cone ahead of the drone, labelled), 8 boxes
// with velocity arrows and ids, 4 ground-truth boxes, HUD and the LiDAR inset.
Overlay full_overlay() {
  Overlay ov;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 24000; ++i) {
    const float az = (u(rng) - 0.5f) * 1.23f, el = (u(rng) - 0.5f) * 1.35f,
                r = 1.0f + 11.0f * u(rng);
    const Eigen::Vector3f p(r * std::cos(el) * std::cos(az), r * std::cos(el) * std::sin(az),
                            std::max(0.0f, 1.5f + r * std::sin(el)));
    const dynobs::PointLabel label = p.z() < 0.05f ? dynobs::PointLabel::Ground
                                     : i % 7 == 0  ? dynobs::PointLabel::Dynamic
                                                   : dynobs::PointLabel::Static;
    ov.add_point(p, color_for(label));
  }
  for (int i = 0; i < 8; ++i) {
    dynobs::Obb b;
    b.center = {5.0 + i, (i % 2 ? 1.0 : -1.0), 0.9};
    b.size = {0.6, 0.6, 1.2};
    ov.boxes.push_back({b, colors::kBox});
    ov.arrows.push_back({b.center.cast<float>(),
                         (b.center + Eigen::Vector3d(0, 1, 0)).cast<float>(), colors::kVelocity});
    ov.labels.push_back({(b.center + Eigen::Vector3d(0, 0, 0.8)).cast<float>(),
                         "id " + std::to_string(i),
                         {255, 255, 255}});
    if (i < 4) ov.gt_boxes.push_back(b);
  }
  ov.hud = {"frame 123  t = 12.30 s", "points 24000  tracks 8", "MOTA 0.91"};
  dynobs::Pose sensor;
  sensor.p = {0.0, 0.0, 1.5};
  ov.sensor = sensor;
  return ov;
}

void BM_RenderFrame(benchmark::State& state, bool with_overlay) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  World world;
  SceneRenderer renderer(world.m, w, h);
  const Overlay ov = with_overlay ? full_overlay() : Overlay{};
  const CameraSpec cam = parse_camera("chase:drone,6,-20");
  std::vector<std::uint8_t> rgb;
  renderer.render(world.d, cam, ov, rgb);  // warm-up (first frame compiles llvmpipe shaders)
  for (auto _ : state) {
    renderer.render(world.d, cam, ov, rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.SetItemsProcessed(state.iterations());  // items/s = frames/s
  state.counters["points"] = static_cast<double>(ov.points.size());
  if (with_overlay && std::getenv("DYNOBS_BENCH_PNG") != nullptr) {
    write_png(std::string(std::getenv("DYNOBS_BENCH_PNG")), w, h, rgb);
  }
}
BENCHMARK_CAPTURE(BM_RenderFrame, overlay24k, true)
    ->Args({1280, 720})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderFrame, world_only, false)
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Encode cost per frame on a rendered 1280x720 frame (slightly changing, as in a video).
void BM_EncodeFrame(benchmark::State& state, bool h264) {
  const int w = 1280, h = 720;
  World world;
  SceneRenderer renderer(world.m, w, h);
  const Overlay ov = full_overlay();
  std::vector<std::vector<std::uint8_t>> frames(8);
  CameraSpec cam = parse_camera("chase:drone,6,-20");
  for (size_t i = 0; i < frames.size(); ++i) {
    cam.azimuth = 2.0 * i;
    renderer.render(world.d, cam, ov, frames[i]);
  }
  const std::string path = "/tmp/dynobs_bench_render_" + std::to_string(::getpid()) + ".mp4";
  VideoConfig cfg;
  cfg.prefer_h264 = h264;
  cfg.background = false;  // the encoder alone, on this thread
  auto video = std::make_unique<VideoWriter>(path, w, h, 30, cfg);
  size_t k = 0;
  for (auto _ : state) video->write(frames[k++ % frames.size()].data());
  video->close();
  state.SetLabel(video->codec());
  state.SetItemsProcessed(state.iterations());
  std::remove(path.c_str());
}
BENCHMARK_CAPTURE(BM_EncodeFrame, h264, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_EncodeFrame, mpeg4, false)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// What dynobs render does per video frame: render 1280x720 with the 24k-point overlay, then
// encode it (H.264); in line (the encoder waits for the renderer and the other way round) or on
// the writer's own thread, rendering frame N+1 while N is encoded. Items/s = video frames/s.
void BM_RenderAndEncode(benchmark::State& state, bool background) {
  const int w = 1280, h = 720;
  World world;
  SceneRenderer renderer(world.m, w, h);
  const Overlay ov = full_overlay();
  CameraSpec cam = parse_camera("chase:drone,6,-20");
  std::vector<std::uint8_t> rgb;
  renderer.render(world.d, cam, ov, rgb);  // warm-up
  const std::string path = "/tmp/dynobs_bench_render_" + std::to_string(::getpid()) + ".mp4";
  VideoConfig cfg;
  cfg.background = background;
  auto video = std::make_unique<VideoWriter>(path, w, h, 30, cfg);
  int k = 0;
  for (auto _ : state) {
    cam.azimuth = 0.5 * (k++ % 16);
    renderer.render(world.d, cam, ov, rgb);
    video->write(rgb.data());
  }
  video->close();  // the frames still queued are part of the cost
  state.SetLabel(video->codec() + (background ? ", background" : ", in line"));
  state.SetItemsProcessed(state.iterations());
  std::remove(path.c_str());
}
BENCHMARK_CAPTURE(BM_RenderAndEncode, in_line, false)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderAndEncode, background, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
