#include "core/calibration/rig_io.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

// One simulated calibration recording (12 board views seen by the protocol
// rig) shared by the tests of this file.
class CalibrateCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = cli_test::ScratchDir("calibrate", "data");
    const cli_test::Output output = cli_test::RunSwarmtrack(
        "simulate --objects 5 --frames 2 --board-views 12 --out " + data_.string(), data_);
    ASSERT_EQ(output.exit_code, 0) << output.err;
  }

  void SetUp() override {
    dir_ = cli_test::ScratchDir("calibrate",
                                testing::UnitTest::GetInstance()->current_test_info()->name());
  }

  int Run(const std::string& arguments) {
    const cli_test::Output output = cli_test::RunSwarmtrack(arguments, dir_);
    out_ = output.out;
    err_ = output.err;
    return output.exit_code;
  }

  static std::string Views(const std::string& camera) {
    return (data_ / "calibration" / camera).string();
  }

  static fs::path data_;
  fs::path dir_;
  std::string out_, err_;
};

fs::path CalibrateCommandTest::data_;

TEST_F(CalibrateCommandTest, RecoversTheSimulatedRigAndWritesTheReport) {
  const std::string rig_path = (dir_ / "rig.yml").string();
  const std::string report_path = (dir_ / "report.json").string();
  ASSERT_EQ(Run("calibrate --left " + Views("left") + " --right " + Views("right") +
                " --board 9x6 --square 0.08 --out " + rig_path + " --report " + report_path),
            0)
      << err_;
  EXPECT_NE(out_.find("views: 12 looked at; board found left 12, right 12, both 12"),
            std::string::npos)
      << out_;
  EXPECT_NE(out_.find("stereo:       RMS"), std::string::npos);
  EXPECT_NE(out_.find("held out:"), std::string::npos);
  const StereoRig truth = ReadRig((data_ / "rig.yml").string());
  const StereoRig rig = ReadRig(rig_path);
  EXPECT_NEAR(rig.left.K(0, 0) / truth.left.K(0, 0), 1.0, 0.005);
  EXPECT_NEAR(rig.right.K(1, 1) / truth.right.K(1, 1), 1.0, 0.005);
  EXPECT_NEAR(rig.Baseline() / truth.Baseline(), 1.0, 0.005);
  EXPECT_LT(std::acos(rig.RelativeTranslation().normalized().dot(
                truth.RelativeTranslation().normalized())) *
                180 / M_PI,
            0.5);
  const nlohmann::json report = nlohmann::json::parse(cli_test::ReadFile(report_path));
  EXPECT_EQ(report["views"].size(), 12u);
  EXPECT_LT(report["rms_px"]["stereo"].get<double>(), 0.2);
  EXPECT_GT(report["holdout"]["corner_pairs"].get<int>(), 0);
}

TEST_F(CalibrateCommandTest, PutsTheWorldOnTheBoardWhenAsked) {
  const std::string rig_path = (dir_ / "rig.json").string();
  ASSERT_EQ(Run("calibrate --left " + Views("left") + " --right " + Views("right") +
                " --square 0.08 --world board --world-view 2 --out " + rig_path),
            0)
      << err_;
  const StereoRig rig = ReadRig(rig_path);
  EXPECT_GT(rig.left.Center().z(), 0.5);  // the cameras are above the board's plane
  EXPECT_GT(rig.right.Center().z(), 0.5);
}

TEST_F(CalibrateCommandTest, RefusesBadInputAndWritesNoRig) {
  const std::string rig_path = (dir_ / "rig.yml").string();
  const std::string sources = " --left " + Views("left") + " --right " + Views("right");
  // A board size that does not match the board filmed.
  EXPECT_EQ(Run("calibrate" + sources + " --board 8x6 --last 3 --out " + rig_path), 2);
  EXPECT_NE(err_.find("8x6 chessboard board was not found in any of the 4 views"),
            std::string::npos)
      << err_;
  // Too few views.
  EXPECT_EQ(Run("calibrate" + sources + " --square 0.08 --last 2 --out " + rig_path), 2);
  EXPECT_NE(err_.find("only 3 views of the left camera"), std::string::npos) << err_;
  // Malformed options.
  EXPECT_EQ(Run("calibrate" + sources + " --board 9 --out " + rig_path), 2);
  EXPECT_NE(err_.find("--board"), std::string::npos) << err_;
  EXPECT_EQ(Run("calibrate" + sources + " --square -1 --out " + rig_path), 2);
  EXPECT_NE(err_.find("square size"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(rig_path));

  // No board anywhere, and images of two sizes in one camera.
  fs::create_directories(dir_ / "blank");
  fs::create_directories(dir_ / "sizes");
  for (int i = 0; i < 3; ++i) {
    const std::string name = "frame_" + std::to_string(i) + ".png";
    cv::imwrite((dir_ / "blank" / name).string(), cv::Mat(120, 160, CV_8U, cv::Scalar(128)));
    cv::imwrite((dir_ / "sizes" / name).string(),
                cv::Mat(i == 1 ? 60 : 120, 160, CV_8U, cv::Scalar(128)));
  }
  const std::string blank = (dir_ / "blank").string();
  EXPECT_EQ(Run("calibrate --left " + blank + " --right " + blank + " --out " + rig_path), 2);
  EXPECT_NE(err_.find("was not found in any of the 3 views of the left camera"), std::string::npos)
      << err_;
  const std::string sizes = (dir_ / "sizes").string();
  EXPECT_EQ(Run("calibrate --left " + sizes + " --right " + blank + " --out " + rig_path), 2);
  EXPECT_NE(err_.find("frame_1.png"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(rig_path));
}

TEST_F(CalibrateCommandTest, ChecksTheScaleOfARig) {
  const StereoRig rig = ReadRig((data_ / "rig.yml").string());
  const Eigen::Vector3d a(0.3, 0.4, 0.5), b(0.3, 0.4, 1.0);  // 0.5 m apart
  const std::string points = (dir_ / "wand.csv").string();
  {
    std::ofstream out(points);
    out << "left_ax,left_ay,right_ax,right_ay,left_bx,left_by,right_bx,right_by\n";
    const auto pixel = [](const Camera& camera, const Eigen::Vector3d& p) {
      const Eigen::Vector2d x = camera.Project(p);
      return std::to_string(x.x()) + "," + std::to_string(x.y());
    };
    out << pixel(rig.left, a) << "," << pixel(rig.right, a) << "," << pixel(rig.left, b) << ","
        << pixel(rig.right, b) << "\n";
  }
  const std::string rig_path = (data_ / "rig.yml").string();
  ASSERT_EQ(Run("check-scale --rig " + rig_path + " --points " + points + " --length 0.5"), 0)
      << err_;
  EXPECT_NE(out_.find("1 observation of a known length 0.5 m"), std::string::npos) << out_;
  EXPECT_NE(out_.find("measured mean 0.500000 m"), std::string::npos) << out_;
  EXPECT_NE(out_.find("worst 0.000 %"), std::string::npos) << out_;
  ASSERT_EQ(Run("check-scale --rig " + rig_path + " --points " + points + " --length 0.55"), 0);
  EXPECT_NE(out_.find("error -9.09"), std::string::npos) << out_;

  // A file without the expected columns, and a missing length.
  std::ofstream(dir_ / "bad.csv") << "x,y\n1,2\n";
  EXPECT_EQ(Run("check-scale --rig " + rig_path + " --points " + (dir_ / "bad.csv").string() +
                " --length 0.5"),
            2);
  EXPECT_NE(err_.find("left_ax"), std::string::npos) << err_;
  EXPECT_EQ(Run("check-scale --rig " + rig_path + " --points " + points), 2);
  EXPECT_NE(err_.find("--length"), std::string::npos) << err_;
}

}  // namespace
}  // namespace swarmtrack
