// parse_seeds: the one seed-list syntax of every command that runs over seeds.
#include <gtest/gtest.h>

#include "dynobs/app/seeds.hpp"
#include "temp_dir.hpp"

using dynobs::app::parse_seeds;
using dynobs::test::error_of;
using Seeds = std::vector<std::uint64_t>;

TEST(AppSeeds, ReadsSeedsRangesAndListsInTheOrderGiven) {
  EXPECT_EQ(parse_seeds("7"), Seeds({7}));
  EXPECT_EQ(parse_seeds("1..5"), Seeds({1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_seeds("1,3"), Seeds({1, 3}));  // was: seed 1 only
  EXPECT_EQ(parse_seeds("6..10"), Seeds({6, 7, 8, 9, 10}));
  EXPECT_EQ(parse_seeds("9..10,1..2, 5"), Seeds({9, 10, 1, 2, 5}));
  EXPECT_EQ(parse_seeds("0..0"), Seeds({0}));
  EXPECT_EQ(parse_seeds("9000000000000000"), Seeds({9'000'000'000'000'000ULL}));
}

TEST(AppSeeds, RefusesWhatIsNotAListOfSeeds) {
  for (const char* bad : {"", "1..2x", "x", "1,,2", "1,", "-1", "1.5", "1..", "..3", "1...3",
                          "1..2..3", "0x10", "1 2"}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(error_of([&] { parse_seeds(bad); }).find("expected seeds as N, A..B"),
              std::string::npos)
        << error_of([&] { parse_seeds(bad); });
  }
  EXPECT_NE(error_of([] { parse_seeds("5..3"); }).find("A <= B"), std::string::npos);
  EXPECT_NE(error_of([] { parse_seeds("9000000000000001"); }).find("above the largest seed"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_seeds("4294967297000000000000"); }).find("expected seeds"),
            std::string::npos);
}

TEST(AppSeeds, RefusesASeedListedTwice) {
  EXPECT_NE(error_of([] { parse_seeds("1,1"); }).find("seed 1 is listed twice"), std::string::npos);
  EXPECT_NE(error_of([] { parse_seeds("1..5,3..8"); }).find("seed 3 is listed twice"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_seeds("10..20,5..10"); }).find("seed 10 is listed twice"),
            std::string::npos);
}

TEST(AppSeeds, BoundsTheCountBeforeExpandingAnything) {
  EXPECT_EQ(parse_seeds("1..100000").size(), dynobs::app::kMaxSeeds);
  EXPECT_NE(error_of([] { parse_seeds("0..9000000000000000"); }).find("more than 100000 seeds"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_seeds("1..60000,100001..160000"); }).find("more than"),
            std::string::npos);
}
