#include "dynobs/perception/dbscan.hpp"

#include <algorithm>
#include <cstring>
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
  // The search runs in the grid's order (position j holds point order[j]), so that a candidate's
  // coordinates and flags are contiguous (no gather through order[]); points are still visited
  // and queued in index order, so the labels are those of Algorithm 1. Coordinates are split per
  // axis for the 4-wide distance test.
  std::vector<int> pos(n);
  for (std::size_t j = 0; j < n; ++j) pos[static_cast<std::size_t>(order[j])] = static_cast<int>(j);
  // kPad spare slots: the 4-wide loop below reads up to 3 past a cell's end (masked off).
  constexpr std::size_t kPad = 3;
  std::vector<float> xs(n + kPad, 0.0f), ys(n + kPad, 0.0f), zs(n + kPad, 0.0f);
  for (std::size_t j = 0; j < n; ++j) {
    xs[j] = sorted[j].x();
    ys[j] = sorted[j].y();
    zs[j] = sorted[j].z();
  }
  std::vector<int> label(n);
  for (std::size_t j = 0; j < n; ++j) label[j] = out.cluster_id[static_cast<std::size_t>(order[j])];
  std::vector<std::uint8_t> core(n, 0);
  // Range query: |N_ε(p)| (p included) and, in fresh[0..nfresh), the neighbours not yet queued.
  // S is a set (S <- S ∪ N): each point enters it once. A labelled point was queued first, so
  // "not queued" is also "not yet in a cluster". Raw pointers keep the inner loop free of reloads
  // (no aliasing through push_back).
  std::vector<int> fresh(n + 4);  // the branch-free loop writes up to 4 slots past the last
  std::size_t nfresh = 0;
  std::vector<std::uint8_t> queued(n + kPad, 0);
  const float* xp = xs.data();
  const float* yp = ys.data();
  const float* zp = zs.data();
  const std::uint8_t* qd = queued.data();
  int* fp = fresh.data();
  auto range_query = [&](std::size_t j0) {
    std::size_t nf = 0;
    const Eigen::Vector3f p = sorted[j0];
    const float px = p.x(), py = p.y(), pz = p.z();
    const int c = grid.cell_of(static_cast<std::size_t>(order[j0]));
    // Four candidates at a time (GCC vector extensions: SSE on x86-64, NEON on ARM), with the same
    // IEEE single-precision operations as (q - p).squaredNorm() <= ε², summed in its order
    // (dx² + (dy² + dz²)), so the same neighbours.
    using F4 = float __attribute__((vector_size(16)));
    using I4 = std::int32_t __attribute__((vector_size(16)));
    const F4 vx = {px, px, px, px}, vy = {py, py, py, py}, vz = {pz, pz, pz, pz};
    const F4 ve = {eps2, eps2, eps2, eps2};
    const I4 lane_id = {0, 1, 2, 3};
    I4 vcount = {0, 0, 0, 0};
    for (int k = nb_begin[c]; k < nb_begin[c + 1]; ++k) {
      const int cell = nb[k];
      if (grid.cell_distance2(cell, p) > eps2) continue;  // no point of that cell can be within ε
      const int end = grid.cell_begin(cell + 1);
      for (int j = grid.cell_begin(cell); j < end; j += 4) {
        F4 x, y, z;
        std::memcpy(&x, xp + j, sizeof x);
        std::memcpy(&y, yp + j, sizeof y);
        std::memcpy(&z, zp + j, sizeof z);
        const F4 dx = x - vx, dy = y - vy, dz = z - vz;
        const F4 d2 = dx * dx + (dy * dy + dz * dz);
        // Lanes past the cell's end read the next cell (or the padding) and are masked off.
        const I4 in = (d2 <= ve) & (lane_id < end - j);
        vcount -= in;
        // Branch-free: about half of the candidates are neighbours, so a branch mispredicts often.
        for (int l = 0; l < 4; ++l) {
          fp[nf] = j + l;
          nf += static_cast<std::size_t>(in[l] & 1) & (qd[j + l] == 0);
        }
      }
    }
    const std::size_t count =
        static_cast<std::size_t>(vcount[0]) + static_cast<std::size_t>(vcount[1]) +
        static_cast<std::size_t>(vcount[2]) + static_cast<std::size_t>(vcount[3]);
    nfresh = nf;
    return count;
  };
  const std::size_t min_pts = static_cast<std::size_t>(config.min_pts);
  std::vector<int> seeds;
  int next_id = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t ji = static_cast<std::size_t>(pos[i]);
    if (label[ji] != kUndefined) continue;
    if (range_query(ji) < min_pts) {
      label[ji] = kNoise;
      continue;
    }
    const int id = next_id++;
    label[ji] = id;
    core[ji] = 1;
    seeds.clear();
    queued[ji] = 1;
    for (std::size_t f = 0; f < nfresh; ++f) {
      const int q = fresh[f];
      if (static_cast<std::size_t>(q) != ji) {
        seeds.push_back(q);
        queued[static_cast<std::size_t>(q)] = 1;
      }
    }
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      const std::size_t q = static_cast<std::size_t>(seeds[s]);
      if (label[q] == kNoise) {
        label[q] = id;  // border point (already known not to be core)
        continue;
      }
      if (label[q] != kUndefined) continue;
      label[q] = id;
      if (range_query(q) < min_pts) continue;  // border point
      core[q] = 1;
      for (std::size_t f = 0; f < nfresh; ++f) {
        seeds.push_back(fresh[f]);
        queued[static_cast<std::size_t>(fresh[f])] = 1;
      }
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    out.cluster_id[static_cast<std::size_t>(order[j])] = label[j];
    out.core[static_cast<std::size_t>(order[j])] = core[j];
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
  auto find = [&](int c) { return merge_root(parent, c); };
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
  if (merges > 0) relabel_merged(parent, result);
  return merges;
}

int merge_root(std::vector<int>& parent, int c) {
  while (parent[c] != c) c = parent[c] = parent[parent[c]];
  return c;
}

void relabel_merged(std::vector<int>& parent, DbscanResult& result) {
  const int nc = result.num_clusters;
  auto find = [&](int c) { return merge_root(parent, c); };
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
}

}  // namespace dynobs
