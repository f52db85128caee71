#include "dynobs/sim/lidar_config.hpp"

#include <cmath>
#include <functional>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>

namespace dynobs::sim {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& what) {
  throw std::invalid_argument("lidar parameter '" + key + "' = '" + value + "': expected " + what);
}

double parse_double(const std::string& key, const std::string& value) {
  std::istringstream is(value);
  is.imbue(std::locale::classic());
  double v = 0.0;
  is >> v;
  if (value.empty() || is.fail() || !is.eof() || !std::isfinite(v)) fail(key, value, "a number");
  return v;
}

long parse_int(const std::string& key, const std::string& value) {
  std::istringstream is(value);
  is.imbue(std::locale::classic());
  long v = 0;
  is >> v;
  if (value.empty() || is.fail() || !is.eof()) fail(key, value, "an integer");
  return v;
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

using Setter = std::function<void(LidarConfig&, const std::string&, const std::string&)>;

/// A setter for a double field that must satisfy lo < v (or lo <= v) and v <= hi.
Setter real(double LidarConfig::*field, double lo, bool lo_open, double hi, const char* what) {
  return [=](LidarConfig& c, const std::string& key, const std::string& value) {
    const double v = parse_double(key, value);
    if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi)) fail(key, value, what);
    c.*field = v;
  };
}

Setter integer(int LidarConfig::*field, long lo, long hi, const char* what) {
  return [=](LidarConfig& c, const std::string& key, const std::string& value) {
    const long v = parse_int(key, value);
    if (v < lo || v > hi) fail(key, value, what);
    c.*field = static_cast<int>(v);
  };
}

const std::vector<std::pair<std::string, Setter>>& setters() {
  static const std::vector<std::pair<std::string, Setter>> s = {
      {"points_per_frame",
       integer(&LidarConfig::points_per_frame, 1, 10000000, "an integer in [1, 10000000]")},
      {"frame_period", real(&LidarConfig::frame_period, 0.0, true, 10.0, "a period in (0, 10] s")},
      {"min_range",
       [](LidarConfig& c, const std::string& k, const std::string& v) {
         const double x = parse_double(k, v);
         if (!(x >= 0.0)) fail(k, v, "a range >= 0 m");
         if (!(x < c.max_range))
           fail(k, v, "a range below max_range (" + std::to_string(c.max_range) + " m)");
         c.min_range = x;
       }},
      {"max_range",
       [](LidarConfig& c, const std::string& k, const std::string& v) {
         const double x = parse_double(k, v);
         if (!(x > 0.0) || !(x <= 1e4)) fail(k, v, "a range in (0, 10000] m");
         if (!(x > c.min_range))
           fail(k, v, "a range above min_range (" + std::to_string(c.min_range) + " m)");
         c.max_range = x;
       }},
      {"range_resolution",
       real(&LidarConfig::range_resolution, 0.0, false, 1.0, "a step in [0, 1] m (0: none)")},
      {"range_noise_sigma",
       real(&LidarConfig::range_noise_sigma, 0.0, false, 10.0, "a sigma in [0, 10] m")},
      {"angle_noise_sigma_deg",
       real(&LidarConfig::angle_noise_sigma_deg, 0.0, false, 10.0, "a sigma in [0, 10] deg")},
      {"fov_h_deg", real(&LidarConfig::fov_h_deg, 0.0, true, 179.0, "an angle in (0, 179] deg")},
      {"fov_v_deg", real(&LidarConfig::fov_v_deg, 0.0, true, 179.0, "an angle in (0, 179] deg")},
      {"lines", integer(&LidarConfig::lines, 1, 255, "an integer in [1, 255]")},
      {"line_spacing_deg",
       real(&LidarConfig::line_spacing_deg, 0.0, false, 10.0, "an angle in [0, 10] deg")},
      {"line_time_offset",
       real(&LidarConfig::line_time_offset, -100.0, false, 100.0, "a time in [-100, 100] s")},
      {"omega1_rpm",
       real(&LidarConfig::omega1_rpm, -1e6, false, 1e6, "a speed in [-1e6, 1e6] rpm")},
      {"omega2_rpm",
       real(&LidarConfig::omega2_rpm, -1e6, false, 1e6, "a speed in [-1e6, 1e6] rpm")},
      {"pattern_csv",
       [](LidarConfig& c, const std::string&, const std::string& v) { c.pattern_csv = v; }},
      {"threads", integer(&LidarConfig::threads, 1, 256, "an integer in [1, 256]")},
  };
  return s;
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

std::vector<std::string> lidar_param_keys() {
  std::vector<std::string> keys;
  for (const auto& [k, s] : setters()) keys.push_back(k);
  return keys;
}

void set_lidar_param(LidarConfig& config, const std::string& key, const std::string& value) {
  for (const auto& [k, setter] : setters()) {
    if (k == key) {
      LidarConfig c = config;  // a failed override leaves `config` unchanged
      setter(c, key, value);
      validate(c);
      config = c;
      return;
    }
  }
  throw std::invalid_argument("unknown lidar parameter '" + key +
                              "': expected one of: " + list(lidar_param_keys()));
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
  if (c.threads < 1) bad("threads", "at least 1 thread");
}

}  // namespace dynobs::sim
