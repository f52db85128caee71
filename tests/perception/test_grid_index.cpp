// GridIndex against brute force, with its dense cell table and with its hash table: every point
// within one cell edge of a query lies in the returned neighbour cells, both tables give the same
// cells in the same order, and a far outlier (which makes the bounding box too large for the
// dense table) changes nothing for the other points.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "dynobs/perception/grid_index.hpp"

namespace dynobs {
namespace {

std::vector<Eigen::Vector3f> cloud(std::uint32_t seed, int n) {
  std::mt19937 rng(seed);
  // Different extents per axis, so a mixed-up stride of the dense table shows.
  std::uniform_real_distribution<float> x(-6.0f, 6.0f), y(-3.0f, 2.0f), z(-0.5f, 2.5f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(x(rng), y(rng), z(rng));
  return pts;
}

/// Indices of the indexed points in the cells around q.
std::set<int> candidates(const GridIndex& g, const Eigen::Vector3f& q, bool planar = false) {
  std::vector<int> cells;
  g.neighbour_cells(q, cells, planar);
  std::set<int> out;
  for (int c : cells)
    for (int j = g.cell_begin(c); j < g.cell_begin(c + 1); ++j) out.insert(g.order()[j]);
  return out;
}

TEST(PerceptionGridIndex, DenseAndHashedTablesFindEveryNeighbourAndAgree) {
  const float cell = 0.3f;
  std::vector<Eigen::Vector3f> pts = cloud(7, 3000);
  GridIndex dense;
  dense.build(pts, cell);
  ASSERT_TRUE(dense.dense());
  std::vector<Eigen::Vector3f> with_outlier = pts;
  with_outlier.emplace_back(9.0e4f, -9.0e4f, 3.0e4f);  // 0.3 m cells over 90 km: too many
  GridIndex hashed;
  hashed.build(with_outlier, cell);
  ASSERT_FALSE(hashed.dense());
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> xy(-7.0f, 7.0f), z(-1.0f, 3.0f);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3f q(xy(rng), xy(rng), z(rng));  // inside, on the rim and outside the box
    const std::set<int> a = candidates(dense, q), b = candidates(hashed, q);
    EXPECT_EQ(a, b) << "query " << q.transpose();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if ((pts[i] - q).norm() <= cell) {
        EXPECT_TRUE(a.count(static_cast<int>(i)))
            << "point " << i << " missed near " << q.transpose();
      }
    }
    EXPECT_EQ(dense.find_cell(q) >= 0, hashed.find_cell(q) >= 0);
    // Nearest point within the cell edge: the least (squared distance, index) of brute force.
    std::pair<float, int> want(cell * cell, -1);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::pair<float, int> e((pts[i] - q).squaredNorm(), static_cast<int>(i));
      if (e.first <= cell * cell && (want.second < 0 || e < want)) want = e;
    }
    EXPECT_EQ(dense.nearest(q, cell * cell), want) << "query " << q.transpose();
    EXPECT_EQ(hashed.nearest(q, cell * cell), want) << "query " << q.transpose();
    // k nearest: the k least (squared distance, index) pairs within the radius, sorted.
    std::vector<std::pair<float, int>> all;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const float d2 = (pts[i] - q).squaredNorm();
      if (d2 <= cell * cell) all.emplace_back(d2, static_cast<int>(i));
    }
    std::sort(all.begin(), all.end());
    for (int k : {1, 3, 8, 40}) {  // 40: more than any query here holds, so all of them
      std::vector<std::pair<float, int>> want_k(all.begin(),
                                                all.begin() + std::min<std::size_t>(k, all.size()));
      std::vector<std::pair<float, int>> got;
      dense.knearest(q, cell * cell, k, got);
      EXPECT_EQ(got, want_k) << "k " << k << " query " << q.transpose();
      hashed.knearest(q, cell * cell, k, got);
      EXPECT_EQ(got, want_k) << "k " << k << " query " << q.transpose();
    }
    for (float r2 : {0.0025f, 0.01f, cell * cell}) {
      const bool want_any = !all.empty() && all.front().first <= r2;
      EXPECT_EQ(dense.any_within(q, r2), want_any) << r2 << " query " << q.transpose();
      EXPECT_EQ(hashed.any_within(q, r2), want_any) << r2 << " query " << q.transpose();
    }
    const std::pair<float, int> near = dense.nearest(q, 0.01f);
    EXPECT_EQ(near.second >= 0, want.second >= 0 && want.first <= 0.01f);
  }
  // Same cells, numbered alike, in the same visiting order.
  for (int c = 0; c < dense.cell_count(); ++c) {
    std::vector<int> ca, cb;
    dense.neighbour_cells(c, ca);
    hashed.neighbour_cells(c, cb);
    EXPECT_EQ(ca, cb) << "cell " << c;
  }
}

TEST(PerceptionGridIndex, FarFromTheOriginTheSearchStaysExact) {
  // 5 km out, a float's ulp is 0.5 mm: the pruning bounds (gaps to the neighbour slabs, computed
  // from p's offset in its cell) must still never skip a cell that holds one of the k nearest.
  const float cell = 0.3f;
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 4; ++k)
        pts.emplace_back(5000.0f + 0.1f * i, -3000.0f + 0.1f * j, 10.0f + 0.1f * k);
  GridIndex g;
  g.build(pts, cell);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.2f, 2.2f);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3f q(5000.0f + u(rng), -3000.0f + u(rng), 10.0f + 0.2f * u(rng));
    std::vector<std::pair<float, int>> all;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const float d2 = (pts[i] - q).squaredNorm();
      if (d2 <= cell * cell) all.emplace_back(d2, static_cast<int>(i));
    }
    std::sort(all.begin(), all.end());
    std::vector<std::pair<float, int>> got;
    g.knearest(q, cell * cell, 8, got);
    all.resize(std::min<std::size_t>(8, all.size()));
    EXPECT_EQ(got, all) << q.transpose();
    EXPECT_EQ(g.nearest(q, cell * cell).second, all.empty() ? -1 : all.front().second);
    EXPECT_EQ(g.any_within(q, 0.0025f), !all.empty() && all.front().first <= 0.0025f);
  }
}

TEST(PerceptionGridIndex, PlanarQueriesAndDegenerateInputs) {
  // 2-D data stored with z = 0, queried in its plane only.
  std::vector<Eigen::Vector3f> uv;
  for (int i = 0; i < 50; ++i) uv.emplace_back(0.01f * static_cast<float>(i), 0.0f, 0.0f);
  GridIndex g;
  g.build(uv, 0.02f);
  EXPECT_TRUE(g.dense());
  const std::set<int> c = candidates(g, Eigen::Vector3f(0.1f, 0.0f, 0.0f), true);
  for (int i = 8; i <= 12; ++i) EXPECT_TRUE(c.count(i)) << i;
  // Planar nearest: the least (squared distance, index) within the radius, as brute force finds.
  for (float u = -0.05f; u < 0.56f; u += 0.0037f) {
    const Eigen::Vector3f q(u, 0.004f, 0.0f);
    std::pair<float, int> want(0.0004f, -1);
    for (std::size_t i = 0; i < uv.size(); ++i) {
      const std::pair<float, int> e((uv[i] - q).squaredNorm(), static_cast<int>(i));
      if (e.first <= 0.0004f && (want.second < 0 || e < want)) want = e;
    }
    EXPECT_EQ(g.nearest(q, 0.0004f, true), want) << u;
  }
  // Empty and single-point sets; non-finite coordinates are clamped, not undefined.
  GridIndex e;
  e.build({}, 0.3f);
  EXPECT_EQ(e.cell_count(), 0);
  EXPECT_TRUE(candidates(e, Eigen::Vector3f::Zero()).empty());
  const std::vector<Eigen::Vector3f> odd = {Eigen::Vector3f(1.0f, 2.0f, 3.0f),
                                            Eigen::Vector3f::Constant(std::nanf("")),
                                            Eigen::Vector3f::Constant(1e30f)};
  GridIndex o;
  o.build(odd, 0.3f);
  EXPECT_FALSE(o.dense());
  EXPECT_EQ(candidates(o, Eigen::Vector3f(1.0f, 2.0f, 3.0f)).count(0), 1u);
  EXPECT_EQ(o.nearest(Eigen::Vector3f(1.1f, 2.0f, 3.0f), 0.09f).second, 0);
  EXPECT_EQ(e.nearest(Eigen::Vector3f::Zero(), 0.09f).second, -1);
  // A non-finite point (filed in cell 0) or query is never anyone's neighbour.
  const std::vector<Eigen::Vector3f> with_nan = {Eigen::Vector3f(0.05f, 0.0f, 0.0f),
                                                 Eigen::Vector3f::Constant(std::nanf(""))};
  GridIndex n;
  n.build(with_nan, 0.3f);
  std::vector<std::pair<float, int>> nn;
  n.knearest(Eigen::Vector3f::Zero(), 0.09f, 8, nn);
  ASSERT_EQ(nn.size(), 1u);
  EXPECT_EQ(nn.front().second, 0);
  const Eigen::Vector3f bad = Eigen::Vector3f::Constant(std::nanf(""));
  n.knearest(bad, 0.09f, 8, nn);
  EXPECT_TRUE(nn.empty());
  EXPECT_EQ(n.nearest(bad, 0.09f).second, -1);
  EXPECT_FALSE(n.any_within(bad, 0.09f));
  // A dense table at the clamped end of the coordinate range, queried from the other end: the
  // cell offset (2^31) does not fit an int (UBSan in tools/sanitize would report it).
  const std::vector<Eigen::Vector3f> far = {Eigen::Vector3f(-1e12f, 0.0f, 0.0f),
                                            Eigen::Vector3f(-1e12f, 0.1f, 0.0f)};
  GridIndex f;
  f.build(far, 0.3f);
  EXPECT_TRUE(f.dense());
  const Eigen::Vector3f other_end(1e12f, 0.0f, 0.0f);
  EXPECT_EQ(f.find_cell(other_end), -1);
  EXPECT_EQ(f.nearest(other_end, 0.09f).second, -1);
  EXPECT_TRUE(candidates(f, other_end).empty());
  EXPECT_EQ(candidates(f, Eigen::Vector3f(-1e12f, 0.0f, 0.0f)).size(), 2u);
  // Ties go to the lower index, as a sort of (distance, index) pairs would have it.
  const std::vector<Eigen::Vector3f> twins = {Eigen::Vector3f(0.5f, 0.0f, 0.0f),
                                              Eigen::Vector3f(0.1f, 0.0f, 0.0f),
                                              Eigen::Vector3f(-0.1f, 0.0f, 0.0f)};
  GridIndex t;
  t.build(twins, 0.3f);
  EXPECT_EQ(t.nearest(Eigen::Vector3f::Zero(), 0.09f).second, 1);
}

}  // namespace
}  // namespace dynobs
