#include "core/geometry/triangulation.h"

#include "core/geometry/protocol_rig.h"
#include "core/geometry/test_rigs.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <random>

namespace swarmtrack {
namespace {

TEST(Triangulation, NoiseFreeProjectionsRecoverThePoint) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const StereoRig& rig : {MakeProtocolRig(), MakeDistortedProtocolRig()}) {
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const Eigen::Vector3d world(unit(rng), unit(rng), unit(rng));
      const Triangulation result =
          Triangulate(rig, rig.left.Project(world), rig.right.Project(world));
      ASSERT_TRUE(result.ok);
      EXPECT_FALSE(result.behind_camera);
      EXPECT_LT(result.left_error_px, 1e-6);
      EXPECT_LT(result.right_error_px, 1e-6);
      worst = std::max(worst, (result.point - world).norm() / world.norm());
    }
    EXPECT_LT(worst, 1e-9);
  }
}

TEST(Triangulation, ReportsReprojectionErrorsOfInconsistentPairs) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d world(0.5, 0.4, 0.6);
  const Eigen::Vector2d left = rig.left.Project(world);
  const Eigen::Vector2d right = rig.right.Project(world);
  const Eigen::Vector3d line = [&] {
    const Eigen::Vector3d l = rig.F * left.homogeneous();
    return Eigen::Vector3d(l / l.head<2>().norm());
  }();
  // 4 px off the epipolar line: the optimum splits the error between views.
  const Triangulation result = Triangulate(rig, left, right + 4.0 * line.head<2>());
  ASSERT_TRUE(result.ok);
  EXPECT_GT(result.left_error_px, 0.5);
  EXPECT_GT(result.right_error_px, 0.5);
  EXPECT_LT(result.left_error_px + result.right_error_px, 4.0 + 1e-6);
  EXPECT_GT(result.left_error_px + result.right_error_px, 3.0);
  // Refinement beats the linear estimate in reprojection error.
  Eigen::Vector3d linear;
  ASSERT_TRUE(TriangulateLinear(rig, rig.left.PixelToNormalized(left),
                                rig.right.PixelToNormalized(right + 4.0 * line.head<2>()),
                                &linear));
  const double linear_cost =
      (rig.left.Project(linear) - left).squaredNorm() +
      (rig.right.Project(linear) - right - 4.0 * line.head<2>()).squaredNorm();
  EXPECT_LE(
      result.left_error_px * result.left_error_px + result.right_error_px * result.right_error_px,
      linear_cost + 1e-12);
}

TEST(Triangulation, FlagsPointsBehindTheCameras) {
  const StereoRig rig = MakeProtocolRig();
  // Mirror a point through the midpoint of the centres: it is behind both.
  const Eigen::Vector3d midpoint = 0.5 * (rig.left.Center() + rig.right.Center());
  const Eigen::Vector3d behind = 2.0 * midpoint - Eigen::Vector3d(0.5, 0.5, 0.5);
  ASSERT_FALSE(rig.left.IsInFront(behind));
  const Triangulation result =
      Triangulate(rig, rig.left.Project(behind), rig.right.Project(behind));
  ASSERT_TRUE(result.ok);
  EXPECT_TRUE(result.behind_camera);
  EXPECT_LT((result.point - behind).norm(), 1e-9);
}

TEST(Triangulation, WeakRigsAndParallelRaysGiveNoPoint) {
  StereoRig weak = MakeProtocolRig();
  weak.weak = true;
  const Eigen::Vector3d world(0.5, 0.5, 0.5);
  EXPECT_FALSE(Triangulate(weak, weak.left.Project(world), weak.right.Project(world)).ok);

  // Two parallel cameras seeing the same pixel: the rays never meet.
  StereoRig parallel;
  parallel.left =
      Camera::LookAt("l", 640, 480, 500, Eigen::Vector2d(320, 240), Eigen::Vector3d(0, 0, 0),
                     Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::UnitZ());
  parallel.right =
      Camera::LookAt("r", 640, 480, 500, Eigen::Vector2d(320, 240), Eigen::Vector3d(0.2, 0, 0),
                     Eigen::Vector3d(0.2, 1, 0), Eigen::Vector3d::UnitZ());
  parallel.UpdateFundamental();
  const Triangulation result =
      Triangulate(parallel, Eigen::Vector2d(100, 50), Eigen::Vector2d(100, 50));
  EXPECT_FALSE(result.ok);
  EXPECT_TRUE(std::isnan(result.point.x()));
}

// With isotropic 1 px noise the first-order covariance of the estimate is
// sigma^2 (J^T J)^-1, J the 4x3 Jacobian of both projections.
void ExpectCovarianceMatchesPrediction(const StereoRig& rig, const Eigen::Vector3d& world,
                                       unsigned seed) {
  Eigen::Matrix<double, 2, 3> left_jacobian, right_jacobian;
  const Eigen::Vector2d left = rig.left.Project(world, &left_jacobian);
  const Eigen::Vector2d right = rig.right.Project(world, &right_jacobian);
  Eigen::Matrix<double, 4, 3> jacobian;
  jacobian << left_jacobian, right_jacobian;
  const Eigen::Matrix3d predicted = (jacobian.transpose() * jacobian).inverse();

  constexpr int kSamples = 2000;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Eigen::Vector3d> errors;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const Triangulation result = Triangulate(rig, left + Eigen::Vector2d(noise(rng), noise(rng)),
                                             right + Eigen::Vector2d(noise(rng), noise(rng)));
    ASSERT_TRUE(result.ok);
    errors.push_back(result.point - world);
    mean += errors.back() / kSamples;
  }
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& e : errors) sample += (e - mean) * (e - mean).transpose();
  sample /= kSamples - 1;
  EXPECT_NEAR(sample.trace() / predicted.trace(), 1.0, 0.15) << "sample\n"
                                                             << sample << "\npredicted\n"
                                                             << predicted;
  // The largest axis (depth) agrees too, and the estimate is unbiased.
  EXPECT_NEAR(sample.eigenvalues().real().maxCoeff() / predicted.eigenvalues().real().maxCoeff(),
              1.0, 0.15);
  EXPECT_LT(mean.norm(), 4.0 * std::sqrt(predicted.trace() / kSamples));
}

TEST(Triangulation, NoiseCovarianceMatchesFirstOrderPrediction) {
  ExpectCovarianceMatchesPrediction(MakeProtocolRig(), Eigen::Vector3d(0.5, 0.5, 0.5), 31);
  ExpectCovarianceMatchesPrediction(MakeDistortedProtocolRig(), Eigen::Vector3d(0.1, 0.9, 0.2), 32);
}

}  // namespace
}  // namespace swarmtrack
