#include "dynobs/perception/shadow_merge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "dynobs/perception/obb.hpp"

namespace dynobs {
namespace {

/// The points of `members` within `reach` of the box [lo, hi].
std::vector<int> near_box(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<int>& members, const Eigen::Vector3f& lo,
                          const Eigen::Vector3f& hi, float reach) {
  std::vector<int> out;
  for (int i : members) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
    const Eigen::Vector3f d = (lo - p).cwiseMax(p - hi).cwiseMax(Eigen::Vector3f::Zero());
    if (d.squaredNorm() <= reach * reach) out.push_back(i);
  }
  return out;
}

/// The two nearest points of clusters a and b (indices into points) and their squared distance;
/// only points within `reach` of the other cluster's box [lo, hi] are compared.
float nearest_pair(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& a,
                   const Eigen::Vector3f& a_lo, const Eigen::Vector3f& a_hi,
                   const std::vector<int>& b, const Eigen::Vector3f& b_lo,
                   const Eigen::Vector3f& b_hi, float reach, int& ia, int& ib) {
  const std::vector<int> a_near = near_box(points, a, b_lo, b_hi, reach);
  const std::vector<int> b_near = near_box(points, b, a_lo, a_hi, reach);
  float best = std::numeric_limits<float>::infinity();
  for (int i : a_near) {
    for (int j : b_near) {
      const float d =
          (points[static_cast<std::size_t>(i)] - points[static_cast<std::size_t>(j)]).squaredNorm();
      if (d < best) {
        best = d;
        ia = i;
        ib = j;
      }
    }
  }
  return best;
}

/// Whether at least half of `members` (and at least one) lie inside `box` grown by margin.
bool half_inside(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& members,
                 const Obb& box, double margin) {
  std::size_t inside = 0;
  for (int i : members)
    inside += contains(box, points[static_cast<std::size_t>(i)].cast<double>(), margin);
  return inside > 0 && 2 * inside >= members.size();
}

/// Whether the gap between pa and pb lies in the shadow of something nearer than `near`: of its
/// samples, at least min_shadowed have a return in `now` clearly in front of range `near` in their
/// direction, and none was seen empty (Free).
bool gap_in_shadow(const DepthImage& now, const Eigen::Vector3f& pa, const Eigen::Vector3f& pb,
                   float near, const ShadowMergeConfig& config) {
  const int n = std::max(1, static_cast<int>((pb - pa).norm() / config.step));
  const Eigen::Vector3f& o = now.origin();
  int shadowed = 0;
  for (int k = 1; k <= n; ++k) {
    const float f = static_cast<float>(k) / static_cast<float>(n + 1);
    const Eigen::Vector3f s = pa + f * (pb - pa);
    const float r = (s - o).norm();
    if (!(r > 0.0f)) continue;
    if (now.test(s) == RayTest::Free) return false;
    shadowed += now.test(o + (near / r) * (s - o)) == RayTest::Occluded;
  }
  return shadowed > 0 && shadowed >= config.min_shadowed * n;
}

}  // namespace

int merge_shadowed(const std::vector<Eigen::Vector3f>& points, const DepthImage& now,
                   const std::vector<SplitBox>& boxes, const ShadowMergeConfig& config,
                   DbscanResult& result) {
  const int nc = result.num_clusters;
  if (config.max_gap <= 0.0 || nc < 2) return 0;
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<Eigen::Vector3f> lo(nc, Eigen::Vector3f::Constant(inf)),
      hi(nc, Eigen::Vector3f::Constant(-inf));
  std::vector<std::vector<int>> members(static_cast<std::size_t>(nc));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = result.cluster_id[i];
    if (c < 0) continue;
    lo[c] = lo[c].cwiseMin(points[i]);
    hi[c] = hi[c].cwiseMax(points[i]);
    members[static_cast<std::size_t>(c)].push_back(static_cast<int>(i));
  }
  // Candidate pairs: both small enough, their boxes within max_gap.
  const float max_gap = static_cast<float>(config.max_gap);
  const float max_extent = static_cast<float>(config.max_extent);
  auto small = [&](const Eigen::Vector3f& l, const Eigen::Vector3f& h) {
    return h.x() - l.x() <= max_extent && h.y() - l.y() <= max_extent;
  };
  std::vector<std::pair<int, int>> pairs;
  std::vector<char> candidate(static_cast<std::size_t>(nc), 0);
  for (int a = 0; a < nc; ++a) {
    if (!small(lo[a], hi[a])) continue;
    for (int b = a + 1; b < nc; ++b) {
      if (!small(lo[b], hi[b])) continue;
      const Eigen::Vector3f gap =
          (lo[a] - hi[b]).cwiseMax(lo[b] - hi[a]).cwiseMax(Eigen::Vector3f::Zero());
      if (gap.squaredNorm() > max_gap * max_gap) continue;
      pairs.emplace_back(a, b);
      candidate[static_cast<std::size_t>(a)] = candidate[static_cast<std::size_t>(b)] = 1;
    }
  }
  if (pairs.empty()) return 0;
  // Per candidate: whether it is (half inside) a moving track's box or a static track's, and its
  // nearest range from the image's origin.
  std::vector<char> moving(static_cast<std::size_t>(nc), 0), still(moving);
  std::vector<float> near(static_cast<std::size_t>(nc), inf);
  for (int c = 0; c < nc; ++c) {
    const std::size_t cu = static_cast<std::size_t>(c);
    if (!candidate[cu]) continue;
    for (const SplitBox& b : boxes) {
      if (half_inside(points, members[cu], b.box, config.box_margin))
        (b.moving ? moving : still)[cu] = 1;
    }
    for (int i : members[cu])
      near[cu] = std::min(near[cu], (points[static_cast<std::size_t>(i)] - now.origin()).norm());
  }
  // Union-find over the pairs in order; each group's box (and moving flag) kept at its root.
  std::vector<int> parent(nc);
  for (int c = 0; c < nc; ++c) parent[c] = c;
  auto find = [&](int c) { return merge_root(parent, c); };
  std::vector<Eigen::Vector3f> group_lo = lo, group_hi = hi;
  int merges = 0;
  for (const auto& [a, b] : pairs) {
    const int ra = find(a), rb = find(b);
    if (ra == rb) continue;
    // A moving object's part, and nothing a static track holds.
    if (!(moving[ra] || moving[rb]) || still[ra] || still[rb]) continue;
    const Eigen::Vector3f glo = group_lo[ra].cwiseMin(group_lo[rb]);
    const Eigen::Vector3f ghi = group_hi[ra].cwiseMax(group_hi[rb]);
    if (!small(glo, ghi)) continue;
    int ia = -1, ib = -1;
    const float d2 =
        nearest_pair(points, members[static_cast<std::size_t>(a)], lo[a], hi[a],
                     members[static_cast<std::size_t>(b)], lo[b], hi[b], max_gap, ia, ib);
    if (!(d2 <= max_gap * max_gap)) continue;
    // The shadow must be cast by a third object, nearer than every point of both clusters: the
    // gap between an occluder and what lies behind it is always in the occluder's own shadow.
    const float nearest =
        std::min(near[static_cast<std::size_t>(a)], near[static_cast<std::size_t>(b)]);
    if (!gap_in_shadow(now, points[static_cast<std::size_t>(ia)],
                       points[static_cast<std::size_t>(ib)], nearest, config))
      continue;
    const int root = std::min(ra, rb), other = std::max(ra, rb);
    parent[other] = root;
    group_lo[root] = glo;
    group_hi[root] = ghi;
    moving[root] = moving[ra] | moving[rb];
    ++merges;
  }
  if (merges > 0) relabel_merged(parent, result);
  return merges;
}

}  // namespace dynobs
