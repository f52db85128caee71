#include "dynobs/app/video.hpp"

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "dynobs/app/overlay.hpp"
#include "dynobs/render/camera.hpp"
#include "dynobs/render/png.hpp"
#include "dynobs/render/scene_renderer.hpp"
#include "dynobs/render/video_writer.hpp"

namespace dynobs::app {

namespace {

/// The renderer and the encoder of one run.
class VideoHook {
 public:
  VideoHook(const io::Scenario& s, const VideoOptions& o)
      : camera_(render::parse_camera(o.camera)),
        size_(render::parse_size(o.size)),
        fps_(o.fps),
        options_(o.overlay),
        still_(o.still),
        still_at_(o.still_at),
        duration_(s.sim.duration) {
    if (fps_ < 1 || fps_ > 240)
      throw std::invalid_argument("--fps " + std::to_string(fps_) + ": expected 1..240");
    if (!o.path.empty())
      video_ = std::make_unique<render::VideoWriter>(o.path, size_.width, size_.height, fps_);
  }

  /// Called after every physics step; renders when a video frame (or the still) is due.
  void step(const StepEvent& e) {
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

  /// Finishes the file.
  void close() {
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

RunResult run_with_video(const io::Scenario& scenario, RunOptions run, const VideoOptions& video) {
  run.also.file("--video", video.path).file("--still", video.still);
  run_outputs(scenario, run).check();  // before the encoder opens its temporary file
  VideoHook hook(scenario, video);
  auto chained = run.on_step;
  run.on_step = [&](const StepEvent& e) {
    hook.step(e);
    if (chained) chained(e);
  };
  RunResult r = run_scenario(scenario, run);
  hook.close();
  return r;
}

}  // namespace dynobs::app
