#include <cmath>
#include <filesystem>
#include <set>

#include "dynobs/io/scenario.hpp"
#include "yaml_reader.hpp"

namespace fs = std::filesystem;

namespace dynobs::io {

namespace {

constexpr double kDeg = M_PI / 180.0;

/// Reads `key` of `m` through the scenario key `table_key` (its type and range), if present.
void read_key(const YamlMap& m, const std::string& key, const params::ParamTable& keys,
              const std::string& table_key) {
  if (!m.has(key)) return;
  const std::string text = m.scalar(key);
  try {
    keys.set(table_key, text);
  } catch (const params::ParamError& e) {
    m.fail(key, "expected " + e.expected + ", got '" + text + "'");
  }
}

sim::MotionSpec read_motion(const YamlMap& m) {
  sim::MotionSpec s;
  const std::string type = m.string("type", "static");
  if (m.has("start")) {
    auto v = m.numbers("start", 2);
    s.start = {v[0], v[1]};
    s.has_start = true;
  }
  s.yaw = m.number("yaw_deg", 0.0) * kDeg;
  if (type == "static") {
    s.type = sim::MotionSpec::Type::Static;
  } else if (type == "waypoints") {
    s.type = sim::MotionSpec::Type::Waypoints;
    for (const auto& r : m.rows("points", 2)) s.points.emplace_back(r[0], r[1]);
    if (s.points.size() < 2) m.fail("points", "expected at least two waypoints");
    s.speed = m.number_in("speed", 1.0, 1e-3, 50.0);
    s.mode = m.string("mode", "loop");
    if (s.mode != "once" && s.mode != "loop" && s.mode != "back_and_forth")
      m.fail("mode", "expected once, loop or back_and_forth, got '" + s.mode + "'");
    s.dwell = m.number_in("dwell", 0.0, 0.0, 1e6);
  } else if (type == "random_walk") {
    s.type = sim::MotionSpec::Type::RandomWalk;
    auto region = m.rows("region", 2);
    if (region.size() != 2) m.fail("region", "expected [[xmin, ymin], [xmax, ymax]]");
    s.region_min = {region[0][0], region[0][1]};
    s.region_max = {region[1][0], region[1][1]};
    if (!(s.region_max.array() > s.region_min.array()).all())
      m.fail("region", "expected [[xmin, ymin], [xmax, ymax]] with xmax > xmin and ymax > ymin");
    auto speed = m.numbers("speed", 2);
    if (!(speed[0] > 0 && speed[1] >= speed[0] && speed[1] <= 50))
      m.fail("speed", "expected [min, max] with 0 < min <= max <= 50 (m/s)");
    s.speed_min = speed[0];
    s.speed_max = speed[1];
    if (m.has("dwell")) {
      auto d = m.numbers("dwell", 2);
      if (!(d[0] >= 0 && d[1] >= d[0]))
        m.fail("dwell", "expected [min, max] seconds with 0 <= min <= max");
      s.dwell_min = d[0];
      s.dwell_max = d[1];
    }
    s.min_leg = m.number_in("min_leg", 1.0, 0.0, 1e6);
  } else if (type == "constant_velocity") {
    s.type = sim::MotionSpec::Type::ConstantVelocity;
    auto v = m.numbers("velocity", 2);
    s.velocity = {v[0], v[1]};
    if (s.velocity.norm() > 50) m.fail("velocity", "speed above 50 m/s is not plausible");
    if (m.has("region")) {
      auto region = m.rows("region", 2);
      if (region.size() != 2) m.fail("region", "expected [[xmin, ymin], [xmax, ymax]]");
      s.region_min = {region[0][0], region[0][1]};
      s.region_max = {region[1][0], region[1][1]};
      if (!(s.region_max.array() > s.region_min.array()).all() ||
          !(s.start.array() >= s.region_min.array()).all() ||
          !(s.start.array() <= s.region_max.array()).all())
        m.fail("region", "expected [[xmin, ymin], [xmax, ymax]] enclosing start");
      s.bounce = true;
    }
  } else {
    m.fail("type",
           "expected static, waypoints, random_walk or constant_velocity, got '" + type + "'");
  }
  if (m.has("pauses")) {
    for (const auto& r : m.rows("pauses", 2)) {
      if (!(r[0] >= 0 && r[1] > 0))
        m.fail("pauses", "expected [[start_s, duration_s], ...] with duration > 0");
      s.pauses.emplace_back(r[0], r[1]);
    }
  }
  m.finish();
  return s;
}

sim::ActorSpec read_actor(const YamlMap& m, int index) {
  sim::ActorSpec a;
  a.id = static_cast<int>(m.integer("id", index + 1));
  if (a.id < 1) m.fail("id", "expected an integer >= 1");
  a.kind = m.string("type", "pedestrian");
  if (a.kind != "pedestrian" && a.kind != "cuboid")
    m.fail("type", "expected pedestrian or cuboid, got '" + a.kind + "'");
  if (a.kind == "pedestrian") {
    a.height = m.number_in("height", 1.75, 0.5, 2.5);
    a.rgb = {0.85, 0.55, 0.35};
  } else {
    auto sz = m.numbers("size", 3);
    for (double v : sz)
      if (!(v > 0.01 && v < 50)) m.fail("size", "expected three edge lengths in (0.01, 50) m");
    a.size = {sz[0], sz[1], sz[2]};
    a.elevation = m.number_in("elevation", 0.0, 0.0, 100.0);
    a.rgb = {0.3, 0.45, 0.85};
  }
  a.face_motion = m.boolean("face_motion", a.kind == "pedestrian");
  if (m.has("rgb")) {
    auto c = m.numbers("rgb", 3);
    a.rgb = {c[0], c[1], c[2]};
  }
  a.motion = read_motion(m.map("motion"));
  m.finish();
  return a;
}

/// The drone: its scalar keys through the scenario keys, then the path and the LiDAR mount.
void read_drone(const YamlMap& m, const params::ParamTable& keys, sim::DroneSpec& d) {
  for (const char* k : {"mass", "arm", "speed", "altitude", "start_delay"})
    read_key(m, k, keys, std::string("drone.") + k);
  d.loop = m.boolean("loop", d.loop);
  for (const auto& r : m.rows("path", 0)) {
    if (r.size() == 2) {
      d.path.emplace_back(r[0], r[1], d.altitude);
    } else if (r.size() == 3) {
      d.path.emplace_back(r[0], r[1], r[2]);
    } else {
      m.fail("path", "expected waypoints [x, y] (at drone.altitude) or [x, y, z]");
    }
  }
  if (d.path.empty()) m.fail("path", "expected at least one waypoint");
  if (m.has("mount")) {
    YamlMap mount = m.map("mount");
    if (mount.has("xyz")) {
      auto v = mount.numbers("xyz", 3);
      d.mount_xyz = {v[0], v[1], v[2]};
    }
    if (mount.has("rpy_deg")) {
      auto v = mount.numbers("rpy_deg", 3);
      d.mount_rpy_deg = {v[0], v[1], v[2]};
    }
    mount.finish();
  }
  m.finish();
}

/// sensor: {preset: NAME, set: {field: value, ...}}.
void read_sensor(const YamlMap& m, Scenario& s) {
  if (m.has("preset")) {
    try {
      s.sim.lidar = sim::lidar_preset(m.string("preset"));
    } catch (const std::invalid_argument& e) {
      m.fail("preset", e.what());
    }
  }
  if (m.has("set")) {
    const YamlMap set = m.map("set");
    for (const auto& [k, v] : flatten(set)) {
      try {
        set_sensor_value(s, k, v);
      } catch (const std::exception& e) {
        set.fail(k, e.what());
      }
    }
  }
  m.finish();
}

/// The limits of one method: mota_min, miss_rate_max, ... (the other keys are the caller's).
void read_thresholds(const YamlMap& m, RegressionThresholds& r) {
  auto number = [&](const char* key, std::optional<double>& out) {
    if (m.has(key)) out = m.number(key);
  };
  auto count = [&](const char* key, std::optional<long>& out) {
    if (!m.has(key)) return;
    out = m.integer(key, 0);
    if (*out < 0) m.fail(key, "expected an integer >= 0");
  };
  number("mota_min", r.mota_min);
  number("miss_rate_max", r.miss_rate_max);
  number("fp_rate_max", r.fp_rate_max);
  number("position_error_max", r.position_error_max);
  number("velocity_error_max", r.velocity_error_max);
  count("dynamic_reports_max", r.dynamic_reports_max);
  count("min_matches", r.min_matches);
}

/// regression: {duration: S, seed: N, mota_min: X, ..., dynobs: {mota_min: Y, ...}}.
RegressionSpec read_regression(const YamlMap& m) {
  RegressionSpec r;
  if (m.has("duration")) r.duration = m.number_in("duration", 0, 0.1, 36000.0);
  if (m.has("seed")) {
    const long seed = m.integer("seed", 0);
    if (seed < 0) m.fail("seed", "expected an integer >= 0");
    r.seed = static_cast<std::uint64_t>(seed);
  }
  read_thresholds(m, r);
  if (m.has("dynobs")) {
    const YamlMap d = m.map("dynobs");
    RegressionThresholds t;
    read_thresholds(d, t);
    d.finish();
    r.dynobs = t;
  }
  m.finish();
  return r;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const YamlMap m(load_yaml_file(path), path, "");
  Scenario s;
  s.file = path;
  const params::ParamTable keys = scenario_params(s);
  s.sim.name = m.string("name", fs::path(path).stem().string());
  const std::string scene = m.string("scene");
  fs::path scene_path =
      fs::path(scene).is_absolute() ? fs::path(scene) : fs::path(path).parent_path() / scene;
  std::error_code ec;
  if (!fs::is_regular_file(scene_path, ec))
    m.fail("scene", "scene file '" + scene_path.string() + "' does not exist");
  s.sim.scene = fs::weakly_canonical(scene_path).string();
  for (const char* k : {"duration", "timestep", "seed", "moving_threshold"})
    read_key(m, k, keys, k);
  if (m.has("sensor")) read_sensor(m.map("sensor"), s);
  read_drone(m.map("drone"), keys, s.sim.drone);
  if (m.has("actors")) {
    YAML::Node actors = m.node("actors");
    if (!actors.IsSequence()) m.fail("actors", "expected a list of actors");
    std::set<int> ids;
    for (std::size_t i = 0; i < actors.size(); ++i) {
      YamlMap a(actors[i], path, "actors[" + std::to_string(i) + "]");
      s.sim.actors.push_back(read_actor(a, static_cast<int>(i)));
      if (!ids.insert(s.sim.actors.back().id).second)
        throw ConfigError(a.where(actors[i]) + "actors[" + std::to_string(i) +
                          "].id: duplicate id " + std::to_string(s.sim.actors.back().id));
    }
  }
  if (m.has("perception")) {
    const YamlMap p = m.map("perception");
    for (const auto& [k, v] : flatten(p)) {
      try {
        set_param(s.perception, k, v);
      } catch (const std::exception& e) {
        p.fail(k, e.what());
      }
      s.perception_keys.insert(k);
    }
  }
  if (m.has("scoring")) {
    const YamlMap sc = m.map("scoring");
    read_key(sc, "max_dist", keys, "scoring.max_dist");
    read_key(sc, "min_visible_points", keys, "scoring.min_visible_points");
    sc.finish();
  }
  if (m.has("regression")) s.regression = read_regression(m.map("regression"));
  m.finish();
  validate(s);
  return s;
}

}  // namespace dynobs::io
