#include "core/geometry/epipolar.h"

#include "core/geometry/protocol_rig.h"
#include "core/geometry/test_rigs.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace swarmtrack {
namespace {

double DistanceToPolyline(const std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[i + 1];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

std::vector<Eigen::Vector3d> RandomCubePoints(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(unit(rng), unit(rng), unit(rng));
  return points;
}

StereoRig WeakCopy(const StereoRig& rig) {
  StereoRig weak;
  weak.weak = true;
  weak.left.name = rig.left.name;
  weak.left.width = rig.left.width;
  weak.left.height = rig.left.height;
  weak.right.name = rig.right.name;
  weak.right.width = rig.right.width;
  weak.right.height = rig.right.height;
  weak.F = 3.7 * rig.F;  // any scale
  return weak;
}

TEST(StereoRig, FundamentalAndRelativePoseAgreeWithCameras) {
  const StereoRig rig = MakeDistortedProtocolRig();
  EXPECT_NEAR(rig.F.norm(), 1.0, 1e-12);
  const Eigen::Vector3d world(0.2, 0.8, 0.4);
  const Eigen::Vector3d left_cam = rig.left.CamFromWorld(world);
  const Eigen::Vector3d right_cam = rig.right.CamFromWorld(world);
  EXPECT_NEAR((rig.RelativeRotation() * left_cam + rig.RelativeTranslation() - right_cam).norm(),
              0.0, 1e-12);
  EXPECT_NEAR(right_cam.normalized().dot(rig.Essential() * left_cam.normalized()), 0.0, 1e-12);
  EXPECT_NEAR(rig.RelativeTranslation().norm(), rig.Baseline(), 1e-12);
  EXPECT_NEAR(rig.Baseline(), (rig.left.Center() - rig.right.Center()).norm(), 1e-12);
  // Rank 2 with the epipoles at the projections of the other centre.
  const Eigen::Vector3d epipole_left =
      rig.left.ProjectionMatrix() * rig.right.Center().homogeneous();
  EXPECT_NEAR((rig.F * epipole_left).norm(), 0.0, 1e-12 * epipole_left.norm());
}

TEST(Epipolar, TruePairsHaveZeroDistanceWithAndWithoutDistortion) {
  for (const StereoRig& rig : {MakeProtocolRig(), MakeDistortedProtocolRig()}) {
    double worst = 0.0;
    for (const Eigen::Vector3d& world : RandomCubePoints(2000, 5)) {
      const Eigen::Vector2d left = rig.left.Project(world);
      const Eigen::Vector2d right = rig.right.Project(world);
      worst = std::max({worst, EpipolarDistance(rig, View::kLeft, left, right),
                        EpipolarDistance(rig, View::kRight, right, left),
                        PairingCost(rig, left, right)});
    }
    EXPECT_LT(worst, 1e-6);
  }
}

TEST(Epipolar, DistanceGrowsWithPerpendicularOffset) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d world(0.4, 0.6, 0.5);
  const Eigen::Vector2d left = rig.left.Project(world);
  const Eigen::Vector2d right = rig.right.Project(world);
  const Eigen::Vector3d line = EpipolarLine(rig, View::kLeft, left);
  EXPECT_NEAR(line.head<2>().norm(), 1.0, 1e-12);
  const Eigen::Vector2d moved = right + 3.0 * line.head<2>();
  EXPECT_NEAR(EpipolarDistance(rig, View::kLeft, left, moved), 3.0, 1e-9);
  // Moving along the line changes nothing.
  const Eigen::Vector2d along = right + 25.0 * Eigen::Vector2d(-line.y(), line.x());
  EXPECT_LT(EpipolarDistance(rig, View::kLeft, left, along), 1e-9);
  // rho is the mean of both directions, each close to 3 px here.
  const double rho = PairingCost(rig, left, moved);
  EXPECT_NEAR(rho,
              0.5 * (EpipolarDistance(rig, View::kLeft, left, moved) +
                     EpipolarDistance(rig, View::kRight, moved, left)),
              1e-12);
  EXPECT_GT(rho, 2.0);
  EXPECT_LT(rho, 4.0);
  EXPECT_DOUBLE_EQ(rho, PairingCostIdeal(rig.F, left, moved));
}

TEST(Epipolar, WeakRigGivesTheSameDistances) {
  const StereoRig rig = MakeProtocolRig();
  const StereoRig weak = WeakCopy(rig);
  ASSERT_FALSE(weak.HasMetric());
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (const Eigen::Vector3d& world : RandomCubePoints(200, 6)) {
    const Eigen::Vector2d left = rig.left.Project(world) + Eigen::Vector2d(noise(rng), noise(rng));
    const Eigen::Vector2d right =
        rig.right.Project(world) + Eigen::Vector2d(noise(rng), noise(rng));
    EXPECT_NEAR(PairingCost(weak, left, right), PairingCost(rig, left, right), 1e-9);
    EXPECT_NEAR(EpipolarDistance(weak, View::kRight, right, left),
                EpipolarDistance(rig, View::kRight, right, left), 1e-9);
  }
}

TEST(Epipolar, DistortedCurvePassesThroughTrueCorrespondence) {
  const StereoRig rig = MakeDistortedProtocolRig();
  double worst = 0.0;
  for (const Eigen::Vector3d& world : RandomCubePoints(60, 8)) {
    const Eigen::Vector2d left = rig.left.Project(world);
    const Eigen::Vector2d right = rig.right.Project(world);
    const std::vector<Eigen::Vector2d> in_right = EpipolarCurve(rig, View::kLeft, left);
    const std::vector<Eigen::Vector2d> in_left = EpipolarCurve(rig, View::kRight, right);
    ASSERT_GT(in_right.size(), 10u);
    worst =
        std::max({worst, DistanceToPolyline(in_right, right), DistanceToPolyline(in_left, left)});
    for (const Eigen::Vector2d& point : in_right) EXPECT_TRUE(rig.right.IsInImage(point));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Epipolar, CurveIsBentByDistortionAndEndsAtTheBorder) {
  const StereoRig rig = MakeDistortedProtocolRig();
  const Eigen::Vector2d left = rig.left.Project(Eigen::Vector3d(0.1, 0.2, 0.9));
  const std::vector<Eigen::Vector2d> curve = EpipolarCurve(rig, View::kLeft, left, 4.0);
  ASSERT_GT(curve.size(), 2u);
  auto on_border = [&](const Eigen::Vector2d& p) {
    return std::min({p.x() + 0.5, p.y() + 0.5, 799.5 - p.x(), 799.5 - p.y()}) < 1e-6;
  };
  EXPECT_TRUE(on_border(curve.front()));
  EXPECT_TRUE(on_border(curve.back()));
  // The chord between the ends misses the middle of the curve by pixels.
  const Eigen::Vector2d a = curve.front(), b = curve.back();
  const Eigen::Vector2d normal = Eigen::Vector2d(b.y() - a.y(), a.x() - b.x()).normalized();
  double bulge = 0.0;
  for (const Eigen::Vector2d& p : curve) bulge = std::max(bulge, std::abs((p - a).dot(normal)));
  EXPECT_GT(bulge, 2.0);
  // Without distortion the curve is the straight epipolar line.
  const StereoRig straight = MakeProtocolRig();
  const Eigen::Vector3d line = EpipolarLine(straight, View::kLeft, left);
  for (const Eigen::Vector2d& p : EpipolarCurve(straight, View::kLeft, left)) {
    EXPECT_LT(std::abs(line.dot(p.homogeneous())), 1e-9);
  }
}

TEST(Epipolar, CurveMissingTheImageIsEmpty) {
  StereoRig rig = WeakCopy(MakeProtocolRig());
  // F * (u, v, 1) = (1, 0, -5000): the line x = 5000, right of the image.
  rig.F << 0, 0, 1, 0, 0, 0, 0, 0, -5000;
  EXPECT_TRUE(EpipolarCurve(rig, View::kLeft, Eigen::Vector2d(10, 10)).empty());
}

}  // namespace
}  // namespace swarmtrack
