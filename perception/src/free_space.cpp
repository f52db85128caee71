#include "dynobs/perception/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace

// Inlined into the test of single points (perf: a call per point and image was 2.2 % of
// bench_perception's samples); batches go through direction_cells.
[[gnu::always_inline]] inline int DepthImage::cell_of(const Eigen::Vector3f& s,
                                                      float& range) const {
  range = s.norm();
  return direction_cell(s.x(), s.y(), s.z(), range, grid_);
}

void DepthImage::project(const std::vector<Eigen::Vector3f>& points, const int* idx, std::size_t n,
                         Projection& out) const {
  out.x.resize(n);
  out.y.resize(n);
  out.z.resize(n);
  out.range.resize(n);
  out.cell.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f s = rt_ * (points[idx ? static_cast<std::size_t>(idx[k]) : k] - origin_);
    out.x[k] = s.x();
    out.y[k] = s.y();
    out.z[k] = s.z();
    out.range[k] = s.norm();
  }
  direction_cells(out.x.data(), out.y.data(), out.z.data(), out.range.data(), n, grid_,
                  out.cell.data());
}

DepthImage::DepthImage(double time, const Pose& pose, const std::vector<Eigen::Vector3f>& points,
                       double fov_h_deg, double fov_v_deg, double parallax,
                       const FreeSpaceConfig& config, double max_range)
    : time_(time) {
  parallax_ = static_cast<float>(std::max(0.0, parallax));
  rt_ = pose.q.toRotationMatrix().transpose().cast<float>();
  origin_ = pose.p.cast<float>();
  const double cell = config.cell_deg * kDeg;
  const float inv_cell = static_cast<float>(1.0 / cell);
  cell_rad_ = static_cast<float>(cell);
  // One spare cell on every side, so the rim cells of the field of view have four neighbours.
  const int width = static_cast<int>(std::ceil(std::min(fov_h_deg, 360.0) * kDeg / cell)) + 2;
  const int height = static_cast<int>(std::ceil(std::min(fov_v_deg, 180.0) * kDeg / cell)) + 2;
  grid_ = CellGrid{static_cast<float>(-0.5 * std::min(fov_h_deg, 360.0) * kDeg - cell),
                   static_cast<float>(-0.5 * std::min(fov_v_deg, 180.0) * kDeg - cell), inv_cell,
                   width, height};
  margin_ = static_cast<float>(config.margin);
  margin_per_m_ = static_cast<float>(config.margin_per_m);
  az_half_ = static_cast<float>(0.5 * std::min(fov_h_deg, 360.0) * kDeg);
  el_half_ = static_cast<float>(0.5 * std::min(fov_v_deg, 180.0) * kDeg);
  empty_radius_ = std::clamp(config.empty_radius, 0, kMaxRadius);
  empty_limit_ = static_cast<float>(std::max(0.0, max_range - config.empty_range_margin));
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  nearest_.assign(cells, kInf);
  thread_local Projection proj;  // reused: no allocation per frame
  project(points, nullptr, points.size(), proj);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int c = proj.cell[k];
    if (c >= 0) nearest_[c] = std::min(nearest_[c], proj.range[k]);
  }
  // Which of the four sides of each cell's 3x3 block hold a return, from the cells that do (no
  // branch per neighbour: the loops vectorise).
  thread_local std::vector<std::uint8_t> has;
  has.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) has[c] = nearest_[c] < kInf ? 1 : 0;
  sides_.assign(cells, 0);
  for (int y = 1; y + 1 < height; ++y) {
    const std::uint8_t* a = &has[static_cast<std::size_t>(y - 1) * width];
    const std::uint8_t* b = &has[static_cast<std::size_t>(y) * width];
    const std::uint8_t* d = &has[static_cast<std::size_t>(y + 1) * width];
    std::uint8_t* out = &sides_[static_cast<std::size_t>(y) * width];
    for (int x = 1; x + 1 < width; ++x) {
      const int left = a[x - 1] | b[x - 1] | d[x - 1], right = a[x + 1] | b[x + 1] | d[x + 1];
      const int below = a[x - 1] | a[x] | a[x + 1], above = d[x - 1] | d[x] | d[x + 1];
      out[x] = static_cast<std::uint8_t>(left | right << 1 | below << 2 | above << 3);
    }
  }
  // Square-neighbourhood minima, one ring at a time: the (2r+1)^2 minimum is the 3x3 minimum of
  // the (2r-1)^2 one, taken separably (rows, then columns).
  std::vector<float> row(cells);
  const std::vector<float>* prev = &nearest_;
  for (int r = 1; r <= kMaxRadius; ++r) {
    const std::vector<float>& src = *prev;
    for (int y = 0; y < height; ++y) {
      const float* in = &src[static_cast<std::size_t>(y) * width];
      float* out = &row[static_cast<std::size_t>(y) * width];
      // width >= 2 (a spare cell each side of the field of view); the ends have one neighbour.
      out[0] = std::min(in[0], in[1]);
      for (int x = 1; x + 1 < width; ++x) out[x] = std::min(in[x], std::min(in[x - 1], in[x + 1]));
      out[width - 1] = std::min(in[width - 1], in[width - 2]);
    }
    std::vector<float>& block = block_min_[r - 1];
    block.resize(cells);
    for (int y = 0; y < height; ++y) {
      const float* up = &row[static_cast<std::size_t>(std::max(0, y - 1)) * width];
      const float* mid = &row[static_cast<std::size_t>(y) * width];
      const float* dn = &row[static_cast<std::size_t>(std::min(height - 1, y + 1)) * width];
      float* out = &block[static_cast<std::size_t>(y) * width];
      for (int x = 0; x < width; ++x) out[x] = std::min(mid[x], std::min(up[x], dn[x]));
    }
    prev = &block;
  }
}

RayTest DepthImage::test(const Eigen::Vector3f& p_world) const {
  float range = 0.0f;
  const int c = cell_of(rt_ * (p_world - origin_), range);
  return judge(c, range);
}

void DepthImage::test(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& idx,
                      RayTest* out) const {
  thread_local Projection proj;
  project(points, idx.data(), idx.size(), proj);
  for (std::size_t k = 0; k < idx.size(); ++k) out[k] = judge(proj.cell[k], proj.range[k]);
}

RayTest DepthImage::judge(int c, float range) const {
  if (c < 0) return RayTest::Unseen;
  const float margin = margin_ + margin_per_m_ * range;
  if (nearest_[c] < range - margin) return RayTest::Occluded;
  if (sides_[c] != 0xF) return RayTest::Unseen;
  // Cells the parallax of the ray origins spans at this range beyond the half cell that the 3x3
  // block already covers around the point.
  const float extra = std::max(0.0f, std::ceil(parallax_ / (range * cell_rad_) - 0.5f));
  const int r = 1 + static_cast<int>(std::min(extra, static_cast<float>(kMaxRadius)));
  if (r > kMaxRadius) return RayTest::Unseen;
  return block_min_[r - 1][c] > range + margin ? RayTest::Free : RayTest::Seen;
}

bool DepthImage::empty(const Eigen::Vector3f& p_world) const {
  if (empty_radius_ <= 0) return false;
  const Eigen::Vector3f s = rt_ * (p_world - origin_);
  float range = 0.0f;
  const int c = cell_of(s, range);
  if (c < 0 || !(range < empty_limit_)) return false;
  const float az = direction_atan2(s.y(), s.x()) / az_half_;
  const float el = direction_atan2(s.z(), std::sqrt(s.x() * s.x() + s.y() * s.y())) / el_half_;
  if (az * az + el * el > 1.0f) return false;
  return !(block_min_[empty_radius_ - 1][c] < kInf);
}

FreeSpaceHistory::FreeSpaceHistory(FreeSpaceConfig config) : config_(config) {}

void FreeSpaceHistory::add(std::shared_ptr<const DepthImage> image) {
  const double keep_from = image->time() - config_.max_age - kFrameTimeSlack;
  images_.push_back(std::move(image));
  while (!images_.empty() && images_.front()->time() < keep_from) images_.pop_front();
}

std::vector<const DepthImage*> FreeSpaceHistory::images(double t) const {
  std::vector<const DepthImage*> out;
  for (const auto& im : images_) {
    const double age = t - im->time();
    if (age >= config_.min_age - kFrameTimeSlack && age <= config_.max_age + kFrameTimeSlack)
      out.push_back(im.get());
  }
  return out;
}

FreeSpaceCounts FreeSpaceHistory::test(const std::vector<const DepthImage*>& images,
                                       const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<int>& idx,
                                       std::vector<std::uint8_t>& state,
                                       const FreeSpaceConfig& config) {
  FreeSpaceCounts counts;
  const bool empty_claims = config.empty_radius > 0 && !images.empty() &&
                            images.size() >= static_cast<std::size_t>(config.empty_images);
  // Image by image, each projecting the cluster's points in one batch (direction_cells).
  const std::size_t n = idx.size();
  thread_local std::vector<RayTest> tests;
  tests.resize(images.size() * n);
  for (std::size_t k = 0; k < images.size(); ++k)
    images[k]->test(points, idx, tests.data() + k * n);
  for (std::size_t j = 0; j < n; ++j) {
    const int i = idx[j];
    bool seen = false, free = false, judged = false;
    for (std::size_t k = 0; k < images.size(); ++k) {
      const RayTest r = tests[k * n + j];
      seen |= r == RayTest::Seen || r == RayTest::Free;
      free |= r == RayTest::Free;
      judged |= r != RayTest::Unseen;
    }
    if (empty_claims && !judged &&
        std::all_of(images.begin(), images.end(),
                    [&](const DepthImage* im) { return im->empty(points[i]); }))
      seen = free = true;
    state[i] = free ? 2 : seen ? 1 : 0;
    counts.tested += seen;
    counts.free += free;
  }
  return counts;
}

bool has_free_space_evidence(const FreeSpaceCounts& counts, const FreeSpaceConfig& config) {
  return counts.free >= config.min_points &&
         static_cast<double>(counts.free) >= config.min_fraction * counts.tested;
}

}  // namespace dynobs
