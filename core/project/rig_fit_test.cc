#include "core/project/rig_fit.h"

#include "core/geometry/protocol_rig.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace swarmtrack {
namespace {

std::unique_ptr<MemoryFrameSource> Frames(const std::string& name, cv::Size size) {
  return std::make_unique<MemoryFrameSource>(name, std::vector<cv::Mat>{cv::Mat(size, CV_8U, 0.0)});
}

class RigFitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_.left.width = 800;
    rig_.left.height = 800;
    rig_.right.width = 640;
    rig_.right.height = 480;
  }

  StereoRig rig_ = MakeProtocolRig();
};

TEST_F(RigFitTest, ImagesOfTheRigsSizesFit) {
  EXPECT_FALSE(RigImageMismatch(rig_, "rig.yml", CameraImages{"left.avi", {800, 800}},
                                CameraImages{"right.avi", {640, 480}}));
  const auto left = Frames("left.avi", {800, 800});
  const auto right = Frames("right.avi", {640, 480});
  EXPECT_FALSE(RigImageMismatch(rig_, "rig.yml", left.get(), right.get()));
  EXPECT_NO_THROW(CheckRigFitsImages(rig_, "rig.yml", left.get(), right.get()));
}

TEST_F(RigFitTest, CamerasWithoutImagesAreNotChecked) {
  EXPECT_FALSE(RigImageMismatch(rig_, "rig.yml", nullptr, nullptr));
  const auto right = Frames("right", {640, 480});
  EXPECT_FALSE(RigImageMismatch(rig_, "rig.yml", nullptr, right.get()));
  const auto wrong = Frames("wrong", {10, 10});
  EXPECT_TRUE(RigImageMismatch(rig_, "rig.yml", nullptr, wrong.get()));
}

TEST_F(RigFitTest, AMismatchNamesTheCameraTheSizesAndBothFiles) {
  const auto left = Frames("calib/left", {640, 480});
  const auto right = Frames("calib/right", {640, 480});
  const std::optional<Error> error =
      RigImageMismatch(rig_, "rigs/rig.yml", left.get(), right.get());
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code(), ErrorCode::kValidation);
  EXPECT_EQ(error->message(),
            "the left images 'calib/left' are 640x480 pixels but the rig expects 800x800");
  EXPECT_EQ(error->location().file, "rigs/rig.yml");
  EXPECT_EQ(error->location().key, "cameras[0].image_width");
  EXPECT_EQ(std::string(error->what()),
            "rigs/rig.yml: cameras[0].image_width: the left images 'calib/left' are 640x480 "
            "pixels but the rig expects 800x800");

  // The right camera is named when only it differs.
  const auto fitting_left = Frames("left", {800, 800});
  const auto tall = Frames("right", {640, 481});
  const std::optional<Error> right_error =
      RigImageMismatch(rig_, "rig.yml", fitting_left.get(), tall.get());
  ASSERT_TRUE(right_error);
  EXPECT_EQ(right_error->message(),
            "the right images 'right' are 640x481 pixels but the rig expects 640x480");
  EXPECT_EQ(right_error->location().key, "cameras[1].image_width");

  try {
    CheckRigFitsImages(rig_, "rig.yml", fitting_left.get(), tall.get());
    FAIL() << "expected the mismatch to throw";
  } catch (const Error& thrown) {
    EXPECT_EQ(thrown.message(), right_error->message());
  }
}

TEST_F(RigFitTest, SwappedCamerasAreAMismatch) {
  EXPECT_TRUE(RigImageMismatch(rig_, "rig.yml", CameraImages{"l", {640, 480}},
                               CameraImages{"r", {800, 800}}));
}

}  // namespace
}  // namespace swarmtrack
