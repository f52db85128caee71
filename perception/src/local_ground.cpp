#include "dynobs/perception/local_ground.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>

#include "dynobs/perception/voxel_key.hpp"

namespace dynobs {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::int64_t cell_key(int cx, int cy) {
  // The bits of cx above those of cy (shifted unsigned: a negative value shifted is undefined).
  return static_cast<std::int64_t>(
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
      static_cast<std::uint64_t>(static_cast<std::uint32_t>(cy)));
}

struct Cell {
  int cx = 0, cy = 0;
  int begin = 0, end = 0;                         // into the sorted point list
  Eigen::Vector3f low = Eigen::Vector3f::Zero();  // its second-lowest point (the lowest if alone)
  bool ground = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
};

/// The finite points' (cell key, index) pairs in ascending order, as std::sort would give them:
/// a counting sort over the cells, whose few hundred keys alone are sorted (perf: sorting all the
/// pairs was 3.4 % of bench_perception's samples).
const std::vector<std::pair<std::int64_t, int>>& sort_by_cell(
    const std::vector<Eigen::Vector3f>& points, double inv) {
  thread_local std::vector<std::pair<std::int64_t, int>> pairs, order;
  thread_local std::vector<int> cell_of, count;
  thread_local std::vector<std::pair<std::int64_t, int>> keys;
  thread_local VoxelKeyMap map;
  pairs.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const double fx = std::floor(p.x() * inv), fy = std::floor(p.y() * inv);
    if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) continue;
    pairs.emplace_back(cell_key(static_cast<int>(fx), static_cast<int>(fy)), static_cast<int>(i));
  }
  // Cell ids in first-seen order. The map's empty marker is ~0, the key of cell (-1, -1); with the
  // top bit flipped it would be cx = 2^31 - 1, which |fx| < 1e9 excludes.
  constexpr std::uint64_t kFlip = 1ull << 63;
  map.reset(pairs.size());
  cell_of.resize(pairs.size());
  keys.clear();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    bool inserted = false;
    const std::uint64_t key = static_cast<std::uint64_t>(pairs[k].first) ^ kFlip;
    const int id = map.insert(key, static_cast<int>(keys.size()), inserted);
    if (inserted) keys.emplace_back(pairs[k].first, id);
    cell_of[k] = id;
  }
  std::sort(keys.begin(), keys.end());
  // Start of each cell's run in key order; within a run the indices keep their ascending order.
  count.assign(keys.size() + 1, 0);
  for (int id : cell_of) ++count[static_cast<std::size_t>(id) + 1];
  std::vector<int> start(keys.size(), 0);
  int at = 0;
  for (const auto& [key, id] : keys) {
    start[static_cast<std::size_t>(id)] = at;
    at += count[static_cast<std::size_t>(id) + 1];
  }
  order.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    order[static_cast<std::size_t>(start[static_cast<std::size_t>(cell_of[k])]++)] = pairs[k];
  return order;
}

}  // namespace

LocalGround::LocalGround(GroundConfig config) : config_(config) {}

bool LocalGround::height_at(double x, double y, double& z) const {
  const double inv = 1.0 / config_.local_cell;
  const int cx = static_cast<int>(std::floor(x * inv)), cy = static_cast<int>(std::floor(y * inv));
  const Plane* best = nullptr;
  int best_d = 1 << 30;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const std::int64_t key = cell_key(cx + dx, cy + dy);
      const auto it = std::lower_bound(planes_.begin(), planes_.end(), key,
                                       [](const Plane& p, std::int64_t k) { return p.key < k; });
      if (it == planes_.end() || it->key != key) continue;
      const int d = dx * dx + dy * dy;
      if (d < best_d) {
        best_d = d;
        best = &*it;
      }
    }
  }
  if (!best || !(std::abs(best->normal.z()) > 1e-6)) return false;
  // In its own cell the plane; farther out the plane at that cell's centre (a tilted plane
  // extrapolated over metres goes wrong).
  const double inside = best_d == 0;
  const double px = inside ? x : (best->cx + 0.5) * config_.local_cell;
  const double py = inside ? y : (best->cy + 0.5) * config_.local_cell;
  z = -(best->normal.x() * px + best->normal.y() * py + best->d) / best->normal.z();
  return std::isfinite(z);
}

LocalGroundResult LocalGround::segment(const std::vector<Eigen::Vector3f>& points,
                                       std::vector<std::uint8_t>& is_ground) {
  const GroundConfig& config = config_;
  planes_.clear();
  LocalGroundResult out;
  is_ground.assign(points.size(), 0);
  const double g = config.local_cell;
  const double inv = 1.0 / g;
  // Points sorted by cell (key, then index: deterministic).
  const std::vector<std::pair<std::int64_t, int>>& order = sort_by_cell(points, inv);
  std::vector<Cell> cells;
  std::vector<std::int64_t> keys;
  for (std::size_t k = 0; k < order.size();) {
    std::size_t e = k;
    while (e < order.size() && order[e].first == order[k].first) ++e;
    Cell c;
    const Eigen::Vector3f& p0 = points[order[k].second];
    c.cx = static_cast<int>(std::floor(p0.x() * inv));
    c.cy = static_cast<int>(std::floor(p0.y() * inv));
    c.begin = static_cast<int>(k);
    c.end = static_cast<int>(e);
    // Second-lowest point: robust to one stray return below the ground.
    int lo1 = -1, lo2 = -1;
    for (std::size_t j = k; j < e; ++j) {
      const int i = order[j].second;
      if (lo1 < 0 || points[i].z() < points[lo1].z()) {
        lo2 = lo1;
        lo1 = i;
      } else if (lo2 < 0 || points[i].z() < points[lo2].z()) {
        lo2 = i;
      }
    }
    c.low = points[lo2 >= 0 ? lo2 : lo1];
    cells.push_back(c);
    keys.push_back(order[k].first);
    k = e;
  }
  out.cells = static_cast<int>(cells.size());
  if (cells.empty()) return out;
  auto find = [&](int cx, int cy) {
    const auto it = std::lower_bound(keys.begin(), keys.end(), cell_key(cx, cy));
    return it != keys.end() && *it == cell_key(cx, cy) ? static_cast<int>(it - keys.begin()) : -1;
  };
  // Seeds: cells whose low point is within max_step of the low percentile of all cells' lows.
  std::vector<float> lows(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) lows[c] = cells[c].low.z();
  const std::size_t q =
      std::min(lows.size() - 1,
               static_cast<std::size_t>(config.percentile * static_cast<double>(lows.size())));
  std::nth_element(lows.begin(), lows.begin() + static_cast<std::ptrdiff_t>(q), lows.end());
  const float seed_limit = lows[q] + static_cast<float>(config.local_max_step);
  const double slope = std::tan(config.local_max_slope_deg * kPi / 180.0);
  std::deque<int> queue;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c].low.z() <= seed_limit) {
      cells[c].ground = true;
      queue.push_back(static_cast<int>(c));
    }
  }
  // Growth: a neighbour is ground if its low point is reachable under the slope and step limits.
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int n = find(cells[c].cx + dx, cells[c].cy + dy);
        if (n < 0 || cells[n].ground) continue;
        const Eigen::Vector3f d = cells[n].low - cells[c].low;
        const double run = std::hypot(d.x(), d.y());
        if (std::abs(d.z()) <= slope * run + config.local_max_step) {
          cells[n].ground = true;
          queue.push_back(n);
        }
      }
    }
  }
  // Per ground cell: the least-squares plane of its 3x3 ground neighbourhood's low points.
  const double min_nz = std::cos(config.local_max_slope_deg * kPi / 180.0);
  auto fit = [&](const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& normal, double& d) {
    if (pts.size() < 3) return false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    const Eigen::Vector3d lambda = es.eigenvalues();
    Eigen::Vector3d n = es.eigenvectors().col(0);
    if (n.z() < 0) n = -n;
    // Collinear points (a one-cell-wide strip) or a plane steeper than the slope limit: no plane.
    if (!(lambda(1) > 1e-4 * static_cast<double>(pts.size())) || !n.allFinite() || n.z() < min_nz)
      return false;
    normal = n.normalized();
    d = -normal.dot(mean);
    return true;
  };
  for (Cell& c : cells) {
    if (!c.ground) continue;
    ++out.ground_cells;
    std::vector<Eigen::Vector3d> lowpts;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int n = find(c.cx + dx, c.cy + dy);
        if (n >= 0 && cells[n].ground) lowpts.push_back(cells[n].low.cast<double>());
      }
    }
    c.normal = Eigen::Vector3d::UnitZ();
    c.d = -static_cast<double>(c.low.z());
    fit(lowpts, c.normal, c.d);
    planes_.push_back(Plane{cell_key(c.cx, c.cy), c.cx, c.cy, c.normal, c.d});
    for (int j = c.begin; j < c.end; ++j) {
      const int i = order[static_cast<std::size_t>(j)].second;
      if (c.normal.dot(points[i].cast<double>()) + c.d < config.inlier_threshold) {
        is_ground[i] = 1;
        ++out.inliers;
      }
    }
  }
  return out;
}

}  // namespace dynobs
