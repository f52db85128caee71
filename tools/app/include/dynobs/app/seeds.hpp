// Seed lists, the syntax of `dynobs sweep --seeds`: a seed ("5"), a range
// ("1..5", both ends included) or a comma-separated list of them ("1,3", "1..3,7,10..12").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace dynobs::app {

/// The largest seed a scenario takes (its `seed:` key's bound).
constexpr std::uint64_t kMaxSeed = 9'000'000'000'000'000ULL;
/// The most seeds one list may hold (the bound of a sweep; see README "Running wide").
constexpr std::size_t kMaxSeeds = 100'000;

/// The seeds `text` lists, in the order given; throws std::invalid_argument saying what is wrong
/// (not a seed or range, a range A..B with A > B, a seed above kMaxSeed, a seed listed twice,
/// more than kMaxSeeds seeds). Checked on the ranges before any is expanded.
std::vector<std::uint64_t> parse_seeds(std::string_view text);

}  // namespace dynobs::app
