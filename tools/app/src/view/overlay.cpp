#include "dynobs/app/overlay.hpp"

#include <cstdio>

#include "dynobs/render/color.hpp"

namespace dynobs::app {

render::Overlay make_overlay(const StepEvent& e, const OverlayOptions& options) {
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
    render::add_tracks(&o, r.tracks);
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
  if (options.ground_truth && e.frame) render::add_ground_truth(&o, e.frame->gt);
  o.sensor = e.sim.world().sensor_pose();
  return o;
}

}  // namespace dynobs::app
