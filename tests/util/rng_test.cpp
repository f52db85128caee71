// rng.hpp: SplitMix64 gives the reference sequence, and the unit intervals are what they claim.
#include "dynobs/util/rng.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace rng = dynobs::rng;

namespace {

TEST(Rng, SplitMix64GivesTheReferenceSequence) {
  // Vigna's splitmix64.c seeded with 0 starts 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4.
  rng::SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xe220a8397b1dcdafull);
  EXPECT_EQ(g.next(), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(rng::mix64(0), 0xe220a8397b1dcdafull);
}

TEST(Rng, SameSeedSameNumbersDifferentSeedOthers) {
  rng::SplitMix64 a(7), b(7), c(8);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, UnitIntervalsHaveTheirEnds) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(rng::unit_from_zero(0), 0.0);
  EXPECT_LT(rng::unit_from_zero(kMax), 1.0);
  EXPECT_GT(rng::unit_to_one(0), 0.0);
  EXPECT_EQ(rng::unit_to_one(kMax), 1.0);
  rng::SplitMix64 g(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = g.uniform(-2.0, 5.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 5.0);
  }
}

}  // namespace
