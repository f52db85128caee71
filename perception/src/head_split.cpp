#include "dynobs/perception/head_split.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs {
namespace {

/// Pieces of the layer points (indices into `points`) connected in x, y within eps; each piece's
/// member list, in the order of the first member.
std::vector<std::vector<int>> pieces_xy(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<int>& layer, double eps) {
  const float eps2 = static_cast<float>(eps * eps);
  std::vector<int> piece(layer.size(), -1);
  std::vector<std::vector<int>> out;
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < layer.size(); ++s) {
    if (piece[s] >= 0) continue;
    const int id = static_cast<int>(out.size());
    out.emplace_back();
    piece[s] = id;
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      out[static_cast<std::size_t>(id)].push_back(layer[a]);
      const Eigen::Vector2f pa = points[static_cast<std::size_t>(layer[a])].head<2>();
      for (std::size_t b = 0; b < layer.size(); ++b) {
        if (piece[b] >= 0) continue;
        if ((points[static_cast<std::size_t>(layer[b])].head<2>() - pa).squaredNorm() > eps2)
          continue;
        piece[b] = id;
        stack.push_back(b);
      }
    }
  }
  return out;
}

/// A piece whose x, y spread is a line (minor / major standard deviation below 0.12) or longer than
/// 0.7 m is part of a wall or a box face; the top of a head and shoulders, even seen from one side,
/// is an arc about a quarter as deep as it is wide and at most 0.7 m long.
bool flat_xy(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& piece) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int i : piece) m += points[static_cast<std::size_t>(i)].head<2>().cast<double>();
  m /= static_cast<double>(piece.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : piece) {
    const Eigen::Vector2d d = points[static_cast<std::size_t>(i)].head<2>().cast<double>() - m;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double lo = std::max(0.0, eig.eigenvalues()(0)), hi = eig.eigenvalues()(1);
  if (!(lo > 0.12 * 0.12 * hi)) return true;
  // Wider than a person's shoulders and arms (0.7 m) along its major axis: a face, not a head.
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  double smin = std::numeric_limits<double>::infinity(), smax = -smin;
  for (int i : piece) {
    const double s = major.dot(points[static_cast<std::size_t>(i)].head<2>().cast<double>() - m);
    smin = std::min(smin, s);
    smax = std::max(smax, s);
  }
  return smax - smin > 0.7;
}

}  // namespace

int split_by_heads(const std::vector<Eigen::Vector3f>& points, const SplitConfig& config,
                   std::vector<std::vector<int>>& clusters) {
  if (!config.heads) return 0;
  // The layer of a wall or a hedge is large; its pieces say nothing about people.
  constexpr std::size_t kMaxLayer = 600;
  int splits = 0;
  const std::size_t original = clusters.size();
  for (std::size_t c = 0; c < original; ++c) {
    const std::vector<int>& idx = clusters[c];
    if (static_cast<int>(idx.size()) < 2 * config.min_points) continue;
    float zlo = std::numeric_limits<float>::infinity(), zhi = -zlo;
    Eigen::Vector2f lo = Eigen::Vector2f::Constant(zlo), hi = Eigen::Vector2f::Constant(zhi);
    for (int i : idx) {
      const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
      zlo = std::min(zlo, p.z());
      zhi = std::max(zhi, p.z());
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    if (zhi - zlo < config.head_min_height) continue;
    if ((hi - lo).maxCoeff() > config.head_max_extent) continue;
    std::vector<int> layer;
    const float from = zhi - static_cast<float>(config.head_layer);
    for (int i : idx)
      if (points[static_cast<std::size_t>(i)].z() >= from) layer.push_back(i);
    if (layer.size() > kMaxLayer) continue;
    std::vector<std::vector<int>> pieces = pieces_xy(points, layer, config.head_eps);
    std::stable_sort(
        pieces.begin(), pieces.end(), [](const std::vector<int>& x, const std::vector<int>& y) {
          return x.size() > y.size();  // stable order: ties keep the first member's order
        });
    if (pieces.size() < 2 || static_cast<int>(pieces[1].size()) < config.head_min_points ||
        static_cast<double>(pieces[1].size()) <
            config.head_min_ratio * static_cast<double>(pieces[0].size()))
      continue;
    // Heads and shoulders stand upright through the layer; a box's top plate, seen from above
    // beside the top edge of its near face, is a flat piece.
    bool upright = true;
    for (std::size_t k = 0; k < 2; ++k) {
      float plo = std::numeric_limits<float>::infinity(), phi = -plo;
      for (int i : pieces[k]) {
        plo = std::min(plo, points[static_cast<std::size_t>(i)].z());
        phi = std::max(phi, points[static_cast<std::size_t>(i)].z());
      }
      upright = upright && phi - plo >= 0.5f * static_cast<float>(config.head_layer);
      upright = upright && !flat_xy(points, pieces[k]);
    }
    if (!upright) continue;
    Eigen::Vector2f centre[2];
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2f m = Eigen::Vector2f::Zero();
      for (int i : pieces[static_cast<std::size_t>(k)])
        m += points[static_cast<std::size_t>(i)].head<2>();
      centre[k] = m / static_cast<float>(pieces[static_cast<std::size_t>(k)].size());
    }
    const Eigen::Vector2f axis = centre[1] - centre[0];
    const float separation = axis.norm();
    if (!(separation >= config.head_min_separation)) continue;
    const Eigen::Vector2f u = axis / separation;
    const Eigen::Vector2f mid = 0.5f * (centre[0] + centre[1]);
    const float half_gap = 0.5f * static_cast<float>(config.head_eps);
    const float below = from - static_cast<float>(config.head_layer);
    int in_gap = 0;
    std::vector<std::vector<int>> parts(2);
    for (int i : idx) {
      const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
      const float s_along = u.dot(p.head<2>() - mid);
      if (std::abs(s_along) <= half_gap && p.z() < from && p.z() >= below) ++in_gap;
      parts[s_along < 0.0f ? 0 : 1].push_back(i);
    }
    if (in_gap > 1) continue;
    bool ok = true;
    for (const std::vector<int>& part : parts)
      ok = ok && static_cast<int>(part.size()) >= config.min_points;
    if (!ok) continue;
    clusters[c] = std::move(parts[0]);
    for (std::size_t k = 1; k < parts.size(); ++k) clusters.push_back(std::move(parts[k]));
    ++splits;
  }
  return splits;
}

}  // namespace dynobs
