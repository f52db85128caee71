#include "dynobs/perception/dbscan.hpp"

#include <algorithm>
#include <limits>

#include "dynobs/perception/grid_index.hpp"

namespace dynobs {

DbscanResult dbscan(const std::vector<Eigen::Vector3f>& input, const DbscanConfig& config) {
  constexpr int kUndefined = -2;
  constexpr int kNoise = -1;
  const std::size_t n = input.size();
  DbscanResult out;
  out.cluster_id.assign(n, kUndefined);
  out.core.assign(n, 0);
  // Non-finite points are parked far away (never neighbours of finite points) and marked noise.
  std::vector<Eigen::Vector3f> points = input;
  for (std::size_t i = 0; i < n; ++i) {
    if (!points[i].allFinite()) {
      points[i] = Eigen::Vector3f::Constant(1e30f);
      out.cluster_id[i] = kNoise;
    }
  }
  const float eps = static_cast<float>(config.eps);
  const float eps2 = eps * eps;
  GridIndex grid;
  grid.build(points, eps);
  // Neighbour cells of each occupied cell, computed once (flat array).
  const int cells = grid.cell_count();
  std::vector<int> nb_begin(cells + 1, 0), nb;
  nb.reserve(static_cast<std::size_t>(cells) * 9);
  std::vector<int> tmp;
  for (int c = 0; c < cells; ++c) {
    grid.neighbour_cells(c, tmp);
    nb.insert(nb.end(), tmp.begin(), tmp.end());
    nb_begin[c + 1] = static_cast<int>(nb.size());
  }
  const std::vector<int>& order = grid.order();
  const std::vector<Eigen::Vector3f>& sorted = grid.sorted_points();
  // Range query: |N_ε(p)| (p included) and, in fresh[0..nfresh), the neighbours not yet in a
  // cluster and not yet queued (only those can still change label). Raw pointers keep the inner
  // loop free of reloads (no aliasing through push_back).
  std::vector<int> fresh(n + 1);  // +1: the branch-free loop writes one slot past the last
  std::size_t nfresh = 0;
  std::vector<std::uint8_t> queued(n, 0);  // S is a set (S <- S ∪ N): each point enters it once
  const Eigen::Vector3f* sp = sorted.data();
  const int* op = order.data();
  const int* label = out.cluster_id.data();
  const std::uint8_t* qd = queued.data();
  int* fp = fresh.data();
  auto range_query = [&](std::size_t i) {
    std::size_t count = 0, nf = 0;
    const Eigen::Vector3f p = points[i];
    const int c = grid.cell_of(i);
    for (int k = nb_begin[c]; k < nb_begin[c + 1]; ++k) {
      const int cell = nb[k];
      if (grid.cell_distance2(cell, p) > eps2) continue;  // no point of that cell can be within ε
      const int end = grid.cell_begin(cell + 1);
      for (int j = grid.cell_begin(cell); j < end; ++j) {
        // Branch-free: about half of the candidates are neighbours, so a branch mispredicts often.
        const int q = op[j];
        const bool in = (sp[j] - p).squaredNorm() <= eps2;
        count += in;
        fp[nf] = q;
        nf += in & (label[q] < 0) & (qd[q] == 0);
      }
    }
    nfresh = nf;
    return count;
  };
  const std::size_t min_pts = static_cast<std::size_t>(config.min_pts);
  std::vector<int> seeds;
  int next_id = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (out.cluster_id[i] != kUndefined) continue;
    if (range_query(i) < min_pts) {
      out.cluster_id[i] = kNoise;
      continue;
    }
    const int id = next_id++;
    out.cluster_id[i] = id;
    out.core[i] = 1;
    seeds.clear();
    queued[i] = 1;
    for (std::size_t f = 0; f < nfresh; ++f) {
      const int q = fresh[f];
      if (static_cast<std::size_t>(q) != i) {
        seeds.push_back(q);
        queued[q] = 1;
      }
    }
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      const int q = seeds[s];
      if (out.cluster_id[q] == kNoise) {
        out.cluster_id[q] = id;  // border point (already known not to be core)
        continue;
      }
      if (out.cluster_id[q] != kUndefined) continue;
      out.cluster_id[q] = id;
      if (range_query(static_cast<std::size_t>(q)) < min_pts) continue;  // border point
      out.core[q] = 1;
      for (std::size_t f = 0; f < nfresh; ++f) {
        seeds.push_back(fresh[f]);
        queued[fresh[f]] = 1;
      }
    }
  }
  out.num_clusters = next_id;
  return out;
}

int merge_fragments(const std::vector<Eigen::Vector3f>& points, const DbscanConfig& config,
                    DbscanResult& result) {
  const int nc = result.num_clusters;
  if (config.merge_z_gap < 0.0 || nc < 2) return 0;
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<Eigen::Vector3f> lo(nc, Eigen::Vector3f::Constant(inf)),
      hi(nc, Eigen::Vector3f::Constant(-inf));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = result.cluster_id[i];
    if (c < 0) continue;
    lo[c] = lo[c].cwiseMin(points[i]);
    hi[c] = hi[c].cwiseMax(points[i]);
  }
  std::vector<int> parent(nc);
  for (int c = 0; c < nc; ++c) parent[c] = c;
  auto find = [&](int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  const float m = static_cast<float>(config.merge_xy_margin);
  const float gz = static_cast<float>(config.merge_z_gap);
  const float mx = static_cast<float>(config.merge_max_xy);
  int merges = 0;
  for (int a = 0; a < nc; ++a) {
    for (int b = a + 1; b < nc; ++b) {
      const int ra = find(a), rb = find(b);
      if (ra == rb) continue;
      // Box of each group is kept at its root.
      bool ok = true;
      for (int d = 0; d < 2 && ok; ++d) {
        ok = lo[ra](d) - m <= hi[rb](d) + m && lo[rb](d) - m <= hi[ra](d) + m &&
             std::max(hi[ra](d), hi[rb](d)) - std::min(lo[ra](d), lo[rb](d)) <= mx;
      }
      if (!ok) continue;
      const float gap = std::max(lo[ra](2), lo[rb](2)) - std::min(hi[ra](2), hi[rb](2));
      if (gap > gz) continue;
      const int root = std::min(ra, rb), other = std::max(ra, rb);
      parent[other] = root;
      lo[root] = lo[root].cwiseMin(lo[other]);
      hi[root] = hi[root].cwiseMax(hi[other]);
      ++merges;
    }
  }
  if (merges == 0) return 0;
  std::vector<int> remap(nc, -1);
  int next = 0;
  for (int c = 0; c < nc; ++c) {
    const int r = find(c);
    if (remap[r] < 0) remap[r] = next++;
    remap[c] = remap[r];
  }
  for (int& c : result.cluster_id) {
    if (c >= 0) c = remap[c];
  }
  result.num_clusters = next;
  return merges;
}

}  // namespace dynobs
