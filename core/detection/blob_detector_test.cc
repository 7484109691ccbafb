#include "core/detection/blob_detector.h"

#include "core/detection/detection_test_util.h"
#include "core/detection/synthetic_blobs.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

using testing::Images;
using testing::ScoreDetections;

TEST(DiscCoverageTest, MatchesTheDiscArea) {
  const double radius = 2.5;
  double total = 0;
  for (int y = -4; y <= 4; ++y) {
    for (int x = -4; x <= 4; ++x) total += DiscCoverage(x, y, 0.3, -0.2, radius, 64);
  }
  EXPECT_NEAR(total, M_PI * radius * radius, 0.01);
  EXPECT_EQ(DiscCoverage(0, 0, 0, 0, radius, 16), 1.0);
  EXPECT_EQ(DiscCoverage(4, 0, 0, 0, radius, 16), 0.0);
}

TEST(SyntheticBlobsTest, SameSeedSameFrameAndIsolationIsComputed) {
  SyntheticFrameOptions options;
  options.size = {200, 150};
  options.blob_count = 30;
  const SyntheticFrame a = RenderSyntheticFrame(options, 5);
  const SyntheticFrame b = RenderSyntheticFrame(options, 5);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0);
  ASSERT_EQ(a.blobs.size(), 30u);
  int isolated = 0;
  for (const SyntheticBlob& blob : a.blobs) isolated += blob.isolated ? 1 : 0;
  EXPECT_GT(isolated, 5);
  EXPECT_LT(isolated, 30);
  const SyntheticFrame c = RenderSyntheticFrame(options, 6);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_INF), 50);
}

TEST(BackgroundTest, MedianRemovesMovingBlobsAndKeepsStaticSpots) {
  SyntheticFrameOptions options;
  options.size = {160, 120};
  options.blob_count = 20;
  options.noise_sigma = 0;
  const auto frames = RenderSyntheticSequence(options, 9, 100);
  const cv::Mat background = MedianBackground(Images(frames));
  SyntheticFrameOptions empty = options;
  empty.blob_count = 0;
  const cv::Mat expected = RenderSyntheticFrame(empty, 1).image;
  // Only where blobs overlap in most frames could the median differ.
  cv::Mat difference;
  cv::absdiff(background, expected, difference);
  EXPECT_LE(cv::countNonZero(difference > 2), 5);
  EXPECT_EQ(background.type(), CV_8UC1);
}

TEST(NoiseTest, EstimatesTheSigmaOfEightAndSixteenBitFrames) {
  for (const int depth : {CV_8U, CV_16U}) {
    for (const double sigma_levels : {0.7, 2.0, 5.0}) {
      SyntheticFrameOptions options;
      options.size = {300, 200};
      options.depth = depth;
      options.blob_count = 40;
      options.noise_sigma = sigma_levels / 255;
      const auto frames = RenderSyntheticSequence(options, 4, 11);
      const double expected = sigma_levels / 255 * FullScale(depth);
      // Below one grey level, 8-bit rounding adds noise of its own.
      const double tolerance = depth == CV_8U && sigma_levels < 1 ? 0.25 : 0.1;
      EXPECT_NEAR(EstimateNoiseSigma(Images(frames)), expected, tolerance * expected)
          << "depth " << depth << " sigma " << sigma_levels;
    }
  }
}

TEST(NoiseTest, IgnoresClippedPixels) {
  SyntheticFrameOptions options;
  options.size = {300, 200};
  options.blob_count = 20;
  auto frames = Images(RenderSyntheticSequence(options, 3, 5));
  // A saturated left half, as an overexposed backlight gives.
  for (cv::Mat& frame : frames) frame(cv::Rect(0, 0, 150, 200)).setTo(255);
  EXPECT_NEAR(EstimateNoiseSigma(frames), 2.0, 0.2);
  for (cv::Mat& frame : frames) frame.setTo(255);
  EXPECT_EQ(EstimateNoiseSigma(frames), 0);
}

class DetectorTest : public ::testing::Test {
 protected:
  // Detects frames[k] against the median of all frames with a fixed threshold.
  DetectionSequence DetectAll(const std::vector<SyntheticFrame>& frames,
                              const DetectionOptions& options, double threshold) {
    const BlobDetector detector(options, MedianBackground(Images(frames)), threshold);
    DetectionWorkspace workspace;
    DetectionSequence sequence;
    for (const SyntheticFrame& frame : frames) {
      sequence.frames.push_back(detector.Detect(frame.image, &workspace));
    }
    return sequence;
  }
};

TEST_F(DetectorTest, FindsIsolatedBlobsAccuratelyInBothPolarities) {
  for (const Polarity polarity : {Polarity::kDarkOnBright, Polarity::kBrightOnDark}) {
    SyntheticFrameOptions frame_options;
    frame_options.size = {400, 300};
    frame_options.blob_count = 60;
    frame_options.polarity = polarity;
    const auto frames = RenderSyntheticSequence(frame_options, 9, 21);
    DetectionOptions options;
    options.polarity = polarity;
    const auto score = ScoreDetections(frames, DetectAll(frames, options, 12), 2.5);
    EXPECT_GT(score.isolated, 150);
    EXPECT_LT(score.RmsError(), 0.1) << PolarityName(polarity);
    EXPECT_GE(score.Recall(), 0.995) << PolarityName(polarity);
    EXPECT_EQ(score.false_detections, 0) << PolarityName(polarity);

    // The wrong polarity sees nothing but the far side of the noise.
    options.polarity =
        polarity == Polarity::kDarkOnBright ? Polarity::kBrightOnDark : Polarity::kDarkOnBright;
    const auto wrong = ScoreDetections(frames, DetectAll(frames, options, 12), 2.5);
    EXPECT_EQ(wrong.found, 0);
  }
}

TEST_F(DetectorTest, ReportsAreaContrastAndRasterOrder) {
  SyntheticFrameOptions frame_options;
  frame_options.size = {120, 100};
  frame_options.blob_count = 0;
  frame_options.static_spots = 0;
  frame_options.noise_sigma = 0;
  const cv::Mat background = RenderSyntheticFrame(frame_options, 1).image;
  cv::Mat frame = background.clone();
  // Two solid squares: 4x4 at contrast 100 and 3x5 at contrast 50.
  frame(cv::Rect(70, 10, 4, 4)) -= 100;
  frame(cv::Rect(20, 60, 3, 5)) -= 50;
  DetectionOptions options;
  const BlobDetector detector(options, background, 20);
  DetectionWorkspace workspace;
  const auto detections = detector.Detect(frame, &workspace);
  ASSERT_EQ(detections.size(), 2u);
  EXPECT_DOUBLE_EQ(detections[0].x, 71.5);
  EXPECT_DOUBLE_EQ(detections[0].y, 11.5);
  EXPECT_DOUBLE_EQ(detections[0].area, 16);
  EXPECT_NEAR(detections[0].intensity, 100.0 / 255, 1e-12);
  EXPECT_DOUBLE_EQ(detections[1].x, 21);
  EXPECT_DOUBLE_EQ(detections[1].y, 62);
  EXPECT_DOUBLE_EQ(detections[1].area, 15);
  EXPECT_NEAR(detections[1].intensity, 50.0 / 255, 1e-12);

  // Area limits and the threshold both filter.
  options.min_area = 16;
  EXPECT_EQ(BlobDetector(options, background, 20).Detect(frame, &workspace).size(), 1u);
  options = DetectionOptions();
  options.max_area = 15;
  EXPECT_EQ(BlobDetector(options, background, 20).Detect(frame, &workspace).size(), 1u);
  EXPECT_EQ(BlobDetector(DetectionOptions(), background, 60).Detect(frame, &workspace).size(), 1u);
}

// The run labeler must find exactly OpenCV's 8-connected components.
TEST_F(DetectorTest, ComponentsMatchOpenCvOnRandomShapes) {
  cv::Mat noise(150, 203, CV_8U);
  cv::RNG random(42);
  random.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, {0, 0}, 1.2);
  cv::Mat mask = smooth > 134;  // irregular blobs, holes, diagonal contacts
  mask.row(0).setTo(255);       // touches the borders too
  mask.col(202).setTo(255);
  mask.at<uint8_t>(100, 3) = 255;  // single pixels
  mask.at<uint8_t>(101, 4) = 255;  // ...joined diagonally
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  ASSERT_GT(count, 30);
  // OpenCV's labels in raster order of their first pixel.
  std::vector<int> order;
  std::vector<bool> seen(count, false);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      const int label = labels.at<int>(y, x);
      if (label > 0 && !seen[label]) {
        seen[label] = true;
        order.push_back(label);
      }
    }
  }
  // Uniform contrast: the weighted centroid is the plain centroid.
  const cv::Mat background(mask.size(), CV_8U, cv::Scalar(200));
  cv::Mat frame = background.clone();
  frame.setTo(150, mask);
  DetectionOptions options;
  options.min_area = 1;
  DetectionWorkspace workspace;
  const auto detections = BlobDetector(options, background, 20).Detect(frame, &workspace);
  ASSERT_EQ(detections.size(), order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const int label = order[k];
    EXPECT_EQ(detections[k].area, stats.at<int>(label, cv::CC_STAT_AREA)) << "blob " << k;
    EXPECT_NEAR(detections[k].x, centroids.at<double>(label, 0), 1e-9) << "blob " << k;
    EXPECT_NEAR(detections[k].y, centroids.at<double>(label, 1), 1e-9) << "blob " << k;
  }
}

TEST_F(DetectorTest, OpeningRemovesThinStructures) {
  cv::Mat background(60, 60, CV_8U, cv::Scalar(200));
  cv::Mat frame = background.clone();
  frame(cv::Rect(5, 5, 20, 1)) -= 100;   // a one-pixel line
  frame(cv::Rect(40, 40, 5, 5)) -= 100;  // a solid blob
  DetectionOptions options;
  DetectionWorkspace workspace;
  EXPECT_EQ(BlobDetector(options, background, 20).Detect(frame, &workspace).size(), 2u);
  options.opening_radius = 1;
  const auto opened = BlobDetector(options, background, 20).Detect(frame, &workspace);
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_DOUBLE_EQ(opened[0].x, 42);
  EXPECT_DOUBLE_EQ(opened[0].area, 25);
}

TEST(MergedTest, MarksBlobsMuchLargerThanTheMedian) {
  DetectionSequence sequence;
  sequence.frames.resize(2);
  for (double area : {20.0, 21.0, 19.0, 35.0}) sequence.frames[0].push_back({1, 1, area});
  for (double area : {20.0, 40.0}) sequence.frames[1].push_back({1, 1, area});
  EXPECT_DOUBLE_EQ(MarkMergedDetections(&sequence, 1.8, 0), 21);  // upper median
  EXPECT_FALSE(sequence.frames[0][3].merged);                     // 35 < 37.8
  EXPECT_TRUE(sequence.frames[1][1].merged);
  EXPECT_FALSE(sequence.frames[1][0].merged);
  EXPECT_DOUBLE_EQ(MarkMergedDetections(&sequence, 1.5, 0), 21);
  EXPECT_TRUE(sequence.frames[0][3].merged);
  EXPECT_DOUBLE_EQ(MarkMergedDetections(&sequence, 1.8, 10), 10);
  EXPECT_TRUE(sequence.frames[0][0].merged);
  DetectionSequence empty;
  EXPECT_DOUBLE_EQ(MarkMergedDetections(&empty, 1.8, 0), 0);
}

TEST(DetectionOptionsTest, ValidateNamesEachProblem) {
  EXPECT_TRUE(DetectionOptions().Validate().empty());
  const auto problems_of = [](auto change) {
    DetectionOptions options;
    change(options);
    return options.Validate().size();
  };
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.background_frames = 0; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) {
              o.threshold_mode = ThresholdMode::kAbsolute;
              o.threshold = -1;
            }),
            1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.noise_factor = 0; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.noise_factor = NAN; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.opening_radius = -1; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.min_area = 0; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.max_area = 2; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.merged_area_factor = 1; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.typical_area = -3; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) { o.first_frame = -1; }), 1u);
  EXPECT_EQ(problems_of([](DetectionOptions& o) {
              o.first_frame = 5;
              o.last_frame = 4;
            }),
            1u);
}

TEST(FrameLevelTest, IsTheInterpolatedMedianOfTheGrid) {
  EXPECT_DOUBLE_EQ(FrameLevel(cv::Mat(40, 60, CV_8U, cv::Scalar(200))), 200.0);
  EXPECT_DOUBLE_EQ(FrameLevel(cv::Mat(40, 60, CV_16U, cv::Scalar(4000))), 4000.0);
  // Half the grid rows at 100, half at 101: the level lies between them.
  cv::Mat split(40, 60, CV_8U, cv::Scalar(100));
  split.rowRange(20, 40).setTo(101);
  EXPECT_NEAR(FrameLevel(split), 100.5, 1e-9);
}

TEST(NormalizeFrameLevelsTest, BringsFlickeringFramesToTheMedianLevel) {
  std::vector<cv::Mat> steady(3, cv::Mat(20, 20, CV_8U, cv::Scalar(200)));
  EXPECT_EQ(NormalizeFrameLevels(&steady), 0);
  std::vector<cv::Mat> frames = {
      cv::Mat(20, 20, CV_8U, cv::Scalar(200)), cv::Mat(20, 20, CV_8U, cv::Scalar(180)),
      cv::Mat(20, 20, CV_8U, cv::Scalar(201)), cv::Mat(20, 20, CV_8U, cv::Scalar(220))};
  // The median level is the upper one, 201; 180 is the farthest from it.
  EXPECT_NEAR(NormalizeFrameLevels(&frames), 1 - 180.0 / 201, 1e-9);
  for (const cv::Mat& frame : frames) EXPECT_EQ(frame.at<uint8_t>(5, 5), 201);
}

// Deep blobs (peak 150) alone, with hundreds of faint ones (peak 20) spread
// over the frame (faint objects), or with faint ones around each deep one
// (compression artefacts): only the last raises the threshold.
TEST(AutomaticThresholdTest, RisesAboveFaintBlobsThatSurroundDeepOnes) {
  enum class Faint { kNone, kSpread, kAround };
  const auto frames_with = [](Faint faint) {
    std::vector<cv::Mat> frames;
    for (int k = 0; k < 4; ++k) {
      cv::Mat frame(200, 200, CV_8U, cv::Scalar(200));
      // The +-1 texture changes every frame: noise sigma about 1.3.
      for (int y = 0; y < 200; ++y) {
        for (int x = 0; x < 200; ++x) frame.at<uint8_t>(y, x) += ((x * 7 + y * 13 + k) % 3) - 1;
      }
      for (int i = 0; i < 10; ++i) {
        const int x = 10 + 18 * i;
        const int y = 20 + 3 * k + 12 * (i % 2) * 5;
        cv::rectangle(frame, {x, y}, {x + 2, y + 2}, cv::Scalar(50), cv::FILLED);
        for (int j = 0; j < 10; ++j) {
          if (faint == Faint::kSpread) {
            const int fy = 130 + 6 * j;
            cv::rectangle(frame, {x + k, fy}, {x + k + 1, fy + 1}, cv::Scalar(180), cv::FILLED);
          } else if (faint == Faint::kAround && j < 4) {
            const int fx = x + (j % 2 ? 7 : -6);
            const int fy = y + (j < 2 ? -6 : 7);
            cv::rectangle(frame, {fx, fy}, {fx + 1, fy + 1}, cv::Scalar(180), cv::FILLED);
          }
        }
      }
      frames.push_back(frame);
    }
    return frames;
  };
  const DetectionOptions options;
  const auto estimate = [&](Faint faint) {
    const std::vector<cv::Mat> frames = frames_with(faint);
    return EstimateAutomaticThreshold(frames, MedianBackground(frames), options);
  };
  const AutomaticThreshold plain = estimate(Faint::kNone);
  EXPECT_EQ(plain.faint_count, 0);
  EXPECT_DOUBLE_EQ(plain.threshold, plain.noise_threshold);

  const AutomaticThreshold spread = estimate(Faint::kSpread);
  EXPECT_EQ(spread.faint_count, 400);
  EXPECT_EQ(spread.artefact_count, 0);
  EXPECT_LT(spread.faint_near, 1.5 * spread.faint_near_by_chance);
  EXPECT_DOUBLE_EQ(spread.threshold, spread.noise_threshold);
  EXPECT_NE(spread.explanation.find("taken for faint objects"), std::string::npos)
      << spread.explanation;

  const AutomaticThreshold around = estimate(Faint::kAround);
  EXPECT_EQ(around.artefact_count, 160);
  EXPECT_DOUBLE_EQ(around.faint_near, 1.0);
  EXPECT_NEAR(around.artefact_peak, 20, 2);
  EXPECT_NEAR(around.object_peak, 150, 2);
  EXPECT_NEAR(around.threshold, std::sqrt(around.artefact_peak * around.object_peak), 1e-9);
  EXPECT_NE(around.explanation.find("compression artefacts"), std::string::npos)
      << around.explanation;
}

}  // namespace
}  // namespace swarmtrack
