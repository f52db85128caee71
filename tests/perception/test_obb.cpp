// Oriented bounding boxes: rotated boxes, degenerate inputs, axis alignment to a reference.
#include <gtest/gtest.h>

#include <random>

#include "dynobs/perception/obb.hpp"
#include "dynobs/perception/tracker.hpp"

namespace dynobs {
namespace {

std::vector<int> all_indices(std::size_t n) {
  std::vector<int> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<int>(i);
  return idx;
}

TEST(PerceptionObb, RecoversAxesAndExtentsOfRotatedBox) {
  // Solid box 2.0 x 1.0 x 0.4, rotated by a generic rotation, centred at (3, -1, 2).
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  const Eigen::Vector3d size(2.0, 1.0, 0.4), centre(3.0, -1.0, 2.0);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d local(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z());
    pts.push_back((rot * local + centre).cast<float>());
  }
  const Obb box = fit_obb(pts, all_indices(pts.size()));
  for (int j = 0; j < 3; ++j) {
    EXPECT_GT(std::abs(box.axes.col(j).dot(rot.col(j))), 0.999) << "axis " << j;
    EXPECT_NEAR(box.size(j), size(j), 0.02) << "size " << j;
  }
  EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-9);
  EXPECT_LT((box.center - centre).norm(), 0.02);
  for (const auto& p : pts) EXPECT_TRUE(contains(box, p.cast<double>(), 1e-6));
}

TEST(PerceptionObb, CentreIsMidExtentNotCentroid) {
  // Many points on one end of a segment: centroid near that end, centre in the middle.
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 100; ++i) pts.emplace_back(0.01f * (i % 10), 0.0f, 0.001f * (i / 10));
  pts.emplace_back(4.0f, 0.0f, 0.0f);
  const Obb box = fit_obb(pts, all_indices(pts.size()));
  EXPECT_NEAR(box.center.x(), 2.0, 1e-3);
  EXPECT_LT(centroid(pts, all_indices(pts.size())).x(), 0.1);
  EXPECT_NEAR(box.size(0), 4.0, 1e-3);
}

TEST(PerceptionObb, DegenerateInputsGiveFiniteBoxes) {
  ObbConfig cfg;
  const std::vector<Eigen::Vector3f> one = {{1, 2, 3}};
  Obb b = fit_obb(one, {0}, cfg);
  EXPECT_TRUE(b.center.allFinite() && b.axes.allFinite() && b.size.allFinite());
  EXPECT_NEAR((b.center - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(b.size.minCoeff(), cfg.min_size, 1e-12);
  const std::vector<Eigen::Vector3f> two = {{0, 0, 0}, {1, 1, 0}};
  b = fit_obb(two, {0, 1}, cfg);
  EXPECT_NEAR(b.size(0), std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(b.size(1), cfg.min_size, 1e-6);
  EXPECT_NEAR(b.axes.determinant(), 1.0, 1e-9);
  const std::vector<Eigen::Vector3f> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  b = fit_obb(three, {0, 1, 2}, cfg);
  EXPECT_TRUE(b.size.allFinite());
  EXPECT_NEAR(b.size(2), cfg.min_size, 1e-6);  // planar: thin third axis
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.1f * i, 0.2f * i, -0.1f * i);
  b = fit_obb(line, all_indices(line.size()), cfg);
  EXPECT_TRUE(b.axes.allFinite());
  EXPECT_NEAR(b.axes.determinant(), 1.0, 1e-9);
  EXPECT_NEAR(b.size(0), 49.0 * std::sqrt(0.06), 1e-4);
  b = fit_obb(line, {}, cfg);
  EXPECT_TRUE(b.size.allFinite());
}

TEST(PerceptionObb, AlignBoxResolvesSignAndPermutation) {
  const Eigen::Matrix3d ref =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  // Observed axes: permuted (2,0,1) and sign-flipped copy of ref, slightly perturbed.
  const Eigen::Matrix3d small =
      Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Obb obs;
  obs.axes.col(0) = small * ref.col(2);
  obs.axes.col(1) = -(small * ref.col(0));
  obs.axes.col(2) = obs.axes.col(0).cross(obs.axes.col(1));
  obs.size = Eigen::Vector3d(3.0, 1.0, 2.0);  // along obs axes
  const Obb a = align_box(obs, ref);
  EXPECT_LT(Eigen::AngleAxisd(a.axes * ref.transpose()).angle(), 0.06);
  EXPECT_NEAR(a.size(0), 1.0, 1e-12);  // ref axis 0 was obs axis 1
  EXPECT_NEAR(a.size(1), 2.0, 1e-12);
  EXPECT_NEAR(a.size(2), 3.0, 1e-12);
}

TEST(PerceptionObb, SegmentMeetsAgreesWithSamplingTheSegment) {
  // A rotated, tilted box; random segments; the reference samples each segment densely with
  // contains(). The slab test may only disagree where a segment grazes the box (no sample close
  // enough to tell).
  Obb box;
  box.center = Eigen::Vector3d(1.0, -2.0, 0.5);
  box.size = Eigen::Vector3d(1.5, 1.0, 0.9);
  box.axes = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int meets = 0, graze = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p = box.center + 0.6 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d d(u(rng), u(rng), 0.3 * u(rng));
    bool sampled = false, near = false;
    for (int j = 0; j <= 4000; ++j) {
      const Eigen::Vector3d q = p + (j / 4000.0) * d;
      sampled = sampled || contains(box, q, 0.1);
      near = near || (contains(box, q, 0.11) && !contains(box, q, 0.09));
    }
    if (segment_meets(box, p, d, 0.1) != sampled) {
      EXPECT_TRUE(near) << k;
      ++graze;
    }
    meets += sampled;
  }
  EXPECT_GT(meets, 200);  // both answers occur often
  EXPECT_LT(meets, 1800);
  EXPECT_LT(graze, 20);
  // A point behind a box, seen from a sensor in front of it, slides back into it.
  Obb face;
  face.center = Eigen::Vector3d(9.0, 2.0, 0.45);
  face.size = Eigen::Vector3d(0.1, 1.0, 0.9);
  EXPECT_TRUE(
      segment_meets(face, Eigen::Vector3d(9.5, 2.0, 0.8), Eigen::Vector3d(-0.5, 0, 0), 0.0));
  EXPECT_FALSE(
      segment_meets(face, Eigen::Vector3d(9.5, 2.0, 1.2), Eigen::Vector3d(-0.5, 0, 0), 0.0));
  EXPECT_FALSE(
      segment_meets(face, Eigen::Vector3d(9.7, 2.0, 0.8), Eigen::Vector3d(-0.5, 0, 0), 0.0));
  // A zero-length segment is the point itself.
  EXPECT_TRUE(segment_meets(face, face.center, Eigen::Vector3d::Zero(), 0.0));
  EXPECT_FALSE(segment_meets(face, Eigen::Vector3d(9.5, 2.0, 0.8), Eigen::Vector3d::Zero(), 0.0));
}

}  // namespace
}  // namespace dynobs
