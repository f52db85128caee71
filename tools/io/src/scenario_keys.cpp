#include <stdexcept>

#include "dynobs/io/scan_pattern_csv.hpp"
#include "dynobs/io/scenario.hpp"

namespace dynobs::io {

namespace {

/// A real scenario key in [lo, hi].
void real(params::ParamTable& t, const char* key, double& field, double lo, double hi) {
  const params::Range r{lo, hi};
  t.real(key, field, r, "a number in " + r.text());
}

/// drone.altitude: the height of every waypoint (those given as [x, y] and all others).
params::Param altitude(sim::DroneSpec& d) {
  params::Param p;
  p.key = "drone.altitude";
  p.range = params::Range{0.2, 100.0};
  p.expected = "a number in " + p.range.text();
  p.numeric = true;
  p.parse = [&d, range = p.range, want = p.expected](std::string_view s) {
    const auto v = text::to_double(s);
    if (!v || !range.contains(*v)) return want;
    for (auto& w : d.path) w.z() = *v;
    d.altitude = *v;
    return std::string();
  };
  p.show = [&d] { return params::shortest(d.altitude); };
  p.number = [&d] { return d.altitude; };
  return p;
}

}  // namespace

bool RegressionThresholds::empty() const {
  return !mota_min && !miss_rate_max && !fp_rate_max && !position_error_max &&
         !velocity_error_max && !dynamic_reports_max && !min_matches;
}

bool RegressionSpec::empty() const {
  return !duration && !seed && RegressionThresholds::empty() && !dynobs;
}

params::ParamTable scenario_params(Scenario& s) {
  params::ParamTable t;
  real(t, "duration", s.sim.duration, 0.1, 36000.0);
  real(t, "timestep", s.sim.timestep, 1e-4, 0.05);
  t.integer("seed", s.sim.seed, params::Range{0, 9e15}, "an integer in [0, 9e+15]");
  real(t, "moving_threshold", s.sim.moving_threshold, 0.0, 10.0);
  real(t, "drone.speed", s.sim.drone.speed, 0.0, 20.0);
  t.add(altitude(s.sim.drone));
  real(t, "drone.mass", s.sim.drone.mass, 0.2, 20.0);
  real(t, "drone.arm", s.sim.drone.arm, 0.05, 1.0);
  real(t, "drone.start_delay", s.sim.drone.start_delay, 0.0, 1e6);
  real(t, "scoring.max_dist", s.scoring.max_dist, 1e-3, 100.0);
  t.integer("scoring.min_visible_points", s.scoring.min_visible_points, params::Range{0, 1e9},
            "an integer in [0, 1e+09]");
  return t;
}

void set_sensor_value(Scenario& s, const std::string& key, const std::string& value) {
  if (key == "preset") {
    sim::LidarConfig next = sim::lidar_preset(value);
    const params::ParamTable from = sim::lidar_params(s.sim.lidar), to = sim::lidar_params(next);
    for (const auto& k : s.sensor_keys)
      if (const params::Param* p = from.find(k)) to.set(k, p->show());
    sim::validate(next);
    s.sim.lidar = next;
    return;
  }
  if (key == "pattern_csv") {
    s.pattern_csv = value;
  } else {
    sim::set_lidar_param(s.sim.lidar, key, value);
  }
  s.sensor_keys.insert(key);
}

std::vector<std::string> sensor_keys() {
  std::vector<std::string> keys = sim::lidar_param_keys();
  keys.push_back("pattern_csv");
  return keys;
}

void set_scenario_value(Scenario& s, const std::string& key, const std::string& value) {
  const std::string where = "--set " + key + "=" + value;
  Scenario next = s;  // a refused value leaves `s` unchanged
  try {
    if (text::starts_with(key, "sensor.")) {
      set_sensor_value(next, key.substr(7), value);
    } else if (text::starts_with(key, "perception.")) {
      set_param(next.perception, key.substr(11), value);
      next.perception_keys.insert(key.substr(11));
    } else {
      scenario_params(next).set(key, value);
    }
  } catch (const params::ParamError& e) {
    if (e.kind == params::ParamError::Kind::BadValue && !text::starts_with(key, "perception."))
      throw ConfigError(where + ": expected " + e.expected);
    if (e.kind == params::ParamError::Kind::UnknownKey && e.key == key)
      throw ConfigError("--set " + key + ": unknown key (known: " + e.expected +
                        ", sensor.preset, sensor.<field>, perception.<param>)");
    throw ConfigError(where + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
  try {
    validate(next);
  } catch (const ConfigError& e) {
    throw ConfigError(where + ": " + e.what());
  }
  s = std::move(next);
}

void validate(Scenario& s) {
  const std::string name = s.file.empty() ? s.sim.name : s.file;
  try {
    sim::validate(s.sim);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(name + ": " + e.what());
  }
  // Validity check 1 of §3.2 uses the sensor's field of view and range gate.
  const sim::LidarConfig& l = s.sim.lidar;
  auto follow = [&](const char* key, double& field, double sensor_value) {
    if (!s.perception_keys.count(key)) field = sensor_value;
  };
  follow("motion.fov_h_deg", s.perception.motion.fov_h_deg, l.fov_h_deg);
  follow("motion.fov_v_deg", s.perception.motion.fov_v_deg, l.fov_v_deg);
  follow("motion.min_range", s.perception.motion.min_range, l.min_range);
  follow("motion.max_range", s.perception.motion.max_range, l.max_range);
  try {
    dynobs::validate(s.perception);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(name + ": perception: " + e.what());
  }
  s.sim.pattern.reset();
  if (!s.pattern_csv.empty()) {
    try {
      s.sim.pattern = read_scan_pattern_csv(s.pattern_csv, l.lines);
    } catch (const std::exception& e) {
      throw ConfigError(name + ": sensor.pattern_csv: " + e.what());
    }
  }
}

}  // namespace dynobs::io
