#include "dynobs/sim/lidar_config.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "dynobs/util/text.hpp"

namespace dynobs::sim {

namespace {

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// How sensor parameters word a refusal: "lidar parameter 'KEY' = 'VALUE': expected WHAT".
params::Wording wording() {
  params::Wording w;
  w.bad_value = [](const std::string& key, const std::string& value, const std::string& what) {
    return "lidar parameter '" + key + "' = '" + value + "': expected " + what;
  };
  w.unknown_key = [](const std::string& key, const std::vector<std::string>& keys) {
    return "unknown lidar parameter '" + key + "': expected one of: " + list(keys);
  };
  w.not_a_number = "a number";
  w.not_an_integer = "an integer";
  return w;
}

/// A range field whose limit depends on the other range field: min_range < max_range.
params::Param range_limit(const char* key, double& field, const double& other, bool is_min) {
  params::Param p;
  p.key = key;
  p.expected = is_min ? "a range >= 0 m" : "a range in (0, 10000] m";
  p.numeric = true;
  p.range = is_min ? params::Range{0.0} : params::Range{0.0, 1e4, true};
  p.parse = [&field, &other, is_min, range = p.range, want = p.expected](std::string_view s) {
    const auto v = text::to_double(s);
    if (!v) return std::string("a number");
    if (!range.contains(*v)) return want;
    if (is_min ? !(*v < other) : !(*v > other))
      return std::string(is_min ? "a range below max_range (" : "a range above min_range (") +
             std::to_string(other) + " m)";
    field = *v;
    return std::string();
  };
  p.show = [&field] { return params::shortest(field); };
  p.number = [&field] { return field; };
  return p;
}

}  // namespace

LidarConfig lidar_preset(const std::string& name) {
  LidarConfig c;  // defaults are the avia preset
  c.preset = name;
  if (name == "avia") return c;
  if (name == "paper") {
    c.points_per_frame = 12000;  // Table 1: 300 horizontal x 40 vertical samples per frame
    return c;
  }
  throw std::invalid_argument("unknown lidar preset '" + name +
                              "': expected one of: " + list(lidar_preset_names()));
}

std::vector<std::string> lidar_preset_names() {
  return {"avia", "paper"};
}

params::ParamTable lidar_params(LidarConfig& c) {
  using params::Range;
  params::ParamTable t(wording());
  t.integer("points_per_frame", c.points_per_frame, Range{1, 10000000},
            "an integer in [1, 10000000]");
  t.real("frame_period", c.frame_period, Range{0.0, 10.0, true}, "a period in (0, 10] s");
  t.add(range_limit("min_range", c.min_range, c.max_range, true));
  t.add(range_limit("max_range", c.max_range, c.min_range, false));
  t.real("range_resolution", c.range_resolution, Range{0.0, 1.0}, "a step in [0, 1] m (0: none)");
  t.real("range_noise_sigma", c.range_noise_sigma, Range{0.0, 10.0}, "a sigma in [0, 10] m");
  t.real("angle_noise_sigma_deg", c.angle_noise_sigma_deg, Range{0.0, 10.0},
         "a sigma in [0, 10] deg");
  t.real("fov_h_deg", c.fov_h_deg, Range{0.0, 179.0, true}, "an angle in (0, 179] deg");
  t.real("fov_v_deg", c.fov_v_deg, Range{0.0, 179.0, true}, "an angle in (0, 179] deg");
  t.integer("lines", c.lines, Range{1, 255}, "an integer in [1, 255]");
  t.real("line_spacing_deg", c.line_spacing_deg, Range{0.0, 10.0}, "an angle in [0, 10] deg");
  t.real("line_time_offset", c.line_time_offset, Range{-100.0, 100.0}, "a time in [-100, 100] s");
  t.real("omega1_rpm", c.omega1_rpm, Range{-1e6, 1e6}, "a speed in [-1e6, 1e6] rpm");
  t.real("omega2_rpm", c.omega2_rpm, Range{-1e6, 1e6}, "a speed in [-1e6, 1e6] rpm");
  t.integer("threads", c.threads, Range{0, 256},
            "an integer in [0, 256] (0: every hardware thread)");
  return t;
}

int LidarConfig::resolved_threads() const {
  if (threads > 0) return threads;
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
}

std::vector<std::string> lidar_param_keys() {
  LidarConfig c;
  return lidar_params(c).keys();
}

void set_lidar_param(LidarConfig& config, const std::string& key, const std::string& value) {
  LidarConfig c = config;  // a failed override leaves `config` unchanged
  lidar_params(c).set(key, value);
  validate(c);
  config = c;
}

void validate(const LidarConfig& c) {
  auto bad = [](const std::string& field, const std::string& what) {
    throw std::invalid_argument("lidar config: " + field + ": expected " + what);
  };
  if (c.points_per_frame < 1) bad("points_per_frame", "at least 1 point");
  if (!(c.frame_period > 0.0)) bad("frame_period", "a positive period");
  if (!(c.min_range >= 0.0)) bad("min_range", "a range >= 0");
  if (!(c.max_range > c.min_range)) bad("max_range", "a range above min_range");
  if (!(c.range_resolution >= 0.0)) bad("range_resolution", "a step >= 0");
  if (!(c.range_noise_sigma >= 0.0)) bad("range_noise_sigma", "a sigma >= 0");
  if (!(c.angle_noise_sigma_deg >= 0.0)) bad("angle_noise_sigma_deg", "a sigma >= 0");
  if (!(c.fov_h_deg > 0.0 && c.fov_h_deg < 180.0)) bad("fov_h_deg", "an angle in (0, 180)");
  if (!(c.fov_v_deg > 0.0 && c.fov_v_deg < 180.0)) bad("fov_v_deg", "an angle in (0, 180)");
  if (c.lines < 1 || c.lines > 255) bad("lines", "1 to 255 lines");
  if (!(c.line_spacing_deg >= 0.0) || (c.lines - 1) * c.line_spacing_deg >= c.fov_v_deg)
    bad("line_spacing_deg", "a spacing whose line stack fits in fov_v_deg");
  if (c.threads < 0) bad("threads", "0 (every hardware thread) or a thread count");
}

}  // namespace dynobs::sim
