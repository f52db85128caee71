#include "dynobs/sim/lidar.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "dynobs/util/rng.hpp"

namespace dynobs::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Samples per chunk: the unit of work (and of ray packets) of a batch, fixed so that the result
/// does not depend on the thread count. A multiple of 16 (one rtcIntersect16 packet).
constexpr int kChunk = 256;
/// Samples per batch: bounds memory for long intervals (the result does not depend on it).
constexpr std::int64_t kBatch = 1 << 16;

/// sin and cos of x: Taylor polynomials to x^15 / x^16 for |x| <= 1 (truncation < 3e-15),
/// libm beyond (never for the AVIA's FOV of ±38.6°).
inline void small_sincos(double x, double& s, double& c) {
  if (!(std::abs(x) <= 1.0)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // Estrin's scheme in z = x², z², z⁴: short dependency chains.
  const double z = x * x, z2 = z * z, z4 = z2 * z2;
  const double s01 = 1.0 - z * (1.0 / 6), s23 = 1.0 / 120 - z * (1.0 / 5040);
  const double s45 = 1.0 / 362880 - z * (1.0 / 39916800);
  const double s67 = 1.0 / 6227020800.0 - z * (1.0 / 1307674368000.0);
  s = x * ((s01 + z2 * s23) + z4 * (s45 + z2 * s67));
  const double c01 = 1.0 - z * 0.5, c23 = 1.0 / 24 - z * (1.0 / 720);
  const double c45 = 1.0 / 40320 - z * (1.0 / 3628800);
  const double c67 = 1.0 / 479001600.0 - z * (1.0 / 87178291200.0);
  const double c8 = 1.0 / 20922789888000.0;
  c = (c01 + z2 * c23) + z4 * ((c45 + z2 * c67) + z4 * c8);
}

/// small_sincos, with shorter series for the tiny half-angles of a sensor's rotation within one
/// physics step (|x| <= 0.05: truncation < 2e-13).
inline void rotation_sincos(double x, double& s, double& c) {
  if (!(std::abs(x) <= 0.05)) {
    small_sincos(x, s, c);
    return;
  }
  const double z = x * x;
  s = x * (1.0 - z * (1.0 / 6 - z * (1.0 / 120)));
  c = 1.0 - z * (0.5 - z * (1.0 / 24 - z * (1.0 / 720)));
}

/// Natural log of a positive normal double: exponent plus 2·atanh((m−1)/(m+1)) for the mantissa
/// m in [√½, √2) (series to s^15, truncation < 2e-14).
inline double fast_log(double u) {
  std::uint64_t b;
  std::memcpy(&b, &u, sizeof b);
  int e = static_cast<int>((b >> 52) & 0x7ff) - 1023;
  b = (b & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;  // mantissa in [1, 2)
  double m;
  std::memcpy(&m, &b, sizeof m);
  if (m > 1.4142135623730951) {
    m *= 0.5;
    ++e;
  }
  const double s = (m - 1.0) / (m + 1.0), z = s * s, z2 = z * z, z4 = z2 * z2;
  const double series = ((1.0 + z * (1.0 / 3)) + z2 * (1.0 / 5 + z * (1.0 / 7))) +
                        z4 * ((1.0 / 9 + z * (1.0 / 11)) + z2 * (1.0 / 13 + z * (1.0 / 15)));
  return e * 0.69314718055994530942 + 2.0 * s * series;
}

/// cos and sin of 2π·u for u in [0, 1]: quadrant from round(4u), then small_sincos on ±π/4.
inline void turn_sincos(double u, double& c, double& s) {
  const double v = 4.0 * u;
  const int j = static_cast<int>(v + 0.5);  // v + 0.5 > 0: truncation is floor
  double sx, cx;
  small_sincos((v - j) * (0.5 * kPi), sx, cx);
  // quadrant j: (c, s) = (cx, sx), (−sx, cx), (−cx, −sx), (sx, −cx), without branches (j is
  // random: a switch mispredicts)
  std::uint64_t bs, bc;
  std::memcpy(&bs, &sx, sizeof bs);
  std::memcpy(&bc, &cx, sizeof bc);
  const std::uint64_t swap = 0 - static_cast<std::uint64_t>(j & 1);
  const std::uint64_t rc = (bs & swap) | (bc & ~swap), rs = (bc & swap) | (bs & ~swap);
  const std::uint64_t sign_c = static_cast<std::uint64_t>(((j + 1) >> 1) & 1) << 63;
  const std::uint64_t sign_s = static_cast<std::uint64_t>((j >> 1) & 1) << 63;
  const std::uint64_t oc = rc ^ sign_c, os = rs ^ sign_s;
  std::memcpy(&c, &oc, sizeof c);
  std::memcpy(&s, &os, sizeof s);
}

/// x rounded to the nearest integer, ties to even, for |x| < 2^51 (else x): no libm call.
inline double round_half_even(double x) {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 · 2^52
  if (!(std::abs(x) < 0x1.0p51)) return x;
  return (x + kMagic) - kMagic;  // IEEE double arithmetic (SSE2): not folded without -ffast-math
}

void check_pose(const Pose& pose) {
  if (!pose.p.allFinite() || !pose.q.coeffs().allFinite() || std::abs(pose.q.norm() - 1.0) > 1e-6)
    throw std::invalid_argument(
        "Lidar::scan: sensor pose must have a finite position and a unit quaternion");
}

}  // namespace

void lidar_noise(std::uint64_t seed, std::int64_t k, double out[3]) {
  const std::uint64_t base = rng::mix64(seed ^ rng::mix64(static_cast<std::uint64_t>(k)));
  double u[4];
  for (int i = 0; i < 4; ++i)
    u[i] = rng::unit_to_one(rng::mix64(base + static_cast<std::uint64_t>(i)));
  // Box–Muller: two pairs of uniforms give four independent normals; three are used.
  const double r0 = std::sqrt(-2.0 * fast_log(u[0])), r1 = std::sqrt(-2.0 * fast_log(u[2]));
  double c1, s1, c3, s3;
  turn_sincos(u[1], c1, s1);
  turn_sincos(u[3], c3, s3);
  out[0] = r0 * c1;
  out[1] = r0 * s1;
  out[2] = r1 * c3;
}

/// One piece of the sensor path: the pose at its start and the motion to its end. The rotation
/// at a ∈ [0, 1] is R0 · Rot(axis, a·θ) (slerp), applied to a direction d by Rodrigues' formula
/// with the half-angle's sin and cos from small_sincos: no division or square root per ray.
struct Lidar::Segment {
  double ta = 0.0, inv_span = 0.0;
  Eigen::Vector3d p0, dp;   // position at the start, change to the end
  Eigen::Matrix3d R0;       // rotation at the start
  Eigen::Vector3d axis;     // unit axis of q0⁻¹·q1 (zero if none)
  double half_angle = 0.0;  // θ / 2 of q0⁻¹·q1, in [0, π/2]
  bool still = false;
};

/// What every chunk of one scan_impl() call shares, and where it writes per-sample results.
struct Lidar::Batch {
  const RayCaster* caster = nullptr;
  const std::vector<std::int32_t>* geom_label = nullptr;
  bool labelled = false;
  double stamp = 0.0, t0 = 0.0, t1 = 0.0, inv_frame = 0.0;
  std::vector<double> seg_start;  // segment start times (ascending)
  std::vector<Segment> segs;
  // per sample of the batch
  std::vector<Eigen::Vector3f> point;
  std::vector<float> time;
  std::vector<std::uint8_t> line, hit;
  std::vector<std::int32_t> label;
};

struct Lidar::Parallel {
  explicit Parallel(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

Lidar::Lidar(const LidarConfig& config, std::uint64_t seed)
    : Lidar(config, seed, ScanPattern::rosette(config)) {}

Lidar::Lidar(const LidarConfig& config, std::uint64_t seed, ScanPattern pattern)
    : config_((validate(config), config)),
      pattern_(std::move(pattern)),
      seed_(seed),
      parallel_(config.resolved_threads() > 1
                    ? std::make_shared<Parallel>(config.resolved_threads())
                    : nullptr) {}

void Lidar::scan(double t0, double t1, const Pose& sensor_at_t0, const Pose& sensor_at_t1,
                 const RayCaster& caster, const std::vector<std::int32_t>& geom_label,
                 Scan& out) const {
  if (!(t1 > t0)) return;
  if (!std::isfinite(t0) || !std::isfinite(t1))
    throw std::invalid_argument("Lidar::scan: interval times must be finite");
  Pose path[2] = {sensor_at_t0, sensor_at_t1};
  path[0].t = t0;
  path[1].t = t1;
  scan_impl(t0, t1, path, 2, caster, geom_label, out);
}

void Lidar::scan_path(const std::vector<Pose>& path, const RayCaster& caster,
                      const std::vector<std::int32_t>& geom_label, Scan& out) const {
  if (path.size() < 2) throw std::invalid_argument("Lidar::scan_path: needs at least two poses");
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].t) || (i > 0 && path[i].t < path[i - 1].t))
      throw std::invalid_argument("Lidar::scan_path: pose times must be finite and non-decreasing");
  const double t0 = path.front().t, t1 = path.back().t;
  if (!(t1 > t0)) return;
  scan_impl(t0, t1, path.data(), static_cast<int>(path.size()), caster, geom_label, out);
}

void Lidar::scan_impl(double t0, double t1, const Pose* path, int path_size,
                      const RayCaster& caster, const std::vector<std::int32_t>& geom_label,
                      Scan& out) const {
  if (!geom_label.empty() && static_cast<int>(geom_label.size()) < caster.num_geoms())
    throw std::invalid_argument("Lidar::scan: geom_label has " + std::to_string(geom_label.size()) +
                                " entries, expected one per geom (" +
                                std::to_string(caster.num_geoms()) + ")");
  for (int i = 0; i < path_size; ++i) check_pose(path[i]);
  const std::int64_t k0 = pattern_.first_at_or_after(t0);
  const std::int64_t k1 = pattern_.first_at_or_after(t1);
  if (k1 <= k0) return;

  // Scratch kept per calling thread (no per-frame allocation). The lambdas below must reach it
  // through the local reference: named directly, a TBB worker would see its own thread_local.
  thread_local Batch scratch;
  Batch& b = scratch;
  b.seg_start.clear();
  b.segs.clear();
  b.caster = &caster;
  b.geom_label = &geom_label;
  b.labelled = !out.label.empty() || out.points.empty();
  b.stamp = out.stamp;
  b.t0 = t0;
  b.t1 = t1;
  b.inv_frame = 1.0 / (t1 - t0);
  for (int i = 0; i + 1 < path_size; ++i) {
    const Pose &a = path[i], &c = path[i + 1];
    Segment s;
    s.ta = a.t;
    s.inv_span = c.t > a.t ? 1.0 / (c.t - a.t) : 0.0;
    s.p0 = a.p;
    s.dp = c.p - a.p;
    s.R0 = a.q.toRotationMatrix();
    Eigen::Quaterniond rel = a.q.conjugate() * c.q;
    if (rel.w() < 0.0) rel.coeffs() = -rel.coeffs();  // the short way round, as slerp
    const double sn = rel.vec().norm();
    s.axis = sn > 0.0 ? Eigen::Vector3d(rel.vec() / sn) : Eigen::Vector3d::Zero();
    s.half_angle = std::atan2(sn, rel.w());
    s.still = a.p == c.p && a.q.coeffs() == c.q.coeffs();
    b.seg_start.push_back(a.t);
    b.segs.push_back(s);
  }

  const std::int64_t total = k1 - k0;
  const std::size_t reserve = out.points.size() + static_cast<std::size_t>(total);
  out.points.reserve(reserve);
  out.time.reserve(reserve);
  out.line.reserve(reserve);
  if (b.labelled) out.label.reserve(reserve);
  for (std::int64_t c0 = k0; c0 < k1; c0 += kBatch) {
    const int n = static_cast<int>(std::min(k1, c0 + kBatch) - c0);
    b.point.resize(static_cast<std::size_t>(n));
    b.time.resize(static_cast<std::size_t>(n));
    b.line.resize(static_cast<std::size_t>(n));
    b.hit.assign(static_cast<std::size_t>(n), 0);
    b.label.resize(static_cast<std::size_t>(n));
    const int chunks = (n + kChunk - 1) / kChunk;
    auto run = [&](int j0, int j1) {
      for (int j = j0; j < j1; ++j) {
        const int first = j * kChunk;
        scan_samples(b, c0 + first, std::min(kChunk, n - first), first);
      }
    };
    if (parallel_ && chunks >= 2) {
      parallel_->arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, chunks, 1),
                          [&](const tbb::blocked_range<int>& r) { run(r.begin(), r.end()); });
      });
    } else {
      run(0, chunks);
    }
    for (int i = 0; i < n; ++i) {
      if (!b.hit[static_cast<std::size_t>(i)]) continue;
      out.points.push_back(b.point[static_cast<std::size_t>(i)]);
      out.time.push_back(b.time[static_cast<std::size_t>(i)]);
      out.line.push_back(b.line[static_cast<std::size_t>(i)]);
      if (b.labelled) out.label.push_back(b.label[static_cast<std::size_t>(i)]);
    }
  }
}

void Lidar::scan_samples(Batch& b, std::int64_t k0, int n, int first) const {
  ScanSample smp[kChunk];
  double ca[kChunk], sa[kChunk], ce[kChunk], se[kChunk];
  Eigen::Vector3f origins[kChunk], dirs[kChunk];
  float times[kChunk], dist[kChunk];
  int geom[kChunk];
  pattern_.samples(k0, n, smp);
  // Rays go to Embree grouped by laser line (each line's consecutive samples are ~1° apart, the
  // interleaved lines are not): coherent packets traverse faster. Fixed per chunk, so the
  // packets, like the results, do not depend on the thread count.
  int order[kChunk], count[256] = {0};
  for (int i = 0; i < n; ++i) ++count[smp[i].line & 255];
  for (int l = 0, acc = 0; l < 256; ++l) {
    const int c = count[l];
    count[l] = acc;
    acc += c;
  }
  for (int i = 0; i < n; ++i) order[i] = count[smp[i].line & 255]++;

  const int nseg = static_cast<int>(b.segs.size());
  int seg = static_cast<int>(std::upper_bound(b.seg_start.begin(), b.seg_start.end(), smp[0].t) -
                             b.seg_start.begin()) -
            1;
  seg = std::max(0, std::min(nseg - 1, seg));
  for (int i = 0; i < n; ++i) {
    const ScanSample& s = smp[i];
    small_sincos(s.az, sa[i], ca[i]);
    small_sincos(s.el, se[i], ce[i]);
    const Eigen::Vector3d d(ce[i] * ca[i], ce[i] * sa[i], se[i]);
    while (seg + 1 < nseg && s.t >= b.seg_start[static_cast<std::size_t>(seg + 1)]) ++seg;
    const Segment& g = b.segs[static_cast<std::size_t>(seg)];
    const int o = order[i];
    times[o] = static_cast<float>(std::min(1.0, std::max(0.0, (s.t - b.t0) * b.inv_frame)));
    if (g.still) {
      origins[o] = g.p0.cast<float>();
      dirs[o] = (g.R0 * d).cast<float>();
      continue;
    }
    const double a = (s.t - g.ta) * g.inv_span;  // in [0, 1): pose at the sample's own time
    double sh, ch;
    rotation_sincos(a * g.half_angle, sh, ch);
    const Eigen::Vector3d u = sh * g.axis;  // the unit quaternion (ch, u) of Rot(axis, a·θ)
    const Eigen::Vector3d uxd = 2.0 * u.cross(d);
    const Eigen::Vector3d dr = d + ch * uxd + u.cross(uxd);
    origins[o] = (g.p0 + a * g.dp).cast<float>();
    dirs[o] = (g.R0 * dr).cast<float>();
  }
  float sorted_dist[kChunk];
  int sorted_geom[kChunk];
  b.caster->cast(origins, dirs, times, n, 0.0f, static_cast<float>(config_.max_range), sorted_dist,
                 sorted_geom, 1);
  for (int i = 0; i < n; ++i) {
    dist[i] = sorted_dist[order[i]];
    geom[i] = sorted_geom[order[i]];
  }

  const double angle_sigma = config_.angle_noise_sigma_deg * kPi / 180.0;
  const double res = config_.range_resolution, inv_res = res > 0.0 ? 1.0 / res : 0.0;
  // Hits in range first, without branches (hit and miss interleave unpredictably), then the
  // noise and output of the hits only.
  int hits[kChunk], nh = 0;
  for (int i = 0; i < n; ++i) {
    hits[nh] = i;
    nh += (geom[i] >= 0) & (dist[i] >= config_.min_range) & (dist[i] <= config_.max_range);
  }
  for (int h = 0; h < nh; ++h) {
    const int i = hits[h];
    const double r = dist[i];
    double z[3];
    lidar_noise(seed_, k0 + i, z);
    double range = r + config_.range_noise_sigma * z[0];
    if (res > 0.0) range = round_half_even(range * inv_res) * res;
    if (!(range > 0.0)) continue;
    const Eigen::Vector3d d0(ce[i] * ca[i], ce[i] * sa[i], se[i]);
    Eigen::Vector3d d = d0;
    if (angle_sigma > 0.0) {
      // angular noise as a small step along the az/el tangents (first order in σ ≈ 1e-3 rad)
      const Eigen::Vector3d d_az(-ce[i] * sa[i], ce[i] * ca[i], 0.0);     // ∂d/∂az
      const Eigen::Vector3d d_el(-se[i] * ca[i], -se[i] * sa[i], ce[i]);  // ∂d/∂el
      // d0, d_az, d_el are orthogonal with norms 1, ce, 1: |step|² = x below, exactly, and
      // 1/√(1 + x) is its series to x³ for x < 1e-3 (truncation < 3e-13; x ≈ 1e-5 typically)
      const double x = angle_sigma * angle_sigma * (z[1] * z[1] * ce[i] * ce[i] + z[2] * z[2]);
      const double inv =
          x < 1e-3 ? 1.0 - x * (0.5 - x * (0.375 - x * 0.3125)) : 1.0 / std::sqrt(1.0 + x);
      d = (d0 + angle_sigma * (z[1] * d_az + z[2] * d_el)) * inv;
    }
    const auto o = static_cast<std::size_t>(first + i);
    b.point[o] = (range * d).cast<float>();
    // max(): with the 1 ns slack of first_at_or_after a sample may precede the stamp by < 1 ns.
    // The offset is float32, as a recording stores it, and never rounds past the interval's last
    // pose t1: a few ns past it, `dynobs run` (which has no later pose yet) takes the end pose
    // while `dynobs perceive` on the recording interpolates towards the next frame's first pose.
    float off = static_cast<float>(std::max(0.0, smp[i].t - b.stamp));
    while (off > 0.0f && b.stamp + static_cast<double>(off) > b.t1) off = std::nextafter(off, 0.0f);
    b.time[o] = off;
    b.line[o] = static_cast<std::uint8_t>(smp[i].line);
    if (b.labelled)
      b.label[o] =
          b.geom_label->empty() ? kGtStatic : (*b.geom_label)[static_cast<std::size_t>(geom[i])];
    b.hit[o] = 1;
  }
}

}  // namespace dynobs::sim
