#include "video_hook.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dynobs/app/progress.hpp"
#include "dynobs/render/camera.hpp"
#include "dynobs/render/color.hpp"
#include "dynobs/render/png.hpp"
#include "dynobs/render/scene_renderer.hpp"
#include "dynobs/render/video_writer.hpp"

namespace dynobs::cli {

render::Overlay make_overlay(const app::StepEvent& e, const OverlayOptions& options) {
  render::Overlay o;
  char line[256];
  std::snprintf(line, sizeof line, "%s  t = %5.2f s", e.sim.world().config().name.c_str(),
                e.sim.time());
  o.hud.push_back(line);
  if (e.result) {
    const FrameResult& r = *e.result;
    o.points.reserve(r.cloud.size());
    o.point_colors.reserve(r.cloud.size());
    for (std::size_t i = 0; i < r.cloud.size(); ++i) {
      if (!options.ground_points && r.point_label[i] == PointLabel::Ground) continue;
      o.add_point(r.cloud[i], render::color_for(r.point_label[i]));
    }
    for (const auto& t : r.tracks) {
      if (t.label == ObjectLabel::Static) continue;
      render::OverlayBox b;
      b.box = t.box;
      b.color = t.label == ObjectLabel::Dynamic ? render::colors::kBox : render::colors::kUncertain;
      if (t.lost) b.color = render::Rgb{150, 150, 150};
      o.boxes.push_back(b);
      const Eigen::Vector3f c = t.box.center.cast<float>();
      o.arrows.push_back(
          render::OverlayArrow{c, c + t.velocity.cast<float>(), render::colors::kVelocity});
      std::snprintf(line, sizeof line, "#%d %.1f m/s%s", t.id, t.velocity.norm(),
                    t.lost ? " (lost)" : "");
      o.labels.push_back(render::OverlayLabel{
          c + Eigen::Vector3f(0, 0, 0.6f * static_cast<float>(t.box.size.z()) + 0.2f), line,
          render::Rgb{255, 255, 255}});
    }
    const auto& tm = r.timings;
    std::snprintf(line, sizeof line,
                  "perception %.1f ms: acc %.1f  voxel %.1f  ground %.1f  dbscan %.1f  motion %.1f "
                  " obb %.1f  "
                  "track %.1f",
                  tm.total, tm.accumulate, tm.voxel, tm.ground, tm.cluster, tm.motion, tm.obb,
                  tm.track);
    o.hud.push_back(line);
  }
  const auto m = e.mot.metrics();
  if (m.num_gt > 0) {
    std::snprintf(line, sizeof line,
                  "running MOTA %.1f%%  (miss %.1f%%  FP %.1f%%  mismatch %.1f%%)", 100 * m.mota,
                  100 * m.miss_rate, 100 * m.fp_rate, 100 * m.mismatch_rate);
    o.hud.push_back(line);
  }
  o.hud.push_back("points: red static, green dynamic, yellow uncertain; white boxes: dynamic OBBs");
  if (options.ground_truth && e.frame) {
    for (const auto& g : e.frame->gt) {
      if (!g.moving) continue;
      Obb b;
      b.center = g.center;
      b.axes = g.q.toRotationMatrix();
      b.size = g.size;
      o.gt_boxes.push_back(b);
    }
  }
  o.sensor = e.sim.world().sensor_pose();
  return o;
}

namespace {

class Mp4Hook : public VideoHook {
 public:
  Mp4Hook(const io::Scenario& s, const std::string& path, const std::string& camera,
          const std::string& size, int fps, const OverlayOptions& options, std::string still,
          double still_at)
      : camera_(render::parse_camera(camera)),
        size_(render::parse_size(size)),
        fps_(fps),
        options_(options),
        still_(std::move(still)),
        still_at_(still_at),
        duration_(s.sim.duration) {
    if (fps < 1 || fps > 240)
      throw std::invalid_argument("--fps " + std::to_string(fps) + ": expected 1..240");
    if (!path.empty())
      video_ = std::make_unique<render::VideoWriter>(path, size_.width, size_.height, fps);
  }

  void step(const app::StepEvent& e) override {
    if (!renderer_) {
      renderer_ =
          std::make_unique<render::SceneRenderer>(e.sim.world().model(), size_.width, size_.height);
      render::apply_camera(camera_, e.sim.world().model(), e.sim.world().data(),
                           &probe_);  // validates the body
    }
    const double t = e.sim.time();
    const bool want_still = !still_.empty() && !still_done_ && t + 1e-9 >= still_at_;
    // Video frame k shows time k / fps, for k / fps < duration: a 0.5 s run at 20 fps is 10 frames.
    const double next = static_cast<double>(video_ ? video_->frames() : 0) / fps_;
    const bool want_video = video_ && t + 1e-9 >= next && next < duration_ - 1e-9;
    if (!want_still && !want_video) return;
    renderer_->render(e.sim.world().data(), camera_, make_overlay(e, options_), rgb_);
    if (want_video) video_->write(rgb_.data());
    if (want_still) {
      render::write_png(still_, size_.width, size_.height, rgb_);
      still_done_ = true;
    }
  }

  void close() override {
    if (video_) video_->close();
    if (!still_.empty() && !still_done_)
      throw std::runtime_error(still_ + ": the run ended before --still-at " +
                               std::to_string(still_at_) + " s");
  }

 private:
  render::CameraSpec camera_;
  render::ImageSize size_;
  int fps_;
  OverlayOptions options_;
  std::string still_;
  double still_at_;
  bool still_done_ = false;
  double duration_;
  std::unique_ptr<render::VideoWriter> video_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::vector<std::uint8_t> rgb_;
  mjvCamera probe_{};
};

}  // namespace

std::unique_ptr<VideoHook> make_video_hook(const io::Scenario& scenario, const std::string& path,
                                           const std::string& camera, const std::string& size,
                                           int fps, const OverlayOptions& options,
                                           const std::string& still, double still_at) {
  return std::make_unique<Mp4Hook>(scenario, path, camera, size, fps, options, still, still_at);
}

}  // namespace dynobs::cli
