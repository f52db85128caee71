// Faults injected between the simulated sensor and the perception (dynobs faults): what a real
// drone's LiDAR driver and odometry do wrong — frames that never arrive, noisy or late poses,
// blind azimuth sectors, a blinded sensor, jittered time stamps. Every fault is seeded: the same
// seed, kind and rate give the same faulty inputs, so a study's files are the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/perception/trajectory.hpp"
#include "dynobs/perception/types.hpp"

namespace dynobs::app {

/// The kinds of fault, each with its rate in its own unit (fault_unit()).
enum class FaultKind {
  Drop,             ///< each frame is lost with probability rate
  PosePosition,     ///< pose position error, N(0, rate m) per axis, one draw per frame
  PoseOrientation,  ///< pose orientation error, N(0, rate deg) per axis, one draw per frame
  PoseDelay,        ///< the pose stamped t is the true pose at t - rate ms
  SectorDropout,    ///< each of 8 azimuth sectors is blind in a frame with probability rate
  Blinded,          ///< this share of the run's whole seconds has no points at all
  FrameTimeJitter,  ///< each frame stamp is off by N(0, rate ms) (its point times with it)
  PointTimeJitter,  ///< each point time is off by N(0, rate ms)
};

/// All kinds, in the order studies list them.
const std::vector<FaultKind>& all_fault_kinds();
/// "drop", "pose_position", ... (the names --faults takes).
std::string to_string(FaultKind kind);
/// The kind named `name`; std::invalid_argument listing the names otherwise.
FaultKind fault_kind_from_string(const std::string& name);
/// The unit of a kind's rate: "fraction", "m", "deg" or "ms".
std::string fault_unit(FaultKind kind);
/// The rates a study uses by default (the first is 0: no fault).
std::vector<double> default_fault_rates(FaultKind kind);
/// Throws std::invalid_argument naming the kind unless `rate` is allowed: a fraction in [0, 1];
/// a position sigma in [0, 10] m, an orientation sigma in [0, 90] deg, a delay in [0, 1000] ms,
/// a jitter sigma in [0, 1000] ms.
void check_fault_rate(FaultKind kind, double rate);

/// One fault at one rate.
struct FaultSpec {
  FaultKind kind = FaultKind::Drop;
  double rate = 0.0;
};

/// Applies one FaultSpec to a run's frames and poses. Decisions depend only on (seed, kind, rate,
/// frame index, point index), never on the order of calls.
class FaultInjector {
 public:
  /// `duration` is the run's length (s), for the blinded seconds. Checks the rate.
  FaultInjector(FaultSpec spec, std::uint64_t seed, double duration);

  /// False when frame `frame` never reaches the perception.
  bool delivers(int frame) const;
  /// The pose the perception is given for the true sample `pose`, fed with frame `frame`;
  /// `truth` holds the true poses (at least up to pose.t).
  Pose pose(const Pose& pose, int frame, const Trajectory& truth) const;
  /// Changes `scan` as the fault would (points removed, stamp or times moved). Point times stay
  /// inside the poses given so far, [fed.begin(), fed.end()], as a driver clamps them; stamps
  /// stay after `previous_stamp` (the last stamp delivered, or -inf).
  void apply(Scan& scan, const Trajectory& fed, double previous_stamp) const;

  const FaultSpec& spec() const { return spec_; }

 private:
  FaultSpec spec_;
  std::uint64_t base_;
  std::vector<int> blinded_seconds_;  // sorted
  std::uint64_t frame_hash(int frame) const;
};

}  // namespace dynobs::app
