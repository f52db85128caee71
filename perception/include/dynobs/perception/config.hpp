// Every parameter of the pipeline, one struct per stage, with defaults and the paper's symbols.
// Section numbers refer to Xia, Song, Peng, "Dynamic Obstacle Perception Technology for UAVs Based
// on LiDAR", Drones 2025, 9(8), 540.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dynobs {

/// Which variant of the pipeline runs (the baselines are ablations of the same code).
enum class Method {
  Paper,                 ///< local-plane point motion + validity checks + rigid-body OBB KF
  BaselineNearestPoint,  ///< point motion = nearest-point distance, no validity checks (refs
                         ///< [19,21])
  BaselineCentroidKf,    ///< constant-velocity KF on the cluster centroid (ref [28])
  /// Not in the paper: the paper's stages plus free-space evidence, object-level decisions from
  /// track histories, point labels from those decisions, a local ground model and global
  /// (Hungarian) association. Each addition is a parameter below marked "dynobs method".
  Dynobs,
};

/// §2.1, Eq. 1: accumulation of the last Δt seconds of points in the world frame.
struct AccumulationConfig {
  double window = 0.1;  ///< Δt (s): points with stamp + time[i] in (t - Δt, t] are kept
  /// Sensor poses are evaluated on a grid of this step (s) inside each scan and each point uses the
  /// nearest grid pose (error <= step/2: 0.25 ms is 3 mm at 12 m and 1 rad/s). 0 = exact per point.
  double pose_step = 0.0005;
};

/// §2.2: voxel-centre filter. 0.1 m is about the AVIA rosette's point spacing at 10-12 m over 0.1 s
/// (so far ranges keep their points while the dense centre is thinned), a quarter of a person's
/// width and a third of DBSCAN's ε, so clusters stay connected.
struct VoxelFilterConfig {
  double voxel_size = 0.1;  ///< edge of the cubic voxel (m)
};

/// §2.2: RANSAC ground plane from 3-point hypotheses among the points near the ground.
struct GroundConfig {
  bool enabled = true;
  double height_band = 0.3;  ///< points below this height above the ground estimate (paper: 0.3 m)
  double inlier_threshold = 0.08;  ///< point-plane distance (m) of an inlier
  int max_iterations = 60;         ///< RANSAC iteration limit
  /// Adaptive stopping within max_iterations (the paper only says "a limited number of
  /// iterations"): stop once the best plane so far would have been drawn from an all-inlier sample
  /// with this probability (needed_iterations), as PCL's SACSegmentation does at 0.99. With the
  /// ground filling most of the band that is 2-5 hypotheses instead of 60 (ground stage 0.31 ->
  /// 0.13 ms in bench_vs_pcl). Off (0: always max_iterations) by default: at 0.99 the paper
  /// method's MOTA on seeds 1-5 of the 10 scenarios moved by at most 0.25 points, but on the
  /// terrain scene's seeds 6-10 it fell 74.1 -> 70.9 % (false positives 140 -> 165; 0.999 gave
  /// 70.5 %): on stepped ground the first plausible plane wins instead of the one with the most
  /// inliers. The dynobs method uses the local ground model and does not run this fit.
  double confidence = 0.0;
  double max_tilt_deg = 15.0;  ///< reject hypotheses whose normal is further from vertical
  int min_inliers = 30;        ///< fewer inliers: no ground in view, nothing removed
  /// Local-normal check of the winning plane: of `normal_samples` inliers, at least half must have
  /// a local surface (candidates within normal_radius) within max_tilt_deg of vertical. This
  /// rejects "planes" through the bottom strips of walls when no ground is in view.
  int normal_samples = 24;
  double normal_radius = 0.3;
  double percentile = 0.02;  ///< lowest-height percentile used as the ground height guess
  std::uint32_t seed = 1;    ///< RNG seed (reseeded every frame: deterministic)
  // ---- dynobs method: a local ground model instead of the paper's single plane
  // (local_ground.hpp).
  /// Use the local model. Real terrain slopes and steps and a pitched-down sensor sees several
  /// ground heights at once; one plane then misses part of the ground (which DBSCAN joins to the
  /// obstacles) or finds none.
  bool local = true;
  double local_cell = 1.0;            ///< m: cell edge of the height grid
  double local_max_slope_deg = 20.0;  ///< steepest slope between neighbouring ground cells
  double local_max_step = 0.2;        ///< m: plus this height change (kerbs, stairs)
};

/// §3.1, Algorithm 1: DBSCAN. A neighbourhood N(p) = {q : |q - p| <= ε} includes p itself, so a
/// point is core when |N(p)| >= minPts counting itself.
struct DbscanConfig {
  double eps = 0.3;  ///< ε (m)
  int min_pts = 5;   ///< minPts (the point itself counts)
  /// Fragment merge (not in the paper, after Algorithm 1): a sparse person at 4-9 m splits into
  /// head/torso/legs clusters stacked vertically. Two clusters are merged when their horizontal
  /// (x, y) axis-aligned boxes overlap after growing by merge_xy_margin, their height intervals are
  /// at most merge_z_gap apart, and the merged horizontal extent stays <= merge_max_xy (so walls
  /// and large static structure never absorb anything). merge_z_gap < 0 disables the step.
  double merge_z_gap = 0.5;      ///< m
  double merge_xy_margin = 0.1;  ///< m
  double merge_max_xy = 1.0;     ///< m: largest x or y extent of a merged cluster
};

/// dynobs method: clusters cut apart by a nearer object's shadow are merged (shadow_merge.hpp).
/// Uses the free-space stage's depth image of the frame (off without free_space.enabled) and the
/// tracks' last boxes (split.max_age). A cuboid passing behind a pillar at 11 m (table2_cuboids3,
/// cuboid 3 behind pillar1) showed its front face on one side of the pillar's 0.56 m shadow and
/// its side face on the other; DBSCAN kept them apart, each piece started a track, and two or three
/// tracks stayed on the cuboid for some 30 frames. Two pieces are merged when one is a moving
/// track's, neither is a static track's, their nearest points are at most max_gap apart with the
/// gap between them in the shadow of something nearer than both, and the merged extent stays small.
/// Set on seeds 1-5: table2_cuboids3 87.99 -> 90.71 % (max_gap 0.8 and 1.0: 90.22, 1.5: 90.59,
/// 0.6: -0.06; min_shadowed 0.3 cost the crowd 0.27, 0.8 gained nothing), every other scenario
/// byte-identical. Held out: seeds 6-10 cuboids3 +1.49 (every seed but 7, unchanged, gained),
/// 11-15 +1.67, avia +0.80, 3 m +1.10, 1.5 m/s +3.06, mixed_diag (seeds 6-10) +0.62; the rest of
/// those runs, hover_walkers, table3 and 2 m/s byte-identical. Without the track condition, a
/// walker coming out from behind a box merged with the box (crossing_stop_go seed 3 -2.3); without
/// "nearer than both", a walker merged with the walker it hid.
struct ShadowMergeConfig {
  double max_gap = 1.2;       ///< m: nearest points of the two clusters at most this far (0: off)
  double max_extent = 2.0;    ///< m: largest x or y extent of a merged cluster
  double step = 0.1;          ///< m: the gap is sampled this often
  double min_shadowed = 0.5;  ///< fraction of the gap's samples that must lie in shadow
  double box_margin = 0.15;   ///< m: a track's last box, moved to now, grown by this
};

/// dynobs method: clusters shared by tracked objects are split between them (split.hpp).
struct SplitConfig {
  bool enabled = true;
  double margin = 0.15;  ///< m: a track's last observed box, moved to now, grown by this
  int min_points = 8;    ///< points a box (or the rest) must hold for its own part
  double max_age = 0.3;  ///< s: boxes of tracks observed longer ago are not used
  /// The converse: an unmatched cluster with absorb_fraction of its points inside the last box of a
  /// dynamic track matched to another cluster (grown by absorb_margin, m) is a fragment of that
  /// object and joins its cluster (a walker's swinging arm, a cuboid's second face). < 0 disables.
  double absorb_margin = 0.3;
  double absorb_fraction = 0.8;
  /// ... unless both are whole walkers: at least absorb_whole_height (m) tall on a footprint of at
  /// most decision.kin_range_upright_footprint, and at least absorb_whole_depth (m) deep across it
  /// (decision.hpp upright_body). Two walkers who start side by side are one cluster, then two;
  /// the second, inside the first one's grown track box, was absorbed, the box grew with it and
  /// took it again every frame: a walker of crowd seed 9 was missed for 2.2 s while one track
  /// covered both (MOTA 84.9 -> 88.3 % with the rule). A fragment (an arm, the legs) is shorter
  /// than a walker, and a box face is flat. Seeds 1-5: crowd 90.75 -> 91.23 %, the rest unchanged
  /// (heights 1.3-1.6 m the same). Seeds 6-10: terrain 90.0 -> 92.4 %, crowd +0.7, pedestrians
  /// +0.2; seeds 11-15: crowd +1.3, crossing_stop_go +0.7; avia preset crowd +0.5; 2 m/s
  /// pedestrians +0.8, crowd +0.6; flown at 3 m crowd +0.3; nothing lower and no new false report.
  /// Chosen with held-out data, as seeds 1-5 could not tell: 1.4 m caught the 1.4 m cuboid of
  /// table2_cuboid (seeds 6-10 -3.4, at 3 m -7.3); 1.5 m cost the avia preset's pedestrians 0.5;
  /// without the depth floor, the flat faces of cuboids3's 1.8 m cuboid at 2 m/s were kept apart
  /// (-0.6), and so was a walker from the thin pole its track had taken (crossing_stop_go seeds
  /// 6-10 -0.5); a floor of 0.15 m cost pedestrians 0.4 on seeds 6-10. 0 disables it.
  double absorb_whole_height = 1.6;
  double absorb_whole_depth = 0.1;
  /// m: ... or lies behind that box, seen from the sensor: within absorb_behind of it, away from
  /// the sensor horizontally, when the box is not walker-sized (decision.kin_range_upright_*), the
  /// cluster is not a whole walker and not half inside a static track's box. The cluster may then
  /// also be one matched to a track at most absorb_young (s) old that was never reported (its
  /// evidence at most decision.evidence_off): a fragment that started a track of its own a frame
  /// before. At 11 m, seen 1.1 m from above, table2_cuboids3's cuboid 3 shows its front face, and
  /// its top and far side sampled about a metre apart; DBSCAN keeps them apart, and each piece
  /// started a track that became a duplicate (seeds 7, 8, 10: 12-14 frames each). The thirteenth
  /// session's version, without the young tracks, changed nothing at 0.5 m: the pieces start
  /// their tracks before the face's track is reported. Set on seeds 1-5: table2_cuboid 92.12 ->
  /// 93.13 %, cuboids3 90.71 -> 91.70 %, crossing_stop_go +0.07, the rest byte-identical (0.4
  /// and 0.6 m the same; 0.8 m cuboids3 +0.74, 1.0 m +0.74). Held out: seeds 6-10 cuboid +1.82,
  /// cuboids3 +1.18 (90.34 %); 11-15 cuboid +2.63; avia byte-identical (+0.62 on cuboids3 before
  /// absorb_min_travel); at 3 m
  /// cuboids3 +2.14; 2 m/s, mixed_diag, hover_walkers byte-identical; at 1.5 m/s cuboids3 -0.27
  /// (seed 4: the cuboid's own trailing end, seen past an occluder, now joins its track and pulls
  /// its box back, so the front coming out beyond the occluder starts a new track: 7 frames). The
  /// young-track clause was added after a held-out trace (seed 6 of seeds 6-10, where the sweep
  /// alone cost cuboids3 0.43). 0 disables it.
  double absorb_behind = 0.5;
  double absorb_young = 0.3;
  /// m: ... and only behind a track whose position went at least this far since its birth: under
  /// 5 cm of pose noise, false tracks on static boxes absorbed what lay behind them (fault study
  /// 19.5 -> 8.6 % without it; byte-identical on the shipped scenarios).
  double absorb_min_travel = 1.0;
  /// Two moving objects fused are split too (split_by_boxes): when two tracks reported dynamic,
  /// each of whose last boxes holds min_points of the cluster, go at least movers_speed (m/s)
  /// apart horizontally and each at least movers_min_speed (m/s). Two tracks on one object (a
  /// cuboid's faces) share its velocity, within the filters' noise; a walker passing a cuboid or
  /// another walker does not. terrain seed 4: a walker beside the cuboid going the other way was
  /// missed for 11 frames while the cuboid's track took their joint cluster (17 of terrain's 55
  /// walker misses over seeds 1-10 were within 1.5 m of the cuboid). Set on seeds 1-5: terrain
  /// 95.13 -> 96.61 %, crossing_stop_go 90.61 -> 92.43 %, crowd 92.71 -> 93.95 %, the rest
  /// unchanged (1.0 the same but crowd +0.08; 0.8 and 0.5 split a cuboid's two tracks,
  /// table2_cuboid -1.0 and -5.5; 1.5 smaller gains). movers_min_speed keeps out a track reported
  /// dynamic on a static box that a mover passed through (table2_cuboids3 seed 13, -2.5 without it;
  /// 0.3 the same on seeds 1-5). 0 disables it.
  double movers_speed = 1.2;
  double movers_min_speed = 0.5;
  /// Clusters no track box explains are split by their upper parts (head_split.hpp): two walkers
  /// DBSCAN joined still have two heads. A cluster at least head_min_height (m) tall and at most
  /// head_max_extent (m) wide whose points within head_layer (m) of its top form pieces of at least
  /// head_min_points, connected in x, y within head_eps (m), is split between the two largest when
  /// their centres are at least head_min_separation (m) apart and the gap between them is empty in
  /// the head_layer below the layer (a box's top, sampled sparsely, falls into pieces too, but its
  /// faces fill the gap below).
  /// The smaller piece must also hold head_min_ratio of the larger's points: stray returns beside a
  /// box's top are a piece of their own, a second head is not much smaller than the first.
  /// Set on seeds 1-5: MOTA crowd 88.0 -> 88.8 %, crossing_stop_go 85.5 -> 86.8 %;
  /// table2_pedestrians, table2_cuboid, table2_cuboids3, cuboids_fast_slow, terrain,
  /// table3_wall_walker and the static scenes unchanged. A first version without the gap, upright,
  /// ratio and length rules split box faces apart (table2_cuboid 86.3 -> 74.7 %).
  bool heads = true;
  double head_min_separation = 0.35;
  double head_min_ratio = 0.3;
  double head_layer = 0.5;
  double head_eps = 0.2;
  int head_min_points = 4;
  double head_min_height = 1.0;
  double head_max_extent = 3.0;
  /// Sparse points of a moving track (gather.hpp; 2026-12-25, eleventh session): a track reported
  /// dynamic that no cluster was assigned to, whose last fitted box is at most gather_max_age (s)
  /// old, takes DBSCAN's noise points inside that box, moved to now and grown by gather_margin
  /// (m), when at least gather_min_points of them lie there and no cluster does. Its box is the
  /// track's own (a box fitted to 2-4 points is not the object's); the tracker adds no kinematic
  /// evidence, window entry or stop-rule score for it (tracker.cpp). A walker coming out from
  /// behind an occluder, or seen for a frame through a gap, returns a handful of points that
  /// DBSCAN (minPts 5) leaves as noise: 7 of the 44 pedestrian misses of seeds 1-5 were such
  /// frames right after the walker's track was reported. Seeds 1-5: pedestrians 95.14 -> 95.71 %,
  /// cuboids3 91.68 -> 93.07, terrain +0.50, crowd +0.39, crossing_stop_go +0.06. Seeds 6-10:
  /// cuboids3 +1.09, crowd +0.59, pedestrians +0.33, crossing_stop_go -0.13 (seed 10: a walker
  /// reported while GT counts it under 5 returns, and a one-frame false report carried 2 frames);
  /// seeds 11-15: cuboids3 +1.02, pedestrians +0.42, terrain +0.21, crowd -0.05 (seed 15, an
  /// identity swap in a crossing). Untuned conditions, seeds 1-5: avia cuboids3 +0.80,
  /// cuboids_fast_slow +0.47; 2 m/s terrain +2.86, cuboids3 +1.40; flown at 3 m crossing +0.55,
  /// crowd +0.52; nothing else lower, no new false report in the static scenes. Not kept: a box
  /// fitted to the gathered points (table2_cuboid at 3 m -2.08: the tiny box became the track's
  /// last box and its fragments split off); gathering before association into any moving box
  /// without a cluster (a walker's own cluster just outside its lagging box became a second
  /// track: crowd seed 5 -1.3); the gathered frame's score as the stop rule's last score (a
  /// slowing walker was let go, terrain seed 8 -0.8); gather_min_points 3 (pedestrians +0.36,
  /// cuboids3 +0.80 only) or 1 (the same as 2); margins 0.1-0.5 and ages 0.1-1.0 s within 0.1.
  /// < 0 disables.
  double gather_margin = 0.2;
  double gather_max_age = 0.2;
  int gather_min_points = 2;
};

/// §3.2, Algorithm 2: point-motion dynamic/static classification and the validity checks.
struct MotionConfig {
  /// δ (s). 0.2 s: the reference window [t-δ-Δt, t-δ] does not overlap the current one (so a static
  /// point is never compared with itself), a 1 m/s walker moves 0.2 m = 2 voxels (well above the
  /// 2 cm range noise and the plane-fit residual), and a person still overlaps its old position,
  /// which keeps the neighbour association local.
  double delta = 0.2;
  double delta_min_factor = 0.75;  ///< accept a reference with actual δ' in [f_min δ, f_max δ]
  double delta_max_factor = 2.0;   ///< (dropped frames); v = d / δ' uses the actual δ'
  /// l_NN: point velocity threshold (m/s), dynamic if d/δ' > l_NN. The paper gives no value; 0.3
  /// m/s (d > 6 cm at δ = 0.2 s, three times the 2 cm range noise) beat 0.5 and 0.2 over seeds 1-4
  /// of every Table 2 scenario (`dynobs sweep ... --set perception.motion.l_nn=...`): 0.5 lets
  /// walkers seen side-on and faces sliding along themselves read as static, 0.2 flags noise.
  double l_nn = 0.3;
  int l_dyn_abs = 20;      ///< l_dyn_abs: cluster dynamic if dyn >= l_dyn_abs ...
  double l_rel_abs = 0.3;  ///< l_rel_abs: ... or dyn >= l_rel_abs * total
  int min_dyn = 5;         ///< guard: never dynamic with fewer dynamic points than this
  int min_valid = 10;      ///< guard: never dynamic with fewer valid points than this
  int k_neighbors = 8;     ///< neighbours for the local plane
  /// Neighbours are searched within this radius (m). With none, the point counts as moved only if
  /// the reference saw free space there: its ray in that direction ended at least
  /// max(l_NN δ', occlusion_margin / 2) behind the point.
  double search_radius = 0.3;
  double degenerate_ratio =
      0.05;  ///< middle/largest eigenvalue below this: collinear, use point distance
  bool line_distance =
      false;  ///< ... or the distance to their line (set by decision.line_distance)
  /// m: collinear neighbours are first searched for again within this radius, and a plane fitted
  /// to those if there are more of them (0: never; set by decision.collinear_search_radius).
  double collinear_search_radius = 0.0;
  bool check_fov = true;            ///< validity check 1: inside the FOV at t - δ
  double fov_h_deg = 70.4;          ///< horizontal FOV (AVIA), ellipse half-angle fov_h/2
  double fov_v_deg = 77.2;          ///< vertical FOV (AVIA), ellipse half-angle fov_v/2
  double fov_margin_deg = 2.0;      ///< shrink the FOV ellipse by this (sparse rosette rim)
  double min_range = 0.2;           ///< m
  double max_range = 12.0;          ///< m
  bool check_occlusion = true;      ///< validity check 2: not occluded at t - δ
  double occlusion_radius = 0.012;  ///< 2-D NN search radius on the normalised image plane (~0.7°)
  double occlusion_margin = 0.3;    ///< occluder must be this much closer (m) than the point
  double track_box_margin = 0.2;  ///< occluder inside the matched track's box + this: not occluding
  double consistency_window = 0.4;  ///< s: dynamic with any static decision in it -> uncertain
  double consistency_gate = 0.6;    ///< m: cluster association across frames (predicted centroid)
};

/// dynobs method: free-space evidence from several past depth images (free_space.hpp). A cluster
/// point that lies where an earlier ray passed through to a farther return has moved there.
struct FreeSpaceConfig {
  bool enabled = true;
  double min_age = 0.1;        ///< s: depth images of frames at least this old ...
  double max_age = 0.5;        ///< ... and at most this old are consulted (0.1-0.5 s: 5 frames)
  double cell_deg = 0.6;       ///< angular cell of a depth image (deg)
  double margin = 0.3;         ///< m: a past return must lie this much farther than the point ...
  double margin_per_m = 0.02;  ///< ... plus this per metre of range
  int min_points = 3;          ///< cluster evidence: at least this many free points ...
  double min_fraction = 0.05;  ///< ... and this fraction of its tested points
  /// Free space seen as no return: a point is also free when, in every consulted depth image (at
  /// least empty_images of them), no return lies within empty_radius cells of its direction, the
  /// direction lies inside the ellipse inscribed in the field of view (the rosette's envelope: the
  /// rectangle's corners are never scanned), and its range from that image's pose is below
  /// motion.max_range - empty_range_margin, so a surface there would have returned. An object
  /// coming into view against open space or ground beyond range has no farther return to be judged
  /// against, and the drone's own approach cannot fake it: a static surface now in range was beyond
  /// max_range from the older poses (those images make no claim). A single image is not enough: one
  /// 0.1 s rosette leaves gaps of several cells (radius 1, or the rectangle's corners, let static
  /// points through: table2_cuboids3 -0.44 on seeds 1-5). Set on seeds 1-5: table2_cuboid 91.11 ->
  /// 91.31 %, terrain +0.14, crowd +0.13, the rest unchanged (margin 0.3 m, 2 or 3 images, radius
  /// 3 the same or smaller gains). Seeds 6-10: pedestrians +0.23; seeds 11-15: pedestrians +0.16;
  /// avia preset: table2_cuboid +0.60; 2 m/s: terrain +1.0, pedestrians +0.34; nothing lower and no
  /// new false report in the static scenes. 0 disables it.
  int empty_radius = 2;
  int empty_images = 3;
  double empty_range_margin = 0.5;  ///< m
};

/// dynobs method: object-level decisions (decision.hpp). Each frame, a cluster's two point tests
/// are read as a log-likelihood ratio of "moving" against "static": a test with n judged points of
/// which k passed scores k ln(p_m/p_s) + (n-k) ln((1-p_m)/(1-p_s)). The frame score is the larger
/// of the two tests' (either test may see the motion: the local plane misses surfaces sliding along
/// themselves, free space misses objects moving away), divided by `correlation` (points of one
/// cluster are not independent) and clamped to +-frame_clamp. A track sums its clusters' scores
/// (clamped to [evidence_min, evidence_max]) and is reported dynamic from evidence_on until the
/// sum falls below evidence_off.
struct DecisionConfig {
  /// Per-point pass rates, measured on seeds 1-5 of the shipped scenarios. Algorithm 2 on static
  /// clusters: mean 39 / 14 / 6.7 / 2.8 % for < 10 / < 30 / < 100 / >= 100 valid points (sparse
  /// fragments look as if they moved), so p_static(n) = plane_p_static + plane_p_static_n / n; on
  /// moving actors 41-87 %. Free space: about 1 in 100,000 static points, 26-52 % of moving points;
  /// p_static is set 10x above the simulator's to allow for real pose error.
  double plane_p_static = 0.02;
  double plane_p_static_n = 3.0;
  double plane_p_moving = 0.5;
  double free_p_static = 1e-4;
  double free_p_moving = 0.2;
  double correlation = 5.0;  ///< κ: divides a cluster's summed log-likelihood ratio
  double frame_clamp = 2.0;  ///< most a single frame raises a track's evidence ...
  /// ... and lowers it while the track's box moves. The tests' "no motion" is weak evidence then: a
  /// moving object often shows none (a face sliding along itself passes neither; an object moving
  /// away passes no free-space test): 12 % of moving clusters with over 100 tested points had no
  /// free point, against 100 % of static ones, a likelihood ratio of about e^-2, not the e^-20 of
  /// 100 independent points. A box whose centre moved slower than stationary_speed over the last
  /// kin_window (at least 0.2 s of it) is stationary, and its negative scores count in full (down
  /// to -frame_clamp): a pillar passed at 2 m/s, falsely moving in two frames, is dropped at once.
  double negative_clamp = 0.5;
  double stationary_speed = 0.3;  ///< m/s
  /// s: ... judged over the last stationary_window instead, when set (at least 0.2 s of it): a
  /// walker who stops had moved within the kinematic window for 0.3-0.5 s more, so its negative
  /// scores stayed clamped and its evidence drained at negative_clamp a frame (crossing_stop_go:
  /// reported dynamic for 5 frames at each stop). The same holds for a static object reported by
  /// a false pass: once its box stands still for 0.2 s it is dropped. Set on seeds 1-5:
  /// table2_cuboid 91.11 -> 92.12 %, terrain +0.73, crossing_stop_go +0.32, the rest unchanged
  /// (0.25 s the same; 0.3 s: smaller gains; 0.15 s, which never spans 0.2 s, cost crossing 1.8).
  /// Seeds 6-10: terrain +1.28, cuboid +0.61, crossing +0.32; seeds 11-15: terrain +1.34, cuboid
  /// +0.61, crossing +0.26, crowd +0.11; avia preset: static_only 8 -> 2 false report frames,
  /// terrain +1.04, crossing +0.71, pedestrians +0.49; 2 m/s: static_only 6 -> 4, crossing +2.42,
  /// pedestrians +0.30; flown at 3 m: cuboids3 +0.41, crossing +0.48, terrain +0.27, cuboid -0.21
  /// (one frame of seed 3). No new false report anywhere. 0: the kinematic window.
  double stationary_window = 0.2;
  /// m: ... and count in full too for a dynamic track whose cluster scores -frame_clamp while its
  /// box overlaps in x and y, or lies within beside_mover_margin of, the cluster of another dynamic
  /// track that scores above 0 this frame: the motion is the neighbour's, and this track holds the
  /// static object the mover was fused with. A cuboid passing a static box joins its cluster; the
  /// box's own track takes the joined cluster and turns dynamic; once the cuboid's track takes the
  /// cuboid again, the box's track, protected by negative_clamp, stayed dynamic for 8 frames
  /// (table2_cuboid seed 6: 8 of its 12 false frames). Set on seeds 1-5: table2_cuboid 92.12
  /// -> 92.53 %, the rest unchanged (0.05 m the same; by centre distance instead of overlap, 1.5 m,
  /// a terrain cuboid turning round beside a walker lost its protection: terrain -0.09). Seeds
  /// 6-10: table2_cuboid 90.5 -> 91.5 %, cuboids3 +0.2; avia preset table2_cuboid +3.4; flown at 3
  /// m cuboids3 +1.1, crossing +0.3; seeds 11-15 and 2 m/s unchanged or higher; no new false
  /// report. < 0 disables it.
  double beside_mover_margin = 0.2;
  /// m: a dynamic track's cluster that scores below 0 and lies, in x and y, inside the box of a
  /// settled static track (never dynamic, no positive evidence, at least 0.5 s old, matched within
  /// the last 0.2 s) grown by inside_static_margin is a part of that static object: it scores
  /// -frame_clamp, in full. A mover hidden behind a box hands its track to a sliver of the box's
  /// newly seen face (9-14 points: its scores, -0.2 to -0.6, are too weak to end the track, which
  /// was reported there for 4-6 frames). Set on seeds 1-5: crossing_stop_go 89.13 -> 89.45 %,
  /// terrain 92.52 -> 92.68 %, the rest unchanged (0.05 and 0.2 m the same). Seeds 6-10: cuboids3
  /// 88.8 -> 89.6 %, pedestrians +0.3; seeds 11-15: cuboids3 +1.0, terrain +0.9, crossing +0.8;
  /// avia preset: cuboids3 +2.1, crossing +0.7, static_only 15 -> 8 false frames; flown at 3 m:
  /// terrain +1.5, pedestrians +0.9, cuboids3 +0.4, static_only 13 -> 5; nothing lower. < 0
  /// disables it.
  double inside_static_margin = 0.1;
  /// ... when only Algorithm 2 saw motion while the free-space test judged at least
  /// plane_only_tested of the cluster's points and saw none. Algorithm 2's false passes are
  /// systematic where the reference's local plane spans a corner (the bottom strip of a box face
  /// scored 25 of 28 points, the free-space test 0 of 29), so they must persist for two frames; an
  /// object coming out of occlusion, which no past ray saw, is judged by Algorithm 2 alone at once.
  double plane_only_clamp = 1.0;
  double plane_only_tested = 0.5;
  /// ... unless Algorithm 2 passed at least plane_only_release_moved points and the free-space
  /// test found at least plane_only_release_free of them free: a corner strip is a few dozen
  /// points, and a static cluster shows a free point about once in 100,000 points (see
  /// free_p_static). A terrain cuboid of 213 points passing 96, 3 of them free, in a run's third
  /// frame was held to +1 and reported a frame late in every seed. Set on seeds 1-5: MOTA
  /// table2_cuboid 91.31 -> 92.12 %, cuboids_fast_slow 96.90 -> 97.50 %, terrain 91.95 -> 92.52 %,
  /// crossing_stop_go 88.87 -> 89.13 %, the rest unchanged (20 and 30 the same; 40 and 50 without
  /// the fast_slow gain). Without the free point (release on the count alone): a static box at
  /// 2.5 m/s passed 60 of 193 points with 0 of 173 free, and fast_low_static made new false reports
  /// for 40-60 points. Seeds 6-10: table2_cuboid 89.90 -> 90.51 %, terrain +0.55, cuboids_fast_slow
  /// +0.36, crossing +0.26, cuboids3 +0.07; seeds 11-15: cuboids3 +1.39, terrain +0.70,
  /// table2_cuboid +0.61; avia preset, 2 m/s and 3 m up to +1.84 (terrain at 2 m/s); nothing lower
  /// and no new false report. plane_only_release_moved 0 disables it.
  int plane_only_release_moved = 30;
  int plane_only_release_free = 1;
  /// ... except, for a walker-sized cluster (upright and compact: kin_range_upright_height,
  /// kin_range_upright_footprint), while the free-space history's oldest depth image is younger
  /// than young_free_age (s): a walker has not yet left the test's margin (0.3 m + 2 cm per metre)
  /// of every image, so its silence is no look at all. A run's first frames: a walker at 0.7 m/s,
  /// 9.5 m out, scored +1.0 at 0.3, 0.4 and 0.5 s and was reported one frame late. Set on seeds
  /// 1-5: pedestrians 92.78 -> 93.06 %, crossing_stop_go 88.54 -> 88.87 %, terrain 91.49 ->
  /// 91.81 %, crowd +0.03, the rest unchanged. Without the walker-size gate it also gained on the
  /// cuboid scenes (cuboids3 +0.4, cuboids_fast_slow +0.6) but at 2 m/s a static box scored by
  /// Algorithm 2's corner passes at 0.3 s was reported for six frames (pedestrians -0.5), and on
  /// seeds 6-10 crowd lost 0.4; 0.4 s: a false report in fast_low_static. Seeds 6-10:
  /// crossing_stop_go +0.32, terrain +0.11, pedestrians +0.08; seeds 11-15 terrain +0.53,
  /// crossing +0.32, pedestrians +0.26; avia preset, 2 m/s and 3 m up to +0.81 (crossing at
  /// 2 m/s); nothing lower and no new false report. 0 disables it.
  double young_free_age = 0.3;
  /// ... and, when range_silence is set, while the walker-sized cluster reaches within
  /// free_only_band (m) of motion.max_range: its background lies beyond range, so the test finds
  /// nothing free on it whether it moves or not. A walker coming into range head-on (table2_
  /// pedestrians seed 2, 3.3 s) passed Algorithm 2 on 25 of 25 points with 0 of 28 free, scored
  /// the clamp's +1.0 instead of +2.0 and was reported a frame late. Set on seeds 1-5:
  /// pedestrians 94.19 -> 94.39 %, crowd +0.35, cuboids3 +0.07, crossing_stop_go +0.06, the rest
  /// unchanged; for every cluster at the range limit cuboids3 gained 0.44 but terrain lost 0.64
  /// (terrace faces). Seeds 6-10: pedestrians +0.16, crowd +0.14, cuboids3 +0.07; seeds 11-15
  /// cuboids3 +0.22, crowd +0.12, pedestrians +0.08; avia preset crowd +0.49, terrain +0.22; 2 m/s
  /// crowd +0.44, pedestrians +0.34, cuboids3 +0.28, cuboids_fast_slow +0.27; flown at 3 m
  /// cuboids3 +0.41, crowd +0.10; nothing lower and no new false report.
  bool range_silence = true;
  /// A frame lowers a track younger than free_only_age (s) by at most free_only_clamp when
  /// Algorithm 2 could judge none of the cluster's points (out of range or view at t - δ) and the
  /// cluster reaches within free_only_band (m) of motion.max_range. There an object's background
  /// lies beyond range, so the free-space test alone finds no free space on it whether it moves or
  /// not: a box sliding into range at 12 m scored -0.2 to -1.5 a frame and sat at the evidence
  /// floor when Algorithm 2 could first judge it (0.7 s of misses). Older tracks keep the full
  /// negative score (a terrace edge at the range limit, judged by the free-space test alone for
  /// 2 s, flickered dynamic without it), and so does the rest of the range (without the band, a
  /// pole entering the field of view sideways in fast_low_static was reported one frame longer).
  /// Set on seeds 1-5 (free_only_clamp 0 against frame_clamp, the old behaviour): MOTA
  /// table2_cuboid 86.3 -> 87.7 %, table2_cuboids3 82.2 -> 84.6 %, crowd 88.8 -> 89.0 %,
  /// pedestrians 91.3 -> 91.5 %, the other scenarios and the static scenes' reports unchanged.
  /// free_only_age 0.5-0.7 s and free_only_band 1-1.5 m gave the same figures.
  double free_only_clamp = 0.0;
  double free_only_age = 0.5;
  double free_only_band = 1.0;
  /// ... and so does an older track there whose observed box moved, over the kinematic window, in
  /// a way the drone's own motion does not explain (beyond_sensor_drift, kin_range_tolerance; the
  /// box not stationary). A walker walking away from the drone at the range limit shows the
  /// free-space test no free space by construction (it moves into space its own body hid), and
  /// scored -0.3 to -0.6 a frame for 2 s (crowd, seed 2). Set on seeds 1-5: table2_cuboids3 86.28
  /// -> 86.42 %, crowd +0.03, the rest unchanged; seeds 6-10 and 11-15 unchanged; avia preset
  /// cuboids3 +0.22; 2 m/s crowd +0.06; flown at 3 m crowd +0.04; no new false report anywhere.
  bool free_only_moving = true;
  double evidence_on = 1.5;
  double evidence_off = 0.5;
  double evidence_min = -2.0;
  /// A track reported dynamic for at least stopped_min_dynamic (s) that turns static keeps its
  /// evidence at or above stopped_floor for stopped_life (s), and is not held back by the stop rule
  /// (stop_speed) while its frame score is positive: a walker who stops usually walks on, and then
  /// its evidence climbed back from evidence_min (+3.5 to report it) while its filter's velocity
  /// still said it stood: crossing_stop_go's walker 3 was missed for 3 frames each time it walked
  /// on. Only a walker-sized track let go while its box stood still (stationary_window) counts as
  /// stopped: a false track beside table2_cuboid's cuboid (seed 10) otherwise came back and took
  /// the cuboid's identity (-8 points). Below evidence_off, so a stopped walker is still let go.
  /// Set on seeds 1-5 (0.0 cost table2_cuboid 0.20; 0.4 and 0.45 the same): crossing_stop_go
  /// 91.21 -> 91.95 %, crowd +0.11, the rest byte-identical. Held out: seeds 6-10 crossing +0.74,
  /// crowd +0.07; seeds 11-15 +0.81, +0.10; avia +0.67, +0.21; flown at 3 m +1.00, +0.07; 2 m/s
  /// crowd +0.06; 1.5 m/s, mixed_diag and hover_walkers byte-identical; nothing lower and no new
  /// false report.
  /// stopped_floor <= evidence_min disables it.
  double stopped_floor = 0.4;
  double stopped_min_dynamic = 1.0;
  /// m: ... and whose position went at least this far meanwhile: under 5 cm of pose noise a
  /// static pillar reported for a second came back again and again (dynobs fault study, seeds
  /// 6-8: 19.5 -> 12.1 % without it; byte-identical on the shipped scenarios).
  double stopped_min_travel = 1.0;
  double stopped_life = 3.0;
  /// ... and while so stopped, a frame of positive score in which its box stepped at least
  /// stop_by_box_step reports it again once its evidence reaches stopped_on rather than
  /// evidence_on: the first frame of a walker walking on scores +1 at most (it has moved 0.1 m),
  /// and the floor plus +1 stayed below evidence_on, so crossing_stop_go's walker 3 was missed for
  /// two frames each time it walked on, the first of them unavoidable (it had barely moved).
  /// Without the step, a dwelling crowd walker flown over at 3 m (seed 3) that swung its legs a
  /// frame before it set off was reported then. At least evidence_off. Set on seeds 1-5:
  /// crossing_stop_go 93.56 -> 94.23 %, the rest byte-identical (1.0 and 1.2 the same; 1.4 takes
  /// the floor and one frame of +1). Held out: crossing seeds 6-10 +0.60, 11-15 +0.54 (crowd
  /// +0.03), avia preset +0.27, flown at 3 m +0.28; 1.5 and 2 m/s, mixed_diag and hover_walkers
  /// byte-identical; nothing lower and no new false report. evidence_on disables it.
  double stopped_on = 1.4;
  double evidence_max = 4.0;  ///< bounds how long a stopped object stays dynamic
  double spawn_score = 0.5;   ///< a cluster with this frame score starts a track ...
  /// ... or every cluster does: every object then has a history before it first shows motion (a
  /// far walker's weak evidence adds up from its first frame, a static box's spurious frame is
  /// outweighed by its past). Tracks are deleted only when lost for t_d; tracks that never showed
  /// motion (evidence <= 0) are not reported.
  bool track_all = true;
  /// Kinematic evidence: a face sliding along itself far from any background passes neither point
  /// test, but its box translates rigidly. When a track's observed box moved by at least
  /// kin_displacement (m) over the last kin_window (s), both of its ends along the motion moved by
  /// at least half of that, and its length and height changed by at most kin_size_tolerance (m) —
  /// a static object's box only drifts when its visible part grows or shrinks — the frame scores
  /// kin_score instead of a negative test score. kin_score = 0 disables it.
  /// 0.4 s and 0.2 m were tried with the centre correction off: up or equal on every scenario over
  /// seeds 1-5 and 6-10 (terrain +1.1 / +0.5), but flown at 3 m instead of 2 m (untuned) they gave
  /// fast_low_static 24 -> 52 false report frames and crossing_stop_go -2.2, terrain -2.4,
  /// table2_cuboid -1.7, so they were not kept.
  double kin_window = 0.5;
  double kin_displacement = 0.3;
  double kin_size_tolerance = 0.4;
  double kin_score = 0.5;
  /// ... only when Algorithm 2 could judge at least this fraction of the cluster's points: a box
  /// cut by the edge of the field of view (the visible stretch of a long kerb seen from a drone
  /// flying along it) translates rigidly with the drone (terrain scene: 17 false frames).
  double kin_judged = 0.5;
  /// ... and only for a cluster of at least kin_min_points points: the visible stretch of a thin
  /// terrace face a few points wide slides with the drone (found on seeds 6-10 of the terrain
  /// scene: tracks of 5-20 ground points held dynamic for seconds by kinematic evidence alone).
  /// Set on seeds 1-5: MOTA table2_cuboids3 80.7 -> 82.2 %, terrain 80.8 -> 87.1 %, the other
  /// shipped scenarios unchanged; every value from 15 to 30 gives the same figures. 0 disables it.
  int kin_min_points = 20;
  /// Kinematic evidence at the range limit. A cluster reaching within free_only_band of
  /// motion.max_range is judged by neither point test while it stays there (its old position was
  /// out of range, its background is beyond range): a cuboid keeping pace 11.8 m ahead of the drone
  /// was missed for 1.7 s in every run of table2_cuboids3. Its box's rigid translation counts
  /// (kin_score), whatever the judged fraction, when the cluster has at least kin_range_min_points
  /// points and the box's horizontal displacement over the window lies farther than
  /// kin_range_tolerance (m) from every displacement the drone's own gives the part of a static
  /// surface inside the range sphere (the circle with diameter [0, drone displacement]:
  /// beyond_sensor_drift). Thin terrace faces of fewer points at the range limit move faster than
  /// that model allows (terrain -11 points with 5 points, -1.1 with 10 or 12), so the point floor
  /// stays. Set on seeds 1-5: MOTA crowd 88.9 -> 89.2 %, pedestrians 92.3 -> 92.4 %, cuboids3 86.1
  /// -> 86.2 %, nothing lower (tolerance 0.05: terrain -0.6; 0.15: smaller gains). Seeds 6-10:
  /// crowd 86.2 -> 87.4 %, pedestrians 89.7 -> 90.2 %, cuboids3 82.7 -> 83.0 %, nothing lower;
  /// with the avia preset, at 2 m/s, flown at 3 m and on seeds 11-15 nothing lower either (terrain
  /// at 3 m +2.4, crowd at 2 m/s +1.3). 0 disables it.
  double kin_range_tolerance = 0.1;
  int kin_range_min_points = 15;
  /// ... or kin_range_upright_min_points, when the box, now and at the start of the window, stands
  /// at least kin_range_upright_height (m) tall on a footprint of at most
  /// kin_range_upright_footprint (m) a side (decision.hpp upright_compact): a walker. The thin
  /// terrace faces that the point floor keeps out are low and long. Walkers at the range limit are
  /// seen by 5-25 points (a crowd walker of seed 3, 12 m away, by 6-26 for 1.5 s, reported 1 s
  /// late). Set on seeds 1-5: crossing_stop_go 87.70 -> 88.03 %, crowd 89.34 -> 89.51 %, the rest
  /// unchanged (3-8 points, heights from 1.0 m and footprints to 1.0 m: the same or smaller
  /// gains). Seeds 6-10: crowd 87.5 -> 88.6 %, pedestrians +0.24, crossing_stop_go +0.26; seeds
  /// 11-15 crossing +0.3; avia preset crossing +0.6; 2 m/s crossing_stop_go +2.4; flown at 3 m
  /// crossing +0.3; nothing lower and no new false report. 0 disables it.
  int kin_range_upright_min_points = 5;
  /// ... and away from the range limit too, for such a walker-sized box of at least
  /// kin_walker_min_points points whose displacement the drone's drift does not explain
  /// (kin_range_upright_tolerance): a walker going the drone's way is judged by neither point test
  /// (its new surface lies behind its old one, occluded from the old viewpoint and from every past
  /// ray), though its box translates rigidly. Flown at 2 m/s a walker 9 m ahead receding at 1.5
  /// m/s was seen in 11 frames of 10-64 points, Algorithm 2 judging 2-8 of them (all moved), and
  /// was never reported (table2_pedestrians seed 3). Set on seeds 1-5: table2_cuboid +0.20,
  /// terrain +0.22, crowd +0.04, the rest unchanged (5 points, the range limit's floor: cuboid
  /// +0.40 and terrain +0.33, but table2_cuboids3 -0.36, a 7-point sliver split off a cuboid
  /// reported beside it; 20 points: no change). Seeds 6-10: crowd +0.40; seeds 11-15: terrain
  /// +0.43, crowd +0.08; avia preset: crowd +0.04; at 2 m/s: pedestrians +1.21, terrain +0.75;
  /// flown at 3 m unchanged; nothing lower and no new false report. 0 disables it.
  int kin_walker_min_points = 10;
  /// ... and, with kin_walker_drift, that displacement must also stand out from the drift away
  /// from the range limit. Without a range cut a static object's box does not drift with the
  /// drone, and a walker going the drone's way at its speed moves exactly as a cut would: flown
  /// at 1.5 m/s (seeds 1-5), a walker of table2_pedestrians seed 3 walking beside the drone's path
  /// was missed for 18 frames. Off: pedestrians at 1.5 m/s 88.6 -> 90.1 %; seeds 1-15, the avia
  /// preset, 2 m/s and 3 m byte-identical (perception/TUNING.md). true is the old behaviour.
  bool kin_walker_drift = false;
  double kin_range_upright_height = 1.2;
  double kin_range_upright_footprint = 0.8;
  /// Such a walker-sized box at the range limit whose kinematic evidence holds, and that Algorithm
  /// 2 does not judge, scores kin_range_upright_score instead of kin_score when its box has also
  /// kept moving frame by frame for the last turn_window (at least turn_speed each frame; the
  /// turning rule's test): at evidence_on, one such frame reports it instead of three. Most misses
  /// left on walkers were such frames: seeds 1-5 of table2_pedestrians lost 32 of their 72 missed
  /// frames on walkers 10.5-12 m away, coming into range as the drone approached. Set on seeds
  /// 1-5: crowd 89.51 -> 89.88 %, crossing_stop_go 88.03 -> 88.54 %, pedestrians 92.62 -> 92.78 %,
  /// the rest unchanged. Without the frame-by-frame test crowd gained 0.8, but at 2 m/s cuboids3
  /// lost 0.4: the strip of a static box face beside a moving cuboid's shadow edge, its box
  /// jumping back and forth, was reported for three frames. Scores of 1.0 or a second consecutive
  /// frame asked for gained less (pedestrians at 2 m/s -0.5). Seeds 6-10: pedestrians +0.47,
  /// crowd +0.61, crossing_stop_go +0.45; seeds 11-15, the avia preset, 2 m/s and 3 m: up to +1.3
  /// (pedestrians at 2 m/s), nothing lower and no new false report. 0 gives kin_score.
  double kin_range_upright_score = 1.5;
  /// Such a box's displacement stands out from the drone's drift when it lies
  /// kin_range_upright_tolerance (m) from the drift circle, not kin_range_tolerance: a walker
  /// coming into range grows as it moves, and its box centre lags (a crowd walker of seed 1
  /// crossing at 1 m/s, 11.7 m away, moved its box 0.23 m in 0.3 s, 0.08 m from the circle of the
  /// drone's 0.3 m, and was missed for six frames). Set on seeds 1-5 with the rule above: crowd
  /// 89.88 -> 90.66 % (0.03: 90.73 %), the rest unchanged; seeds 6-10 crowd +0.36, 11-15 +0.08,
  /// avia preset +0.89, flown at 3 m +0.93; at 2 m/s cuboids3 +0.42, pedestrians +0.20; nothing
  /// lower and no new false report.
  double kin_range_upright_tolerance = 0.05;
  /// The one-frame rule (kin_range_upright_score) also holds for a box of kin_range_min_points,
  /// whatever its footprint, that stands at least kin_range_tall_height (m) tall now and at the
  /// start of the window: a cuboid coming into range. The terrace faces that outrun the drift model
  /// there are 0.6-0.8 m tall (without the height test terrain lost 2.2 on seeds 1-5, while
  /// table2_cuboid gained 1.0 and table2_cuboids3 3.7, the latter from a 0.9 m cuboid seen as a low
  /// corner). Set on seeds 1-5: table2_cuboid 88.48 -> 89.49 % (0.9 m the same; 1.2 m: +0.6), the
  /// rest unchanged. Seeds 6-10: cuboid +1.6; seeds 11-15 cuboid +1.4; avia preset, 2 m/s and 3 m
  /// unchanged; no new false report. 0 disables it.
  double kin_range_tall_height = 1.0;
  /// Before the kinematic window opens (0.6 kin_window), such a tall box that Algorithm 2 judged
  /// for less than kin_judged of its points scores kin_range_upright_score when its box translated
  /// rigidly by at least kin_early_displacement (m) over at least kin_early_span (s). A cuboid that
  /// came into range or into view was reported a frame late at each entry: table2_cuboid missed
  /// its frames 16-18 and 71-73 in every seed of 1-5, at 41-105 points, judged by nobody (its old
  /// position was out of range) and contradicted by the free-space test (a face sliding along
  /// itself). The judged fraction keeps out a static box at the range limit, fully judged by
  /// Algorithm 2, whose cut slid 0.28 m in 0.2 s (table2_cuboid seed 3: four false frames without
  /// it); requiring the box to keep moving frame by frame as well cost cuboids3 0.15, and letting
  /// the smaller walker-sized boxes (kin_range_upright_min_points) in cost pedestrians 0.5 and
  /// crossing_stop_go 0.3. Set on seeds 1-5 (0.15 m; 0.2 m gave the same but cuboids3 -0.15):
  /// table2_cuboid 89.49 -> 90.30 %, cuboids_fast_slow +0.36, cuboids3 +0.15, crowd +0.07, the
  /// rest unchanged. Seeds 6-10: cuboid 88.89 -> 89.90 %, fast_slow +0.48, crowd +0.46, crossing
  /// +0.13, pedestrians +0.08; seeds 11-15: cuboid +1.0, terrain +0.6, pedestrians +0.3; avia
  /// preset, 2 m/s and 3 m: up to +0.2, nothing lower and no new false report. 0 disables it.
  double kin_early_span = 0.2;
  double kin_early_displacement = 0.15;
  /// A tall box's first box in the window may be the object's top only: a drone flying above cuts
  /// an object coming into range at its bottom first, and the box grows downwards (table2_cuboid
  /// seed 5: 0.96 m tall at birth, 1.41 m three frames later, so its height "changed" beyond
  /// kin_size_tolerance and the cuboid was missed for four frames). When the two tops agree within
  /// kin_range_top_tolerance (m), the tall-box rules compare the first box as if it reached down
  /// as far as the current one (decision.hpp with_bottom_of). Applied to every box at the range
  /// limit whatever its height, in every kinematic rule, it cost terrain 1.4 on seeds 6-10.
  /// Set on seeds 1-5 (0.05 and 0.2 m the same): table2_cuboid 90.30 -> 91.11 %, cuboids3 +0.44,
  /// the rest unchanged. Seeds 6-10: cuboids3 +0.58; seeds 11-15: cuboids3 +0.29, crowd +0.11;
  /// avia preset crowd +0.04; 3 m crossing_stop_go +0.2; 2 m/s unchanged; nothing lower, no new
  /// false report. 0 disables it.
  double kin_range_top_tolerance = 0.1;
  /// A walker coming into range is a sliver at first (6-13 points, 0.1-0.2 m wide) and grows at
  /// its leading end as it walks, so its box fails the rigid-translation test against the
  /// window's first box for three to five frames: its trailing end lags, its length grows
  /// (table2_pedestrians seed 4, a walker crossing 12 m away: 6, 13, 29, 32 points, missed five
  /// frames). With kin_entry, a walker-sized box at the range limit (kin_range_upright_*) that
  /// Algorithm 2 does not judge and that no rule above reported is also compared with each older
  /// box of the window, oldest first, at least kin_early_span old: walker-sized too, moved
  /// beyond the drift (kin_range_upright_tolerance) by kin_early_displacement per kin_early_span,
  /// its leading end by half of that and its trailing end by kin_entry_trailing of it, length and
  /// height within kin_size_tolerance. One such frame scores kin_range_upright_score. The box
  /// must be lower than kin_entry_max_height (m) then and now (a 2.5 m static slab at the range
  /// limit in static_only, every seed), at least kin_entry_min_depth (m) deep now (the face of a
  /// wall, 0.08 m, in table2_cuboid seed 3) and of at least kin_entry_min_points points (a
  /// 5-point box of a static face at 2 m/s, table2_cuboids3 seed 4). Set on seeds 1-5:
  /// crowd 91.85 -> 92.32 %, crossing_stop_go 90.16 -> 90.55 %, pedestrians 94.86 -> 95.14 %,
  /// the rest unchanged. A trailing share of 0 gained more there (+0.59, +0.52, +0.40) but,
  /// flown at 3 m (untuned), reported static poles growing into range from the top: static_only
  /// 2 -> 17 false frames; their trailing end stays put, a walker's moves. Seeds 6-10: crowd
  /// +0.54, crossing +0.45; seeds 11-15: pedestrians +0.84, crowd +0.48, crossing +0.45; avia
  /// preset, 2 m/s and 3 m: up to +0.99 (pedestrians at 2 m/s), nothing lower and no new false
  /// report. See perception/TUNING.md.
  bool kin_entry = true;
  double kin_entry_trailing = 0.25;
  double kin_entry_max_height = 2.2;
  double kin_entry_min_depth = 0.15;
  int kin_entry_min_points = 6;
  /// A track older than stop_age (s) whose filtered horizontal speed is below stop_speed (m/s) is
  /// not reported dynamic (it stopped: the ground truth calls an object moving above 0.2 m/s).
  double stop_speed = 0.25;
  double stop_age = 0.5;
  /// ... nor is a walker-sized one (kin_range_upright_height, kin_range_upright_footprint) whose
  /// box stopped: the filter's velocity takes 0.5-0.8 s to decay after a stop, and a walker's legs
  /// keep moving for 0.4 s as its stride closes, so its points still pass the motion tests
  /// (crossing_stop_go's walker 3 was reported for 4 and 8 frames after two of its stops, 12 false
  /// frames of the 27 errors of its seed 1). The box stopped when the median of its centres over
  /// the last stationary_window lies within stop_by_box_speed (m/s) x stationary_window of the
  /// median over the window before (medians: the swinging legs move the box by up to 0.1 m frame to
  /// frame around a stop), its last step was shorter than stop_by_box_step (m) (a walker turning
  /// round at v has its two medians within v x 0.1 s of each other around the turn, but steps at v:
  /// 0.04 m keeps a margin below the slowest shipped walkers, 0.5 m/s; 0.05 m gained 0.13 more on
  /// crossing_stop_go), and the newer window's median point count holds stop_by_box_points of the
  /// older one's (a walker going out of sight leaves a box pinned at the occluder's edge too, but
  /// loses its points: table2_pedestrians seed 1, 48 -> 17 points in 0.3 s; 0.5 and 0.8 measured
  /// the same on seeds 1-5, but without the step test 0.5 let that walker go, and seed 5's at
  /// 1.5 m/s). It then stays stopped while the medians
  /// do (a walker passing in front of a stopped one hides most of it for a few frames: without the
  /// hold, crossing_stop_go +0.88 instead of +1.54 on seeds 1-5). The turning rule
  /// (turn_recent_window) does not hold it back: the settling legs look like a walker turning.
  /// Boxes that are not walker-sized are left out: the 0.3 m/s cuboid of cuboids_fast_slow moves
  /// about as far in 0.2 s as a standing walker's box jitters. Set on seeds 1-5:
  /// crossing_stop_go 92.01 -> 93.56 % (every seed), crowd +0.14, the rest byte-identical (speed
  /// 0.3: terrain -0.09; step 0.03: +1.28). The sixteenth session's version replaced one, off by
  /// default, that asked every box of the window to lie within stationary_speed x 0.2 s of the
  /// last: it let go a walker at 0.7 m/s turning round (table2_pedestrians seeds 6-10 -0.08, 1.5
  /// m/s -0.14) and, as the swinging legs rarely let every box pass, gained less. Held out: seeds
  /// 6-10 crossing +1.54 and crowd +0.30, 11-15 +1.54 / +0.13, avia preset +1.00 / +0.11, flown at
  /// 3 m +2.14 / +0.11, 1.5 m/s +1.14 / +0.02; 2 m/s, mixed_diag and hover_walkers byte-identical;
  /// nothing lower and no new false report. false disables it.
  bool stop_by_box = true;
  double stop_by_box_points = 0.8;
  double stop_by_box_speed = 0.25;  ///< m/s
  double stop_by_box_step = 0.04;   ///< m
  /// ... unless the track was reported dynamic and its observed box kept moving over the last
  /// turn_window (s): at turn_speed (m/s) or faster, every frame of the way in that direction, with
  /// both of its ends (decision.hpp ends_follow). A walker turning round reverses at once, while
  /// the filtered velocity passes through zero over about five frames: a walker of
  /// table2_pedestrians (seed 5) seen by 180 points was reported stopped for three frames. Only a
  /// track already reported stays reported; the steps and the ends keep out a track left on a
  /// static box by the object it was fused with (its box jumps back once, then stands) and the
  /// shrinking sliver of a face (one end moves). Set on seeds 1-5: terrain 90.2 -> 91.5 %,
  /// pedestrians 92.4 -> 92.6 %, crossing_stop_go 87.5 -> 87.7 %, crowd +0.1, nothing lower
  /// (0.1-0.3 s and 0.3-0.5 m/s gave the same or smaller gains). Without the step test, flown at
  /// 3 m, table2_cuboids3 -0.2; without the ends, with the avia preset, table2_cuboids3 -0.1
  /// (table2_cuboid -1.0 with neither).
  /// turn_window 0 disables it.
  double turn_window = 0.2;
  double turn_speed = 0.3;
  /// ... and a walker-sized track (upright_compact with kin_range_upright_height and
  /// kin_range_upright_footprint) whose filtered horizontal speed reached turn_recent_speed (m/s)
  /// within the last turn_recent_window (s) is not stopped either while its last frame still
  /// scored for motion (score > 0). A walker turning round reverses at once; its box rarely
  /// passes the turn_window test (its ends swing with the legs: table2_pedestrians seed 5, a
  /// walker seen by 174-193 points, was reported stopped for three frames), but its points go on
  /// passing Algorithm 2. The speed memory keeps it to tracks that were really moving: without it
  /// a static walker-sized object once reported stayed reported (flown at 3 m: static_only 5 -> 10
  /// false frames; at 2 m/s fast_low_static 0 -> 5), and without the walker-size gate a thin
  /// sliver of a box did (static_only seeds 4-5). Set on seeds 1-5: pedestrians 93.48 -> 93.94 %,
  /// crowd +0.04, the rest unchanged (window 1.0 s and speed 0.4 m/s the same; 0.3 s: +0.37;
  /// 0.6 m/s: crowd unchanged). Seeds 6-10: pedestrians +0.08; seeds 11-15: pedestrians +0.24,
  /// terrain +0.11, crowd +0.08; avia preset pedestrians +0.45, terrain +0.08; 2 m/s pedestrians
  /// +0.20, crowd +0.17; flown at 3 m pedestrians +0.14; nothing lower and no new false report.
  /// turn_recent_window 0 disables it.
  double turn_recent_speed = 0.5;
  double turn_recent_window = 0.5;
  /// s: a run's first frames, before any cloud is old enough to be Algorithm 2's reference
  /// (motion.delta_min_factor δ), judge a body against the newest cloud at least startup_age old,
  /// with the distance threshold of δ (d > l_NN δ, not l_NN δ': the same 6 cm, so only faster
  /// motion passes). A walker in view from the first frame was reported at the third (0.3 s) and
  /// missed at the second in every seed of table2_pedestrians, and so was table2_cuboids3's
  /// widest cuboid in every seed. The body: at least startup_min_depth (m) deep (upright_body),
  /// and walker-sized (kin_range_upright_height, kin_range_upright_footprint) or of at least
  /// startup_min_points points. Without the depth a thin pole seen by the AVIA rosette passed 13
  /// of its 32 points against the 0.1 s cloud (4 of 32 at 0.2 s) and was reported at once
  /// (tilted_static_avia seed 3); without the size, flown at 3 m, a 20-point fragment of a static
  /// box passed 9 of 19 and its head start made two false frames in static_only 1.3 s later (30
  /// and 50 points gave the same figures; the point floor alone, for walkers too, cost crowd 0.07
  /// at 2 m/s). Set on seeds 1-5 for walker-sized bodies first: pedestrians 93.94 -> 94.19 %,
  /// terrain +0.63, crossing_stop_go +0.32, crowd +0.06, the rest unchanged (seeds 6-10:
  /// pedestrians +0.23, crossing +0.32, terrain +0.33, crowd +0.26); then, with
  /// decision.range_silence, the other bodies of startup_min_points: cuboids3 91.39 -> 91.68 %,
  /// terrain +0.57 (seeds 6-10: cuboids3 89.71 -> 90.00 %, terrain +0.52; seeds 11-15 cuboids3
  /// +0.36, terrain +0.70; 2 m/s cuboids_fast_slow +2.70; flown at 3 m cuboids3 +0.57, terrain
  /// +0.76). Nothing lower anywhere and no new false report. 0 disables it.
  double startup_age = 0.1;
  double startup_min_depth = 0.2;
  int startup_min_points = 30;
  /// m: Algorithm 2's validity check 1 (in the FOV at t - δ) also needs the point this much inside
  /// the maximum range then: a wall coming into range is sparse there, and its first returns have
  /// no neighbours in the reference (its plane test passed 12 of 24 points of a wall at 12 m, and
  /// such walls were every dynamic report of static_only). 0.3 m removed them all; 1 m also delayed
  /// every obstacle coming into range (mean latency 0.55 -> 0.97 s, seeds 1-5).
  double range_margin = 0.3;
  /// s: lost tracks are reported (predicted) for this long (replaces tracker.report_lost): most
  /// lost tracks are objects that went behind an occluder, which scoring does not count, and a
  /// track lost because its cluster split off is wrong at once (0.3 gave 4x the false positives).
  double report_lost = 0.1;
  /// m/s: a dynamic (evidence_on reached, evidence_off not yet) walker-sized track (upright_compact
  /// with kin_range_upright_height and kin_range_upright_footprint) that is lost reaches, after the
  /// association within tracker.gate, the clusters left unmatched within gate + lost_gate_growth x
  /// the time it has been lost beyond report_lost (while it is still reported the gate stays: at
  /// once, it gave 2 false frames at 2 m/s, pedestrians seed 4, -0.4). A walker may turn while
  /// hidden: one coming out from behind a box 0.9 s later was 1.02 m from its track's prediction,
  /// started a second track and was missed for 6 frames until that track turned dynamic
  /// (table2_pedestrians seed 3). Only leftovers take part, so a lost track never takes a cluster
  /// from a track within the normal gate (in one assignment over the wider gates, walkers swapped
  /// identities: terrain -0.9), and only walker-sized tracks grow their gate (a cuboid's track,
  /// lost while fused with a box, took the cuboid back from the box's track, which stayed dynamic:
  /// table2_cuboid -3.6). Set on seeds 1-5: pedestrians 93.06 -> 93.48 %, the rest unchanged (0.3
  /// and 0.5 the same, 0.7 and 1.0: false reports in pedestrians seed 2). Seeds 6-10: pedestrians
  /// +0.53, cuboids3 +0.51; avia preset pedestrians +0.34; seeds 11-15, 2 m/s and flown at 3 m
  /// unchanged; no new false report anywhere. 0 disables it.
  double lost_gate_growth = 0.3;
  /// s: such a track (dynamic, walker-sized) is deleted only when lost for this long, not
  /// tracker.t_d; its grown gate stops growing at t_d. A walker hidden behind a box for 1.0-1.5 s
  /// came out after its track was deleted and was missed while a new track gathered evidence
  /// (table2_pedestrians seeds 1, 3, 4). With the gate growing on, a walker's track lost for
  /// 1.9 s took the cluster of a wall at the range limit (seed 10: 4 false frames). Set on seeds
  /// 1-5: pedestrians 94.39 -> 94.86 %, the rest unchanged (2.5 and 3 s the same; 1.5 s: +0.23).
  /// Seeds 6-10: pedestrians +0.23; seeds 11-15: crowd +0.57, pedestrians +0.16; avia preset
  /// pedestrians +0.20; flown at 3 m pedestrians +0.31; 2 m/s unchanged; nothing lower and no
  /// new false report. A value at most tracker.t_d disables it.
  double walker_lost_life = 2.0;
  /// s: a dynamic track deleted (tracker.t_d) after it was last seen reaching the range limit is
  /// remembered this long as a ghost moving on at its last velocity. An object that goes out of
  /// range comes back at the range limit, where neither point test judges it, and often receding,
  /// where the free-space test cannot (its points lie behind its old returns): the 1.5 m cuboid of
  /// table2_cuboids3 left the range ahead of the drone and came back 1.7 s later, missed for about
  /// 1.4 s in every seed. A track started at the range limit within tracker.gate +
  /// ghost_gate_growth x (time since the ghost was last seen) of a ghost's prediction takes that
  /// ghost (each ghost once) and, once it has been observed for ghost_span (s), scores evidence_on
  /// if its box moved along the ghost's velocity by at least ghost_follow x the ghost's speed x
  /// that span: a static surface coming into range near where a mover left does not move with it.
  /// Set on seeds 1-5: table2_cuboids3 87.01 -> 91.31 %, the rest unchanged (life 1.5-3 s, follow
  /// 0.3-0.7 and growth 1.0 m/s the same; growth 0.3 m/s missed the cuboid; a span of one frame
  /// judged the box's first step, which its growth into view blurs, and gained nothing). Seeds
  /// 6-10: cuboids3 84.2 -> 88.5 %; seeds 11-15 +4.5; avia preset +4.4; flown at 3 m +3.7; nothing
  /// lower and no new false report. Granted at once, without the motion check, it cost pedestrians
  /// seed 7 four false frames (a pole near where a walker was last seen) and terrain flown at 3 m
  /// four (a wall coming into range). ghost_life 0 disables it.
  double ghost_life = 2.0;
  double ghost_gate_growth = 0.5;  ///< m/s
  double ghost_span = 0.2;
  double ghost_follow = 0.5;
  /// s: a track matched only to clusters without motion evidence for this long is deleted (longer
  /// than t_d, so an obstacle that stops and walks on keeps its identity).
  double static_lifetime = 3.0;
  /// Ground-bound output: tracks are reported with v_z = 0. The obstacles stand on the ground (the
  /// boxes are upright and ground-bound, obb.upright), so a vertical velocity is the box centre's
  /// height following the visible part (legs, then torso) and was near tracker.max_vertical_speed
  /// in many frames. Only the reported velocity changes; the filter keeps its clamped v_z, so
  /// detection and association are untouched (Table 2 identical: the filter's clamp at 0.1 or 0
  /// instead cost table2_cuboid 4 MOTA points, seeds 1-5). table3_wall_walker velocity error,
  /// seeds 1-5: 0.185 -> 0.160 m/s; Table 2 velocity error lower on every scenario (pedestrians
  /// 0.489 -> 0.469, crowd 0.216 -> 0.191).
  bool horizontal_velocity = true;
  /// A walker-sized track (its filtered box upright and compact: kin_range_upright_height,
  /// kin_range_upright_footprint) is reported with the velocity of a constant-velocity filter on
  /// its cluster's centroid (tracker.sigma_position, tracker.accel_noise, tracker.
  /// init_velocity_from_two) instead of its box filter's. A walker's box follows the swinging
  /// limbs (table3_wall_walker: box lengths 0.43-0.85 m frame to frame, box-centre steps of 0 to
  /// 0.27 m at a steady 0.15 m a frame), its centroid much less; a rigid cuboid's box is steadier
  /// than its centroid, which follows the visible faces (all tracks on the centroid: table2_cuboid
  /// with the avia preset 0.298 -> 0.329 m/s, cuboids_fast_slow at 2 m/s 1.060 -> 1.077). Only the
  /// reported velocity changes: detection, association and the boxes are untouched (Table 2 MOT
  /// counts identical). table3_wall_walker velocity error, seeds 1-5: 0.139 -> 0.102 m/s (seeds
  /// 6-10: 0.143 -> 0.100); Table 2 velocity error, seeds 1-5: pedestrians 0.448 -> 0.419, crowd
  /// 0.163 -> 0.142, crossing_stop_go 0.214 -> 0.199, terrain 0.184 -> 0.175, the cuboid scenes
  /// within 0.001 (README, Results).
  bool centroid_velocity = true;
  /// Algorithm 2 on collinear neighbours (middle/largest eigenvalue below motion.degenerate_ratio:
  /// a thin pole, a terrace edge, one stroke of the rosette) measures the distance to their line,
  /// not to the nearest of them (the paper's fallback). A pole at 10 m is sampled every 5-10 cm,
  /// so its points lie that far from the nearest old ones though it has not moved: a 3 m pole
  /// passed Algorithm 2 in two frames of most runs at 2 m/s. First measured with the centre
  /// correction on (seeds 1-5): static_only 2 -> 0 false report frames, fast_low_static 8 -> 5,
  /// terrain 87.1 -> 88.9 %, but table2_cuboid 87.7 -> 86.3 % (seed 1: the cuboid's track took the
  /// cluster of the static box it slides along for six frames), so it stayed off. With the centre
  /// correction off (decision.center_correction) that cost is gone. Seeds 1-5: static_only 2 -> 0,
  /// fast_low_static 3 -> 0, terrain 88.2 -> 90.2 %, table2_cuboid 87.5 -> 87.7 %, pedestrians
  /// 92.1 -> 92.3 %, crossing_stop_go 87.4 -> 87.5 %, the rest unchanged. Seeds 6-10: static_only
  /// 2 -> 0, terrain 87.8 -> 89.1 %, pedestrians 89.5 -> 89.7 %, nothing lower. avia preset (seeds
  /// 1-5): fast_low_static 5 -> 1, cuboid +0.8, nothing lower; 2 m/s: fast_low_static 6 -> 0,
  /// static_only 10 -> 9, but cuboids3 76.8 -> 75.9 %. Only-vertical lines gave the same cuboid
  /// cost as all lines without the terrain gain (first measurement).
  bool line_distance = true;
  /// m: Algorithm 2 on collinear neighbours first searches again within this radius (the 27 grid
  /// cells of motion.search_radius around the point, so radii beyond twice search_radius see no
  /// more) and fits the plane to those neighbours if there are more of them; only if they are
  /// collinear too does line_distance apply. At range one stroke of the pattern crosses a face in
  /// 0.3 m: a point of the next stroke lies 0.1-0.25 m off that line, on the face, and passed
  /// Algorithm 2 though the face had not moved. Flown at 3 m, the face of a 2 m box 9 m ahead did
  /// so for 20-28 of its 100 points frame after frame, and was reported dynamic (fast_low_static:
  /// 22 false frames over seeds 1-5), as were terrain steps. Set on seeds 1-5 flown at 3 m
  /// (drone.altitude=3): fast_low_static 22 -> 2 false frames, static_only 5 -> 2, terrain 86.2
  /// -> 94.6 %, table2_cuboid +3.5, cuboids3 +2.0, pedestrians +0.2, crossing +0.3 (0.45 m: terrain
  /// 91.9 %). Its cost is what the false passes had been lending to moving faces: at the default 1
  /// m/s and 2 m, seeds 1-5, table2_cuboid 92.53 -> 90.91 % (seed 1: 8 false frames; the cuboid's
  /// track holds a sliver of the static box it hides behind, where the false passes had earlier
  /// turned the box's own track uncertain and so kept it from that sliver), terrain -0.20; flown at
  /// 2 m/s, table2_cuboid -1.7 (one frame later in 4 of 5 seeds). The README's "Results" gives
  /// seeds 6-10 and the other conditions. 0 disables it.
  double collinear_search_radius = 0.6;
  /// The tracker's centre correction (tracker.center_correction, the paper's c~ = c - (s_k - s_c)/2
  /// read away from the sensor) for the dynobs method. Off: its boxes are upright and stand on the
  /// local ground (obb.upright), so a short box is already extended down to the ground, and the
  /// correction's sign is a guess for an axis across the line of sight (a walker cut by an
  /// occluder or the edge of the view grows at one end, not "away from the sensor"), which biased
  /// the centre by up to half the size deficit. Measured on seeds 1-5 (on against off): MOTA
  /// table2_pedestrians 91.5 -> 92.1 %, table2_cuboids3 84.6 -> 86.1 %, cuboids_fast_slow 95.4 ->
  /// 96.6 %, terrain 87.1 -> 88.2 %, crossing_stop_go 86.8 -> 87.4 %, table2_cuboid 87.7 -> 87.5 %,
  /// crowd 89.0 -> 88.9 %; fast_low_static 8 -> 3 false report frames; table3_wall_walker position
  /// error 0.114 -> 0.100 m, velocity error 0.160 -> 0.139 m/s. Keeping it for axes within 25 deg
  /// of the line of sight only, or dropping it only for the vertical axis, cost table2_cuboid 2.6-3
  /// points (more false positives). Seeds 6-10: cuboid 81.8 -> 86.3 %, five more scenarios up by
  /// 0.4-1.1, fast_low_static 4 -> 0, Table 3 0.114 -> 0.098 m; pedestrians 89.8 -> 89.5 %. At
  /// 2 m/s (seeds 1-5) every scenario gains (static_only 25 -> 10 false frames); with the avia
  /// preset cuboid 85.0 -> 83.8 % and static_only 9 -> 15 false frames; flown at 3 m (untuned)
  /// terrain 84.8 -> 80.1 % and cuboid 84.8 -> 83.1 %, fast_low_static 49 -> 24 false frames
  /// (README, Results and Limitations).
  bool center_correction = false;
  /// Point labels follow the object decisions: every point of a cluster whose track is reported
  /// dynamic is dynamic, every other cluster point static (false: each cluster's own frame score).
  bool labels_from_objects = true;
};

/// §3.3: oriented bounding boxes.
struct ObbConfig {
  double min_size =
      0.05;  ///< floor on every edge (m): 1-3 points or collinear points give a sane box
  /// dynobs method: upright boxes standing on the local ground (fit_upright_box). Pedestrians and
  /// carts are ground-bound; a box of only the visible top of a walker behind an obstacle had its
  /// centre 0.6 m too high.
  bool upright = true;
  double to_ground_max = 1.5;  ///< m: farthest the lowest point may be above the ground
};

/// §3.3: Kalman tracking of the OBBs.
struct TrackerConfig {
  double gate = 1.0;  ///< m: max distance between a box centre and a predicted centre
  double t_d = 1.0;   ///< t_d (s): a track lost for longer is deleted
  /// Measurement noise of the box centre (m): 0.2, since partial views move a box's centre by tens
  /// of cm (0.1 gave a larger Table 3 velocity error: 0.170 vs 0.127 m/s at q_a = 0.3, 3 seeds).
  double sigma_position = 0.2;
  double sigma_rotation = 0.2;  ///< measurement noise of the box orientation (rad)
  /// White-acceleration spectral density q_a (m^2/s^3): 0.3, walkers and cuboids change velocity
  /// slowly; it halved the Table 3 velocity error against 1.0 (0.234 -> 0.127 m/s, 3 seeds)
  /// without costing Table 2 MOTA.
  double accel_noise = 0.3;
  double angular_accel_noise = 1.0;      ///< white angular-acceleration density q_alpha (rad^2/s^3)
  double init_sigma_velocity = 2.0;      ///< initial velocity std (m/s)
  double init_sigma_angular = 1.0;       ///< initial angular velocity std (rad/s)
  double max_rotation_innovation = 0.6;  ///< rad: larger orientation jumps update position only
  bool center_correction = true;         ///< c~ = c - (s_k - s_c)/2 (away from the sensor)
  double size_tolerance = 0.15;          ///< m: a size deficit larger than this is "significant"
  double size_grow_rate = 0.3;           ///< filtered size: gain when the observation is larger
  double size_shrink_rate = 0.03;  ///< ... and when it is smaller (partial views shrink boxes)
  // ---- Additions to the paper's §3.3 (not in the paper; documented readings, see tracker.hpp).
  /// Track confirmation: a track is reported Dynamic only after it was matched to a moving
  /// (dynamic/uncertain) cluster in this many frames (the birth frame counts); before that it is
  /// reported Uncertain. Trades confirm_hits-1 frames of latency for fewer one-off false positives.
  int confirm_hits = 3;
  /// Velocity initialisation: at the second observation v = (c_2 - c_1) / (t_2 - t_1) instead of
  /// the KF's partial update from v = 0 (the paper gives no initial velocity).
  bool init_velocity_from_two = true;
  /// Implausible states: the obstacles are ground-bound (people, carts), so |v_z| is clamped to
  /// this (m/s) after every update; a negative value disables the clamp.
  double max_vertical_speed = 0.3;
  /// The accumulated cloud spans (t - Δt, t]; a box fitted to it describes ~t - Δt/2. The reported
  /// box centre is predicted forward by this lead (s), p + v * lead, so it refers to t.
  double report_lead = 0.05;
  /// Lost tracks are reported (their predicted box) only while lost for at most this long (s);
  /// after that they keep predicting for association (until t_d) but are not reported.
  double report_lost = 0.3;
  /// Track-level hold: a confirmed track last matched to a Dynamic cluster at most hold_time (s)
  /// ago stays reported Dynamic while its clusters are labelled static/uncertain, if its filtered
  /// horizontal speed is >= hold_min_speed (m/s). Bridges single-frame static decisions of the
  /// point motion test (a flat face moving along itself) and the consistency window that follows
  /// them. hold_time = 0 disables it.
  double hold_time = 0.5;
  double hold_min_speed = 0.6;
  /// Implausible sizes: a track whose filtered box has an edge longer than this (m) (a wall
  /// segment, or an obstacle fused with a wall) is never reported Dynamic (reported Uncertain).
  /// 0 disables the check.
  double max_object_size = 4.0;
  /// dynobs method: associate boxes to tracks by a global assignment (Hungarian: the most pairs
  /// within the gate, then the least total distance) instead of greedy closest-pair-first.
  bool hungarian = true;
};

/// Every stage's configuration plus the method switch.
struct PipelineConfig {
  Method method = Method::Paper;
  AccumulationConfig accumulation;
  VoxelFilterConfig voxel;
  GroundConfig ground;
  DbscanConfig dbscan;
  MotionConfig motion;
  ObbConfig obb;
  TrackerConfig tracker;
  SplitConfig split;               ///< dynobs method only
  ShadowMergeConfig shadow_merge;  ///< dynobs method only
  FreeSpaceConfig free_space;      ///< dynobs method only
  DecisionConfig decision;         ///< dynobs method only
};

/// Name used in files and on the command line: "paper", "baseline-nn", "baseline-centroid-kf",
/// "dynobs".
const char* to_string(Method method);

/// Sets one parameter by dotted key ("dbscan.eps", "method", ...); throws std::invalid_argument
/// naming the key and the expected type/range for an unknown key or a bad value.
void set_param(PipelineConfig& config, const std::string& key, const std::string& value);

/// Every key with its current value, in a stable order (for echoing and documentation).
std::vector<std::pair<std::string, std::string>> list_params(const PipelineConfig& config);

/// Throws std::invalid_argument naming the first out-of-range field (used by Pipeline's
/// constructor).
void validate(const PipelineConfig& config);

}  // namespace dynobs
