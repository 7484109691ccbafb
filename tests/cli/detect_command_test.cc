#include "core/detection/synthetic_blobs.h"
#include "core/io/detections.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

class DetectCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("swarmtrack_cli_detect_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs swarmtrack; returns the exit code, with stdout and stderr captured.
  int Run(const std::string& arguments) {
    const cli_test::Output output = cli_test::RunSwarmtrack(arguments, dir_);
    out_ = output.out;
    err_ = output.err;
    return output.exit_code;
  }

  // Writes a sequence of synthetic frames as numbered PNGs; returns the truth.
  std::vector<SyntheticFrame> WriteFrames(const std::string& name, int count, uint64_t seed,
                                          cv::Size size = {240, 180}) {
    SyntheticFrameOptions options;
    options.size = size;
    options.blob_count = 25;
    const auto frames = RenderSyntheticSequence(options, count, seed);
    fs::create_directories(dir_ / name);
    for (int k = 0; k < count; ++k) {
      char file[32];
      std::snprintf(file, sizeof(file), "img_%d.png", k);
      EXPECT_TRUE(cv::imwrite((dir_ / name / file).string(), frames[k].image));
    }
    return frames;
  }

  // A native rig file (formats.md) with the given image sizes.
  std::string WriteRig(cv::Size left, cv::Size right) {
    const std::string path = (dir_ / "rig.yml").string();
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "units"
       << "m"
       << "cameras"
       << "[";
    for (int camera = 0; camera < 2; ++camera) {
      const cv::Size size = camera == 0 ? left : right;
      const cv::Mat K =
          (cv::Mat_<double>(3, 3) << 500, 0, size.width / 2.0, 0, 500, size.height / 2.0, 0, 0, 1);
      const cv::Mat t = (cv::Mat_<double>(3, 1) << (camera == 0 ? 0.0 : -0.2), 0, 0);
      fs << "{"
         << "name" << (camera == 0 ? "left" : "right") << "image_width" << size.width
         << "image_height" << size.height << "K" << K << "dist" << cv::Mat::zeros(1, 5, CV_64F)
         << "R" << cv::Mat::eye(3, 3, CV_64F) << "t" << t << "}";
    }
    fs << "]";
    fs.release();
    return path;
  }

  std::string Path(const std::string& name) const { return "\"" + (dir_ / name).string() + "\""; }

  fs::path dir_;
  std::string out_;
  std::string err_;
};

// Fraction of isolated true blobs with a detection within 0.3 px.
double FoundFraction(const std::vector<SyntheticFrame>& truth, const DetectionSequence& found,
                     int first, int last) {
  int isolated = 0;
  int matched = 0;
  for (int f = first; f <= last; ++f) {
    for (const SyntheticBlob& blob : truth[f].blobs) {
      if (!blob.isolated) continue;
      ++isolated;
      for (const Detection& detection : found.frames[f]) {
        if (std::hypot(detection.x - blob.x, detection.y - blob.y) < 0.3) {
          ++matched;
          break;
        }
      }
    }
  }
  return isolated == 0 ? 0 : static_cast<double>(matched) / isolated;
}

TEST_F(DetectCommandTest, WritesBothCamerasForAFrameRange) {
  const auto left = WriteFrames("left", 8, 10);
  const auto right = WriteFrames("right", 8, 90);
  const std::string rig = WriteRig({240, 180}, {240, 180});
  ASSERT_EQ(Run("detect --left " + Path("left") + " --right " + Path("right") + " --rig \"" + rig +
                "\" --out " + Path("out") + " --first 2 --last 6"),
            0)
      << err_;
  // stderr is a file here: no progress lines.
  EXPECT_EQ(err_.find('\r'), std::string::npos);
  EXPECT_NE(out_.find("left:"), std::string::npos) << out_;
  const DetectionSequence left_found = ReadDetectionsCsv((dir_ / "out" / "left.csv").string());
  const DetectionSequence right_found = ReadDetectionsCsv((dir_ / "out" / "right.csv").string());
  ASSERT_EQ(left_found.frames.size(), 7u);
  ASSERT_EQ(right_found.frames.size(), 7u);
  EXPECT_TRUE(left_found.frames[0].empty());
  EXPECT_TRUE(left_found.frames[1].empty());
  for (int f = 2; f <= 6; ++f) EXPECT_GE(left_found.frames[f].size(), 15u) << "frame " << f;
  EXPECT_GE(FoundFraction(left, left_found, 2, 6), 0.99);
  EXPECT_GE(FoundFraction(right, right_found, 2, 6), 0.99);
  EXPECT_FALSE(std::isnan(left_found.frames[3][0].area));
  EXPECT_GT(left_found.frames[3][0].intensity, 0.3);
}

TEST_F(DetectCommandTest, DifferentLengthsWarnWithTheNumbers) {
  WriteFrames("left", 7, 10);
  WriteFrames("right", 5, 90);
  ASSERT_EQ(Run("detect --left " + Path("left") + " --right " + Path("right") + " --out " +
                Path("out") + " --threshold 15 --polarity dark"),
            0)
      << err_;
  EXPECT_NE(err_.find("warning"), std::string::npos) << err_;
  EXPECT_NE(err_.find("7 frames"), std::string::npos) << err_;
  EXPECT_NE(err_.find("has 5"), std::string::npos) << err_;
  EXPECT_EQ(ReadDetectionsCsv((dir_ / "out" / "left.csv").string()).frames.size(), 5u);
}

TEST_F(DetectCommandTest, BadInputsAreUsageErrors) {
  WriteFrames("left", 4, 10);
  WriteFrames("right", 4, 90);
  const std::string inputs = "--left " + Path("left") + " --right " + Path("right");

  EXPECT_EQ(Run("detect --left " + Path("missing") + " --right " + Path("right") + " --out " +
                Path("out")),
            2);
  EXPECT_NE(err_.find("missing"), std::string::npos) << err_;

  const std::string rig = WriteRig({240, 180}, {320, 240});
  EXPECT_EQ(Run("detect " + inputs + " --rig \"" + rig + "\" --out " + Path("out")), 2);
  EXPECT_NE(err_.find("rig expects 320x240"), std::string::npos) << err_;

  EXPECT_EQ(Run("detect " + inputs + " --out " + Path("out") + " --min-area 0"), 2);
  EXPECT_NE(err_.find("minimum area"), std::string::npos) << err_;

  EXPECT_EQ(Run("detect " + inputs + " --out " + Path("out") + " --last 9"), 2);
  EXPECT_NE(err_.find("outside the 4 frames"), std::string::npos) << err_;

  EXPECT_EQ(Run("detect " + inputs + " --out " + Path("out") + " --polarity grey"), 2);
  EXPECT_EQ(Run("detect " + inputs), 2);  // --out is required

  fs::resize_file(dir_ / "right" / "img_2.png", 60);
  EXPECT_EQ(Run("detect " + inputs + " --out " + Path("out") + " --background-frames 2"), 2);
  EXPECT_NE(err_.find("frame 2"), std::string::npos) << err_;
  EXPECT_NE(err_.find("img_2.png"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "left.csv"));
}

}  // namespace
}  // namespace swarmtrack
