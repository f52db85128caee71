// CLEAR MOT scoring (Bernardin & Stiefelhagen 2008), as used by the paper (Table 2) and
// py-motmetrics. Per frame: ground-truth objects are the moving actors with at least K visible
// points; hypotheses are the tracks labelled dynamic (and uncertain if counted). Every reported
// row is a hypothesis, including a lost track's predicted box. Matching keeps each object's last
// known correspondence if that track is present and still within T = max_dist, then assigns the
// rest by the Hungarian method (most pairs, then least total distance). A mismatch is counted in
// the frame where an object is matched to a track other than its last known one.
//   MOTA = 1 - (f_n + f_p + f_m),  f_* = count / sum over frames of GT objects
//   MOTP = mean centre distance of all matched pairs (m)
#pragma once

#include <Eigen/Core>
#include <map>
#include <vector>

#include "dynobs/eval/mot_pair.hpp"
#include "dynobs/eval/motion_error.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs::eval {

/// Scoring parameters.
struct MotOptions {
  double max_dist = 1.0;       ///< T: largest centre distance of a correspondence (m), inclusive
  int min_visible_points = 1;  ///< K: a moving actor counts as a GT object with >= K LiDAR returns
  bool count_uncertain = false;  ///< tracks labelled uncertain are hypotheses too
  /// Hypotheses left unmatched that lie within T of a moving actor with fewer than K points (an
  /// occluded obstacle a tracker may rightly predict) are neither false positives nor matches
  /// (like MOTChallenge's distractors). Static actors never absorb hypotheses.
  bool ignore_near_occluded = true;
  /// Keep every matched pair, every frame's counts and the speed series (pairs(), frames(),
  /// MotionErrors::series). False bounds the memory of a long run: pairs() and frames() then
  /// hold the last frame's only, and the series is empty; every total, error statistic and
  /// latency is the same to the last bit (they are summed as the frames come).
  bool keep_history = true;
};

/// Totals. Counting follows py-motmetrics: num_matches excludes switches, so
/// num_gt = num_matches + num_switches + num_misses and num_detections = matches + switches.
struct MotMetrics {
  double mota = 0, motp = 0;                             ///< NaN when undefined (no GT / no match)
  double miss_rate = 0, fp_rate = 0, mismatch_rate = 0;  ///< f_n, f_p, f_m
  long num_gt = 0;                                       ///< GT objects summed over frames
  long num_matches = 0;                                  ///< matched pairs that are not switches
  long num_detections = 0;                               ///< all matched pairs
  long num_misses = 0, num_fp = 0, num_switches = 0;
  long num_frames = 0;
  long num_hypotheses = 0;  ///< hypotheses summed over frames
  long num_ignored = 0;     ///< hypotheses excused by ignore_near_occluded
  long num_objects = 0;     ///< distinct GT ids that were ever GT objects
};

/// Counts of one frame.
struct MotFrameStats {
  int frame = 0;
  double time = 0;
  long num_gt = 0, num_hypotheses = 0, matches = 0, switches = 0, misses = 0, fp = 0, ignored = 0;
};

/// A GT object no hypothesis was matched to in one frame.
struct MotMiss {
  int frame = 0;
  double time = 0;
  int gt_id = 0;
  int visible_points = 0;
  Eigen::Vector3d gt_p = Eigen::Vector3d::Zero();
  /// Frames since the object last counted as a GT object (1: it did in the previous frame
  /// scored); -1 when this is the first frame it counts.
  int gap = -1;
  /// Distance to the nearest hypothesis of the frame, matched or not (m); NaN when there is none.
  double nearest = 0;
};

/// When an object first counted as a GT object.
struct FirstSeen {
  int frame = 0;
  double time = 0;
};

/// Incremental CLEAR MOT: feed frames in increasing order, read metrics at any time.
class MotAccumulator {
 public:
  /// Throws std::invalid_argument for max_dist < 0 or min_visible_points < 0.
  explicit MotAccumulator(MotOptions options = {});

  /// Scores one frame: the ground-truth objects and the tracks reported in it. Throws
  /// std::invalid_argument for a non-increasing frame or a repeated id.
  void add_frame(int frame, double time, const std::vector<GtObject>& gt,
                 const std::vector<Track>& tracks);

  /// Totals so far.
  MotMetrics metrics() const;
  /// All matched pairs, in frame order (the last frame's only without keep_history).
  const std::vector<MotPair>& pairs() const { return pairs_; }
  /// Per-frame counts, in frame order (the last frame's only without keep_history).
  const std::vector<MotFrameStats>& frames() const { return frames_; }
  /// Every miss, in frame order and by GT id within a frame (the last frame's only without
  /// keep_history).
  const std::vector<MotMiss>& misses() const { return misses_; }
  /// Position and velocity errors of every matched pair so far.
  MotionErrors motion_errors() const { return motion_.result(); }
  /// The first pair of each GT id whose track was labelled dynamic (detection).
  const std::map<int, FirstSeen>& first_dynamic() const { return first_dynamic_; }
  /// First frame each GT id counted as a GT object.
  const std::map<int, FirstSeen>& first_seen() const { return first_seen_; }
  /// The options in use.
  const MotOptions& options() const { return options_; }

 private:
  MotOptions options_;
  std::map<int, int> last_match_;  // GT id -> last matched track id
  std::map<int, FirstSeen> first_seen_;
  std::vector<MotPair> pairs_;
  std::vector<MotFrameStats> frames_;
  std::vector<MotMiss> misses_;
  std::map<int, int> last_gt_frame_;  // GT id -> last frame it counted as a GT object
  std::map<int, FirstSeen> first_dynamic_;
  MotFrameStats totals_;  // every frame's counts summed
  long num_frames_ = 0;
  MotionErrorAccumulator motion_;
  double dist_sum_ = 0;
  bool any_frame_ = false;
  int last_frame_ = 0;
};

/// True if `track` is a hypothesis under `options` (dynamic, or uncertain if counted).
bool is_hypothesis(const Track& track, const MotOptions& options);

/// Runs the accumulator over whole files' rows: the frame set is every frame present in either
/// list (a frame absent from one list has no rows there); a frame's time is taken from its GT
/// rows, else from its track rows.
MotAccumulator accumulate_mot(const std::vector<io::GtRow>& gt,
                              const std::vector<io::TrackRow>& tracks, const MotOptions& options);

/// CLEAR MOT totals over whole files' rows (see accumulate_mot).
MotMetrics score_mot(const std::vector<io::GtRow>& gt, const std::vector<io::TrackRow>& tracks,
                     const MotOptions& options);

}  // namespace dynobs::eval
