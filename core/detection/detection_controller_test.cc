#include "core/detection/detection_controller.h"

#include "core/detection/detection_test_util.h"
#include "core/detection/synthetic_blobs.h"
#include "core/io/video_source.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <tbb/global_control.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;
using testing::Images;
using testing::ScoreDetections;

// Counts the frames read, to see how far a cancelled run went.
class CountingSource : public FrameSource {
 public:
  explicit CountingSource(std::vector<cv::Mat> frames)
      : FrameSource("counting"), inner_("counting", std::move(frames)) {}
  int FrameCount() const override { return inner_.FrameCount(); }
  cv::Size FrameSize() const override { return inner_.FrameSize(); }
  double Fps() const override { return 0; }
  int Depth() const override { return inner_.Depth(); }
  cv::Mat Frame(int index) override {
    ++reads_;
    return inner_.Frame(index);
  }
  int reads() const { return reads_; }

 private:
  MemoryFrameSource inner_;
  int reads_ = 0;
};

class DetectionControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("swarmtrack_detection_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string WriteImages(const std::string& name, const std::vector<cv::Mat>& images,
                          const std::string& extension) {
    fs::create_directories(dir_ / name);
    for (size_t k = 0; k < images.size(); ++k) {
      char file[32];
      std::snprintf(file, sizeof(file), "%06zu%s", k, extension.c_str());
      EXPECT_TRUE(cv::imwrite((dir_ / name / file).string(), images[k]));
    }
    return (dir_ / name).string();
  }

  std::string WriteVideo(const std::string& name, const std::vector<cv::Mat>& images, int fourcc) {
    const std::string path = (dir_ / name).string();
    cv::VideoWriter writer(path, cv::CAP_FFMPEG, fourcc, 100, images.front().size(), false);
    EXPECT_TRUE(writer.isOpened()) << path;
    for (const cv::Mat& image : images) writer.write(image);
    writer.release();
    return path;
  }

  fs::path dir_;
};

// Simulator-like frames: 800x800, 5 px discs, background 200, objects 40,
// noise sigma 2 grey levels (the simulator's RenderOptions defaults).
SyntheticFrameOptions SimulatorLikeOptions() {
  SyntheticFrameOptions options;
  options.size = {800, 800};
  options.blob_count = 150;
  options.radius = 2.5;
  return options;
}

TEST_F(DetectionControllerTest, MeetsTheAccuracyTargetsOnSimulatorLikeFrames) {
  const auto frames = RenderSyntheticSequence(SimulatorLikeOptions(), 12, 1000);
  MemoryFrameSource source("synthetic", Images(frames));
  DetectionOptions options;
  options.background_frames = 12;
  DetectionController controller(options);
  ASSERT_EQ(controller.Run(source), RunStatus::kSuccess);
  ASSERT_EQ(controller.detections().size(), 1u);
  const auto& summary = controller.summaries()[0];
  EXPECT_NEAR(summary.noise_sigma, 2.0, 0.25);
  EXPECT_NEAR(summary.threshold, 6 * summary.noise_sigma, 1e-9);
  const auto score = ScoreDetections(frames, controller.detections()[0], 2.5);
  std::printf("isolated %d recall %.5f rms %.4f px false %d of %d\n", score.isolated,
              score.Recall(), score.RmsError(), score.false_detections, score.detections);
  EXPECT_GT(score.isolated, 1000);
  EXPECT_LT(score.RmsError(), 0.3);
  EXPECT_GE(score.Recall(), 0.995);
  EXPECT_LT(score.FalseRate(), 0.001);
  EXPECT_EQ(controller.frames_done(), 12);
}

TEST_F(DetectionControllerTest, MarksTouchingPairsAsMerged) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {400, 400};
  frame_options.blob_count = 60;
  frame_options.touching_fraction = 0.2;
  const auto frames = RenderSyntheticSequence(frame_options, 8, 50);
  MemoryFrameSource source("synthetic", Images(frames));
  DetectionController controller(DetectionOptions{});
  ASSERT_EQ(controller.Run(source), RunStatus::kSuccess);
  const auto& detections = controller.detections()[0];
  const auto nearest = [](const std::vector<Detection>& found, double x, double y) {
    const Detection* best = nullptr;
    double best_distance = 1.0;  // pixels
    for (const Detection& detection : found) {
      const double distance = std::hypot(detection.x - x, detection.y - y);
      if (distance < best_distance) {
        best_distance = distance;
        best = &detection;
      }
    }
    return best;
  };
  int isolated = 0;
  int isolated_merged = 0;
  int pairs = 0;
  int pairs_merged = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const auto& blobs = frames[f].blobs;
    for (const SyntheticBlob& blob : blobs) {
      if (blob.isolated) {
        if (const Detection* found = nearest(detections.frames[f], blob.x, blob.y)) {
          ++isolated;
          isolated_merged += found->merged ? 1 : 0;
        }
      } else if (blob.touching >= 0) {
        // A pair seen as one blob has its centroid near the pair's midpoint.
        const SyntheticBlob& other = blobs[blob.touching];
        if (const Detection* found =
                nearest(detections.frames[f], (blob.x + other.x) / 2, (blob.y + other.y) / 2)) {
          ++pairs;
          pairs_merged += found->merged ? 1 : 0;
        }
      }
    }
  }
  const double typical_area = controller.summaries()[0].typical_area;
  EXPECT_GT(typical_area, 20);
  EXPECT_LT(typical_area, 35);
  EXPECT_GT(isolated, 200);
  EXPECT_EQ(isolated_merged, 0);
  EXPECT_GT(pairs, 40);
  EXPECT_GE(pairs_merged, 0.9 * pairs) << pairs_merged << " of " << pairs;
  EXPECT_GE(controller.summaries()[0].merged_count, pairs_merged);
}

TEST_F(DetectionControllerTest, BrightOnDarkSixteenBitTiffSequence) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {400, 300};
  frame_options.blob_count = 60;
  frame_options.depth = CV_16U;
  frame_options.polarity = Polarity::kBrightOnDark;
  const auto frames = RenderSyntheticSequence(frame_options, 8, 77);
  const std::string folder = WriteImages("tiff16", Images(frames), ".tif");
  auto source = OpenFrameSource(folder);
  ASSERT_EQ(source->Depth(), CV_16U);
  DetectionOptions options;
  options.polarity = Polarity::kBrightOnDark;
  DetectionController controller(options);
  ASSERT_EQ(controller.Run(*source), RunStatus::kSuccess);
  // Noise of 2/255 of full scale is ~514 levels at 16 bit.
  EXPECT_NEAR(controller.summaries()[0].noise_sigma, 2.0 * 257, 60);
  const auto score = ScoreDetections(frames, controller.detections()[0], 2.5);
  EXPECT_GT(score.isolated, 200);
  EXPECT_LT(score.RmsError(), 0.3);
  EXPECT_GE(score.Recall(), 0.995);
  EXPECT_LT(score.FalseRate(), 0.001);
}

// No other detection of the frame within 10 pixels.
bool IsLone(const Detection& detection, const std::vector<Detection>& frame) {
  for (const Detection& other : frame) {
    if (&other != &detection && std::hypot(other.x - detection.x, other.y - detection.y) < 10) {
      return false;
    }
  }
  return true;
}

TEST_F(DetectionControllerTest, VideoAndPngFramesGiveTheSameDetections) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {320, 240};
  frame_options.blob_count = 40;
  const auto images = Images(RenderSyntheticSequence(frame_options, 10, 300));
  DetectionController png(DetectionOptions{});
  auto png_source = OpenFrameSource(WriteImages("png", images, ".png"));
  ASSERT_EQ(png.Run(*png_source), RunStatus::kSuccess);
  const DetectionSequence& reference = png.detections()[0];
  ASSERT_GT(reference.TotalCount(), 300);

  // FFV1 is lossless: identical detections. MJPG moves centroids slightly
  // (JPEG blocks), within 0.25 px.
  struct Codec {
    const char* file;
    int fourcc;
    double tolerance_px;
    double min_matched;
  };
  for (const Codec& codec :
       {Codec{"ffv1.avi", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 1e-9, 1.0},
        Codec{"mjpg.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 0.25, 0.99}}) {
    auto video = OpenFrameSource(WriteVideo(codec.file, images, codec.fourcc));
    DetectionController controller(DetectionOptions{});
    ASSERT_EQ(controller.Run(*video), RunStatus::kSuccess) << codec.file;
    const DetectionSequence& decoded = controller.detections()[0];
    ASSERT_EQ(decoded.frames.size(), reference.frames.size());
    int matched = 0;
    double worst = 0;
    int compared = 0;
    for (size_t f = 0; f < reference.frames.size(); ++f) {
      for (const Detection& expected : reference.frames[f]) {
        // Lossy codecs may bridge blobs a few pixels apart: compare lone ones.
        if (!IsLone(expected, reference.frames[f])) continue;
        ++compared;
        double best = 1e9;
        for (const Detection& found : decoded.frames[f]) {
          best = std::min(best, std::hypot(found.x - expected.x, found.y - expected.y));
        }
        if (best <= codec.tolerance_px) ++matched;
        if (best < 1) worst = std::max(worst, best);
      }
    }
    std::printf("%s: %d of %d lone blobs matched, worst shift %.4f px\n", codec.file, matched,
                compared, worst);
    EXPECT_GT(compared, 250);
    EXPECT_GE(matched, codec.min_matched * compared) << codec.file;
    if (codec.min_matched == 1.0) {
      EXPECT_EQ(decoded.TotalCount(), reference.TotalCount());
    }
  }
}

TEST_F(DetectionControllerTest, OutputDoesNotDependOnTheThreadCount) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {300, 200};
  frame_options.blob_count = 40;
  const auto images = Images(RenderSyntheticSequence(frame_options, 16, 9));
  const auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    MemoryFrameSource source("synthetic", images);
    DetectionController controller(DetectionOptions{});
    EXPECT_EQ(controller.Run(source), RunStatus::kSuccess);
    return controller.detections()[0];
  };
  const DetectionSequence serial = run(1);
  const DetectionSequence parallel = run(4);
  ASSERT_EQ(serial.frames.size(), parallel.frames.size());
  for (size_t f = 0; f < serial.frames.size(); ++f) {
    ASSERT_EQ(serial.frames[f].size(), parallel.frames[f].size()) << "frame " << f;
    for (size_t k = 0; k < serial.frames[f].size(); ++k) {
      EXPECT_EQ(serial.frames[f][k].x, parallel.frames[f][k].x);
      EXPECT_EQ(serial.frames[f][k].y, parallel.frames[f][k].y);
    }
  }
}

TEST_F(DetectionControllerTest, FrameRangeAndStereoPairs) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {200, 160};
  frame_options.blob_count = 15;
  const auto left = Images(RenderSyntheticSequence(frame_options, 12, 1));
  frame_options.size = {240, 160};
  const auto right = Images(RenderSyntheticSequence(frame_options, 10, 500));
  StereoSource stereo(std::make_unique<MemoryFrameSource>("L", left),
                      std::make_unique<MemoryFrameSource>("R", right));
  DetectionOptions options;
  options.first_frame = 3;
  options.last_frame = 6;
  std::vector<Progress> reports;
  DetectionController controller(options);
  controller.SetProgressCallback([&](const Progress& p) { reports.push_back(p); });
  ASSERT_EQ(controller.Run(stereo), RunStatus::kSuccess);
  ASSERT_EQ(controller.detections().size(), 2u);
  for (const DetectionSequence& camera : controller.detections()) {
    ASSERT_EQ(camera.frames.size(), 7u);
    for (int f = 0; f < 3; ++f) EXPECT_TRUE(camera.frames[f].empty());
    for (int f = 3; f <= 6; ++f) EXPECT_GE(camera.frames[f].size(), 5u) << "frame " << f;
  }
  // The right camera's blobs are not the left's.
  EXPECT_NE(controller.detections()[0].frames[4][0].x, controller.detections()[1].frames[4][0].x);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage, "detect");
  EXPECT_EQ(reports.back().done, 4);
  EXPECT_EQ(reports.back().total, 4);
  EXPECT_EQ(reports.front().stage, "background");

  options.last_frame = 10;  // the common range is 0..9
  DetectionController outside(options);
  EXPECT_EQ(outside.Run(stereo), RunStatus::kFailed);
  ASSERT_TRUE(outside.error().has_value());
  EXPECT_EQ(outside.error()->code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(outside.error()->message().find("10 frames"), std::string::npos)
      << outside.error()->message();
}

TEST_F(DetectionControllerTest, InvalidOptionsFailTheRun) {
  MemoryFrameSource source("synthetic", {cv::Mat(20, 20, CV_8U, cv::Scalar(9))});
  DetectionOptions options;
  options.min_area = 0;
  DetectionController controller(options);
  EXPECT_EQ(controller.Run(source), RunStatus::kFailed);
  EXPECT_EQ(controller.error()->code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(controller.error()->message().find("minimum area"), std::string::npos);
  // One frame cannot give an automatic threshold.
  DetectionController single(DetectionOptions{});
  EXPECT_EQ(single.Run(source), RunStatus::kFailed);
  EXPECT_EQ(single.error()->code(), ErrorCode::kInvalidArgument);
}

TEST_F(DetectionControllerTest, CorruptFrameFailsWithItsIndex) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {200, 160};
  frame_options.blob_count = 15;
  const auto images = Images(RenderSyntheticSequence(frame_options, 9, 1));
  const std::string folder = WriteImages("seq", images, ".png");
  fs::resize_file(dir_ / "seq" / "000005.png", 100);
  auto source = OpenFrameSource(folder);
  DetectionOptions options;
  options.background_frames = 3;  // samples 0, 4, 8: frame 5 is met while detecting
  DetectionController controller(options);
  EXPECT_EQ(controller.Run(*source), RunStatus::kFailed);
  ASSERT_TRUE(controller.error().has_value());
  EXPECT_EQ(controller.error()->code(), ErrorCode::kParse);
  const std::string what = controller.error()->what();
  EXPECT_NE(what.find("frame 5"), std::string::npos) << what;
  EXPECT_NE(what.find("000005.png"), std::string::npos) << what;
}

// With BadFramePolicy::kSkip the run goes on: the unreadable frames (one
// cut PNG, one of another size, one sampled for the background) are listed
// once each and have no detections; the others are detected as without them.
TEST_F(DetectionControllerTest, SkipPolicyLeavesUnreadableFramesOut) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {200, 160};
  frame_options.blob_count = 15;
  std::vector<cv::Mat> images = Images(RenderSyntheticSequence(frame_options, 9, 1));
  images[6] = cv::Mat(80, 100, CV_8U, cv::Scalar(200));
  const std::string folder = WriteImages("seq", images, ".png");
  fs::resize_file(dir_ / "seq" / "000005.png", 100);
  fs::resize_file(dir_ / "seq" / "000004.png", 60);  // a background sample
  DetectionOptions options;
  options.background_frames = 3;  // samples 0, 4, 8
  options.threshold_mode = ThresholdMode::kAbsolute;
  options.bad_frames = BadFramePolicy::kSkip;
  DetectionController controller(options);
  auto source = OpenFrameSource(folder);
  ASSERT_EQ(controller.Run(*source), RunStatus::kSuccess) << controller.error()->what();
  const std::vector<SkippedFrame>& skipped = controller.skipped_frames();
  ASSERT_EQ(skipped.size(), 3u);
  EXPECT_EQ(skipped[0].frame, 4);
  EXPECT_EQ(skipped[1].frame, 5);
  EXPECT_EQ(skipped[2].frame, 6);
  EXPECT_EQ(skipped[0].source, folder);
  EXPECT_NE(skipped[1].reason.find("000005.png"), std::string::npos) << skipped[1].reason;
  EXPECT_NE(skipped[2].reason.find("100x80 pixels; expected 200x160"), std::string::npos)
      << skipped[2].reason;
  const DetectionSequence& detections = controller.detections()[0];
  ASSERT_EQ(detections.frames.size(), 9u);
  for (int frame = 0; frame < 9; ++frame) {
    EXPECT_EQ(detections.frames[frame].empty(), frame >= 4 && frame <= 6) << frame;
  }

  // The same folder fails by default, at the first unreadable frame.
  options.bad_frames = BadFramePolicy::kFail;
  DetectionController strict(options);
  EXPECT_EQ(strict.Run(*source), RunStatus::kFailed);
  EXPECT_NE(std::string(strict.error()->what()).find("frame 4"), std::string::npos);
}

TEST_F(DetectionControllerTest, CancellationStopsWithinAFewFrames) {
  SyntheticFrameOptions frame_options = SimulatorLikeOptions();
  frame_options.size = {200, 160};
  frame_options.blob_count = 15;
  const auto images = Images(RenderSyntheticSequence(frame_options, 4, 1));
  std::vector<cv::Mat> many;
  for (int k = 0; k < 200; ++k) many.push_back(images[k % images.size()]);
  CountingSource source(many);
  StopToken stop;
  DetectionOptions options;
  options.background_frames = 4;
  DetectionController controller(options);
  controller.SetStopToken(stop);
  int reads_at_stop = -1;
  controller.SetProgressCallback([&](const Progress& progress) {
    if (progress.stage == "detect" && progress.done == 5) {
      stop.RequestStop();
      reads_at_stop = source.reads();
    }
  });
  EXPECT_EQ(controller.Run(source), RunStatus::kCancelled);
  ASSERT_GE(reads_at_stop, 0);
  // Frames already in the pipeline finish; nothing new is read.
  EXPECT_LE(source.reads() - reads_at_stop, 1);
  EXPECT_LT(controller.frames_done(), 5 + 2 * 8);
  EXPECT_GE(controller.frames_done(), 5);

  // A stop requested before the run ends it during the background stage.
  CountingSource second(many);
  DetectionController early(options);
  StopToken stopped;
  stopped.RequestStop();
  early.SetStopToken(stopped);
  EXPECT_EQ(early.Run(second), RunStatus::kCancelled);
  EXPECT_EQ(second.reads(), 0);
}

}  // namespace
}  // namespace swarmtrack
