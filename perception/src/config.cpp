#include "dynobs/perception/config.hpp"

#include <locale>
#include <sstream>
#include <stdexcept>

#include "dynobs/perception/free_space.hpp"
#include "dynobs/util/param_table.hpp"

namespace dynobs {
namespace {

using params::ParamTable;

/// Reals are listed with 10 significant digits.
std::string format_real(double v) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(10);
  out << v;
  return out.str();
}

/// A real parameter in [lo, hi].
void real(ParamTable& t, const char* key, double& field, double lo, double hi) {
  const params::Range r{lo, hi};
  t.real(key, field, r, "a real number in " + r.text());
}

/// An integer parameter in [lo, hi].
void integer(ParamTable& t, const char* key, int& field, double lo, double hi) {
  const params::Range r{lo, hi};
  t.integer(key, field, r, "an integer in " + r.text());
}

/// Every parameter of `c`, bound to its field: key, type and admissible range [lo, hi].
ParamTable table(PipelineConfig& c) {
  params::Wording wording;
  wording.real = format_real;
  ParamTable t(wording);
  t.choice("method", c.method,
           {{to_string(Method::Paper), Method::Paper},
            {to_string(Method::BaselineNearestPoint), Method::BaselineNearestPoint},
            {to_string(Method::BaselineCentroidKf), Method::BaselineCentroidKf},
            {to_string(Method::Dynobs), Method::Dynobs}},
           "paper|baseline-nn|baseline-centroid-kf|dynobs");
  real(t, "accumulation.window", c.accumulation.window, 1e-3, 10.0);
  real(t, "accumulation.pose_step", c.accumulation.pose_step, 0.0, 0.1);
  real(t, "voxel.size", c.voxel.voxel_size, 1e-3, 10.0);
  t.boolean("ground.enabled", c.ground.enabled);
  real(t, "ground.height_band", c.ground.height_band, 1e-3, 100.0);
  real(t, "ground.inlier_threshold", c.ground.inlier_threshold, 1e-4, 10.0);
  integer(t, "ground.max_iterations", c.ground.max_iterations, 1, 100000);
  real(t, "ground.confidence", c.ground.confidence, 0.0, 0.999999);
  real(t, "ground.max_tilt_deg", c.ground.max_tilt_deg, 0.0, 90.0);
  integer(t, "ground.min_inliers", c.ground.min_inliers, 3, 1e9);
  integer(t, "ground.normal_samples", c.ground.normal_samples, 0, 10000);
  real(t, "ground.normal_radius", c.ground.normal_radius, 1e-3, 10.0);
  real(t, "ground.percentile", c.ground.percentile, 0.0, 1.0);
  t.integer("ground.seed", c.ground.seed, params::Range{0, 4294967295.0},
            "an unsigned 32-bit integer");
  t.boolean("ground.local", c.ground.local);
  real(t, "ground.local_cell", c.ground.local_cell, 0.05, 100.0);
  real(t, "ground.local_max_slope_deg", c.ground.local_max_slope_deg, 0.0, 80.0);
  real(t, "ground.local_max_step", c.ground.local_max_step, 0.0, 100.0);
  real(t, "dbscan.eps", c.dbscan.eps, 1e-3, 100.0);
  integer(t, "dbscan.min_pts", c.dbscan.min_pts, 1, 1e6);
  real(t, "dbscan.merge_z_gap", c.dbscan.merge_z_gap, -1.0, 100.0);
  real(t, "dbscan.merge_xy_margin", c.dbscan.merge_xy_margin, 0.0, 100.0);
  real(t, "dbscan.merge_max_xy", c.dbscan.merge_max_xy, 0.0, 1000.0);
  real(t, "motion.delta", c.motion.delta, 1e-3, 10.0);
  real(t, "motion.delta_min_factor", c.motion.delta_min_factor, 0.0, 1.0);
  real(t, "motion.delta_max_factor", c.motion.delta_max_factor, 1.0, 100.0);
  real(t, "motion.l_nn", c.motion.l_nn, 0.0, 1000.0);
  integer(t, "motion.l_dyn_abs", c.motion.l_dyn_abs, 1, 1e9);
  real(t, "motion.l_rel_abs", c.motion.l_rel_abs, 0.0, 1.0);
  integer(t, "motion.min_dyn", c.motion.min_dyn, 1, 1e9);
  integer(t, "motion.min_valid", c.motion.min_valid, 1, 1e9);
  integer(t, "motion.k_neighbors", c.motion.k_neighbors, 3, 64);
  real(t, "motion.search_radius", c.motion.search_radius, 1e-3, 100.0);
  real(t, "motion.degenerate_ratio", c.motion.degenerate_ratio, 0.0, 1.0);
  t.boolean("motion.check_fov", c.motion.check_fov);
  real(t, "motion.fov_h_deg", c.motion.fov_h_deg, 1.0, 179.0);
  real(t, "motion.fov_v_deg", c.motion.fov_v_deg, 1.0, 179.0);
  real(t, "motion.fov_margin_deg", c.motion.fov_margin_deg, 0.0, 45.0);
  real(t, "motion.min_range", c.motion.min_range, 0.0, 1000.0);
  real(t, "motion.max_range", c.motion.max_range, 0.0, 10000.0);
  t.boolean("motion.check_occlusion", c.motion.check_occlusion);
  real(t, "motion.occlusion_radius", c.motion.occlusion_radius, 1e-5, 1.0);
  real(t, "motion.occlusion_margin", c.motion.occlusion_margin, 0.0, 100.0);
  real(t, "motion.track_box_margin", c.motion.track_box_margin, 0.0, 100.0);
  real(t, "motion.consistency_window", c.motion.consistency_window, 0.0, 100.0);
  real(t, "motion.consistency_gate", c.motion.consistency_gate, 0.0, 100.0);
  real(t, "obb.min_size", c.obb.min_size, 1e-4, 10.0);
  t.boolean("obb.upright", c.obb.upright);
  real(t, "obb.to_ground_max", c.obb.to_ground_max, 0.0, 100.0);
  real(t, "tracker.gate", c.tracker.gate, 1e-3, 100.0);
  real(t, "tracker.t_d", c.tracker.t_d, 0.0, 1000.0);
  real(t, "tracker.sigma_position", c.tracker.sigma_position, 1e-4, 100.0);
  real(t, "tracker.sigma_rotation", c.tracker.sigma_rotation, 1e-4, 10.0);
  real(t, "tracker.accel_noise", c.tracker.accel_noise, 1e-6, 1e4);
  real(t, "tracker.angular_accel_noise", c.tracker.angular_accel_noise, 1e-6, 1e4);
  real(t, "tracker.init_sigma_velocity", c.tracker.init_sigma_velocity, 1e-4, 1e3);
  real(t, "tracker.init_sigma_angular", c.tracker.init_sigma_angular, 1e-4, 1e3);
  real(t, "tracker.max_rotation_innovation", c.tracker.max_rotation_innovation, 0.0, 3.2);
  t.boolean("tracker.center_correction", c.tracker.center_correction);
  real(t, "tracker.size_tolerance", c.tracker.size_tolerance, 0.0, 100.0);
  real(t, "tracker.size_grow_rate", c.tracker.size_grow_rate, 0.0, 1.0);
  real(t, "tracker.size_shrink_rate", c.tracker.size_shrink_rate, 0.0, 1.0);
  integer(t, "tracker.confirm_hits", c.tracker.confirm_hits, 1, 1000);
  t.boolean("tracker.init_velocity_from_two", c.tracker.init_velocity_from_two);
  real(t, "tracker.max_vertical_speed", c.tracker.max_vertical_speed, -1.0, 100.0);
  real(t, "tracker.report_lead", c.tracker.report_lead, 0.0, 1.0);
  real(t, "tracker.report_lost", c.tracker.report_lost, 0.0, 1000.0);
  real(t, "tracker.hold_time", c.tracker.hold_time, 0.0, 1000.0);
  real(t, "tracker.hold_min_speed", c.tracker.hold_min_speed, 0.0, 100.0);
  real(t, "tracker.max_object_size", c.tracker.max_object_size, 0.0, 1000.0);
  t.boolean("tracker.hungarian", c.tracker.hungarian);
  t.boolean("split.enabled", c.split.enabled);
  real(t, "split.margin", c.split.margin, 0.0, 10.0);
  integer(t, "split.min_points", c.split.min_points, 1, 1e9);
  real(t, "split.max_age", c.split.max_age, 0.0, 100.0);
  real(t, "split.absorb_margin", c.split.absorb_margin, -1.0, 10.0);
  real(t, "split.absorb_fraction", c.split.absorb_fraction, 0.0, 1.0);
  real(t, "split.absorb_whole_height", c.split.absorb_whole_height, 0.0, 100.0);
  real(t, "split.absorb_whole_depth", c.split.absorb_whole_depth, 0.0, 100.0);
  real(t, "split.absorb_behind", c.split.absorb_behind, 0.0, 100.0);
  real(t, "split.absorb_young", c.split.absorb_young, 0.0, 100.0);
  real(t, "split.absorb_min_travel", c.split.absorb_min_travel, 0.0, 1000.0);
  real(t, "split.movers_speed", c.split.movers_speed, 0.0, 100.0);
  real(t, "split.movers_min_speed", c.split.movers_min_speed, 0.0, 100.0);
  real(t, "split.gather_margin", c.split.gather_margin, -1.0, 10.0);
  real(t, "split.gather_max_age", c.split.gather_max_age, 0.0, 100.0);
  integer(t, "split.gather_min_points", c.split.gather_min_points, 1, 1e9);
  t.boolean("split.heads", c.split.heads);
  real(t, "split.head_layer", c.split.head_layer, 0.01, 10.0);
  real(t, "split.head_eps", c.split.head_eps, 0.01, 10.0);
  real(t, "split.head_min_separation", c.split.head_min_separation, 0.0, 100.0);
  real(t, "split.head_min_ratio", c.split.head_min_ratio, 0.0, 1.0);
  integer(t, "split.head_min_points", c.split.head_min_points, 1, 1e9);
  real(t, "split.head_min_height", c.split.head_min_height, 0.0, 100.0);
  real(t, "split.head_max_extent", c.split.head_max_extent, 0.0, 1000.0);
  real(t, "shadow_merge.max_gap", c.shadow_merge.max_gap, 0.0, 100.0);
  real(t, "shadow_merge.max_extent", c.shadow_merge.max_extent, 0.0, 1000.0);
  real(t, "shadow_merge.step", c.shadow_merge.step, 0.01, 10.0);
  real(t, "shadow_merge.min_shadowed", c.shadow_merge.min_shadowed, 0.0, 1.0);
  real(t, "shadow_merge.box_margin", c.shadow_merge.box_margin, 0.0, 10.0);
  t.boolean("free_space.enabled", c.free_space.enabled);
  real(t, "free_space.min_age", c.free_space.min_age, 0.0, 10.0);
  real(t, "free_space.max_age", c.free_space.max_age, 0.0, 10.0);
  real(t, "free_space.cell_deg", c.free_space.cell_deg, 0.05, 10.0);
  real(t, "free_space.margin", c.free_space.margin, 0.0, 100.0);
  real(t, "free_space.margin_per_m", c.free_space.margin_per_m, 0.0, 1.0);
  integer(t, "free_space.min_points", c.free_space.min_points, 1, 1e9);
  real(t, "free_space.min_fraction", c.free_space.min_fraction, 0.0, 1.0);
  integer(t, "free_space.empty_radius", c.free_space.empty_radius, 0, DepthImage::kMaxRadius);
  integer(t, "free_space.empty_images", c.free_space.empty_images, 1, 1000);
  real(t, "free_space.empty_range_margin", c.free_space.empty_range_margin, 0.0, 1000.0);
  real(t, "decision.plane_p_static", c.decision.plane_p_static, 1e-9, 0.999);
  real(t, "decision.plane_p_static_n", c.decision.plane_p_static_n, 0.0, 1e6);
  real(t, "decision.plane_p_moving", c.decision.plane_p_moving, 1e-9, 0.999);
  real(t, "decision.free_p_static", c.decision.free_p_static, 1e-9, 0.999);
  real(t, "decision.free_p_moving", c.decision.free_p_moving, 1e-9, 0.999);
  real(t, "decision.correlation", c.decision.correlation, 1e-3, 1e6);
  real(t, "decision.frame_clamp", c.decision.frame_clamp, 0.0, 1000.0);
  real(t, "decision.negative_clamp", c.decision.negative_clamp, 0.0, 1000.0);
  real(t, "decision.stationary_speed", c.decision.stationary_speed, 0.0, 100.0);
  real(t, "decision.stationary_window", c.decision.stationary_window, 0.0, 10.0);
  real(t, "decision.plane_only_clamp", c.decision.plane_only_clamp, 0.0, 1000.0);
  real(t, "decision.free_only_clamp", c.decision.free_only_clamp, 0.0, 1000.0);
  real(t, "decision.free_only_age", c.decision.free_only_age, 0.0, 1000.0);
  real(t, "decision.free_only_band", c.decision.free_only_band, 0.0, 1000.0);
  t.boolean("decision.free_only_moving", c.decision.free_only_moving);
  real(t, "decision.plane_only_tested", c.decision.plane_only_tested, 0.0, 1.0);
  integer(t, "decision.plane_only_release_moved", c.decision.plane_only_release_moved, 0, 1e9);
  integer(t, "decision.plane_only_release_free", c.decision.plane_only_release_free, 0, 1e9);
  real(t, "decision.young_free_age", c.decision.young_free_age, 0.0, 100.0);
  t.boolean("decision.range_silence", c.decision.range_silence);
  real(t, "decision.evidence_on", c.decision.evidence_on, -1000.0, 1000.0);
  real(t, "decision.evidence_off", c.decision.evidence_off, -1000.0, 1000.0);
  real(t, "decision.evidence_min", c.decision.evidence_min, -1000.0, 0.0);
  real(t, "decision.stopped_floor", c.decision.stopped_floor, -1000.0, 1000.0);
  real(t, "decision.stopped_on", c.decision.stopped_on, -1000.0, 1000.0);
  real(t, "decision.stopped_min_dynamic", c.decision.stopped_min_dynamic, 0.0, 1000.0);
  real(t, "decision.stopped_min_travel", c.decision.stopped_min_travel, 0.0, 1000.0);
  real(t, "decision.stopped_life", c.decision.stopped_life, 0.0, 1000.0);
  t.boolean("decision.stop_by_box", c.decision.stop_by_box);
  real(t, "decision.stop_by_box_points", c.decision.stop_by_box_points, 0.0, 100.0);
  real(t, "decision.stop_by_box_speed", c.decision.stop_by_box_speed, 0.0, 100.0);
  real(t, "decision.stop_by_box_step", c.decision.stop_by_box_step, 0.0, 100.0);
  real(t, "decision.evidence_max", c.decision.evidence_max, 0.0, 1000.0);
  real(t, "decision.spawn_score", c.decision.spawn_score, -1000.0, 1000.0);
  t.boolean("decision.track_all", c.decision.track_all);
  real(t, "decision.kin_window", c.decision.kin_window, 0.01, 100.0);
  real(t, "decision.kin_displacement", c.decision.kin_displacement, 0.0, 100.0);
  real(t, "decision.kin_size_tolerance", c.decision.kin_size_tolerance, 0.0, 100.0);
  real(t, "decision.kin_score", c.decision.kin_score, 0.0, 100.0);
  real(t, "decision.kin_judged", c.decision.kin_judged, 0.0, 1.0);
  integer(t, "decision.kin_min_points", c.decision.kin_min_points, 0, 1e9);
  real(t, "decision.kin_range_tolerance", c.decision.kin_range_tolerance, 0.0, 100.0);
  integer(t, "decision.kin_range_min_points", c.decision.kin_range_min_points, 0, 1e9);
  integer(t, "decision.kin_range_upright_min_points", c.decision.kin_range_upright_min_points, 0,
          1e9);
  integer(t, "decision.kin_walker_min_points", c.decision.kin_walker_min_points, 0, 1e9);
  t.boolean("decision.kin_walker_drift", c.decision.kin_walker_drift);
  real(t, "decision.kin_range_upright_height", c.decision.kin_range_upright_height, 0.0, 100.0);
  real(t, "decision.kin_range_upright_footprint", c.decision.kin_range_upright_footprint, 0.0,
       100.0);
  real(t, "decision.kin_range_upright_score", c.decision.kin_range_upright_score, 0.0, 100.0);
  real(t, "decision.kin_range_upright_tolerance", c.decision.kin_range_upright_tolerance, 0.0,
       100.0);
  real(t, "decision.kin_range_tall_height", c.decision.kin_range_tall_height, 0.0, 100.0);
  real(t, "decision.kin_early_span", c.decision.kin_early_span, 0.0, 100.0);
  real(t, "decision.kin_early_displacement", c.decision.kin_early_displacement, 0.0, 100.0);
  real(t, "decision.kin_range_top_tolerance", c.decision.kin_range_top_tolerance, 0.0, 100.0);
  t.boolean("decision.kin_entry", c.decision.kin_entry);
  real(t, "decision.kin_entry_trailing", c.decision.kin_entry_trailing, -100.0, 0.5);
  real(t, "decision.kin_entry_max_height", c.decision.kin_entry_max_height, 0.0, 100.0);
  real(t, "decision.kin_entry_min_depth", c.decision.kin_entry_min_depth, 0.0, 100.0);
  integer(t, "decision.kin_entry_min_points", c.decision.kin_entry_min_points, 0, 1e9);
  real(t, "decision.stop_speed", c.decision.stop_speed, 0.0, 100.0);
  real(t, "decision.report_lost", c.decision.report_lost, 0.0, 1000.0);
  real(t, "decision.lost_gate_growth", c.decision.lost_gate_growth, 0.0, 100.0);
  real(t, "decision.walker_lost_life", c.decision.walker_lost_life, 0.0, 1e6);
  real(t, "decision.ghost_life", c.decision.ghost_life, 0.0, 1000.0);
  real(t, "decision.ghost_gate_growth", c.decision.ghost_gate_growth, 0.0, 100.0);
  real(t, "decision.ghost_span", c.decision.ghost_span, 0.0, 100.0);
  real(t, "decision.ghost_follow", c.decision.ghost_follow, 0.0, 100.0);
  real(t, "decision.beside_mover_margin", c.decision.beside_mover_margin, -1.0, 100.0);
  real(t, "decision.inside_static_margin", c.decision.inside_static_margin, -1.0, 100.0);
  real(t, "decision.range_margin", c.decision.range_margin, 0.0, 1000.0);
  real(t, "decision.stop_age", c.decision.stop_age, 0.0, 1000.0);
  real(t, "decision.turn_window", c.decision.turn_window, 0.0, 100.0);
  real(t, "decision.turn_speed", c.decision.turn_speed, 0.01, 100.0);
  real(t, "decision.turn_recent_speed", c.decision.turn_recent_speed, 0.0, 100.0);
  real(t, "decision.turn_recent_window", c.decision.turn_recent_window, 0.0, 100.0);
  real(t, "decision.startup_age", c.decision.startup_age, 0.0, 100.0);
  real(t, "decision.startup_min_depth", c.decision.startup_min_depth, 0.0, 100.0);
  integer(t, "decision.startup_min_points", c.decision.startup_min_points, 0, 1e9);
  real(t, "decision.static_lifetime", c.decision.static_lifetime, 0.0, 1000.0);
  t.boolean("decision.labels_from_objects", c.decision.labels_from_objects);
  t.boolean("decision.horizontal_velocity", c.decision.horizontal_velocity);
  t.boolean("decision.centroid_velocity", c.decision.centroid_velocity);
  t.boolean("decision.line_distance", c.decision.line_distance);
  real(t, "decision.collinear_search_radius", c.decision.collinear_search_radius, 0.0, 100.0);
  t.boolean("decision.center_correction", c.decision.center_correction);
  return t;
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
  table(config).set(key, value);
}

std::vector<std::pair<std::string, std::string>> list_params(const PipelineConfig& config) {
  PipelineConfig copy = config;
  return table(copy).values();
}

void validate(const PipelineConfig& config) {
  PipelineConfig copy = config;
  const ParamTable t = table(copy);
  if (const params::Param* p = t.first_out_of_range()) {
    std::ostringstream msg;
    msg.imbue(std::locale::classic());
    msg << "PipelineConfig: field '" << p->key << "' = " << p->number()
        << " is out of range (expected " << p->expected << ")";
    throw std::invalid_argument(msg.str());
  }
  if (config.free_space.max_age < config.free_space.min_age) {
    throw std::invalid_argument(
        "PipelineConfig: field 'free_space.max_age' must be at least 'free_space.min_age'");
  }
  if (config.decision.evidence_off > config.decision.evidence_on) {
    throw std::invalid_argument(
        "PipelineConfig: field 'decision.evidence_off' must be at most 'decision.evidence_on'");
  }
  if (config.decision.stopped_floor >= config.decision.evidence_off) {
    // A stopped mover could never be let go.
    throw std::invalid_argument(
        "PipelineConfig: field 'decision.stopped_floor' must be below 'decision.evidence_off'");
  }
  if (config.decision.stopped_on < config.decision.evidence_off) {
    // A stopped mover reported again below evidence_off would be let go in the same frame.
    throw std::invalid_argument(
        "PipelineConfig: field 'decision.stopped_on' must be at least 'decision.evidence_off'");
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
