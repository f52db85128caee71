#include "dynobs/app/convert.hpp"

#include <mujoco/mujoco.h>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace dynobs::app {

std::vector<io::GtRow> gt_rows(const sim::SimFrame& f) {
  std::vector<io::GtRow> rows;
  for (const auto& g : f.gt) rows.push_back(io::GtRow{f.scan.index, f.end_time, g});
  return rows;
}

std::vector<io::TrackRow> track_rows(int frame, double time, const std::vector<Track>& tracks) {
  std::vector<io::TrackRow> rows;
  for (const auto& t : tracks) rows.push_back(io::TrackRow{frame, time, t});
  return rows;
}

io::Meta recording_meta(const io::Scenario& s, const sim::LidarConfig& l, const std::string& dir) {
  // A path as seen from the recording directory ("" stays "").
  auto relative = [&](const std::string& path) {
    if (path.empty()) return path;
    std::error_code ec;
    const fs::path from = fs::weakly_canonical(fs::absolute(dir), ec);
    const fs::path to = fs::weakly_canonical(fs::absolute(path), ec);
    const fs::path rel = to.lexically_relative(from);
    return rel.empty() ? path : rel.generic_string();
  };
  auto num = [](double v) {
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os.precision(12);
    os << v;
    return os.str();
  };
  io::Meta m;
  m["scenario"] = s.name();
  m["scenario_file"] = relative(s.file);
  m["scene"] = relative(s.sim.scene);
  m["seed"] = std::to_string(s.sim.seed);
  m["duration"] = num(s.sim.duration);
  m["timestep"] = num(s.sim.timestep);
  m["frame_period"] = num(l.frame_period);
  m["start_time"] = "0";
  m["moving_threshold"] = num(s.sim.moving_threshold);
  m["scoring_max_dist"] = num(s.scoring.max_dist);  // what dynobs run scores with; dynobs score
  m["scoring_min_visible_points"] = std::to_string(s.scoring.min_visible_points);  // reads them
  m["sensor_preset"] = l.preset;
  m["sensor_points_per_frame"] = std::to_string(l.points_per_frame);
  m["sensor_min_range"] = num(l.min_range);
  m["sensor_max_range"] = num(l.max_range);
  m["sensor_range_resolution"] = num(l.range_resolution);
  m["sensor_range_noise_sigma"] = num(l.range_noise_sigma);
  m["sensor_angle_noise_sigma_deg"] = num(l.angle_noise_sigma_deg);
  m["sensor_fov_h_deg"] = num(l.fov_h_deg);
  m["sensor_fov_v_deg"] = num(l.fov_v_deg);
  m["world_frame"] = "map";
  m["sensor_frame"] = "lidar";
  m["sensor_axes"] = "x forward, y left, z up";
  m["dynobs_version"] = DYNOBS_VERSION;
  m["mujoco_version"] = std::to_string(mj_version());
  m["point_labels"] = "-1 ground, 0 static world, k>=1 actor id k (gt.csv id)";
  m["gt_time"] = "end of the frame: the time the perception output refers to";
  return m;
}

}  // namespace dynobs::app
