// split_by_heads (dynobs method): two walkers DBSCAN joined are split apart by their heads and
// shoulders; a single walker and a box seen across its corner are left whole.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dynobs/perception/config.hpp"
#include "dynobs/perception/head_split.hpp"

namespace dynobs {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The half of a walker that faces a sensor on the -x side: an elliptic torso and legs (0.45 m
/// wide, 0.25 m deep) up to 1.45 m and a head (0.2 m) up to 1.75 m, sampled every 5 cm.
void add_walker(double x, double y, std::vector<Eigen::Vector3f>& pts) {
  for (double z = 0.1; z <= 1.75; z += 0.05) {
    const bool head = z > 1.5;
    const double a = head ? 0.1 : 0.225, b = head ? 0.1 : 0.125;
    for (double phi = 0.5 * kPi; phi <= 1.5 * kPi + 1e-9; phi += kPi / 12)
      pts.emplace_back(static_cast<float>(x + b * std::cos(phi)),
                       static_cast<float>(y + a * std::sin(phi)), static_cast<float>(z));
  }
}

std::vector<int> all(const std::vector<Eigen::Vector3f>& pts) {
  std::vector<int> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  return idx;
}

SplitConfig heads_on() {
  SplitConfig c;
  c.heads = true;
  return c;
}

TEST(HeadSplit, TwoWalkersSideBySideAreSplitBetweenThem) {
  std::vector<Eigen::Vector3f> pts;
  add_walker(4.0, 0.0, pts);
  const std::size_t first = pts.size();
  add_walker(4.0, 0.7, pts);  // shoulders 25 cm apart: one DBSCAN cluster at eps 0.3
  std::vector<std::vector<int>> clusters{all(pts)};
  ASSERT_EQ(split_by_heads(pts, heads_on(), clusters), 1);
  ASSERT_EQ(clusters.size(), 2u);
  for (const std::vector<int>& part : clusters) {
    ASSERT_FALSE(part.empty());
    const bool left = static_cast<std::size_t>(part.front()) < first;
    for (int i : part) EXPECT_EQ(static_cast<std::size_t>(i) < first, left) << "point " << i;
  }
  EXPECT_EQ(clusters[0].size() + clusters[1].size(), pts.size());
}

TEST(HeadSplit, OffWhenDisabled) {
  std::vector<Eigen::Vector3f> pts;
  add_walker(4.0, 0.0, pts);
  add_walker(4.0, 0.7, pts);
  std::vector<std::vector<int>> clusters{all(pts)};
  SplitConfig off;
  off.heads = false;
  EXPECT_EQ(split_by_heads(pts, off, clusters), 0);
  EXPECT_EQ(clusters.size(), 1u);
}

TEST(HeadSplit, OneWalkerStaysWhole) {
  std::vector<Eigen::Vector3f> pts;
  add_walker(4.0, 0.0, pts);
  std::vector<std::vector<int>> clusters{all(pts)};
  EXPECT_EQ(split_by_heads(pts, heads_on(), clusters), 0);
  EXPECT_EQ(clusters.size(), 1u);
}

TEST(HeadSplit, ABoxSeenAcrossItsCornerStaysWhole) {
  // A 1.0 x 0.8 x 1.4 m box seen from (-x, -y), as found in table2_cuboid: its -x face (with range
  // noise), and of its -y face only the part beyond 0.35 m from the corner, where returns were
  // sparse. The top layer then falls into two upright pieces with an empty gap between them; the
  // -x face's piece is 0.75 m long, longer than a head and shoulders.
  std::vector<Eigen::Vector3f> pts;
  for (double z = 0.1; z <= 1.4 + 1e-9; z += 0.05) {
    for (double y = -0.35; y <= 0.4 + 1e-9; y += 0.05)
      pts.emplace_back(static_cast<float>(2.5 + 0.05 * std::sin(37 * y + 11 * z)),
                       static_cast<float>(y), static_cast<float>(z));
    for (double x = 2.9; x <= 3.5 + 1e-9; x += 0.05)
      pts.emplace_back(static_cast<float>(x),
                       static_cast<float>(-0.4 + 0.05 * std::sin(29 * x + 13 * z)),
                       static_cast<float>(z));
  }
  std::vector<std::vector<int>> clusters{all(pts)};
  EXPECT_EQ(split_by_heads(pts, heads_on(), clusters), 0);
  EXPECT_EQ(clusters.size(), 1u);
}

}  // namespace
}  // namespace dynobs
