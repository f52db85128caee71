#include "dynobs/app/fault_injection.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "dynobs/io/csv.hpp"
#include "dynobs/perception/so3.hpp"
#include "dynobs/util/rng.hpp"

namespace dynobs::app {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSectors = 8;                      // azimuth sectors of the field of view
constexpr double kHalfFov = 35.2 * kPi / 180.0;  // the AVIA's 70.4 deg, half
constexpr double kMaxFrameShift = 0.045;         // s: a jittered stamp moves at most this far

struct KindInfo {
  FaultKind kind;
  const char* name;
  const char* unit;
  std::vector<double> rates;
  double max_rate;
};

const std::vector<KindInfo>& kinds() {
  static const std::vector<KindInfo> k = {
      {FaultKind::Drop, "drop", "fraction", {0, 0.05, 0.10, 0.20}, 1.0},
      {FaultKind::PosePosition, "pose_position", "m", {0, 0.02, 0.05, 0.10}, 10.0},
      {FaultKind::PoseOrientation, "pose_orientation", "deg", {0, 0.2, 0.5, 1.0}, 90.0},
      {FaultKind::PoseDelay, "pose_delay", "ms", {0, 10, 50, 100}, 1000.0},
      {FaultKind::SectorDropout, "sector_dropout", "fraction", {0, 0.10, 0.25, 0.50}, 1.0},
      {FaultKind::Blinded, "blinded", "fraction", {0, 0.05, 0.10, 0.20}, 1.0},
      {FaultKind::FrameTimeJitter, "frame_time_jitter", "ms", {0, 2, 5, 10}, 1000.0},
      {FaultKind::PointTimeJitter, "point_time_jitter", "ms", {0, 1, 2, 5}, 1000.0},
  };
  return k;
}

const KindInfo& info(FaultKind kind) {
  for (const auto& k : kinds())
    if (k.kind == kind) return k;
  throw std::logic_error("unknown fault kind");
}

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// A standard normal number from two hashes (Box-Muller).
double gaussian(std::uint64_t h) {
  const double u1 = rng::unit_to_one(rng::mix64(h));
  const double u2 = rng::unit_from_zero(rng::mix64(h ^ rng::kGolden));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

double uniform(std::uint64_t h) {
  return rng::unit_from_zero(rng::mix64(h));
}

}  // namespace

const std::vector<FaultKind>& all_fault_kinds() {
  static const std::vector<FaultKind> all = [] {
    std::vector<FaultKind> v;
    for (const auto& k : kinds()) v.push_back(k.kind);
    return v;
  }();
  return all;
}

std::string to_string(FaultKind kind) {
  return info(kind).name;
}

FaultKind fault_kind_from_string(const std::string& name) {
  std::string names;
  for (const auto& k : kinds()) {
    if (name == k.name) return k.kind;
    names += (names.empty() ? "" : ", ") + std::string(k.name);
  }
  throw std::invalid_argument("unknown fault '" + name + "' (expected one of " + names + ")");
}

std::string fault_unit(FaultKind kind) {
  return info(kind).unit;
}

std::vector<double> default_fault_rates(FaultKind kind) {
  return info(kind).rates;
}

void check_fault_rate(FaultKind kind, double rate) {
  const KindInfo& k = info(kind);
  if (!(rate >= 0.0 && rate <= k.max_rate)) {
    throw std::invalid_argument("fault " + std::string(k.name) + ": rate " +
                                io::format_exact(rate) + " outside [0, " +
                                io::format_exact(k.max_rate) + "] (" + k.unit + ")");
  }
}

FaultInjector::FaultInjector(FaultSpec spec, std::uint64_t seed, double duration) : spec_(spec) {
  check_fault_rate(spec.kind, spec.rate);
  base_ =
      rng::mix64(rng::mix64(seed) ^ rng::mix64(0xFA17ull + static_cast<std::uint64_t>(spec.kind)) ^
                 rng::mix64(bits(spec.rate)));
  if (spec.kind == FaultKind::Blinded && spec.rate > 0) {
    // round(rate × whole seconds) distinct seconds, drawn by a seeded shuffle.
    const int seconds = std::max(0, static_cast<int>(std::floor(duration)));
    const int n = std::min(seconds, static_cast<int>(std::lround(spec.rate * seconds)));
    std::vector<int> all(static_cast<std::size_t>(seconds));
    std::iota(all.begin(), all.end(), 0);
    rng::SplitMix64 g(base_);
    for (int i = seconds - 1; i > 0; --i) {
      const auto j = static_cast<int>(g.next() % static_cast<std::uint64_t>(i + 1));
      std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(j)]);
    }
    blinded_seconds_.assign(all.begin(), all.begin() + n);
    std::sort(blinded_seconds_.begin(), blinded_seconds_.end());
  }
}

std::uint64_t FaultInjector::frame_hash(int frame) const {
  return rng::mix64(base_ ^
                    rng::mix64(static_cast<std::uint64_t>(static_cast<std::int64_t>(frame))));
}

bool FaultInjector::delivers(int frame) const {
  if (spec_.kind != FaultKind::Drop || spec_.rate <= 0) return true;
  return uniform(frame_hash(frame)) >= spec_.rate;
}

Pose FaultInjector::pose(const Pose& pose, int frame, const Trajectory& truth) const {
  if (spec_.rate <= 0) return pose;
  const std::uint64_t h = frame_hash(frame);
  Pose out = pose;
  switch (spec_.kind) {
    case FaultKind::PosePosition:
      for (int a = 0; a < 3; ++a)
        out.p[a] += spec_.rate * gaussian(h + static_cast<std::uint64_t>(a) * 2);
      break;
    case FaultKind::PoseOrientation: {
      Eigen::Vector3d w;
      for (int a = 0; a < 3; ++a)
        w[a] = spec_.rate * kPi / 180.0 * gaussian(h + static_cast<std::uint64_t>(a) * 2);
      out.q = (Eigen::Quaterniond(so3_exp(w)) * pose.q).normalized();
      break;
    }
    case FaultKind::PoseDelay: {
      const Pose old = truth.at(std::max(truth.begin(), pose.t - spec_.rate * 1e-3));
      out.p = old.p;
      out.q = old.q;
      break;
    }
    default:
      break;
  }
  return out;
}

void FaultInjector::apply(Scan& scan, const Trajectory& fed, double previous_stamp) const {
  if (spec_.rate <= 0) return;
  const std::uint64_t h = frame_hash(scan.index);
  const std::size_t n = scan.points.size();
  std::vector<char> keep;
  switch (spec_.kind) {
    case FaultKind::SectorDropout: {
      bool lost[kSectors];
      for (int s = 0; s < kSectors; ++s)
        lost[s] = uniform(h + static_cast<std::uint64_t>(s) * 2) < spec_.rate;
      keep.assign(n, 1);
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3f& p = scan.points[i];
        const double az = std::atan2(static_cast<double>(p.y()), static_cast<double>(p.x()));
        const int s =
            std::clamp(static_cast<int>(std::floor((az + kHalfFov) / (2 * kHalfFov) * kSectors)), 0,
                       kSectors - 1);
        keep[i] = !lost[s];
      }
      break;
    }
    case FaultKind::Blinded: {
      const int second = static_cast<int>(std::floor(scan.stamp));
      if (std::binary_search(blinded_seconds_.begin(), blinded_seconds_.end(), second))
        keep.assign(n, 0);
      break;
    }
    case FaultKind::FrameTimeJitter: {
      const double shift =
          std::clamp(spec_.rate * 1e-3 * gaussian(h), -kMaxFrameShift, kMaxFrameShift);
      double stamp = scan.stamp + shift;
      if (stamp <= previous_stamp) stamp = std::nextafter(previous_stamp, 1e300);
      // The points keep their offsets from the stamp: the whole frame moves in time.
      const double lo = fed.begin(), hi = fed.end();
      for (std::size_t i = 0; i < n; ++i) {
        const double t = std::clamp(stamp + static_cast<double>(scan.time[i]), lo, hi);
        scan.time[i] = static_cast<float>(t - stamp);
      }
      scan.stamp = stamp;
      break;
    }
    case FaultKind::PointTimeJitter: {
      const double lo = fed.begin(), hi = fed.end();
      for (std::size_t i = 0; i < n; ++i) {
        const double dt = spec_.rate * 1e-3 * gaussian(h ^ rng::mix64(i + 1));
        const double t = std::clamp(scan.stamp + static_cast<double>(scan.time[i]) + dt, lo, hi);
        scan.time[i] = static_cast<float>(t - scan.stamp);
      }
      break;
    }
    default:
      break;
  }
  if (keep.empty()) return;
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    scan.points[m] = scan.points[i];
    scan.time[m] = scan.time[i];
    if (!scan.line.empty()) scan.line[m] = scan.line[i];
    if (!scan.label.empty()) scan.label[m] = scan.label[i];
    ++m;
  }
  scan.points.resize(m);
  scan.time.resize(m);
  if (!scan.line.empty()) scan.line.resize(m);
  if (!scan.label.empty()) scan.label.resize(m);
}

}  // namespace dynobs::app
