// param_table.hpp: typed keys, refusals that leave the field alone, listing, wording.
#include "dynobs/util/param_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <locale>

namespace {

using dynobs::params::ParamError;
using dynobs::params::ParamTable;
using dynobs::params::Range;

enum class Mode { Fast, Exact };

struct Config {
  double gain = 0.5;
  int count = 3;
  std::uint32_t seed = 1;
  bool on = true;
  Mode mode = Mode::Fast;
};

ParamTable table(Config& c) {
  ParamTable t;
  t.real("gain", c.gain, Range{0.0, 1.0, true}, "a gain in (0, 1]");
  t.integer("count", c.count, Range{1, 100}, "an integer in [1, 100]");
  t.integer("seed", c.seed, Range{0, 4294967295.0}, "an unsigned 32-bit integer");
  t.boolean("on", c.on);
  t.choice("mode", c.mode, {{"fast", Mode::Fast}, {"exact", Mode::Exact}}, "fast|exact");
  return t;
}

std::string error_of(Config& c, const std::string& key, const std::string& value) {
  try {
    table(c).set(key, value);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTable, SetsEveryKindOfField) {
  Config c;
  const ParamTable t = table(c);
  t.set("gain", "0.25");
  t.set("count", "1e2");  // a whole number, however it is written
  t.set("seed", "4000000000");
  t.set("on", "false");
  t.set("mode", "exact");
  EXPECT_EQ(c.gain, 0.25);
  EXPECT_EQ(c.count, 100);
  EXPECT_EQ(c.seed, 4000000000u);
  EXPECT_FALSE(c.on);
  EXPECT_EQ(c.mode, Mode::Exact);
}

TEST(ParamTable, RefusedValuesLeaveTheFieldUnchanged) {
  Config c;
  for (const char* bad : {"0", "1.5", "abc", "", "nan", " 0.3"})
    EXPECT_EQ(error_of(c, "gain", bad),
              "parameter 'gain': bad value '" + std::string(bad) + "' (expected a gain in (0, 1])");
  EXPECT_EQ(c.gain, 0.5);
  EXPECT_NE(error_of(c, "count", "2.5"), "");
  EXPECT_NE(error_of(c, "count", "101"), "");
  EXPECT_NE(error_of(c, "seed", "-1"), "");
  EXPECT_NE(error_of(c, "on", "yes"), "");
  EXPECT_NE(error_of(c, "mode", "slow").find("fast|exact"), std::string::npos);
  EXPECT_EQ(c.count, 3);
  EXPECT_EQ(c.seed, 1u);
  EXPECT_TRUE(c.on);
  EXPECT_EQ(c.mode, Mode::Fast);
}

TEST(ParamTable, UnknownKeysListTheKnownOnes) {
  Config c;
  try {
    table(c).set("gian", "0.3");
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.kind, ParamError::Kind::UnknownKey);
    EXPECT_STREQ(e.what(), "unknown parameter 'gian' (expected one of: gain count seed on mode)");
    EXPECT_EQ(e.expected, "gain, count, seed, on, mode");
  }
}

TEST(ParamTable, ErrorsKeepTheirPartsForOtherWordings) {
  Config c;
  try {
    table(c).set("count", "0");
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.kind, ParamError::Kind::BadValue);
    EXPECT_EQ(e.key, "count");
    EXPECT_EQ(e.value, "0");
    EXPECT_EQ(e.expected, "an integer in [1, 100]");
  }
  dynobs::params::Wording w;
  w.bad_value = [](const std::string& k, const std::string& v, const std::string& e) {
    return "--set " + k + "=" + v + ": expected " + e;
  };
  double x = 1;
  ParamTable t(w);
  t.real("x", x, Range{0, 2}, "a number in " + Range{0, 2}.text());
  EXPECT_EQ((Range{1e-3, 1e9}.text()), "[0.001, 1e+09]");
  try {
    t.set("x", "3");
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "--set x=3: expected a number in [0, 2]");
  }
}

TEST(ParamTable, ValuesRoundTripExactly) {
  Config c;
  c.gain = 0.1 + 0.2;  // not a short decimal
  c.mode = Mode::Exact;
  const auto listed = table(c).values();
  ASSERT_EQ(listed.size(), 5u);
  EXPECT_EQ(listed[0].first, "gain");
  Config d;
  const ParamTable t = table(d);
  for (const auto& [k, v] : listed) t.set(k, v);
  EXPECT_EQ(d.gain, c.gain);
  EXPECT_EQ(table(d).values(), listed);
}

TEST(ParamTable, TextsIgnoreTheGlobalLocale) {
  struct Comma : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
  };
  const std::locale saved = std::locale::global(std::locale(std::locale::classic(), new Comma));
  Config c;
  table(c).set("gain", "0.75");
  const std::string range = Range{0.5, 1.5}.text();
  std::locale::global(saved);
  EXPECT_EQ(c.gain, 0.75);
  EXPECT_EQ(range, "[0.5, 1.5]");
}

TEST(ParamTable, FindsTheFirstValueOutsideItsRange) {
  Config c;
  EXPECT_EQ(table(c).first_out_of_range(), nullptr);
  c.count = 0;
  const ParamTable t = table(c);
  ASSERT_NE(t.first_out_of_range(), nullptr);
  EXPECT_EQ(t.first_out_of_range()->key, "count");
}

}  // namespace
