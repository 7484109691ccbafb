#include "core/simulation/renderer.h"

#include "core/geometry/protocol_rig.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

RenderOptions NoiseFree() {
  RenderOptions options;
  options.noise_sigma = 0;
  return options;
}

// Sum of darkness in units of fully covered pixels.
double DarkArea(const cv::Mat& image, const RenderOptions& options) {
  double sum = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      sum += (options.background_level - image.at<uint8_t>(y, x)) /
             (options.background_level - options.object_level);
    }
  }
  return sum;
}

int PixelsDarkerThan(const cv::Mat& image, double level) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) count += image.at<uint8_t>(y, x) < level;
  }
  return count;
}

TEST(Renderer, IsolatedBlobIsAboutFivePixelsAcross) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d center(0.5, 0.5, 0.5);
  const double depth = rig.left.CamFromWorld(center).z();
  EXPECT_NEAR(depth, 3.0, 1e-9);
  const double radius = ProjectedRadius(rig.left, 0.005, depth);
  EXPECT_NEAR(2 * radius, 1600 * 0.01 / 3.0, 1e-9);  // 5.33 px
  const cv::Mat image = RenderFrame(rig.left, {center}, 0.005, NoiseFree(), 1);
  ASSERT_EQ(image.type(), CV_8UC1);
  ASSERT_EQ(image.rows, 800);
  ASSERT_EQ(image.cols, 800);
  // Pixels more than half dark: about the disc area pi r^2 = 22.3 px.
  const int dark = PixelsDarkerThan(image, 120);
  RecordProperty("dark_pixels", dark);
  EXPECT_GE(dark, 18);
  EXPECT_LE(dark, 26);
  // Exact area coverage: total darkness equals the disc area (8-bit rounding aside).
  EXPECT_NEAR(DarkArea(image, NoiseFree()), kPi * radius * radius, 0.15);
  // Darkness is centred on the projection.
  const Eigen::Vector2d c = rig.left.Project(center);
  double sx = 0, sy = 0, sw = 0;
  for (int y = 380; y < 420; ++y) {
    for (int x = 380; x < 420; ++x) {
      const double w = 200.0 - image.at<uint8_t>(y, x);
      sx += w * x;
      sy += w * y;
      sw += w;
    }
  }
  EXPECT_NEAR(sx / sw, c.x(), 0.02);
  EXPECT_NEAR(sy / sw, c.y(), 0.02);
  // The core is fully dark, far pixels are background.
  EXPECT_EQ(
      image.at<uint8_t>(static_cast<int>(std::lround(c.y())), static_cast<int>(std::lround(c.x()))),
      40);
  EXPECT_EQ(image.at<uint8_t>(0, 0), 200);
}

TEST(Renderer, SubPixelPositionKeepsTheArea) {
  const StereoRig rig = MakeProtocolRig();
  for (double shift : {0.0, 0.13, 0.29, 0.5}) {
    const Eigen::Vector3d center(0.5 + shift * 3.0 / 1600, 0.5, 0.5 + shift * 1.7 / 1600);
    const double radius = ProjectedRadius(rig.left, 0.005, rig.left.CamFromWorld(center).z());
    const cv::Mat image = RenderFrame(rig.left, {center}, 0.005, NoiseFree(), 1);
    EXPECT_NEAR(DarkArea(image, NoiseFree()), kPi * radius * radius, 0.15) << shift;
  }
}

TEST(Renderer, RadiusShrinksWithDepth) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d center = rig.left.Center();
  const Eigen::Vector3d toward = (Eigen::Vector3d(0.5, 0.5, 0.5) - center).normalized();
  const cv::Mat near = RenderFrame(rig.left, {center + 1.5 * toward}, 0.005, NoiseFree(), 1);
  const cv::Mat far = RenderFrame(rig.left, {center + 3.0 * toward}, 0.005, NoiseFree(), 1);
  EXPECT_NEAR(DarkArea(near, NoiseFree()) / DarkArea(far, NoiseFree()), 4.0, 0.05);
  // A sphere behind the camera is not drawn.
  const cv::Mat behind = RenderFrame(rig.left, {center - toward}, 0.005, NoiseFree(), 1);
  EXPECT_EQ(PixelsDarkerThan(behind, 199), 0);
}

TEST(Renderer, OverlappingDiscsNeverGetDarkerThanAnObject) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d center(0.5, 0.5, 0.5);
  const cv::Mat image = RenderFrame(
      rig.left, {center, center, center + Eigen::Vector3d(0.003, 0, 0)}, 0.005, NoiseFree(), 1);
  double min_value = 0;
  cv::minMaxLoc(image, &min_value);
  EXPECT_EQ(min_value, 40);
  EXPECT_GT(PixelsDarkerThan(image, 120), 24);  // the pair is wider than one disc
}

TEST(Renderer, SensorNoiseIsSeededAndHasTheRequestedSigma) {
  const StereoRig rig = MakeProtocolRig();
  const RenderOptions options;  // noise sigma 2
  const cv::Mat a = RenderFrame(rig.left, {}, 0.005, options, 5);
  const cv::Mat b = RenderFrame(rig.left, {}, 0.005, options, 5);
  const cv::Mat c = RenderFrame(rig.left, {}, 0.005, options, 6);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_L1), 0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 1e5);
  cv::Scalar mean, stddev;
  cv::meanStdDev(a, mean, stddev);
  EXPECT_NEAR(mean[0], 200, 0.02);
  // 8-bit rounding adds 1/12 to the variance.
  EXPECT_NEAR(stddev[0], std::sqrt(4.0 + 1.0 / 12), 0.02);
}

}  // namespace
}  // namespace swarmtrack
