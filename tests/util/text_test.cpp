// text.hpp: splitting, and numbers that are strict, locale-free and range-checked.
#include "dynobs/util/text.hpp"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdint>
#include <limits>

namespace text = dynobs::text;

namespace {

using Fields = std::vector<std::string>;

TEST(Text, SplitKeepsEmptyFieldsAndTrims) {
  EXPECT_EQ(text::split("a, b,,c ", ','), (Fields{"a", "b", "", "c"}));
  EXPECT_EQ(text::split("", ','), (Fields{""}));
  EXPECT_EQ(text::split("x,", ','), (Fields{"x", ""}));
  EXPECT_EQ(text::split("\tx\r", ','), (Fields{"x"}));
}

TEST(Text, SplitListDropsEmptyItems) {
  EXPECT_EQ(text::split_list("paper,,baseline-nn,"), (Fields{"paper", "baseline-nn"}));
  EXPECT_TRUE(text::split_list("").empty());
}

TEST(Text, SplitWordsAtRunsOfBlanks) {
  EXPECT_EQ(text::split_words("  1.5 \t2  x\r\n"), (Fields{"1.5", "2", "x"}));
  EXPECT_TRUE(text::split_words(" \t ").empty());
}

TEST(Text, NumbersMustBeTheWholeString) {
  EXPECT_EQ(text::to_double("0.25"), 0.25);
  EXPECT_EQ(text::to_double("-1e-3"), -1e-3);
  EXPECT_EQ(text::to_double("+2"), 2.0);
  EXPECT_EQ(text::to_double(".5"), 0.5);
  for (const char* bad : {"", " 1", "1 ", "1.5x", "0x10", "1,5", "+-1", "++1", "e3", "-"})
    EXPECT_FALSE(text::to_double(bad)) << bad;
}

TEST(Text, NonFiniteNumbersOnlyWhenAskedFor) {
  EXPECT_FALSE(text::to_double("nan"));
  EXPECT_FALSE(text::to_double("inf"));
  EXPECT_FALSE(text::to_double("1e999"));  // out of range, not infinity
  EXPECT_TRUE(std::isnan(*text::to_double("nan", true)));
  EXPECT_EQ(*text::to_double("-inf", true), -std::numeric_limits<double>::infinity());
}

TEST(Text, NumbersIgnoreTheProcessLocale) {
  // A locale with a decimal comma must not change how "0.5" reads (skipped where none exists).
  const char* old = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = old ? old : "C";
  bool comma = false;
  for (const char* name : {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE"})
    if (std::setlocale(LC_NUMERIC, name)) {
      comma = true;
      break;
    }
  EXPECT_EQ(text::to_double("0.5"), 0.5);
  EXPECT_FALSE(text::to_double("0,5"));
  std::setlocale(LC_NUMERIC, saved.c_str());
  if (!comma) GTEST_SKIP() << "no decimal-comma locale installed";
}

TEST(Text, IntegersAreDecimalAndFitTheirType) {
  EXPECT_EQ(text::to_int<int>("-12"), -12);
  EXPECT_EQ(text::to_int<int>("+7"), 7);
  EXPECT_EQ(text::to_int<int>("2147483647"), 2147483647);
  EXPECT_FALSE(text::to_int<int>("2147483648"));
  EXPECT_FALSE(text::to_int<std::uint32_t>("-1"));
  for (const char* bad : {"", "7.0", "1e3", "0x1f", " 3", "3 "})
    EXPECT_FALSE(text::to_int<long>(bad)) << bad;
}

TEST(Text, WholeNumbersAreCheckedBeforeNarrowing) {
  EXPECT_EQ(text::to_whole<int>(1e3), 1000);
  EXPECT_FALSE(text::to_whole<int>(2.5));
  EXPECT_FALSE(text::to_whole<int>(2147483648.0));
  EXPECT_EQ(text::to_whole<int>(-2147483648.0), std::numeric_limits<int>::min());
  EXPECT_EQ(text::to_whole<std::uint32_t>(4294967295.0), 4294967295u);
  EXPECT_FALSE(text::to_whole<std::uint32_t>(4294967296.0));
  EXPECT_FALSE(text::to_whole<std::uint32_t>(-1.0));
  EXPECT_FALSE(text::to_whole<std::int64_t>(9223372036854775808.0));  // 2^63
  EXPECT_FALSE(text::to_whole<int>(std::numeric_limits<double>::quiet_NaN()));
}

TEST(Text, ErrorsNameThePlaceTheExpectationAndTheText) {
  const std::string where = text::location("gt.csv", 12) + ": column 'x'";
  try {
    text::fail(where, "a number", "1.2.3");
    FAIL() << "no error";
  } catch (const text::ParseError& e) {
    EXPECT_STREQ(e.what(), "gt.csv:12: column 'x': expected a number, got '1.2.3'");
  }
  EXPECT_EQ(text::location("f.yaml", 0), "f.yaml");
}

}  // namespace
