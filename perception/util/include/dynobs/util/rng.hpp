// Portable, seedable random numbers: SplitMix64 (Steele, Lea, Flood 2014, "Fast splittable
// pseudorandom number generators"). The same numbers on every platform and standard library,
// unlike std::uniform_real_distribution, so a seed means the same scenario everywhere.
#pragma once

#include <cstdint>

namespace dynobs::rng {

/// The golden-ratio increment of SplitMix64.
inline constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;

/// SplitMix64's output for state `z`: a bijective 64-bit mix, also a good hash of a counter
/// (mix64(seed ^ mix64(k)) gives independent numbers per (seed, k), whatever order k comes in).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += kGolden;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) from the top 53 bits of `h`.
constexpr double unit_from_zero(std::uint64_t h) {
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

/// Uniform in (0, 1] from the top 53 bits of `h` (never 0: safe under a logarithm).
constexpr double unit_to_one(std::uint64_t h) {
  return (static_cast<double>(h >> 11) + 1.0) * 0x1.0p-53;
}

/// The SplitMix64 generator: a 64-bit state stepped by kGolden.
class SplitMix64 {
 public:
  /// A generator whose first output is mix64(seed).
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  /// The next 64 random bits.
  std::uint64_t next() {
    const std::uint64_t z = mix64(state_);
    state_ += kGolden;
    return z;
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit_from_zero(next()); }

 private:
  std::uint64_t state_;
};

}  // namespace dynobs::rng
