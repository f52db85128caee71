#include "dynobs/perception/ground.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace dynobs {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Least-squares plane through `idx` (normal = smallest-eigenvalue eigenvector, pointing up).
bool refine(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
            Eigen::Vector3d& n, double& d) {
  if (idx.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : idx) mean += points[i].cast<double>();
  mean /= static_cast<double>(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : idx) {
    const Eigen::Vector3d q = points[i].cast<double>() - mean;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return false;
  Eigen::Vector3d normal = es.eigenvectors().col(0);
  if (normal.z() < 0) normal = -normal;
  if (!normal.allFinite() || normal.norm() < 0.5) return false;
  n = normal.normalized();
  d = -n.dot(mean);
  return true;
}

/// True unless most sampled inliers lie on locally non-horizontal surfaces (see GroundConfig).
bool local_normals_vertical(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<int>& candidates, const std::vector<int>& inliers,
                            const GroundConfig& config, double min_nz, std::mt19937& rng) {
  if (config.normal_samples <= 0 || inliers.empty()) return true;
  std::uniform_int_distribution<std::size_t> pick(0, inliers.size() - 1);
  const float r2 = static_cast<float>(config.normal_radius * config.normal_radius);
  // The candidates once, contiguous (the scan below is most of the check's time).
  std::vector<Eigen::Vector3f> cand(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) cand[k] = points[candidates[k]];
  int evaluated = 0, vertical = 0;
  std::vector<int> nb;
  for (int s = 0; s < config.normal_samples; ++s) {
    // Stop once the remaining samples cannot change the vote (nothing draws from rng after it).
    const int remaining = config.normal_samples - s;
    if (2 * vertical >= evaluated + remaining) return true;
    if (evaluated >= 3 && 2 * vertical + remaining < evaluated) return false;
    const Eigen::Vector3f p = points[inliers[pick(rng)]];
    nb.clear();
    for (std::size_t k = 0; k < cand.size(); ++k) {
      if ((cand[k] - p).squaredNorm() <= r2) nb.push_back(candidates[k]);
    }
    Eigen::Vector3d n;
    double d = 0.0;
    if (nb.size() < 5 || !refine(points, nb, n, d)) continue;
    ++evaluated;
    if (n.z() >= min_nz) ++vertical;
  }
  return evaluated < 3 || 2 * vertical >= evaluated;
}

}  // namespace

int needed_iterations(int inliers, int candidates, double confidence) {
  if (!(confidence > 0.0) || candidates <= 0) return std::numeric_limits<int>::max();
  const double w = static_cast<double>(inliers) / static_cast<double>(candidates);
  const double all_inliers = w * w * w;  // chance that one sample of 3 holds inliers only
  if (!(all_inliers < 1.0)) return 1;
  if (!(all_inliers > 0.0)) return std::numeric_limits<int>::max();
  // log1p: for tiny w^3, log(1 - w^3) rounds to 0 and the quotient to -inf.
  const double k = std::log1p(-std::min(confidence, 1.0 - 1e-12)) / std::log1p(-all_inliers);
  return !(k < static_cast<double>(std::numeric_limits<int>::max()))
             ? std::numeric_limits<int>::max()
             : std::max(1, static_cast<int>(std::ceil(k)));
}

GroundPlane fit_ground_plane(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<int>& candidates, const GroundConfig& config) {
  GroundPlane best;
  const int m = static_cast<int>(candidates.size());
  if (m < 3 || m < config.min_inliers) return best;
  const double min_nz = std::cos(config.max_tilt_deg * kPi / 180.0);
  const double thr = config.inlier_threshold;
  std::mt19937 rng(config.seed);
  std::uniform_int_distribution<int> pick(0, m - 1);
  int best_count = 0;
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
  double best_d = 0.0;
  // The candidates once, contiguous and in double (the same values as casting each time).
  std::vector<Eigen::Vector3d> cand(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k)
    cand[static_cast<std::size_t>(k)] = points[candidates[k]].cast<double>();
  // Adaptive stopping lowers the limit each time a better plane is found.
  int limit = config.max_iterations;
  int it = 0;
  for (; it < limit; ++it) {
    const int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) continue;
    const Eigen::Vector3d& pa = cand[static_cast<std::size_t>(a)];
    const Eigen::Vector3d& pb = cand[static_cast<std::size_t>(b)];
    const Eigen::Vector3d& pc = cand[static_cast<std::size_t>(c)];
    Eigen::Vector3d n = (pb - pa).cross(pc - pa);
    const double len = n.norm();
    if (!(len > 1e-9)) continue;  // collinear sample
    n /= len;
    if (n.z() < 0) n = -n;
    if (n.z() < min_nz) continue;  // too far from vertical
    const double d = -n.dot(pa);
    // Counting stops once the hypothesis has missed m - best_count points: it can then no longer
    // beat the best one (which needs best_count + 1 inliers), so the winner and every result are
    // the same as counting to the end. With the ground filling most of the band, a poor
    // hypothesis is dropped after a few percent of the points.
    int count = 0, misses = 0;
    const int max_misses = m - best_count;
    for (const Eigen::Vector3d& q : cand) {
      if (std::abs(n.dot(q) + d) < thr) {
        ++count;
      } else if (++misses >= max_misses) {
        break;
      }
    }
    if (count > best_count) {
      best_count = count;
      best_n = n;
      best_d = d;
      if (config.confidence > 0.0)
        limit =
            std::min(config.max_iterations, needed_iterations(best_count, m, config.confidence));
    }
  }
  best.hypotheses = it;
  if (best_count < config.min_inliers) return best;
  // Least-squares refinement on the hypothesis' inliers, kept only if it is still near vertical.
  std::vector<int> inl;
  inl.reserve(best_count);
  for (int i : candidates) {
    if (std::abs(best_n.dot(points[i].cast<double>()) + best_d) < thr) inl.push_back(i);
  }
  Eigen::Vector3d n = best_n;
  double d = best_d;
  if (refine(points, inl, n, d) && n.z() >= min_nz) {
    best_n = n;
    best_d = d;
  }
  if (!local_normals_vertical(points, candidates, inl, config, min_nz, rng)) return best;
  best.found = true;
  best.normal = best_n;
  best.d = best_d;
  best.inliers = best_count;
  return best;
}

GroundSegmenter::GroundSegmenter(GroundConfig config) : config_(config) {}

GroundPlane GroundSegmenter::segment(const std::vector<Eigen::Vector3f>& points,
                                     std::vector<std::uint8_t>& is_ground) {
  is_ground.assign(points.size(), 0);
  if (!config_.enabled || points.size() < 3) return GroundPlane{};
  std::vector<int> candidates;
  auto collect_from_plane = [&](const GroundPlane& plane) {
    candidates.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (plane.height(points[i]) < config_.height_band) candidates.push_back(static_cast<int>(i));
    }
  };
  auto collect_from_percentile = [&]() {
    std::vector<float> z(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) z[i] = points[i].z();
    const std::size_t k = std::min(
        z.size() - 1, static_cast<std::size_t>(config_.percentile * static_cast<double>(z.size())));
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(k), z.end());
    const float limit = z[k] + static_cast<float>(config_.height_band);
    candidates.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (points[i].z() < limit) candidates.push_back(static_cast<int>(i));
    }
  };
  GroundPlane plane;
  if (last_.found) {
    collect_from_plane(last_);
    plane = fit_ground_plane(points, candidates, config_);
  }
  if (!plane.found) {
    collect_from_percentile();
    plane = fit_ground_plane(points, candidates, config_);
  }
  if (!plane.found) {
    // Keep the previous estimate as the height reference for the next frame (ground may reappear).
    return plane;
  }
  int inliers = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::abs(plane.height(points[i])) < config_.inlier_threshold) {
      is_ground[i] = 1;
      ++inliers;
    }
  }
  plane.inliers = inliers;
  last_ = plane;
  return plane;
}

}  // namespace dynobs
