#include "dynobs/app/seeds.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dynobs/util/text.hpp"

namespace dynobs::app {

namespace {

/// One item of the list: the seeds first..last.
struct SeedRange {
  std::uint64_t first = 0, last = 0;
};

const char* const kSyntax =
    "expected seeds as N, A..B or a comma-separated list of them (e.g. 1..5, 1,3, 6..10)";

std::uint64_t seed_of(std::string_view s, std::string_view item) {
  const auto v = text::to_int<std::uint64_t>(s);
  if (!v) throw std::invalid_argument(std::string(kSyntax) + ", got '" + std::string(item) + "'");
  if (*v > kMaxSeed)
    throw std::invalid_argument("seed " + std::string(s) + " is above the largest seed, " +
                                std::to_string(kMaxSeed));
  return *v;
}

SeedRange range_of(std::string_view item) {
  const auto dots = item.find("..");
  if (dots == std::string_view::npos) {
    const std::uint64_t s = seed_of(item, item);
    return {s, s};
  }
  const SeedRange r{seed_of(item.substr(0, dots), item), seed_of(item.substr(dots + 2), item)};
  if (r.last < r.first)
    throw std::invalid_argument("seeds " + std::string(item) + ": a range A..B needs A <= B");
  return r;
}

}  // namespace

std::vector<std::uint64_t> parse_seeds(std::string_view text) {
  std::vector<SeedRange> ranges;
  std::uint64_t count = 0;
  for (const auto& item : text::split(text, ',')) {
    if (item.empty())
      throw std::invalid_argument(std::string(kSyntax) + ", got '" + std::string(text) + "'");
    const SeedRange r = range_of(item);
    count += r.last - r.first + 1;  // <= kMaxSeed + 1 per item: no overflow before the check
    if (count > kMaxSeeds)
      throw std::invalid_argument("seeds " + std::string(text) + ": more than " +
                                  std::to_string(kMaxSeeds) + " seeds");
    ranges.push_back(r);
  }
  auto sorted = ranges;
  std::sort(sorted.begin(), sorted.end(),
            [](const SeedRange& a, const SeedRange& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first <= sorted[i - 1].last)
      throw std::invalid_argument("seeds " + std::string(text) + ": seed " +
                                  std::to_string(sorted[i].first) + " is listed twice");
  std::vector<std::uint64_t> seeds;
  seeds.reserve(count);
  for (const auto& r : ranges)
    for (std::uint64_t s = r.first;; ++s) {
      seeds.push_back(s);
      if (s == r.last) break;
    }
  return seeds;
}

}  // namespace dynobs::app
