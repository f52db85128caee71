// Integer voxel coordinates packed into one 64-bit key, and a small open-addressing hash table.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace dynobs {

/// Integer coordinates of the voxel of edge `inv_size`^-1 that contains p.
/// Coordinates are clamped to ±2^30 so that huge or infinite inputs cannot overflow.
inline Eigen::Vector3i voxel_coord(const Eigen::Vector3f& p, float inv_size) {
  auto axis = [inv_size](float v) {
    const float f = std::floor(v * inv_size);
    constexpr float lim = 1073741824.0f;
    return static_cast<int>(f < -lim ? -lim : (f > lim ? lim : (f == f ? f : 0.0f)));
  };
  return Eigen::Vector3i(axis(p.x()), axis(p.y()), axis(p.z()));
}

/// 21 bits per axis (±1,048,575 voxels: ±100 km at 0.1 m); coordinates outside wrap, which only
/// merges voxels that are ~200 km apart.
inline std::uint64_t voxel_key(const Eigen::Vector3i& c) {
  constexpr std::uint64_t mask = (1ull << 21) - 1;
  return (static_cast<std::uint64_t>(c.x()) & mask) |
         ((static_cast<std::uint64_t>(c.y()) & mask) << 21) |
         ((static_cast<std::uint64_t>(c.z()) & mask) << 42);
}

/// Open-addressing (linear probing) map from voxel key to a dense int id, for O(1) voxel look-ups.
class VoxelKeyMap {
 public:
  /// Empties the map and sizes it for up to `expected` keys.
  void reset(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected + 1) cap <<= 1;
    keys_.assign(cap, kEmpty);
    values_.assign(cap, -1);
    mask_ = cap - 1;
  }
  /// Id of `key`, inserting `next_id` if absent (then `inserted` is true).
  int insert(std::uint64_t key, int next_id, bool& inserted) {
    std::size_t h = hash(key) & mask_;
    while (true) {
      if (keys_[h] == key) {
        inserted = false;
        return values_[h];
      }
      if (keys_[h] == kEmpty) {
        keys_[h] = key;
        values_[h] = next_id;
        inserted = true;
        return next_id;
      }
      h = (h + 1) & mask_;
    }
  }
  /// Id of `key`, or -1 when absent.
  int find(std::uint64_t key) const {
    if (keys_.empty()) return -1;
    std::size_t h = hash(key) & mask_;
    while (true) {
      if (keys_[h] == key) return values_[h];
      if (keys_[h] == kEmpty) return -1;
      h = (h + 1) & mask_;
    }
  }

 private:
  static constexpr std::uint64_t kEmpty = ~0ull;  // not a valid packed key (bit 63 set)
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<int> values_;
  std::size_t mask_ = 0;
};

}  // namespace dynobs
