// Rosette statistics: FOV bounds, samples per frame, lines and their elevation offsets,
// non-repetition, coverage growing with integration time, and the closed form itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "dynobs/sim/scan_pattern.hpp"

namespace {

using dynobs::sim::lidar_preset;
using dynobs::sim::LidarConfig;
using dynobs::sim::ScanPattern;
using dynobs::sim::ScanSample;

constexpr double kDeg = M_PI / 180.0;

/// Fraction of the cells of a `cell`° az/el grid over the FOV ellipse hit by samples [k0, k1).
double coverage(const ScanPattern& p, const LidarConfig& c, std::int64_t k0, std::int64_t k1,
                double cell = 0.5) {
  const int nx = static_cast<int>(c.fov_h_deg / cell), ny = static_cast<int>(c.fov_v_deg / cell);
  std::vector<char> hit(static_cast<std::size_t>(nx * ny), 0);
  for (std::int64_t k = k0; k < k1; ++k) {
    const ScanSample s = p.sample(k);
    const int ix = static_cast<int>((s.az / kDeg + 0.5 * c.fov_h_deg) / cell);
    const int iy = static_cast<int>((s.el / kDeg + 0.5 * c.fov_v_deg) / cell);
    if (ix >= 0 && ix < nx && iy >= 0 && iy < ny) hit[static_cast<std::size_t>(iy * nx + ix)] = 1;
  }
  int inside = 0, covered = 0;  // count only cells whose centre lies inside the FOV ellipse
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double x = ((ix + 0.5) * cell - 0.5 * c.fov_h_deg) / (0.5 * c.fov_h_deg);
      const double y = ((iy + 0.5) * cell - 0.5 * c.fov_v_deg) / (0.5 * c.fov_v_deg);
      if (x * x + y * y > 0.9) continue;
      ++inside;
      covered += hit[static_cast<std::size_t>(iy * nx + ix)];
    }
  }
  return static_cast<double>(covered) / inside;
}

TEST(ScanPattern, FovBoundsForEachPreset) {
  for (const char* name : {"paper", "avia"}) {
    const LidarConfig c = lidar_preset(name);
    const ScanPattern p = ScanPattern::rosette(c);
    double max_az = 0, max_el = -90, min_el = 90;
    const std::int64_t n = p.first_at_or_after(1.0);
    for (std::int64_t k = 0; k < n; ++k) {
      const ScanSample s = p.sample(k);
      max_az = std::max(max_az, std::abs(s.az) / kDeg);
      max_el = std::max(max_el, s.el / kDeg);
      min_el = std::min(min_el, s.el / kDeg);
    }
    EXPECT_LE(max_az, 35.2 + 1e-9) << name;
    EXPECT_GT(max_az, 35.0) << name;  // the rosette reaches the edge of the FOV
    EXPECT_LE(max_el, 38.6 + 1e-9) << name;
    EXPECT_GE(min_el, -38.6 - 1e-9) << name;
    EXPECT_GT(max_el, 38.3) << name;
    EXPECT_LT(min_el, -38.3) << name;
  }
}

TEST(ScanPattern, PointsPerFrameForEachPreset) {
  for (const auto& [name, expected] :
       {std::pair<const char*, int>{"paper", 12000}, {"avia", 24000}}) {
    const LidarConfig c = lidar_preset(name);
    EXPECT_EQ(c.points_per_frame, expected);
    const ScanPattern p = ScanPattern::rosette(c);
    for (int f = 0; f < 50; ++f) {
      const std::int64_t k0 = p.first_at_or_after(f * 0.1), k1 = p.first_at_or_after((f + 1) * 0.1);
      EXPECT_EQ(k1 - k0, expected) << name << " frame " << f;
      EXPECT_GE(p.time(k0), f * 0.1 - 1e-9);
      EXPECT_LT(p.time(k0 - 1), f * 0.1 - 1e-9);
      EXPECT_NEAR(static_cast<double>(k0), f * 0.1 * c.rate(), 1e-6);
    }
  }
}

TEST(ScanPattern, SixLinesInterleavedWithElevationOffsets) {
  const LidarConfig c = lidar_preset("avia");
  const ScanPattern p = ScanPattern::rosette(c);
  ASSERT_EQ(p.lines(), 6);
  // Line = k mod 6; over 5 s the rosette's mean elevation is ~0, so the mean elevation of each
  // line is its offset: (l − 2.5) · 1.03°, line 5 − line 0 = 5.15°.
  std::vector<double> sum(6, 0.0);
  std::vector<long> count(6, 0);
  const std::int64_t n = p.first_at_or_after(5.0);
  for (std::int64_t k = 0; k < n; ++k) {
    const ScanSample s = p.sample(k);
    ASSERT_EQ(s.line, static_cast<int>(k % 6));
    sum[s.line] += s.el / kDeg;
    ++count[s.line];
  }
  std::vector<double> mean(6);
  for (int l = 0; l < 6; ++l) mean[l] = sum[l] / count[l];
  EXPECT_NEAR(mean[5] - mean[0], 5.15, 0.05);
  for (int l = 0; l < 6; ++l) EXPECT_NEAR(mean[l], (l - 2.5) * 1.03, 0.05) << "line " << l;
  for (int l = 1; l < 6; ++l) EXPECT_NEAR(mean[l] - mean[l - 1], 1.03, 0.05) << "line " << l;
}

TEST(ScanPattern, MatchesTheRisleyClosedForm) {
  // Independent evaluation of az = a/2·35.2°, el = b/2·(38.6° − 2.575°) + (l − 2.5)·1.03°.
  const LidarConfig c = lidar_preset("avia");
  const ScanPattern p = ScanPattern::rosette(c);
  const double w1 = 7294.0 / 60.0 * 2 * M_PI, w2 = -4664.0 / 60.0 * 2 * M_PI;
  for (std::int64_t k : {0LL, 1LL, 5LL, 777LL, 123456LL, 24000LL * 600 + 3}) {
    const double t = k / 240000.0;
    const int l = static_cast<int>(k % 6);
    const double tau = t + l * 0.005;
    const double a = std::cos(w1 * tau) + std::cos(w2 * tau);
    const double b = std::sin(w1 * tau) + std::sin(w2 * tau);
    const ScanSample s = p.sample(k);
    EXPECT_NEAR(s.t, t, 1e-12);
    EXPECT_EQ(s.line, l);
    EXPECT_NEAR(s.az / kDeg, a / 2 * 35.2, 1e-6) << k;
    EXPECT_NEAR(s.el / kDeg, b / 2 * (38.6 - 2.575) + (l - 2.5) * 1.03, 1e-6) << k;
  }
  const ScanSample s0 = p.sample(0);  // t = 0, line 0: (a, b) = (2, 0)
  EXPECT_NEAR(s0.az / kDeg, 35.2, 1e-9);
  EXPECT_NEAR(s0.el / kDeg, -2.575, 1e-9);
}

TEST(ScanPattern, DoesNotRepeatFrameToFrame) {
  const LidarConfig c = lidar_preset("avia");
  const ScanPattern p = ScanPattern::rosette(c);
  const std::int64_t n = c.points_per_frame;
  int same = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    const ScanSample a = p.sample(i), b = p.sample(i + n);
    if (std::hypot(a.az - b.az, a.el - b.el) < 0.1 * kDeg) ++same;
  }
  EXPECT_LT(same, n / 50);  // sample i of frame 1 is not sample i of frame 0
  const double one = coverage(p, c, 0, n), two = coverage(p, c, 0, 2 * n);
  EXPECT_GT(two, one * 1.3);  // frame 1 lands on cells frame 0 missed
}

TEST(ScanPattern, CoverageGrowsWithIntegrationTime) {
  const LidarConfig c = lidar_preset("avia");
  const ScanPattern p = ScanPattern::rosette(c);
  // 0.2° cells: fine enough that one second of AVIA samples does not saturate the grid
  const double c01 = coverage(p, c, 0, p.first_at_or_after(0.1), 0.2);
  const double c05 = coverage(p, c, 0, p.first_at_or_after(0.5), 0.2);
  const double c10 = coverage(p, c, 0, p.first_at_or_after(1.0), 0.2);
  RecordProperty("coverage_0.1s", std::to_string(c01));
  RecordProperty("coverage_0.5s", std::to_string(c05));
  RecordProperty("coverage_1s", std::to_string(c10));
  std::printf("coverage of 0.2 deg cells: 0.1 s %.3f, 0.5 s %.3f, 1 s %.3f\n", c01, c05, c10);
  EXPECT_GT(c01, 0.05);
  EXPECT_GT(c05, c01 * 1.2);
  EXPECT_GT(c10, c05 * 1.05);
  EXPECT_LT(c10, 0.99);
}

TEST(ScanPattern, LinesTraceDistinctCurves) {
  // With the per-line time offset the six lines are not copies of one curve shifted in elevation:
  // at equal times, line l and line 0 differ in azimuth for most samples.
  const LidarConfig c = lidar_preset("avia");
  const ScanPattern p = ScanPattern::rosette(c);
  int close = 0, total = 0;
  for (std::int64_t k = 0; k < 24000; k += 6) {
    const ScanSample a = p.sample(k);
    for (int l = 1; l < 6; ++l) {
      const ScanSample b = p.sample(k + l);
      close += std::abs(a.az - b.az) < 0.5 * kDeg;
      ++total;
    }
  }
  EXPECT_LT(close, total / 10);
}

TEST(ScanPattern, FirstAtOrAfterIsExactAtBoundaries) {
  const ScanPattern p = ScanPattern::rosette(lidar_preset("paper"));
  for (double t : {-0.35, 0.0, 1e-9, 0.1, 0.3, 7.7, 1234.5}) {
    const std::int64_t k = p.first_at_or_after(t);
    EXPECT_GE(p.time(k), t - 1e-9);
    EXPECT_LT(p.time(k - 1), t - 1e-9);
  }
}

}  // namespace

TEST(ScanPatternTable, RepeatsItsRowsAndRefusesBadTables) {
  using dynobs::sim::ScanSample;
  const std::vector<ScanSample> rows = {{10.0, 0.1, 0.0, 0}, {10.5, -0.1, 0.2, 1}};
  const ScanPattern p = ScanPattern::from_table(rows, 2);
  EXPECT_TRUE(p.is_table());
  EXPECT_EQ(p.table_size(), 2u);
  EXPECT_DOUBLE_EQ(p.table_period(), 1.0);  // span 0.5 + one mean row spacing
  EXPECT_DOUBLE_EQ(p.sample(3).t, 1.5);     // row 1 of the second cycle, times from row 0
  EXPECT_DOUBLE_EQ(p.sample(3).az, -0.1);
  EXPECT_THROW(ScanPattern::from_table({rows[0]}, 2), std::invalid_argument);
  EXPECT_THROW(ScanPattern::from_table({rows[1], rows[0]}, 2), std::invalid_argument);  // time
  EXPECT_THROW(ScanPattern::from_table({rows[0], rows[0]}, 2), std::invalid_argument);  // span
  EXPECT_THROW(ScanPattern::from_table(rows, 1), std::invalid_argument);  // line 1 of 1 line
}
