#include "core/geometry/camera.h"

#include "core/geometry/protocol_rig.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace swarmtrack {
namespace {

// A wide-ish lens with noticeable barrel distortion and decentering.
Camera DistortedCamera() {
  Camera camera = Camera::LookAt("cam", 1280, 960, 900.0, Eigen::Vector2d(641.3, 478.9),
                                 Eigen::Vector3d(0.2, -3.0, 1.0), Eigen::Vector3d(0.5, 0.5, 0.5),
                                 Eigen::Vector3d::UnitZ());
  camera.K(0, 1) = 0.7;  // a little skew exercises the full K
  camera.K(1, 1) = 905.0;
  camera.dist << -0.28, 0.09, 0.0012, -0.0008, -0.012;
  return camera;
}

TEST(Camera, LookAtPutsTargetAtPrincipalPointWithUpUp) {
  const Camera camera =
      Camera::LookAt("c", 800, 600, 1000.0, Eigen::Vector2d(399.5, 299.5),
                     Eigen::Vector3d(0, -5, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR((camera.Project(Eigen::Vector3d::Zero()) - Eigen::Vector2d(399.5, 299.5)).norm(), 0.0,
              1e-12);
  // +z world is up in the image (smaller y), +x world is to the right.
  EXPECT_LT(camera.Project(Eigen::Vector3d(0, 0, 0.1)).y(), 299.5);
  EXPECT_GT(camera.Project(Eigen::Vector3d(0.1, 0, 0)).x(), 399.5);
  EXPECT_NEAR((camera.Center() - Eigen::Vector3d(0, -5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(camera.R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((camera.R.transpose() * camera.R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  // A point 1 m in front at 0.1 m right projects f * 0.1 / 5 px right.
  EXPECT_NEAR(camera.Project(Eigen::Vector3d(0.1, 0, 0)).x(), 399.5 + 1000.0 * 0.1 / 5.0, 1e-9);
}

TEST(Camera, ImageBoundsFollowPixelCentreConvention) {
  Camera camera;
  camera.width = 10;
  camera.height = 5;
  EXPECT_TRUE(camera.IsInImage(Eigen::Vector2d(-0.5, -0.5)));
  EXPECT_TRUE(camera.IsInImage(Eigen::Vector2d(9.49, 4.49)));
  EXPECT_FALSE(camera.IsInImage(Eigen::Vector2d(9.5, 2.0)));
  EXPECT_FALSE(camera.IsInImage(Eigen::Vector2d(2.0, 4.5)));
  EXPECT_FALSE(camera.IsInImage(Eigen::Vector2d(-0.51, 2.0)));
}

TEST(Camera, ProjectionMatrixMatchesProjectWithoutDistortion) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d world(0.3, 0.7, 0.2);
  const Eigen::Vector3d homogeneous = rig.left.ProjectionMatrix() * world.homogeneous();
  EXPECT_NEAR((homogeneous.hnormalized() - rig.left.Project(world)).norm(), 0.0, 1e-9);
  EXPECT_TRUE(rig.left.IsInFront(world));
  EXPECT_FALSE(rig.left.IsInFront(2.0 * rig.left.Center() - world));
}

void ExpectRoundTrip(const Camera& camera, int samples, std::mt19937* rng) {
  std::uniform_real_distribution<double> x(-0.5, camera.width - 0.5);
  std::uniform_real_distribution<double> y(-0.5, camera.height - 0.5);
  double worst_ideal = 0.0, worst_distorted = 0.0;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d pixel(x(*rng), y(*rng));
    const Eigen::Vector2d ideal = camera.UndistortPixel(pixel);
    worst_distorted = std::max(worst_distorted, (camera.DistortPixel(ideal) - pixel).norm());
    // And the other direction, starting from an ideal pixel.
    const Eigen::Vector2d back = camera.UndistortPixel(camera.DistortPixel(pixel));
    worst_ideal = std::max(worst_ideal, (back - pixel).norm());
  }
  EXPECT_LT(worst_distorted, 1e-6);
  EXPECT_LT(worst_ideal, 1e-6);
}

TEST(Camera, UndistortDistortRoundTripInsideImage) {
  std::mt19937 rng(7);
  ExpectRoundTrip(DistortedCamera(), 5000, &rng);
  ExpectRoundTrip(MakeProtocolRig().left, 1000, &rng);
  // The corners are where the iteration is hardest.
  const Camera camera = DistortedCamera();
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(1279.5, -0.5), Eigen::Vector2d(-0.5, 959.5),
        Eigen::Vector2d(1279.5, 959.5)}) {
    EXPECT_LT((camera.DistortPixel(camera.UndistortPixel(corner)) - corner).norm(), 1e-6);
  }
}

TEST(Camera, DistortionActuallyMovesPixels) {
  const Camera camera = DistortedCamera();
  ASSERT_TRUE(camera.HasDistortion());
  const Eigen::Vector2d corner(10.0, 10.0);
  // Barrel distortion: the ideal corner lies further from the centre.
  EXPECT_GT((camera.UndistortPixel(corner) - corner).norm(), 20.0);
  EXPECT_FALSE(MakeProtocolRig().left.HasDistortion());
}

TEST(Camera, ProjectAgreesWithPixelToNormalized) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Camera camera = DistortedCamera();
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d world(unit(rng), unit(rng), unit(rng));
    const Eigen::Vector2d pixel = camera.Project(world);
    const Eigen::Vector3d cam = camera.CamFromWorld(world);
    EXPECT_NEAR((camera.PixelToNormalized(pixel) - cam.hnormalized()).norm(), 0.0, 1e-10);
    const Eigen::Vector3d ideal = camera.ProjectionMatrix() * world.homogeneous();
    EXPECT_NEAR((camera.UndistortPixel(pixel) - ideal.hnormalized()).norm(), 0.0, 1e-6);
  }
}

TEST(Camera, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Camera& camera : {DistortedCamera(), MakeProtocolRig().right}) {
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d world(unit(rng), unit(rng), unit(rng));
      Eigen::Matrix<double, 2, 3> jacobian;
      const Eigen::Vector2d pixel = camera.Project(world, &jacobian);
      EXPECT_EQ(pixel, camera.Project(world));
      Eigen::Matrix<double, 2, 3> numeric;
      const double h = 1e-6;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d delta = h * Eigen::Vector3d::Unit(k);
        numeric.col(k) = (camera.Project(world + delta) - camera.Project(world - delta)) / (2 * h);
      }
      EXPECT_LT((jacobian - numeric).norm(), 1e-5 * jacobian.norm()) << "analytic\n"
                                                                     << jacobian << "\nnumeric\n"
                                                                     << numeric;
    }
  }
}

TEST(Camera, ProtocolRigMatchesBenchmarkProtocol) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d cube_center = Eigen::Vector3d::Constant(0.5);
  for (const Camera* camera : {&rig.left, &rig.right}) {
    EXPECT_EQ(camera->width, 800);
    EXPECT_EQ(camera->height, 800);
    EXPECT_DOUBLE_EQ(camera->K(0, 0), 1600.0);
    EXPECT_DOUBLE_EQ(camera->K(1, 2), 399.5);
    EXPECT_NEAR((camera->Center() - cube_center).norm(), 3.0, 1e-12);
    const Eigen::Vector3d offset = camera->Center() - cube_center;
    EXPECT_NEAR(std::asin(offset.z() / 3.0) * 180.0 / M_PI, 20.0, 1e-9);
    EXPECT_NEAR((camera->Project(cube_center) - Eigen::Vector2d(399.5, 399.5)).norm(), 0.0, 1e-9);
  }
  // Left is at azimuth -30 deg from -y: negative x; 60 deg vergence.
  EXPECT_LT(rig.left.Center().x(), 0.5);
  EXPECT_GT(rig.right.Center().x(), 0.5);
  const Eigen::Vector3d left_axis = rig.left.R.row(2).transpose();
  const Eigen::Vector3d right_axis = rig.right.R.row(2).transpose();
  const Eigen::Vector3d left_flat(left_axis.x(), left_axis.y(), 0.0);
  const Eigen::Vector3d right_flat(right_axis.x(), right_axis.y(), 0.0);
  EXPECT_NEAR(std::acos(left_flat.normalized().dot(right_flat.normalized())) * 180.0 / M_PI, 60.0,
              1e-9);
  // "99.9% of the cube is then visible in both images", by volume.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kSamples = 20000;
  int visible = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector3d point(unit(rng), unit(rng), unit(rng));
    visible += rig.left.IsInFront(point) && rig.right.IsInFront(point) &&
               rig.left.IsInImage(rig.left.Project(point)) &&
               rig.right.IsInImage(rig.right.Project(point));
  }
  EXPECT_NEAR(static_cast<double>(visible) / kSamples, 0.999, 0.0015) << visible;
  EXPECT_NEAR(rig.Baseline(), 2.0 * 3.0 * std::cos(20.0 * M_PI / 180.0) * std::sin(M_PI / 6.0),
              1e-12);
}

}  // namespace
}  // namespace swarmtrack
