// A recording directory (README "File formats"):
//   frames/NNNNNN.pcd  one binary PCD per LiDAR frame (6-digit frame number)
//   frames.csv         frame,stamp,points: the frame index (start time, point count per frame)
//   poses.txt          TUM sensor poses in the world
//   gt.csv             ground truth (optional: absent for real-sensor data)
//   meta.yaml          flat key/value map (scenario, sensor preset, seed, versions, frame_period)
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/io/gt.hpp"
#include "dynobs/io/point_time.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs::io {

/// The most points one frame may hold (the simulated sensor's limit too).
constexpr long kMaxFramePoints = 10000000;

/// One line of frames.csv.
struct FrameInfo {
  int frame = 0;       ///< frame number (file frames/NNNNNN.pcd)
  double stamp = 0.0;  ///< frame start time (s)
  long points = -1;    ///< number of points; -1 if unknown (no frames.csv)
};

/// Flat key/value metadata (meta.yaml).
using Meta = std::map<std::string, std::string>;

/// Path of frame `frame` inside recording `dir`: DIR/frames/NNNNNN.pcd.
std::string frame_path(const std::string& dir, int frame);

/// Reads a flat YAML map of scalars (nested values are kept as flow-style YAML text).
Meta read_meta(const std::string& path);
/// Writes a flat YAML map atomically, keys sorted (deterministic): numbers and true/false plain,
/// every other value double-quoted.
void write_meta(const std::string& path, const Meta& meta);

/// Reads frames.csv (frame,stamp,points; frame numbers strictly increasing).
std::vector<FrameInfo> read_frame_index(const std::string& path);
/// Writes frames.csv atomically (each stamp with the fewest decimals that read back exactly).
void write_frame_index(const std::string& path, const std::vector<FrameInfo>& frames);

/// Writes a recording directory; every file is written atomically. frames.csv is (re)written by
/// finish(), which the destructor calls if it was not called (errors there are swallowed).
class RecordingWriter {
 public:
  /// Creates DIR and DIR/frames (parents too); throws naming DIR on failure.
  explicit RecordingWriter(std::string dir);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Writes frames/NNNNNN.pcd for scan.index (>= 0, increasing) and records it in the index.
  void write_frame(const Scan& scan);
  /// Writes frames/NNNNNN.pcd of a cloud with any fields (an imported frame) stamped `stamp`.
  void write_cloud_frame(int index, double stamp, const PcdCloud& cloud);
  /// Writes poses.txt.
  void write_poses(const std::vector<Pose>& poses);
  /// Writes gt.csv.
  void write_gt(const std::vector<GtRow>& rows);
  /// Writes meta.yaml.
  void write_meta(const Meta& meta);
  /// Writes frames.csv from the frames written so far.
  void finish();
  /// The recording directory.
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::vector<FrameInfo> frames_;
  bool finished_ = false;
};

/// How the frames of a recording are read into scans.
struct ReadOptions {
  std::optional<TimeFieldSpec> time_field;  ///< --time-field (empty: find it by name, infer unit)
  bool keep_zero_points = false;            ///< keep (0,0,0) points (no-return slots) as points
  bool keep_noise = false;                  ///< keep points a Livox `tag` flags as noise
};

/// True if a Livox `tag` byte flags its point as noise: spatial-position noise of high or
/// moderate confidence (bits 1:0 = 01 or 10) or intensity noise (bits 3:2 = 01 or 10). Bits
/// 5:4 (return number) and a low-confidence spatial flag (11) keep the point.
bool livox_tag_is_noise(unsigned tag);

/// Opens a recording directory and validates it: DIR, DIR/frames and poses.txt must exist; frames
/// come from frames.csv, or (if absent) from the frames/ listing with stamp = frame *
/// meta.yaml `frame_period` (+ optional `start_time`). gt.csv and meta.yaml are optional.
/// The per-point time field, its unit and origin are decided once from the first frames
/// (point_time.hpp); notes() says what was decided and assumed.
class RecordingReader {
 public:
  /// Throws with a message naming the missing or bad file.
  explicit RecordingReader(std::string dir, ReadOptions options = {});

  /// The directory.
  const std::string& dir() const { return dir_; }
  /// Number of frames listed.
  std::size_t size() const { return frames_.size(); }
  /// The frame list, in increasing frame number.
  const std::vector<FrameInfo>& frames() const { return frames_; }
  /// Loads the i-th listed frame (index and stamp set; point count checked against frames.csv).
  Scan frame(std::size_t i) const;
  /// Frame numbers missing between the first and last listed frame (dropped frames).
  std::vector<int> dropped_frames() const;
  /// The sensor trajectory from poses.txt.
  const std::vector<Pose>& poses() const { return poses_; }
  /// True if gt.csv exists.
  bool has_gt() const;
  /// Reads gt.csv (throws naming it if absent).
  std::vector<GtRow> gt() const;
  /// meta.yaml contents (empty if absent).
  const Meta& meta() const { return meta_; }
  /// The time between frames (s): meta.yaml frame_period, else the median stamp step, else 0.1.
  double frame_period() const { return period_; }
  /// How per-point times are read.
  const TimeDecoding& time_decoding() const { return time_; }
  /// What was decided or assumed while opening (time field, unit), one line each.
  const std::vector<std::string>& notes() const { return notes_; }
  /// Zero points (no-return slots) dropped by frame() so far.
  std::size_t dropped_zero_points() const { return dropped_zero_; }
  /// Points dropped by frame() so far because their Livox tag flags them as noise.
  std::size_t dropped_noise_points() const { return dropped_noise_; }

 private:
  void open_frames();
  void decide_period_and_time();
  Scan scan_of(const PcdCloud& cloud, const FrameInfo& f, const std::string& path) const;

  std::string dir_;
  ReadOptions options_;
  std::vector<FrameInfo> frames_;
  std::vector<Pose> poses_;
  Meta meta_;
  double period_ = 0.1;
  TimeDecoding time_;
  std::vector<std::string> notes_;
  mutable std::size_t dropped_zero_ = 0, dropped_noise_ = 0;
};

}  // namespace dynobs::io
