#include "dynobs/perception/direction_cells.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dynobs {

#if defined(__SSE2__)
namespace {

// Each function below is its scalar namesake in direction_cells.hpp, four lanes at a time: the
// same IEEE single-precision operations in the same order (no FMA: the scalar code is not
// contracted on this target either), with both sides of a branch computed and one selected.

inline __m128 select(__m128 mask, __m128 if_true, __m128 if_false) {
  return _mm_or_ps(_mm_and_ps(mask, if_true), _mm_andnot_ps(mask, if_false));
}

inline __m128 atan_unit4(__m128 z) {
  const __m128 z2 = _mm_mul_ps(z, z);
  __m128 t = _mm_sub_ps(_mm_set1_ps(0.05265332f), _mm_mul_ps(z2, _mm_set1_ps(0.01172120f)));
  t = _mm_add_ps(_mm_set1_ps(-0.11643287f), _mm_mul_ps(z2, t));
  t = _mm_add_ps(_mm_set1_ps(0.19354346f), _mm_mul_ps(z2, t));
  t = _mm_add_ps(_mm_set1_ps(-0.33262347f), _mm_mul_ps(z2, t));
  t = _mm_add_ps(_mm_set1_ps(0.99997726f), _mm_mul_ps(z2, t));
  return _mm_mul_ps(z, t);
}

inline __m128 atan2_4(__m128 y, __m128 x) {
  constexpr float kPi = 3.14159265358979323846f;
  const __m128 sign = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps();
  const __m128 ax = _mm_andnot_ps(sign, x), ay = _mm_andnot_ps(sign, y);
  const __m128 x_major = _mm_cmpge_ps(ax, ay);
  // One division per lane, as the scalar code's branch takes one: ay / ax or ax / ay.
  const __m128 q = _mm_div_ps(select(x_major, ay, ax), select(x_major, ax, ay));
  const __m128 p = atan_unit4(q);
  __m128 a = select(x_major, p, _mm_sub_ps(_mm_set1_ps(0.5f * kPi), p));
  a = select(_mm_cmplt_ps(x, zero), _mm_sub_ps(_mm_set1_ps(kPi), a), a);
  a = select(_mm_cmplt_ps(y, zero), _mm_xor_ps(a, sign), a);
  const __m128 origin = _mm_and_ps(_mm_cmpngt_ps(ax, zero), _mm_cmpngt_ps(ay, zero));
  return _mm_andnot_ps(origin, a);  // +0 at the origin
}

}  // namespace
#endif

void direction_cells(const float* x, const float* y, const float* z, const float* range,
                     std::size_t n, const CellGrid& grid, int* cell) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 az0 = _mm_set1_ps(grid.az0), el0 = _mm_set1_ps(grid.el0);
  const __m128 inv = _mm_set1_ps(grid.inv_cell), zero = _mm_setzero_ps();
  const __m128 w = _mm_set1_ps(static_cast<float>(grid.width));
  const __m128 h = _mm_set1_ps(static_cast<float>(grid.height));
  const __m128 min_range = _mm_set1_ps(1e-3f);
  alignas(16) int xs[4], ys[4];
  for (; i + 4 <= n; i += 4) {
    const __m128 vx = _mm_loadu_ps(x + i), vy = _mm_loadu_ps(y + i), vz = _mm_loadu_ps(z + i);
    const __m128 vr = _mm_loadu_ps(range + i);
    const __m128 az = atan2_4(vy, vx);
    const __m128 el = atan2_4(vz, _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(vx, vx), _mm_mul_ps(vy, vy))));
    const __m128 fx = _mm_mul_ps(_mm_sub_ps(az, az0), inv);
    const __m128 fy = _mm_mul_ps(_mm_sub_ps(el, el0), inv);
    __m128 ok = _mm_cmpgt_ps(vr, min_range);
    ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmpge_ps(fx, zero), _mm_cmpge_ps(fy, zero)));
    ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmplt_ps(fx, w), _mm_cmplt_ps(fy, h)));
    // Lanes that fail are never converted into a cell, so their conversion may saturate.
    _mm_store_si128(reinterpret_cast<__m128i*>(xs), _mm_cvttps_epi32(_mm_and_ps(ok, fx)));
    _mm_store_si128(reinterpret_cast<__m128i*>(ys), _mm_cvttps_epi32(_mm_and_ps(ok, fy)));
    const int mask = _mm_movemask_ps(ok);
    for (int k = 0; k < 4; ++k) cell[i + k] = (mask >> k) & 1 ? ys[k] * grid.width + xs[k] : -1;
  }
#endif
  for (; i < n; ++i) cell[i] = direction_cell(x[i], y[i], z[i], range[i], grid);
}

}  // namespace dynobs
