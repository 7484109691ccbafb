#include "core/reconstruction/frame_pairings.h"

#include "core/geometry/epipolar.h"
#include "core/geometry/protocol_rig.h"
#include "core/geometry/triangulation.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

namespace swarmtrack {
namespace {

std::vector<Detection> RandomBlobs(std::mt19937_64* rng, int count) {
  std::uniform_real_distribution<double> pixel(0.0, 799.0);
  std::vector<Detection> blobs(count);
  for (Detection& blob : blobs) {
    blob.x = pixel(*rng);
    blob.y = pixel(*rng);
  }
  return blobs;
}

// The detections of a 3D point in both views, at its exact projections.
std::pair<Detection, Detection> ProjectedDetections(const StereoRig& rig,
                                                    const Eigen::Vector3d& point) {
  const Eigen::Vector2d l = rig.left.Project(point), r = rig.right.Project(point);
  Detection left, right;
  left.x = l.x();
  left.y = l.y();
  right.x = r.x();
  right.y = r.y();
  return {left, right};
}

TEST(FramePairingsTest, GridSearchFindsExactlyTheBruteForcePairings) {
  const StereoRig rig = MakeProtocolRig();
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 8; ++trial) {
    const std::vector<Detection> left = RandomBlobs(&rng, 60 + trial * 7);
    const std::vector<Detection> right = RandomBlobs(&rng, 50 + trial * 5);
    const double threshold = 2.0 + 0.25 * trial;
    const FramePairings frame = FindPairings(rig, trial, left, right, threshold);
    std::set<std::pair<int, int>> expected;
    for (int l = 0; l < static_cast<int>(left.size()); ++l) {
      for (int r = 0; r < static_cast<int>(right.size()); ++r) {
        const Eigen::Vector2d lp(left[l].x, left[l].y), rp(right[r].x, right[r].y);
        if (!(PairingCost(rig, lp, rp) < threshold)) continue;
        Eigen::Vector3d point;
        if (!TriangulateLinear(rig, rig.left.PixelToNormalized(lp), rig.right.PixelToNormalized(rp),
                               &point)) {
          continue;
        }
        if (rig.left.IsInFront(point) && rig.right.IsInFront(point)) expected.insert({l, r});
      }
    }
    std::set<std::pair<int, int>> found;
    for (size_t i = 0; i < frame.pairings.size(); ++i) {
      const Pairing& p = frame.pairings[i];
      found.insert({p.left, p.right});
      if (i > 0) {  // sorted by (left, right)
        const Pairing& q = frame.pairings[i - 1];
        EXPECT_TRUE(q.left < p.left || (q.left == p.left && q.right < p.right));
      }
      EXPECT_LT(p.cost, threshold);
      EXPECT_TRUE(p.point.allFinite());
    }
    EXPECT_EQ(found, expected) << "trial " << trial;
    EXPECT_GT(found.size(), 5u);
  }
}

TEST(FramePairingsTest, ProjectedPointsPairAndTriangulate) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d point(0.4, 0.6, 0.3);
  auto [left, right] = ProjectedDetections(rig, point);
  const FramePairings frame = FindPairings(rig, 3, {left}, {right}, 1.0);
  ASSERT_EQ(frame.pairings.size(), 1u);
  EXPECT_EQ(frame.frame, 3);
  EXPECT_NEAR(frame.pairings[0].cost, 0.0, 1e-6);
  EXPECT_LT((frame.pairings[0].point - point).norm(), 1e-6);
}

TEST(FramePairingsTest, MergedBlobsGetAWiderGateAndAScaledCost) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d point(0.4, 0.6, 0.3);
  const Eigen::Vector2d l = rig.left.Project(point);
  auto [left, right] = ProjectedDetections(rig, point);
  // Off the epipolar line by 6 px: rho is 6 px (the shift changes L1 by 6 px
  // and L2 by about as much, see the first test's pixel scale).
  const Eigen::Vector3d line = rig.F * Eigen::Vector3d(l.x(), l.y(), 1.0);
  const Eigen::Vector2d normal = line.head<2>().normalized();
  right.x += 6.0 * normal.x();
  right.y += 6.0 * normal.y();
  const double rho = FindPairings(rig, 0, {left}, {right}, 100.0).pairings.at(0).cost;
  EXPECT_GT(rho, 5.0);
  EXPECT_TRUE(FindPairings(rig, 0, {left}, {right}, 5.0, 2.5).pairings.empty());  // not merged
  right.merged = true;
  const FramePairings merged = FindPairings(rig, 0, {left}, {right}, 5.0, 2.5);
  ASSERT_EQ(merged.pairings.size(), 1u);
  EXPECT_NEAR(merged.pairings[0].cost, rho * 5.0 / 7.5, 1e-9);
  EXPECT_TRUE(FindPairings(rig, 0, {left}, {right}, 5.0, 0.0).pairings.empty());
}

TEST(FramePairingsTest, WeakRigPairsWithoutPoints) {
  StereoRig rig = MakeProtocolRig();
  rig.weak = true;
  const Eigen::Vector3d point(0.5, 0.5, 0.5);
  auto [left, right] = ProjectedDetections(rig, point);
  const FramePairings frame = FindPairings(rig, 0, {left}, {right}, 1.0);
  ASSERT_EQ(frame.pairings.size(), 1u);
  EXPECT_FALSE(frame.pairings[0].point.allFinite());
  EXPECT_TRUE(FindPairings(rig, 0, {}, {right}, 1.0).pairings.empty());
}

}  // namespace
}  // namespace swarmtrack
