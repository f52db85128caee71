// The whole method of §2-3 composed: accumulate -> voxel-centre filter -> RANSAC ground -> DBSCAN
// -> point-motion classification -> OBB -> Kalman tracks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "dynobs/perception/accumulation.hpp"
#include "dynobs/perception/config.hpp"
#include "dynobs/perception/consistency.hpp"
#include "dynobs/perception/free_space.hpp"
#include "dynobs/perception/ground.hpp"
#include "dynobs/perception/local_ground.hpp"
#include "dynobs/perception/motion.hpp"
#include "dynobs/perception/tracker.hpp"
#include "dynobs/perception/trajectory.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs {

/// One DBSCAN cluster of the filtered cloud and its classification.
struct Cluster {
  std::vector<int> indices;  ///< into FrameResult::cloud
  ObjectLabel label = ObjectLabel::Static;
  Obb box;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int dyn = 0;                            ///< dynamic valid points (Algorithm 2)
  int total = 0;                          ///< valid points
  int free = 0;                           ///< dynobs method: points with free-space evidence
  int free_tested = 0;                    ///< dynobs method: points the free-space test could judge
  Evidence evidence = Evidence::Unknown;  ///< dynobs method: this frame's motion evidence
  double score = 0.0;  ///< dynobs method: this frame's motion score (decision.hpp)
  /// dynobs method: reaches within decision.free_only_band of motion.max_range
  bool range_limit = false;
  int track_id = -1;  ///< track this cluster updated or started (-1: none)
  /// dynobs method: sparse points a moving track's box gathered (gather.hpp, split.gather_*); the
  /// box is that track's last observed box moved to now, not fitted to the few points.
  bool gathered = false;
};

/// Raw per-point output of the motion tests (bits), before any cluster or object decision.
enum PointEvidence : std::uint8_t {
  kPlaneTested = 1,  ///< valid for Algorithm 2 (in the FOV and not occluded at t - δ)
  kPlaneMoved = 2,   ///< Algorithm 2: d / δ' > l_NN
  kFreeTested = 4,   ///< dynobs method: judged by a past depth image
  kFreeMoved = 8,    ///< dynobs method: lies in space a past ray saw empty
};

/// Wall-clock milliseconds per stage (std::chrono::steady_clock).
struct StageTimings {
  double accumulate = 0, voxel = 0, ground = 0, cluster = 0, motion = 0, obb = 0, track = 0;
  double total = 0;
};

/// Output of Pipeline::process for one scan.
struct FrameResult {
  int index = 0;                             ///< Scan::index
  double time = 0.0;                         ///< end of the accumulation window (s)
  std::vector<Eigen::Vector3f> cloud;        ///< filtered world cloud
  std::vector<PointLabel> point_label;       ///< per cloud point
  std::vector<std::int32_t> gt_label;        ///< Scan::label of each kept point (empty if none)
  std::vector<int> cluster_id;               ///< per cloud point, -1 = none (ground or noise)
  std::vector<std::uint8_t> point_evidence;  ///< per cloud point, PointEvidence bits
  std::vector<Cluster> clusters;
  std::vector<Track> tracks;  ///< all live tracks, including lost ones
  bool ground_found = false;
  GroundPlane ground;
  bool has_reference = false;      ///< a cloud of about t - δ was available
  std::size_t dropped_points = 0;  ///< non-finite points dropped from this scan
  StageTimings timings;
};

/// Stateful per-sensor pipeline; feed scans in time order. process() runs the paper's steps in the
/// order of §2-3 around one association step; the dynobs method adds its evidence inside them.
class Pipeline {
 public:
  /// Validates the configuration (std::invalid_argument naming the field).
  explicit Pipeline(PipelineConfig config = {});
  /// Processes one scan. Throws std::invalid_argument if scan.stamp is before the previous stamp or
  /// the per-point arrays have inconsistent lengths, std::out_of_range if `sensor_poses` does not
  /// cover the scan's time span (message names the frame index and the times).
  FrameResult process(const Scan& scan, const Trajectory& sensor_poses);
  /// Forgets all state (accumulated points, ground estimate, history, tracks).
  void reset();
  /// The configuration in use.
  const PipelineConfig& config() const { return config_; }

 private:
  double check_input(const Scan& scan, const Trajectory& poses) const;
  void accumulate(const Scan& scan, const Trajectory& poses, double t, FrameResult& out);
  void filter_voxels(FrameResult& out);
  void segment_ground(FrameResult& out);
  void cluster(double t, const Trajectory& poses, FrameResult& out);
  void split_clusters(double t, FrameResult& out);
  void fit_boxes(FrameResult& out);
  std::vector<int> associate(double t, const Eigen::Vector3d& sensor, FrameResult& out);
  void gather_sparse(double t, FrameResult& out, std::vector<int>& track_of);
  void absorb_fragments(double t, const Eigen::Vector3d& sensor, FrameResult& out,
                        std::vector<int>& track_of);
  void classify_motion(double t, const std::vector<int>& track_of, FrameResult& out);
  void decide(double t, const Pose& sensor, const std::vector<int>& track_of, FrameResult& out);
  void track(double t, const Pose& sensor, const std::vector<int>& track_of, FrameResult& out);
  /// dynobs: whether a cluster point lies within decision.free_only_band of motion.max_range.
  bool reaches_range_limit(const std::vector<Eigen::Vector3f>& cloud,
                           const std::vector<int>& indices, const Eigen::Vector3d& sensor) const;
  void label_points(FrameResult& out);
  void remember(double t, const Pose& sensor, const Trajectory& poses, const FrameResult& out);
  /// dynobs: the depth image of the frame's own returns (built once, kept by remember()).
  const DepthImage& frame_image(double t, const Trajectory& poses);
  bool dynobs() const { return config_.method == Method::Dynobs; }

  PipelineConfig config_;
  Accumulator accumulator_;
  GroundSegmenter ground_;
  LocalGround local_ground_;
  MotionHistory history_;
  FreeSpaceHistory free_space_;
  ConsistencyFilter consistency_;
  Tracker tracker_;
  std::vector<Eigen::Vector3f> acc_;  // the accumulated cloud of the frame being processed
  std::shared_ptr<const DepthImage> frame_image_;  // acc_'s depth image, once built
  std::vector<std::int32_t> acc_label_;
  bool started_ = false;
  double last_stamp_ = 0.0;
  double last_time_ = 0.0;
};

}  // namespace dynobs
