// Angular cells of many sensor-frame directions at once: the projection that builds and queries the
// free-space depth images (free_space.hpp), four directions per instruction where SSE2 is there.
#pragma once

#include <cmath>
#include <cstddef>

namespace dynobs {

/// An angular grid: cell (x, y) holds azimuths [az0 + x·cell, az0 + (x+1)·cell) and elevations
/// likewise from el0; inv_cell = 1 / cell (rad⁻¹).
struct CellGrid {
  float az0 = 0.0f, el0 = 0.0f, inv_cell = 1.0f;
  int width = 0, height = 0;
};

/// atan(z) for |z| <= 1 (odd minimax polynomial, |error| < 1e-5 rad). Deterministic and cheap.
[[gnu::always_inline]] inline float direction_atan_unit(float z) {
  const float z2 = z * z;
  return z *
         (0.99997726f +
          z2 * (-0.33262347f +
                z2 * (0.19354346f + z2 * (-0.11643287f + z2 * (0.05265332f - z2 * 0.01172120f)))));
}

/// atan2(y, x) from direction_atan_unit; 0 for (0, 0). The one mapping that builds and queries an
/// image, so its small warp cancels out.
[[gnu::always_inline]] inline float direction_atan2(float y, float x) {
  constexpr float kPi = 3.14159265358979323846f;
  const float ax = std::abs(x), ay = std::abs(y);
  if (!(ax > 0.0f) && !(ay > 0.0f)) return 0.0f;
  float a = ax >= ay ? direction_atan_unit(ay / ax) : 0.5f * kPi - direction_atan_unit(ax / ay);
  if (x < 0.0f) a = kPi - a;
  return y < 0.0f ? -a : a;
}

/// Cell y·width + x of the direction (x, y, z) whose length is `range`, or -1 when range ≤ 1e-3 or
/// the direction lies outside the grid. The reference for direction_cells.
[[gnu::always_inline]] inline int direction_cell(float x, float y, float z, float range,
                                                 const CellGrid& grid) {
  if (!(range > 1e-3f)) return -1;
  const float az = direction_atan2(y, x);
  const float el = direction_atan2(z, std::sqrt(x * x + y * y));
  const float fx = (az - grid.az0) * grid.inv_cell, fy = (el - grid.el0) * grid.inv_cell;
  if (!(fx >= 0.0f && fy >= 0.0f)) return -1;
  // fx < width is int(fx) < width for fx >= 0, and keeps the conversion in range.
  if (!(fx < static_cast<float>(grid.width) && fy < static_cast<float>(grid.height))) return -1;
  return static_cast<int>(fy) * grid.width + static_cast<int>(fx);
}

/// direction_cell for n directions given as arrays: the same result, bit for bit (SSE2 computes
/// the same IEEE operations in the same order, four lanes at a time; the tail and other targets
/// use direction_cell).
void direction_cells(const float* x, const float* y, const float* z, const float* range,
                     std::size_t n, const CellGrid& grid, int* cell);

}  // namespace dynobs
