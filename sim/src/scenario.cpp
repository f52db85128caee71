#include "dynobs/sim/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "dynobs/perception/config.hpp"
#include "dynobs/sim/lidar_config.hpp"
#include "dynobs/sim/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace dynobs::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

MotionSpec read_motion(const YamlMap& m) {
  MotionSpec s;
  const std::string type = m.string("type", "static");
  if (m.has("start")) {
    auto v = m.numbers("start", 2);
    s.start = {v[0], v[1]};
    s.has_start = true;
  }
  s.yaw = m.number("yaw_deg", 0.0) * kDeg;
  if (type == "static") {
    s.type = MotionSpec::Type::Static;
  } else if (type == "waypoints") {
    s.type = MotionSpec::Type::Waypoints;
    for (const auto& r : m.rows("points", 2)) s.points.emplace_back(r[0], r[1]);
    if (s.points.size() < 2) m.fail("points", "expected at least two waypoints");
    s.speed = m.number_in("speed", 1.0, 1e-3, 50.0);
    s.mode = m.string("mode", "loop");
    if (s.mode != "once" && s.mode != "loop" && s.mode != "back_and_forth")
      m.fail("mode", "expected once, loop or back_and_forth, got '" + s.mode + "'");
    s.dwell = m.number_in("dwell", 0.0, 0.0, 1e6);
  } else if (type == "random_walk") {
    s.type = MotionSpec::Type::RandomWalk;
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
    s.type = MotionSpec::Type::ConstantVelocity;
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

ActorSpec read_actor(const YamlMap& m, int index) {
  ActorSpec a;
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

DroneSpec read_drone(const YamlMap& m) {
  DroneSpec d;
  d.mass = m.number_in("mass", d.mass, 0.2, 20.0);
  d.arm = m.number_in("arm", d.arm, 0.05, 1.0);
  d.speed = m.number_in("speed", d.speed, 0.0, 20.0);
  d.altitude = m.number_in("altitude", d.altitude, 0.2, 100.0);
  d.loop = m.boolean("loop", d.loop);
  d.start_delay = m.number_in("start_delay", d.start_delay, 0.0, 1e6);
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
  return d;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const YamlMap m(root, path, "");
  Scenario s;
  s.file = path;
  s.name = m.string("name", fs::path(path).stem().string());
  const std::string scene = m.string("scene");
  fs::path scene_path =
      fs::path(scene).is_absolute() ? fs::path(scene) : fs::path(path).parent_path() / scene;
  std::error_code ec;
  if (!fs::is_regular_file(scene_path, ec))
    m.fail("scene", "scene file '" + scene_path.string() + "' does not exist");
  s.scene = fs::weakly_canonical(scene_path).string();
  s.duration = m.number_in("duration", s.duration, 0.1, 36000.0);
  s.timestep = m.number_in("timestep", s.timestep, 1e-4, 0.05);
  s.seed = static_cast<std::uint64_t>(m.integer("seed", 1));
  s.moving_threshold = m.number_in("moving_threshold", s.moving_threshold, 0.0, 10.0);

  if (m.has("sensor")) {
    YamlMap sensor = m.map("sensor");
    s.sensor_preset = sensor.string("preset", s.sensor_preset);
    LidarConfig lidar;
    try {
      lidar = lidar_preset(s.sensor_preset);
    } catch (const std::exception& e) {
      sensor.fail("preset", e.what());
    }
    if (sensor.has("set")) {
      YamlMap set = sensor.map("set");
      s.sensor_overrides = flatten(set);
      for (const auto& [k, v] : s.sensor_overrides) {
        try {
          set_lidar_param(lidar, k, v);
        } catch (const std::exception& e) {
          set.fail(k, e.what());
        }
      }
    }
    sensor.finish();
    const double ratio = lidar.frame_period / s.timestep;
    if (std::fabs(ratio - std::round(ratio)) > 1e-6)
      m.fail("timestep", "the LiDAR frame period must be a whole number of physics steps");
  }
  s.drone = read_drone(m.map("drone"));
  if (m.has("actors")) {
    YAML::Node actors = m.node("actors");
    if (!actors.IsSequence()) m.fail("actors", "expected a list of actors");
    std::set<int> ids;
    for (std::size_t i = 0; i < actors.size(); ++i) {
      YamlMap a(actors[i], path, "actors[" + std::to_string(i) + "]");
      s.actors.push_back(read_actor(a, static_cast<int>(i)));
      if (!ids.insert(s.actors.back().id).second)
        throw ConfigError(a.where(actors[i]) + "actors[" + std::to_string(i) +
                          "].id: duplicate id " + std::to_string(s.actors.back().id));
    }
  }
  if (m.has("perception")) {
    YamlMap p = m.map("perception");
    s.perception = flatten(p);
    PipelineConfig cfg;
    for (const auto& [k, v] : s.perception) {
      try {
        set_param(cfg, k, v);
      } catch (const std::exception& e) {
        p.fail(k, e.what());
      }
    }
  }
  if (m.has("scoring")) {
    YamlMap sc = m.map("scoring");
    s.scoring.max_dist = sc.number_in("max_dist", s.scoring.max_dist, 1e-3, 100.0);
    s.scoring.min_visible_points =
        static_cast<int>(sc.integer("min_visible_points", s.scoring.min_visible_points));
    sc.finish();
  }
  if (m.has("regression")) {
    YamlMap r = m.map("regression");
    for (const auto& k : r.keys()) s.regression[k] = r.number(k);
  }
  m.finish();
  return s;
}

void set_scenario_value(Scenario& s, const std::string& key, const std::string& value) {
  auto num = [&](double lo, double hi) {
    std::istringstream is(value);
    is.imbue(std::locale::classic());
    double v = 0;
    is >> v;
    if (is.fail() || !is.eof() || !(v >= lo && v <= hi)) {
      std::ostringstream os;
      os << "--set " << key << "=" << value << ": expected a number in [" << lo << ", " << hi
         << "]";
      throw ConfigError(os.str());
    }
    return v;
  };
  const auto starts = [&](const char* p) { return key.rfind(p, 0) == 0; };
  if (key == "duration") {
    s.duration = num(0.1, 36000);
  } else if (key == "seed") {
    s.seed = static_cast<std::uint64_t>(num(0, 9e15));
  } else if (key == "timestep") {
    s.timestep = num(1e-4, 0.05);
  } else if (key == "moving_threshold") {
    s.moving_threshold = num(0, 10);
  } else if (key == "sensor.preset") {
    lidar_preset(value);  // validates
    s.sensor_preset = value;
  } else if (starts("sensor.")) {
    LidarConfig c = lidar_preset(s.sensor_preset);
    set_lidar_param(c, key.substr(7), value);
    s.sensor_overrides.emplace_back(key.substr(7), value);
  } else if (key == "drone.speed") {
    s.drone.speed = num(0, 20);
  } else if (key == "drone.altitude") {
    const double z = num(0.2, 100);
    for (auto& p : s.drone.path) p.z() = z;
    s.drone.altitude = z;
  } else if (starts("perception.")) {
    PipelineConfig cfg;
    set_param(cfg, key.substr(11), value);
    s.perception.emplace_back(key.substr(11), value);
  } else if (key == "scoring.max_dist") {
    s.scoring.max_dist = num(1e-3, 100);
  } else if (key == "scoring.min_visible_points") {
    s.scoring.min_visible_points = static_cast<int>(num(0, 1e9));
  } else {
    throw ConfigError(
        "--set " + key +
        ": unknown key (known: duration, seed, timestep, moving_threshold, "
        "sensor.preset, sensor.<field>, drone.speed, drone.altitude, perception.<param>, "
        "scoring.max_dist, scoring.min_visible_points)");
  }
}

}  // namespace dynobs::sim
