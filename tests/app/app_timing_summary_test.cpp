// summarize_timings: the tail of the per-frame perception latency is reported, not only the median.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "dynobs/app/frame_outputs.hpp"

using dynobs::StageTimings;
using dynobs::app::summarize_timings;

TEST(AppTimingSummary, ReportsMedianTailAndMaximumPerStage) {
  // 200 frames of 1 ms and three spikes: the median and p95 hide them, p99 and max do not.
  std::vector<StageTimings> frames(200);
  for (StageTimings& f : frames) f.total = f.motion = 1.0;
  frames[17].total = 40.0;
  frames[123].total = 9.0;
  frames[123].motion = 7.0;
  frames[50].total = 8.0;
  const auto s = summarize_timings(frames);
  EXPECT_DOUBLE_EQ(s.median.total, 1.0);
  EXPECT_DOUBLE_EQ(s.p95.total, 1.0);
  EXPECT_DOUBLE_EQ(s.p99.total, 8.0);  // sorted rank round(0.99 * 199) = 197 of 0..199
  EXPECT_DOUBLE_EQ(s.max.total, 40.0);
  EXPECT_DOUBLE_EQ(s.max.motion, 7.0);
  EXPECT_NEAR(s.mean_total, (197.0 + 40.0 + 9.0 + 8.0) / 200.0, 1e-12);
}

TEST(AppTimingSummary, NoFramesGiveZeros) {
  const auto s = summarize_timings({});
  EXPECT_EQ(s.p99.total, 0.0);
  EXPECT_EQ(s.max.total, 0.0);
  EXPECT_EQ(s.mean_total, 0.0);
}
