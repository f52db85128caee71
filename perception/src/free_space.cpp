#include "dynobs/perception/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynobs {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kPi = 3.14159265358979323846f;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// atan(z) for |z| <= 1 (odd minimax polynomial, |error| < 1e-5 rad). Deterministic and cheap; the
/// same mapping builds and queries an image, so its small warp cancels out.
[[gnu::always_inline]] inline float atan_unit(float z) {
  const float z2 = z * z;
  return z *
         (0.99997726f +
          z2 * (-0.33262347f +
                z2 * (0.19354346f + z2 * (-0.11643287f + z2 * (0.05265332f - z2 * 0.01172120f)))));
}

[[gnu::always_inline]] inline float fast_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  if (!(ax > 0.0f) && !(ay > 0.0f)) return 0.0f;
  float a = ax >= ay ? atan_unit(ay / ax) : 0.5f * kPi - atan_unit(ax / ay);
  if (x < 0.0f) a = kPi - a;
  return y < 0.0f ? -a : a;
}

}  // namespace

// Inlined into the image build and the test (perf: a call per point and image was 2.2 % of
// bench_perception's samples); the arithmetic is the same.
[[gnu::always_inline]] inline int DepthImage::cell_of(const Eigen::Vector3f& s,
                                                      float& range) const {
  range = s.norm();
  if (!(range > 1e-3f)) return -1;
  const float az = fast_atan2(s.y(), s.x());
  const float el = fast_atan2(s.z(), std::sqrt(s.x() * s.x() + s.y() * s.y()));
  const float fx = (az - az0_) * inv_cell_, fy = (el - el0_) * inv_cell_;
  if (!(fx >= 0.0f && fy >= 0.0f)) return -1;
  const int x = static_cast<int>(fx), y = static_cast<int>(fy);
  if (x >= width_ || y >= height_) return -1;
  return y * width_ + x;
}

DepthImage::DepthImage(double time, const Pose& pose, const std::vector<Eigen::Vector3f>& points,
                       double fov_h_deg, double fov_v_deg, double parallax,
                       const FreeSpaceConfig& config, double max_range)
    : time_(time) {
  parallax_ = static_cast<float>(std::max(0.0, parallax));
  rt_ = pose.q.toRotationMatrix().transpose().cast<float>();
  origin_ = pose.p.cast<float>();
  const double cell = config.cell_deg * kDeg;
  inv_cell_ = static_cast<float>(1.0 / cell);
  cell_rad_ = static_cast<float>(cell);
  // One spare cell on every side, so the rim cells of the field of view have four neighbours.
  width_ = static_cast<int>(std::ceil(std::min(fov_h_deg, 360.0) * kDeg / cell)) + 2;
  height_ = static_cast<int>(std::ceil(std::min(fov_v_deg, 180.0) * kDeg / cell)) + 2;
  az0_ = static_cast<float>(-0.5 * std::min(fov_h_deg, 360.0) * kDeg - cell);
  el0_ = static_cast<float>(-0.5 * std::min(fov_v_deg, 180.0) * kDeg - cell);
  margin_ = static_cast<float>(config.margin);
  margin_per_m_ = static_cast<float>(config.margin_per_m);
  az_half_ = static_cast<float>(0.5 * std::min(fov_h_deg, 360.0) * kDeg);
  el_half_ = static_cast<float>(0.5 * std::min(fov_v_deg, 180.0) * kDeg);
  empty_radius_ = std::clamp(config.empty_radius, 0, kMaxRadius);
  empty_limit_ = static_cast<float>(std::max(0.0, max_range - config.empty_range_margin));
  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  nearest_.assign(cells, kInf);
  for (const Eigen::Vector3f& p : points) {
    float range = 0.0f;
    const int c = cell_of(rt_ * (p - origin_), range);
    if (c >= 0) nearest_[c] = std::min(nearest_[c], range);
  }
  sides_.assign(cells, 0);
  for (int y = 1; y + 1 < height_; ++y) {
    for (int x = 1; x + 1 < width_; ++x) {
      std::uint8_t sides = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!(nearest_[(y + dy) * width_ + x + dx] < kInf)) continue;
          if (dx < 0) sides |= 1;
          if (dx > 0) sides |= 2;
          if (dy < 0) sides |= 4;
          if (dy > 0) sides |= 8;
        }
      }
      sides_[y * width_ + x] = sides;
    }
  }
  // Square-neighbourhood minima, one ring at a time: the (2r+1)^2 minimum is the 3x3 minimum of
  // the (2r-1)^2 one, taken separably (rows, then columns).
  std::vector<float> row(cells);
  const std::vector<float>* prev = &nearest_;
  for (int r = 1; r <= kMaxRadius; ++r) {
    const std::vector<float>& src = *prev;
    for (int y = 0; y < height_; ++y) {
      const float* in = &src[static_cast<std::size_t>(y) * width_];
      float* out = &row[static_cast<std::size_t>(y) * width_];
      for (int x = 0; x < width_; ++x) {
        float m = in[x];
        if (x > 0) m = std::min(m, in[x - 1]);
        if (x + 1 < width_) m = std::min(m, in[x + 1]);
        out[x] = m;
      }
    }
    std::vector<float>& block = block_min_[r - 1];
    block.resize(cells);
    for (int y = 0; y < height_; ++y) {
      const float* up = &row[static_cast<std::size_t>(std::max(0, y - 1)) * width_];
      const float* mid = &row[static_cast<std::size_t>(y) * width_];
      const float* dn = &row[static_cast<std::size_t>(std::min(height_ - 1, y + 1)) * width_];
      float* out = &block[static_cast<std::size_t>(y) * width_];
      for (int x = 0; x < width_; ++x) out[x] = std::min(mid[x], std::min(up[x], dn[x]));
    }
    prev = &block;
  }
}

RayTest DepthImage::test(const Eigen::Vector3f& p_world) const {
  float range = 0.0f;
  const int c = cell_of(rt_ * (p_world - origin_), range);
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
  const float az = fast_atan2(s.y(), s.x()) / az_half_;
  const float el = fast_atan2(s.z(), std::sqrt(s.x() * s.x() + s.y() * s.y())) / el_half_;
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
  for (int i : idx) {
    bool seen = false, free = false, judged = false;
    for (const DepthImage* im : images) {
      const RayTest r = im->test(points[i]);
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
