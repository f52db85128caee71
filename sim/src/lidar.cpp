#include "dynobs/sim/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dynobs::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// SplitMix64 finaliser: a bijective 64-bit mix (Steele, Lea, Flood 2014).
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform in (0, 1] from 53 bits of h.
double unit(std::uint64_t h) {
  return (static_cast<double>(h >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace

void lidar_noise(std::uint64_t seed, std::int64_t k, double out[3]) {
  const std::uint64_t base = mix64(seed ^ mix64(static_cast<std::uint64_t>(k)));
  double u[4];
  for (int i = 0; i < 4; ++i) u[i] = unit(mix64(base + static_cast<std::uint64_t>(i)));
  // Box–Muller: two pairs of uniforms give four independent normals; three are used.
  const double r0 = std::sqrt(-2.0 * std::log(u[0])), r1 = std::sqrt(-2.0 * std::log(u[2]));
  out[0] = r0 * std::cos(2.0 * kPi * u[1]);
  out[1] = r0 * std::sin(2.0 * kPi * u[1]);
  out[2] = r1 * std::cos(2.0 * kPi * u[3]);
}

Lidar::Lidar(const LidarConfig& config, std::uint64_t seed)
    : config_((validate(config), config)),
      pattern_(ScanPattern::from_config(config)),
      seed_(seed) {}

void Lidar::scan(double t0, double t1, const Pose& sensor_at_t0, const Pose& sensor_at_t1,
                 const RayCaster& caster, const std::vector<std::int32_t>& geom_label,
                 Scan& out) const {
  if (!(t1 > t0)) return;
  if (!std::isfinite(t0) || !std::isfinite(t1))
    throw std::invalid_argument("Lidar::scan: interval times must be finite");
  if (!geom_label.empty() && static_cast<int>(geom_label.size()) < caster.num_geoms())
    throw std::invalid_argument("Lidar::scan: geom_label has " + std::to_string(geom_label.size()) +
                                " entries, expected one per geom (" +
                                std::to_string(caster.num_geoms()) + ")");
  for (const Pose* pose : {&sensor_at_t0, &sensor_at_t1})
    if (!pose->p.allFinite() || !pose->q.coeffs().allFinite() ||
        std::abs(pose->q.norm() - 1.0) > 1e-6)
      throw std::invalid_argument(
          "Lidar::scan: sensor pose must have a finite position and a unit quaternion");
  const std::int64_t k0 = pattern_.first_at_or_after(t0);
  const std::int64_t k1 = pattern_.first_at_or_after(t1);
  const bool labelled = !out.label.empty() || out.points.empty();
  // bounded memory for long intervals; chunking does not change the result (per-sample work)
  constexpr std::int64_t kChunk = 1 << 16;
  for (std::int64_t c0 = k0; c0 < k1; c0 += kChunk)
    scan_chunk(c0, std::min(k1, c0 + kChunk), t0, t1, sensor_at_t0, sensor_at_t1, caster,
               geom_label, labelled, out);
}

void Lidar::scan_chunk(std::int64_t k0, std::int64_t k1, double t0, double t1, const Pose& pose0,
                       const Pose& pose1, const RayCaster& caster,
                       const std::vector<std::int32_t>& geom_label, bool labelled,
                       Scan& out) const {
  const int n = static_cast<int>(k1 - k0);
  struct Ray {  // per sample: nominal sensor-frame direction and its az/el tangents
    Eigen::Vector3d d, d_az, d_el;
    double t;
    int line;
  };
  std::vector<Ray> rays(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3f> origins(rays.size()), dirs(rays.size());
  const double span = t1 - t0;
  const bool still = pose0.p == pose1.p && pose0.q.coeffs() == pose1.q.coeffs();
  for (int i = 0; i < n; ++i) {
    const ScanSample s = pattern_.sample(k0 + i);
    Ray& ray = rays[static_cast<std::size_t>(i)];
    const double ca = std::cos(s.az), sa = std::sin(s.az), ce = std::cos(s.el), se = std::sin(s.el);
    ray.d = Eigen::Vector3d(ce * ca, ce * sa, se);
    ray.d_az = Eigen::Vector3d(-ce * sa, ce * ca, 0.0);  // ∂d/∂az
    ray.d_el = Eigen::Vector3d(-se * ca, -se * sa, ce);  // ∂d/∂el
    ray.t = s.t;
    ray.line = s.line;
    if (still) {
      origins[i] = pose0.p.cast<float>();
      dirs[i] = (pose0.q * ray.d).cast<float>();
      continue;
    }
    const double a = (s.t - t0) / span;  // in [0, 1): pose at the sample's own time
    const Eigen::Vector3d p = (1.0 - a) * pose0.p + a * pose1.p;
    const Eigen::Quaterniond q = pose0.q.slerp(a, pose1.q);
    origins[i] = p.cast<float>();
    dirs[i] = (q * ray.d).cast<float>();
  }
  std::vector<float> dist(rays.size());
  std::vector<int> geom(rays.size());
  caster.cast(origins.data(), dirs.data(), n, 0.0f, static_cast<float>(config_.max_range),
              dist.data(), geom.data(), config_.threads);

  const double angle_sigma = config_.angle_noise_sigma_deg * kPi / 180.0;
  const double res = config_.range_resolution;
  for (int i = 0; i < n; ++i) {
    if (geom[i] < 0) continue;
    const double r = dist[i];
    if (r < config_.min_range || r > config_.max_range) continue;
    double z[3];
    lidar_noise(seed_, k0 + i, z);
    double range = r + config_.range_noise_sigma * z[0];
    if (res > 0.0) range = std::round(range / res) * res;
    if (!(range > 0.0)) continue;
    const Ray& ray = rays[static_cast<std::size_t>(i)];
    // angular noise as a small step along the az/el tangents (first order in σ ≈ 1e-3 rad)
    const Eigen::Vector3d d =
        angle_sigma > 0.0 ? (ray.d + angle_sigma * (z[1] * ray.d_az + z[2] * ray.d_el)).normalized()
                          : ray.d;
    out.points.push_back((range * d).cast<float>());
    // max(): with the 1 ns slack of first_at_or_after a sample may precede the stamp by < 1 ns
    out.time.push_back(static_cast<float>(std::max(0.0, ray.t - out.stamp)));
    out.line.push_back(static_cast<std::uint8_t>(ray.line));
    if (labelled)
      out.label.push_back(geom_label.empty() ? kGtStatic
                                             : geom_label[static_cast<std::size_t>(geom[i])]);
  }
}

}  // namespace dynobs::sim
