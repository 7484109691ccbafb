#include "core/geometry/projection.h"

#include "core/io/csv.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace swarmtrack {
namespace {

TEST(DecomposeProjectionMatrix, RecoversKnownCameraForAnyScale) {
  Camera camera = Camera::LookAt("c", 1000, 800, 1200.0, Eigen::Vector2d(510.0, 390.0),
                                 Eigen::Vector3d(2.0, -1.0, 0.7), Eigen::Vector3d(0.1, 0.3, 0.2),
                                 Eigen::Vector3d::UnitZ());
  camera.K(0, 1) = 1.5;
  camera.K(1, 1) = 1190.0;
  for (double scale : {1.0, -3.0, 1e-4}) {
    Eigen::Matrix3d K, R;
    Eigen::Vector3d t;
    ASSERT_TRUE(DecomposeProjectionMatrix(scale * camera.ProjectionMatrix(), &K, &R, &t));
    EXPECT_LT((K - camera.K).norm(), 1e-9 * camera.K.norm());
    EXPECT_LT((R - camera.R).norm(), 1e-12);
    EXPECT_LT((t - camera.t).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  }
}

TEST(DecomposeProjectionMatrix, RejectsSingularAndNonFinite) {
  Eigen::Matrix3d K, R;
  Eigen::Vector3d t;
  Matrix3x4d singular = Matrix3x4d::Zero();
  singular(0, 0) = singular(1, 1) = 1.0;
  singular(2, 3) = 1.0;
  EXPECT_FALSE(DecomposeProjectionMatrix(singular, &K, &R, &t));
  Matrix3x4d nan = Matrix3x4d::Identity();
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(DecomposeProjectionMatrix(nan, &K, &R, &t));
}

TEST(DecomposeProjectionMatrix, RealFlydraCamerasRecomposeUpToScale) {
  CsvReader csv(std::string(SWARMTRACK_TEST_DATA_DIR) + "/flydra/real_flies_flydra_cameras.csv");
  const int width = csv.RequireColumn("width");
  std::vector<int> entries;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      entries.push_back(csv.RequireColumn("p" + std::to_string(r) + std::to_string(c)));
    }
  }
  int cameras = 0;
  while (csv.Next()) {
    EXPECT_EQ(csv.GetInt(width), 656);
    Matrix3x4d P;
    for (int i = 0; i < 12; ++i) P(i / 4, i % 4) = csv.GetDouble(entries[i]);
    Camera camera;
    ASSERT_TRUE(DecomposeProjectionMatrix(P, &camera.K, &camera.R, &camera.t)) << csv.line();
    EXPECT_GT(camera.K(0, 0), 0.0);
    EXPECT_GT(camera.K(1, 1), 0.0);
    EXPECT_EQ(camera.K(1, 0), 0.0);
    EXPECT_NEAR(camera.R.determinant(), 1.0, 1e-12);
    EXPECT_LT((camera.R.transpose() * camera.R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    // Recompose and compare up to scale (sign included).
    const Matrix3x4d recomposed = camera.ProjectionMatrix();
    const double scale = recomposed.cwiseProduct(P).sum() / P.squaredNorm();
    EXPECT_LT((recomposed - scale * P).norm(), 1e-12 * recomposed.norm()) << csv.line();
    // The centre is the null space of P.
    EXPECT_LT((P * camera.Center().homogeneous()).norm(), 1e-9 * P.norm() * camera.Center().norm());
    ++cameras;
  }
  EXPECT_EQ(cameras, 10);
}

}  // namespace
}  // namespace swarmtrack
