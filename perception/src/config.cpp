#include "dynobs/perception/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dynobs {
namespace {

enum class Kind { Real, Int, Bool, Seed, MethodName };

/// One settable parameter: where it lives, its type and its admissible range [lo, hi].
struct Spec {
  const char* key;
  Kind kind;
  void* field;
  double lo;
  double hi;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Spec> specs(PipelineConfig& c) {
  return {
      {"method", Kind::MethodName, &c.method, 0, 0},
      {"accumulation.window", Kind::Real, &c.accumulation.window, 1e-3, 10.0},
      {"accumulation.pose_step", Kind::Real, &c.accumulation.pose_step, 0.0, 0.1},
      {"voxel.size", Kind::Real, &c.voxel.voxel_size, 1e-3, 10.0},
      {"ground.enabled", Kind::Bool, &c.ground.enabled, 0, 1},
      {"ground.height_band", Kind::Real, &c.ground.height_band, 1e-3, 100.0},
      {"ground.inlier_threshold", Kind::Real, &c.ground.inlier_threshold, 1e-4, 10.0},
      {"ground.max_iterations", Kind::Int, &c.ground.max_iterations, 1, 100000},
      {"ground.max_tilt_deg", Kind::Real, &c.ground.max_tilt_deg, 0.0, 90.0},
      {"ground.min_inliers", Kind::Int, &c.ground.min_inliers, 3, 1e9},
      {"ground.normal_samples", Kind::Int, &c.ground.normal_samples, 0, 10000},
      {"ground.normal_radius", Kind::Real, &c.ground.normal_radius, 1e-3, 10.0},
      {"ground.percentile", Kind::Real, &c.ground.percentile, 0.0, 1.0},
      {"ground.seed", Kind::Seed, &c.ground.seed, 0, 4294967295.0},
      {"ground.local", Kind::Bool, &c.ground.local, 0, 1},
      {"ground.local_cell", Kind::Real, &c.ground.local_cell, 0.05, 100.0},
      {"ground.local_max_slope_deg", Kind::Real, &c.ground.local_max_slope_deg, 0.0, 80.0},
      {"ground.local_max_step", Kind::Real, &c.ground.local_max_step, 0.0, 100.0},
      {"dbscan.eps", Kind::Real, &c.dbscan.eps, 1e-3, 100.0},
      {"dbscan.min_pts", Kind::Int, &c.dbscan.min_pts, 1, 1e6},
      {"dbscan.merge_z_gap", Kind::Real, &c.dbscan.merge_z_gap, -1.0, 100.0},
      {"dbscan.merge_xy_margin", Kind::Real, &c.dbscan.merge_xy_margin, 0.0, 100.0},
      {"dbscan.merge_max_xy", Kind::Real, &c.dbscan.merge_max_xy, 0.0, 1000.0},
      {"motion.delta", Kind::Real, &c.motion.delta, 1e-3, 10.0},
      {"motion.delta_min_factor", Kind::Real, &c.motion.delta_min_factor, 0.0, 1.0},
      {"motion.delta_max_factor", Kind::Real, &c.motion.delta_max_factor, 1.0, 100.0},
      {"motion.l_nn", Kind::Real, &c.motion.l_nn, 0.0, 1000.0},
      {"motion.l_dyn_abs", Kind::Int, &c.motion.l_dyn_abs, 1, 1e9},
      {"motion.l_rel_abs", Kind::Real, &c.motion.l_rel_abs, 0.0, 1.0},
      {"motion.min_dyn", Kind::Int, &c.motion.min_dyn, 1, 1e9},
      {"motion.min_valid", Kind::Int, &c.motion.min_valid, 1, 1e9},
      {"motion.k_neighbors", Kind::Int, &c.motion.k_neighbors, 3, 64},
      {"motion.search_radius", Kind::Real, &c.motion.search_radius, 1e-3, 100.0},
      {"motion.degenerate_ratio", Kind::Real, &c.motion.degenerate_ratio, 0.0, 1.0},
      {"motion.check_fov", Kind::Bool, &c.motion.check_fov, 0, 1},
      {"motion.fov_h_deg", Kind::Real, &c.motion.fov_h_deg, 1.0, 179.0},
      {"motion.fov_v_deg", Kind::Real, &c.motion.fov_v_deg, 1.0, 179.0},
      {"motion.fov_margin_deg", Kind::Real, &c.motion.fov_margin_deg, 0.0, 45.0},
      {"motion.min_range", Kind::Real, &c.motion.min_range, 0.0, 1000.0},
      {"motion.max_range", Kind::Real, &c.motion.max_range, 0.0, 10000.0},
      {"motion.check_occlusion", Kind::Bool, &c.motion.check_occlusion, 0, 1},
      {"motion.occlusion_radius", Kind::Real, &c.motion.occlusion_radius, 1e-5, 1.0},
      {"motion.occlusion_margin", Kind::Real, &c.motion.occlusion_margin, 0.0, 100.0},
      {"motion.track_box_margin", Kind::Real, &c.motion.track_box_margin, 0.0, 100.0},
      {"motion.consistency_window", Kind::Real, &c.motion.consistency_window, 0.0, 100.0},
      {"motion.consistency_gate", Kind::Real, &c.motion.consistency_gate, 0.0, 100.0},
      {"obb.min_size", Kind::Real, &c.obb.min_size, 1e-4, 10.0},
      {"obb.upright", Kind::Bool, &c.obb.upright, 0, 1},
      {"obb.to_ground_max", Kind::Real, &c.obb.to_ground_max, 0.0, 100.0},
      {"tracker.gate", Kind::Real, &c.tracker.gate, 1e-3, 100.0},
      {"tracker.t_d", Kind::Real, &c.tracker.t_d, 0.0, 1000.0},
      {"tracker.sigma_position", Kind::Real, &c.tracker.sigma_position, 1e-4, 100.0},
      {"tracker.sigma_rotation", Kind::Real, &c.tracker.sigma_rotation, 1e-4, 10.0},
      {"tracker.accel_noise", Kind::Real, &c.tracker.accel_noise, 1e-6, 1e4},
      {"tracker.angular_accel_noise", Kind::Real, &c.tracker.angular_accel_noise, 1e-6, 1e4},
      {"tracker.init_sigma_velocity", Kind::Real, &c.tracker.init_sigma_velocity, 1e-4, 1e3},
      {"tracker.init_sigma_angular", Kind::Real, &c.tracker.init_sigma_angular, 1e-4, 1e3},
      {"tracker.max_rotation_innovation", Kind::Real, &c.tracker.max_rotation_innovation, 0.0, 3.2},
      {"tracker.center_correction", Kind::Bool, &c.tracker.center_correction, 0, 1},
      {"tracker.size_tolerance", Kind::Real, &c.tracker.size_tolerance, 0.0, 100.0},
      {"tracker.size_grow_rate", Kind::Real, &c.tracker.size_grow_rate, 0.0, 1.0},
      {"tracker.size_shrink_rate", Kind::Real, &c.tracker.size_shrink_rate, 0.0, 1.0},
      {"tracker.confirm_hits", Kind::Int, &c.tracker.confirm_hits, 1, 1000},
      {"tracker.init_velocity_from_two", Kind::Bool, &c.tracker.init_velocity_from_two, 0, 1},
      {"tracker.max_vertical_speed", Kind::Real, &c.tracker.max_vertical_speed, -1.0, 100.0},
      {"tracker.report_lead", Kind::Real, &c.tracker.report_lead, 0.0, 1.0},
      {"tracker.report_lost", Kind::Real, &c.tracker.report_lost, 0.0, 1000.0},
      {"tracker.hold_time", Kind::Real, &c.tracker.hold_time, 0.0, 1000.0},
      {"tracker.hold_min_speed", Kind::Real, &c.tracker.hold_min_speed, 0.0, 100.0},
      {"tracker.max_object_size", Kind::Real, &c.tracker.max_object_size, 0.0, 1000.0},
      {"tracker.hungarian", Kind::Bool, &c.tracker.hungarian, 0, 1},
      {"split.enabled", Kind::Bool, &c.split.enabled, 0, 1},
      {"split.margin", Kind::Real, &c.split.margin, 0.0, 10.0},
      {"split.min_points", Kind::Int, &c.split.min_points, 1, 1e9},
      {"split.max_age", Kind::Real, &c.split.max_age, 0.0, 100.0},
      {"split.absorb_margin", Kind::Real, &c.split.absorb_margin, -1.0, 10.0},
      {"split.absorb_fraction", Kind::Real, &c.split.absorb_fraction, 0.0, 1.0},
      {"free_space.enabled", Kind::Bool, &c.free_space.enabled, 0, 1},
      {"free_space.min_age", Kind::Real, &c.free_space.min_age, 0.0, 10.0},
      {"free_space.max_age", Kind::Real, &c.free_space.max_age, 0.0, 10.0},
      {"free_space.cell_deg", Kind::Real, &c.free_space.cell_deg, 0.05, 10.0},
      {"free_space.margin", Kind::Real, &c.free_space.margin, 0.0, 100.0},
      {"free_space.margin_per_m", Kind::Real, &c.free_space.margin_per_m, 0.0, 1.0},
      {"free_space.min_points", Kind::Int, &c.free_space.min_points, 1, 1e9},
      {"free_space.min_fraction", Kind::Real, &c.free_space.min_fraction, 0.0, 1.0},
      {"decision.plane_p_static", Kind::Real, &c.decision.plane_p_static, 1e-9, 0.999},
      {"decision.plane_p_static_n", Kind::Real, &c.decision.plane_p_static_n, 0.0, 1e6},
      {"decision.plane_p_moving", Kind::Real, &c.decision.plane_p_moving, 1e-9, 0.999},
      {"decision.free_p_static", Kind::Real, &c.decision.free_p_static, 1e-9, 0.999},
      {"decision.free_p_moving", Kind::Real, &c.decision.free_p_moving, 1e-9, 0.999},
      {"decision.correlation", Kind::Real, &c.decision.correlation, 1e-3, 1e6},
      {"decision.frame_clamp", Kind::Real, &c.decision.frame_clamp, 0.0, 1000.0},
      {"decision.negative_clamp", Kind::Real, &c.decision.negative_clamp, 0.0, 1000.0},
      {"decision.stationary_speed", Kind::Real, &c.decision.stationary_speed, 0.0, 100.0},
      {"decision.plane_only_clamp", Kind::Real, &c.decision.plane_only_clamp, 0.0, 1000.0},
      {"decision.plane_only_tested", Kind::Real, &c.decision.plane_only_tested, 0.0, 1.0},
      {"decision.evidence_on", Kind::Real, &c.decision.evidence_on, -1000.0, 1000.0},
      {"decision.evidence_off", Kind::Real, &c.decision.evidence_off, -1000.0, 1000.0},
      {"decision.evidence_min", Kind::Real, &c.decision.evidence_min, -1000.0, 0.0},
      {"decision.evidence_max", Kind::Real, &c.decision.evidence_max, 0.0, 1000.0},
      {"decision.spawn_score", Kind::Real, &c.decision.spawn_score, -1000.0, 1000.0},
      {"decision.track_all", Kind::Bool, &c.decision.track_all, 0, 1},
      {"decision.kin_window", Kind::Real, &c.decision.kin_window, 0.01, 100.0},
      {"decision.kin_displacement", Kind::Real, &c.decision.kin_displacement, 0.0, 100.0},
      {"decision.kin_size_tolerance", Kind::Real, &c.decision.kin_size_tolerance, 0.0, 100.0},
      {"decision.kin_score", Kind::Real, &c.decision.kin_score, 0.0, 100.0},
      {"decision.stop_speed", Kind::Real, &c.decision.stop_speed, 0.0, 100.0},
      {"decision.report_lost", Kind::Real, &c.decision.report_lost, 0.0, 1000.0},
      {"decision.range_margin", Kind::Real, &c.decision.range_margin, 0.0, 1000.0},
      {"decision.stop_age", Kind::Real, &c.decision.stop_age, 0.0, 1000.0},
      {"decision.static_lifetime", Kind::Real, &c.decision.static_lifetime, 0.0, 1000.0},
      {"decision.labels_from_objects", Kind::Bool, &c.decision.labels_from_objects, 0, 1},
  };
}

const char* kind_text(Kind kind) {
  switch (kind) {
    case Kind::Real:
      return "a real number";
    case Kind::Int:
      return "an integer";
    case Kind::Bool:
      return "true|false";
    case Kind::Seed:
      return "an unsigned 32-bit integer";
    case Kind::MethodName:
      return "paper|baseline-nn|baseline-centroid-kf|dynobs";
  }
  return "?";
}

[[noreturn]] void bad_value(const Spec& s, const std::string& value) {
  std::ostringstream msg;
  msg << "parameter '" << s.key << "': bad value '" << value << "' (expected " << kind_text(s.kind);
  if (s.kind == Kind::Real || s.kind == Kind::Int) msg << " in [" << s.lo << ", " << s.hi << "]";
  msg << ")";
  throw std::invalid_argument(msg.str());
}

double parse_number(const Spec& s, const std::string& value) {
  if (value.empty()) bad_value(s, value);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(value.c_str(), &end);
  if (errno != 0 || end != value.c_str() + value.size() || !std::isfinite(v)) bad_value(s, value);
  if (v < s.lo || v > s.hi) bad_value(s, value);
  if ((s.kind == Kind::Int || s.kind == Kind::Seed) && v != std::floor(v)) bad_value(s, value);
  return v;
}

std::string format_real(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

}  // namespace

const char* to_string(Method method) {
  switch (method) {
    case Method::Paper:
      return "paper";
    case Method::BaselineNearestPoint:
      return "baseline-nn";
    case Method::BaselineCentroidKf:
      return "baseline-centroid-kf";
    case Method::Dynobs:
      return "dynobs";
  }
  return "?";
}

void set_param(PipelineConfig& config, const std::string& key, const std::string& value) {
  for (const Spec& s : specs(config)) {
    if (key != s.key) continue;
    switch (s.kind) {
      case Kind::Real:
        *static_cast<double*>(s.field) = parse_number(s, value);
        return;
      case Kind::Int:
        *static_cast<int*>(s.field) = static_cast<int>(parse_number(s, value));
        return;
      case Kind::Seed:
        *static_cast<std::uint32_t*>(s.field) = static_cast<std::uint32_t>(parse_number(s, value));
        return;
      case Kind::Bool:
        if (value == "true" || value == "1") {
          *static_cast<bool*>(s.field) = true;
        } else if (value == "false" || value == "0") {
          *static_cast<bool*>(s.field) = false;
        } else {
          bad_value(s, value);
        }
        return;
      case Kind::MethodName:
        for (Method m : {Method::Paper, Method::BaselineNearestPoint, Method::BaselineCentroidKf,
                         Method::Dynobs}) {
          if (value == to_string(m)) {
            *static_cast<Method*>(s.field) = m;
            return;
          }
        }
        bad_value(s, value);
    }
  }
  std::ostringstream msg;
  msg << "unknown parameter '" << key << "' (expected one of:";
  PipelineConfig scratch;
  for (const Spec& s : specs(scratch)) msg << " " << s.key;
  msg << ")";
  throw std::invalid_argument(msg.str());
}

std::vector<std::pair<std::string, std::string>> list_params(const PipelineConfig& config) {
  PipelineConfig copy = config;
  std::vector<std::pair<std::string, std::string>> out;
  for (const Spec& s : specs(copy)) {
    std::string v;
    switch (s.kind) {
      case Kind::Real:
        v = format_real(*static_cast<double*>(s.field));
        break;
      case Kind::Int:
        v = std::to_string(*static_cast<int*>(s.field));
        break;
      case Kind::Seed:
        v = std::to_string(*static_cast<std::uint32_t*>(s.field));
        break;
      case Kind::Bool:
        v = *static_cast<bool*>(s.field) ? "true" : "false";
        break;
      case Kind::MethodName:
        v = to_string(*static_cast<Method*>(s.field));
        break;
    }
    out.emplace_back(s.key, v);
  }
  return out;
}

void validate(const PipelineConfig& config) {
  PipelineConfig copy = config;
  for (const Spec& s : specs(copy)) {
    double v = 0.0;
    switch (s.kind) {
      case Kind::Real:
        v = *static_cast<double*>(s.field);
        break;
      case Kind::Int:
        v = *static_cast<int*>(s.field);
        break;
      default:
        continue;
    }
    if (!(v >= s.lo && v <= s.hi)) {
      std::ostringstream msg;
      msg << "PipelineConfig: field '" << s.key << "' = " << v << " is out of range (expected "
          << kind_text(s.kind) << " in [" << s.lo << ", " << s.hi << "])";
      throw std::invalid_argument(msg.str());
    }
  }
  if (config.free_space.max_age < config.free_space.min_age) {
    throw std::invalid_argument(
        "PipelineConfig: field 'free_space.max_age' must be at least 'free_space.min_age'");
  }
  if (config.decision.evidence_off > config.decision.evidence_on) {
    throw std::invalid_argument(
        "PipelineConfig: field 'decision.evidence_off' must be at most 'decision.evidence_on'");
  }
  if (!(config.decision.plane_p_moving > config.decision.plane_p_static &&
        config.decision.free_p_moving > config.decision.free_p_static)) {
    throw std::invalid_argument(
        "PipelineConfig: fields 'decision.*_p_moving' must be greater than 'decision.*_p_static'");
  }
  if (config.motion.max_range <= config.motion.min_range) {
    throw std::invalid_argument(
        "PipelineConfig: field 'motion.max_range' must be greater than 'motion.min_range'");
  }
}

}  // namespace dynobs
