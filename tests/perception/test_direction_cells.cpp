// The batched projection of the free-space depth images (direction_cells.hpp): the same cells as
// the one-point reference, bit for bit, and an atan2 within its stated error of libm's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dynobs/perception/direction_cells.hpp"
#include "dynobs/perception/free_space.hpp"

namespace {

using dynobs::CellGrid;

/// The AVIA's 70.4° x 77.2° field of view in 0.6° cells with one spare cell a side, as DepthImage
/// builds it.
CellGrid avia_grid() {
  const double deg = 3.14159265358979323846 / 180.0, cell = 0.6 * deg;
  CellGrid g;
  g.inv_cell = static_cast<float>(1.0 / cell);
  g.width = static_cast<int>(std::ceil(70.4 * deg / cell)) + 2;
  g.height = static_cast<int>(std::ceil(77.2 * deg / cell)) + 2;
  g.az0 = static_cast<float>(-0.5 * 70.4 * deg - cell);
  g.el0 = static_cast<float>(-0.5 * 77.2 * deg - cell);
  return g;
}

struct Directions {
  std::vector<float> x, y, z, range;
  void add(float a, float b, float c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
    range.push_back(std::sqrt(a * a + b * b + c * c));
  }
};

/// Random directions over the whole sphere and inside the field of view, at 0.1-20 m, and the
/// awkward ones: the origin, signed zeros, the axes, |x| = |y| (the polynomial's branch), cell
/// edges, ranges at the 1e-3 m floor and huge coordinates.
Directions awkward_directions() {
  Directions d;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), r(0.1f, 20.0f);
  for (int i = 0; i < 4000; ++i) {
    const float a = u(rng), b = u(rng), c = u(rng), s = r(rng);
    d.add(s * a, s * b, s * c);            // anywhere
    d.add(s, s * 0.7f * b, s * 0.8f * c);  // mostly in view
  }
  const float z = 0.0f, nz = -0.0f, big = 1e30f, tiny = 1e-4f;
  for (float a : {z, nz, 1.0f, -1.0f, tiny, big})
    for (float b : {z, nz, 1.0f, -1.0f, tiny, big})
      for (float c : {z, nz, 0.5f, -0.5f}) d.add(a, b, c);
  for (float s : {0.5f, 3.0f, 11.9f}) {
    d.add(s, s, 0.0f);
    d.add(s, -s, s);
    d.add(-s, s, -s);
  }
  const CellGrid g = avia_grid();
  for (int k = 0; k <= g.width; ++k) {  // azimuths on the cell edges
    const float az = g.az0 + static_cast<float>(k) / g.inv_cell;
    d.add(5.0f * std::cos(az), 5.0f * std::sin(az), 0.0f);
  }
  d.x.push_back(1e-4f);  // a range at the floor, whatever the coordinates
  d.y.push_back(0.0f);
  d.z.push_back(0.0f);
  d.range.push_back(1e-3f);
  d.add(0.0f, 0.0f, 0.0f);
  // Pairs of adjacent floats across a cell edge of the one-point mapping, in azimuth and in
  // elevation: any other rounding anywhere in the batch moves some of these edges.
  std::uniform_real_distribution<float> in_view(-0.5f, 0.5f);
  for (int k = 0; k < 400; ++k) {
    const bool along_y = k % 2 == 0;
    float p[3] = {6.0f, 6.0f * in_view(rng), 6.0f * in_view(rng)};
    float& v = along_y ? p[1] : p[2];
    auto cell = [&](float value) {
      const float saved = v;
      v = value;
      const int c = dynobs::direction_cell(p[0], p[1], p[2],
                                           std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), g);
      v = saved;
      return c;
    };
    float lo = v, hi = v + 0.02f;  // about one cell further at 6 m
    const int c_lo = cell(lo);
    if (c_lo < 0 || cell(hi) == c_lo) continue;
    while (std::nextafter(lo, hi) < hi) {
      const float mid = 0.5f * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (cell(mid) == c_lo ? lo : hi) = mid;
    }
    for (float value : {lo, hi}) {
      v = value;
      d.add(p[0], p[1], p[2]);
    }
  }
  if (d.x.size() % 4 == 0) d.add(2.0f, 0.5f, 0.25f);  // not a multiple of 4: the tail runs too
  return d;
}

TEST(PerceptionDirectionCells, TheBatchGivesTheOnePointCellsBitForBit) {
  const CellGrid g = avia_grid();
  const Directions d = awkward_directions();
  ASSERT_NE(d.x.size() % 4, 0u);
  std::vector<int> batch(d.x.size(), -2);
  dynobs::direction_cells(d.x.data(), d.y.data(), d.z.data(), d.range.data(), d.x.size(), g,
                          batch.data());
  int inside = 0, outside = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    const int one = dynobs::direction_cell(d.x[i], d.y[i], d.z[i], d.range[i], g);
    ASSERT_EQ(batch[i], one) << "direction " << i << ": (" << d.x[i] << ", " << d.y[i] << ", "
                             << d.z[i] << ")";
    ASSERT_GE(one, -1);
    ASSERT_LT(one, g.width * g.height);
    (one >= 0 ? inside : outside) += 1;
  }
  // Both outcomes are exercised in quantity.
  EXPECT_GT(inside, 3000);
  EXPECT_GT(outside, 3000);
}

TEST(PerceptionDirectionCells, TheCellIsTheOneOfTheDirectionsAngles) {
  // Against libm: the cell of a direction well inside a cell is the cell its true angles give.
  const CellGrid g = avia_grid();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> cx(0.1, g.width - 1.1), cy(0.1, g.height - 1.1);
  for (int i = 0; i < 2000; ++i) {
    const double fx = std::floor(cx(rng)) + 0.5, fy = std::floor(cy(rng)) + 0.5;
    const double az = g.az0 + fx / g.inv_cell, el = g.el0 + fy / g.inv_cell;
    const float x = static_cast<float>(std::cos(el) * std::cos(az)),
                y = static_cast<float>(std::cos(el) * std::sin(az)),
                z = static_cast<float>(std::sin(el));
    int cell = -2;
    const float range = std::sqrt(x * x + y * y + z * z);
    dynobs::direction_cells(&x, &y, &z, &range, 1, g, &cell);
    EXPECT_EQ(cell, static_cast<int>(fy) * g.width + static_cast<int>(fx));
  }
}

TEST(PerceptionDirectionCells, Atan2IsWithinItsStatedErrorOfLibm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const float y = u(rng), x = u(rng);
    worst = std::max(worst, std::abs(static_cast<double>(dynobs::direction_atan2(y, x)) -
                                     std::atan2(static_cast<double>(y), static_cast<double>(x))));
  }
  EXPECT_LT(worst, 1.2e-5);
  EXPECT_GT(worst, 1e-7);  // it is a polynomial, not libm
  EXPECT_EQ(dynobs::direction_atan2(0.0f, 0.0f), 0.0f);
  EXPECT_NEAR(dynobs::direction_atan2(1.0f, -1.0f), 3.0 * std::atan(1.0), 1.2e-5);
  EXPECT_NEAR(dynobs::direction_atan2(-1.0f, 0.0f), -2.0 * std::atan(1.0), 1.2e-5);
}

TEST(PerceptionDirectionCells, ADepthImageTestsABatchAsItTestsEachPoint) {
  // A frame of returns on a wall and a box in front of it, tested against a mix of points in
  // front of, on and behind the returns, in view and out of it.
  std::vector<Eigen::Vector3f> frame;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) frame.emplace_back(8.0f, 6.0f * u(rng), 3.0f * u(rng));
  for (int i = 0; i < 3000; ++i) frame.emplace_back(4.0f + 0.2f * u(rng), u(rng), u(rng));
  dynobs::Pose pose;
  pose.p = Eigen::Vector3d(0.0, 0.0, 0.0);
  const dynobs::FreeSpaceConfig config;
  const dynobs::DepthImage image(1.0, pose, frame, 70.4, 77.2, 0.05, config, 12.0);
  std::vector<Eigen::Vector3f> points;
  std::vector<int> idx;
  for (int i = 0; i < 5001; ++i) {
    points.emplace_back(10.0f * u(rng) + 2.0f, 6.0f * u(rng), 3.0f * u(rng));
    if (i % 3 != 1) idx.push_back(i);
  }
  std::vector<dynobs::RayTest> batch(idx.size());
  image.test(points, idx, batch.data());
  int counts[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const dynobs::RayTest one = image.test(points[static_cast<std::size_t>(idx[k])]);
    ASSERT_EQ(batch[k], one) << "point " << idx[k];
    ++counts[static_cast<int>(one)];
  }
  for (int c = 0; c < 4; ++c) EXPECT_GT(counts[c], 50) << "outcome " << c;  // every outcome
}

}  // namespace
