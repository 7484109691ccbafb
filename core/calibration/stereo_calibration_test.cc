#include "core/calibration/stereo_calibration.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/geometry/triangulation.h"
#include "core/io/video_source.h"
#include "core/simulation/board_images.h"
#include "core/simulation/random.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <functional>

namespace swarmtrack {
namespace {

// Two 640x480 cameras 0.3 m apart, turned 5 degrees toward each other, with
// mild barrel distortion on the left.
StereoRig MakeTestRig() {
  StereoRig rig;
  const Eigen::Vector2d principal(319.5, 239.5);
  rig.left = Camera::LookAt("left", 640, 480, 800.0, principal, Eigen::Vector3d(-0.15, 0, 0),
                            Eigen::Vector3d(0.0, 0.0, 1.7), Eigen::Vector3d(0, -1, 0));
  rig.right = Camera::LookAt("right", 640, 480, 820.0, Eigen::Vector2d(323.0, 236.0),
                             Eigen::Vector3d(0.15, 0.01, 0), Eigen::Vector3d(0.0, 0.0, 1.7),
                             Eigen::Vector3d(0, -1, 0));
  rig.left.dist << -0.12, 0.05, 0.0005, -0.0003, 0;
  rig.right.dist << 0.04, -0.02, 0, 0, 0;
  rig.UpdateFundamental();
  return rig;
}

BoardSpec TestBoard() {
  BoardSpec board;
  board.columns = 9;
  board.rows = 6;
  board.square_size = 0.03;
  return board;
}

Error ExpectError(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "expected an Error";
  return Error(ErrorCode::kInternal, "no error");
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

// Exact projections of the board, plus Gaussian corner noise.
CalibrationViewSet CornerViews(const StereoRig& rig, const BoardSpec& board,
                               const std::vector<BoardPose>& poses, double sigma, uint64_t seed) {
  Random random(seed);
  CalibrationViewSet set;
  set.left_size = cv::Size(rig.left.width, rig.left.height);
  set.right_size = cv::Size(rig.right.width, rig.right.height);
  for (size_t i = 0; i < poses.size(); ++i) {
    CalibrationView view;
    view.frame = static_cast<int>(i);
    for (int camera = 0; camera < 2; ++camera) {
      std::vector<cv::Point2f> points = ProjectBoard(rig.camera(camera), board, poses[i]);
      for (cv::Point2f& point : points) {
        point.x += static_cast<float>(random.Normal(0, sigma));
        point.y += static_cast<float>(random.Normal(0, sigma));
      }
      (camera == 0 ? view.left : view.right) = points;
    }
    set.views.push_back(view);
  }
  return set;
}

// Detected points in the order of `truth`: a chessboard may be found turned by 180 degrees.
std::vector<cv::Point2f> InTruthOrder(std::vector<cv::Point2f> found,
                                      const std::vector<cv::Point2f>& truth) {
  if (cv::norm(found.front() - truth.front()) > cv::norm(found.back() - truth.front())) {
    std::reverse(found.begin(), found.end());
  }
  return found;
}

StereoCalibrationOptions OptionsFor(const BoardSpec& board) {
  StereoCalibrationOptions options;
  options.board = board;
  return options;
}

TEST(BoardTest, ParsesSizesAndRejectsBadOnes) {
  int columns = 0, rows = 0;
  ParseBoardSize("9x6", &columns, &rows);
  EXPECT_EQ(columns, 9);
  EXPECT_EQ(rows, 6);
  ParseBoardSize("11X8", &columns, &rows);
  EXPECT_EQ(columns, 11);
  for (const char* bad : {"", "9", "9x", "x6", "9x6x", "nine x six", "9 x6a"}) {
    const Error e = ExpectError([&] { ParseBoardSize(bad, &columns, &rows); });
    EXPECT_NE(e.message().find("COLUMNSxROWS"), std::string::npos) << bad;
  }
  EXPECT_EQ(ParseBoardPattern("acircles"), BoardPattern::kAsymmetricCircles);
  EXPECT_NE(ExpectError([] { ParseBoardPattern("checker"); }).message().find("chessboard"),
            std::string::npos);
}

TEST(BoardTest, ValidatesAndLaysOutPoints) {
  BoardSpec board = TestBoard();
  EXPECT_TRUE(board.Validate().empty());
  EXPECT_FALSE(board.IsPointSymmetric());
  const std::vector<cv::Point3f> points = board.ObjectPoints();
  ASSERT_EQ(points.size(), 54u);
  EXPECT_FLOAT_EQ(points[10].x, 0.03f);  // row 1, column 1
  EXPECT_FLOAT_EQ(points[10].y, 0.03f);
  board.columns = 2;
  board.square_size = 0;
  EXPECT_EQ(board.Validate().size(), 2u);
  board = TestBoard();
  board.columns = 8;
  EXPECT_TRUE(board.IsPointSymmetric());
  board.pattern = BoardPattern::kAsymmetricCircles;
  board.columns = 4;
  board.rows = 11;
  EXPECT_FLOAT_EQ(board.ObjectPoints()[4].x, 0.03f);  // row 1 is shifted by one spacing
  EXPECT_FALSE(board.IsPointSymmetric());
}

TEST(BoardTest, FindsRenderedCornersToATenthOfAPixel) {
  const StereoRig rig = MakeTestRig();
  const BoardSpec board = TestBoard();
  const std::vector<BoardPose> poses = RandomBoardPoses(rig, board, 3, 30, 7);
  const BoardImageRenderer renderer(rig.left, board);
  double squares = 0;
  int count = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto found = DetectBoard(renderer.Render(poses[i], i), board);
    ASSERT_TRUE(found) << "pose " << i;
    const std::vector<cv::Point2f> truth = ProjectBoard(rig.left, board, poses[i]);
    const std::vector<cv::Point2f> ordered = InTruthOrder(*found, truth);
    for (size_t k = 0; k < truth.size(); ++k) {
      const cv::Point2f d = ordered[k] - truth[k];
      squares += d.dot(d);
      ++count;
    }
  }
  EXPECT_LT(std::sqrt(squares / count), 0.1);
  // A different size, or no board, is not found.
  BoardSpec other = board;
  other.columns = 8;
  EXPECT_FALSE(DetectBoard(renderer.Render(poses[0], 1), other));
  EXPECT_FALSE(DetectBoard(cv::Mat(480, 640, CV_8U, cv::Scalar(128)), board));
  EXPECT_FALSE(DetectBoard(cv::Mat(), board));
}

TEST(BoardTest, FindsCircleGrids) {
  const StereoRig rig = MakeTestRig();
  BoardSpec board;
  board.pattern = BoardPattern::kAsymmetricCircles;
  board.columns = 4;
  board.rows = 11;
  board.square_size = 0.02;
  const std::vector<BoardPose> poses = RandomBoardPoses(rig, board, 1, 15, 3);
  const BoardImageRenderer renderer(rig.right, board);
  const auto found = DetectBoard(renderer.Render(poses[0], 5), board);
  ASSERT_TRUE(found);
  const std::vector<cv::Point2f> truth = ProjectBoard(rig.right, board, poses[0]);
  const std::vector<cv::Point2f> ordered = InTruthOrder(*found, truth);
  for (size_t k = 0; k < truth.size(); ++k) EXPECT_LT(cv::norm(ordered[k] - truth[k]), 0.5) << k;
}

// The acceptance test: images rendered from a known rig, with noise.
TEST(StereoCalibrationTest, RecoversTheRigFromRenderedImages) {
  const StereoRig truth = MakeTestRig();
  const BoardSpec board = TestBoard();
  const std::vector<BoardPose> poses = RandomBoardPoses(truth, board, 20, 35, 11);
  std::vector<cv::Mat> left_images, right_images;
  const BoardImageRenderer left_renderer(truth.left, board);
  const BoardImageRenderer right_renderer(truth.right, board);
  for (size_t i = 0; i < poses.size(); ++i) {
    left_images.push_back(left_renderer.Render(poses[i], 2 * i));
    right_images.push_back(right_renderer.Render(poses[i], 2 * i + 1));
  }
  MemoryFrameSource left("left", left_images), right("right", right_images);
  CalibrationCollectOptions collect;
  collect.frame_step = 1;
  int progress_calls = 0;
  const CalibrationViewSet set = CollectCalibrationViews(
      left, right, board, collect, [&](const Progress&) { ++progress_calls; });
  ASSERT_EQ(set.views.size(), 20u);
  EXPECT_GT(progress_calls, 0);

  // The corner noise the images really carry, against the exact projections.
  double squares = 0;
  int count = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    ASSERT_TRUE(set.views[i].left && set.views[i].right) << "view " << i;
    const std::vector<cv::Point2f> exact = ProjectBoard(truth.left, board, poses[i]);
    const std::vector<cv::Point2f> found = InTruthOrder(*set.views[i].left, exact);
    for (size_t k = 0; k < exact.size(); ++k) {
      const cv::Point2f d = found[k] - exact[k];
      squares += d.dot(d);
      ++count;
    }
  }
  const double corner_rms = std::sqrt(squares / count);

  const StereoCalibrationResult result = CalibrateStereo(set, OptionsFor(board));
  ASSERT_EQ(result.status, RunStatus::kSuccess);
  const StereoRig& rig = result.rig;
  for (int camera = 0; camera < 2; ++camera) {
    EXPECT_NEAR(rig.camera(camera).K(0, 0) / truth.camera(camera).K(0, 0), 1.0, 0.005);
    EXPECT_NEAR(rig.camera(camera).K(1, 1) / truth.camera(camera).K(1, 1), 1.0, 0.005);
  }
  EXPECT_LT(AngleDeg(rig.RelativeTranslation(), truth.RelativeTranslation()), 0.5);
  EXPECT_NEAR(rig.Baseline() / truth.Baseline(), 1.0, 0.005);
  // The report's RMS is the noise the corners carry (a little below it: the
  // fit absorbs a few degrees of freedom).
  const CalibrationReport& report = result.report;
  EXPECT_GT(report.left_rms, 0.6 * corner_rms);
  EXPECT_LT(report.left_rms, 1.2 * corner_rms);
  EXPECT_GT(report.views_held_out, 0);
  EXPECT_LT(report.holdout_epipolar_median, 0.3);
  EXPECT_LT(report.holdout_scale_error_mean_percent, 0.5);
  EXPECT_EQ(report.views_total, 20);
  EXPECT_EQ(static_cast<int>(report.views.size()), 20);
  EXPECT_NE(report.ToText().find("stereo:"), std::string::npos);
  EXPECT_EQ(report.ToJson()["views"].size(), 20u);
}

TEST(StereoCalibrationTest, RmsMatchesCornerNoiseAndDropsOutlierViews) {
  const StereoRig truth = MakeTestRig();
  const BoardSpec board = TestBoard();
  const std::vector<BoardPose> poses = RandomBoardPoses(truth, board, 16, 35, 5);
  const double sigma = 0.3;
  CalibrationViewSet set = CornerViews(truth, board, poses, sigma, 9);
  // View 4 of the left camera is off by several pixels (a moved board, a bad detection).
  Random random(1);
  for (cv::Point2f& point : *set.views[4].left) {
    point.x += static_cast<float>(random.Normal(0, 4));
    point.y += static_cast<float>(random.Normal(0, 4));
  }
  set.views[7].included = false;
  set.views[9].right.reset();

  const StereoCalibrationResult result = CalibrateStereo(set, OptionsFor(board));
  const CalibrationReport& report = result.report;
  EXPECT_EQ(report.views[4].use, ViewUse::kLeftOutlier);
  EXPECT_EQ(report.views[7].use, ViewUse::kExcludedByUser);
  EXPECT_EQ(report.views[9].use, ViewUse::kBoardNotFound);
  EXPECT_GT(report.views[4].left_rms, 3.0);
  EXPECT_EQ(report.views_left_used, 14);   // 16 minus the excluded view and the outlier
  EXPECT_EQ(report.views_right_used, 14);  // minus the excluded view and the missing one
  // OpenCV's RMS is per point, over both coordinates: sigma * sqrt(2), a
  // little less for the degrees of freedom the fit absorbs.
  const double point_sigma = sigma * std::sqrt(2.0);
  EXPECT_NEAR(report.left_rms, point_sigma, 0.1 * point_sigma);
  EXPECT_NEAR(report.right_rms, point_sigma, 0.1 * point_sigma);
  EXPECT_NEAR(report.stereo_rms, point_sigma, 0.1 * point_sigma);
  // Held-out pairs: each distance is about sigma (noise on both points).
  EXPECT_GT(report.holdout_pairs, 0);
  EXPECT_GT(report.holdout_epipolar_median, 0.1 * sigma);
  EXPECT_LT(report.holdout_epipolar_median, 1.5 * sigma);
  EXPECT_NEAR(result.rig.Baseline() / truth.Baseline(), 1.0, 0.02);
}

TEST(StereoCalibrationTest, PlacesTheWorldOnTheChosenBoard) {
  const StereoRig truth = MakeTestRig();
  const BoardSpec board = TestBoard();
  const std::vector<BoardPose> poses = RandomBoardPoses(truth, board, 10, 30, 21);
  const CalibrationViewSet set = CornerViews(truth, board, poses, 0.0, 1);
  StereoCalibrationOptions options = OptionsFor(board);
  options.world_frame = WorldFrame::kBoardPose;
  options.world_view = 3;
  const StereoRig rig = CalibrateStereo(set, options).rig;
  // The chosen board's corners triangulate onto z = 0, y flipped (z up).
  for (int k : {0, 8, 45, 53}) {
    const cv::Point2f l = (*set.views[3].left)[k], r = (*set.views[3].right)[k];
    const Eigen::Vector3d point =
        Triangulate(rig, Eigen::Vector2d(l.x, l.y), Eigen::Vector2d(r.x, r.y)).point;
    const cv::Point3f object = board.ObjectPoints()[k];
    EXPECT_NEAR(point.x(), object.x, 1e-4) << k;
    EXPECT_NEAR(point.y(), -object.y, 1e-4) << k;
    EXPECT_NEAR(point.z(), 0.0, 1e-4) << k;
  }
  // Both cameras look down at the floor from above it.
  EXPECT_GT(rig.left.Center().z(), 0.0);
  EXPECT_GT(rig.right.Center().z(), 0.0);
  EXPECT_NEAR(rig.Baseline(), truth.Baseline(), 1e-6);
}

TEST(StereoCalibrationTest, AlignsTheCornerOrderOfSymmetricBoards) {
  const StereoRig truth = MakeTestRig();
  BoardSpec board = TestBoard();
  board.columns = 8;  // 8x6 looks the same turned by 180 degrees
  const std::vector<BoardPose> poses = RandomBoardPoses(truth, board, 10, 30, 4);
  CalibrationViewSet set = CornerViews(truth, board, poses, 0.1, 2);
  for (int i : {1, 5}) std::reverse(set.views[i].right->begin(), set.views[i].right->end());
  const StereoCalibrationResult result = CalibrateStereo(set, OptionsFor(board));
  EXPECT_LT(result.report.stereo_rms, 0.3);
  ASSERT_FALSE(result.report.warnings.empty());
  EXPECT_NE(result.report.warnings.back().find("reversed"), std::string::npos);
}

TEST(StereoCalibrationTest, RefusesBadInputWithClearErrors) {
  const StereoRig truth = MakeTestRig();
  const BoardSpec board = TestBoard();
  const std::vector<BoardPose> poses = RandomBoardPoses(truth, board, 8, 30, 6);

  // No board in any view.
  CalibrationViewSet empty;
  empty.left_size = empty.right_size = cv::Size(640, 480);
  empty.views.resize(6);
  Error e = ExpectError([&] { CalibrateStereo(empty, OptionsFor(board)); });
  EXPECT_EQ(e.code(), ErrorCode::kValidation);
  EXPECT_NE(e.message().find("not found in any of the 6 views of the left camera"),
            std::string::npos);
  EXPECT_NE(e.message().find("inner corners"), std::string::npos);

  // Too few views.
  CalibrationViewSet few = CornerViews(truth, board, poses, 0.1, 3);
  few.views.resize(3);
  e = ExpectError([&] { CalibrateStereo(few, OptionsFor(board)); });
  EXPECT_NE(e.message().find("only 3 views of the left camera"), std::string::npos);
  EXPECT_NE(e.message().find("at least 5"), std::string::npos);

  // Points that do not belong to the given board size.
  BoardSpec other = board;
  other.rows = 5;
  e = ExpectError(
      [&] { CalibrateStereo(CornerViews(truth, board, poses, 0.1, 3), OptionsFor(other)); });
  EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(e.message().find("9x5 board has 45"), std::string::npos);

  // Invalid options.
  StereoCalibrationOptions invalid = OptionsFor(board);
  invalid.min_views = 1;
  invalid.holdout_fraction = 0.9;
  e = ExpectError([&] { CalibrateStereo(few, invalid); });
  EXPECT_NE(e.message().find("min_views"), std::string::npos);
  EXPECT_NE(e.message().find("holdout_fraction"), std::string::npos);

  // A rendered board searched with the wrong size is nowhere found.
  const BoardImageRenderer renderer(truth.left, board);
  std::vector<cv::Mat> images;
  for (size_t i = 0; i < 4; ++i) images.push_back(renderer.Render(poses[i], i));
  MemoryFrameSource left("left", images), right("right", images);
  CalibrationCollectOptions collect;
  collect.frame_step = 1;
  BoardSpec wrong = board;
  wrong.columns = 10;
  const CalibrationViewSet none = CollectCalibrationViews(left, right, wrong, collect);
  e = ExpectError([&] { CalibrateStereo(none, OptionsFor(wrong)); });
  EXPECT_NE(e.message().find("10x6 chessboard board was not found"), std::string::npos);
}

TEST(StereoCalibrationTest, RefusesAnImageSequenceWhoseSizeChanges) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(testing::TempDir()) / "calibration_sizes";
  fs::remove_all(folder);
  fs::create_directories(folder);
  cv::imwrite((folder / "frame_0000.png").string(), cv::Mat(480, 640, CV_8U, cv::Scalar(100)));
  cv::imwrite((folder / "frame_0001.png").string(), cv::Mat(240, 320, CV_8U, cv::Scalar(100)));
  auto left = OpenImageSequence(folder.string());
  auto right = OpenImageSequence(folder.string());
  CalibrationCollectOptions collect;
  collect.frame_step = 1;
  const Error e =
      ExpectError([&] { CollectCalibrationViews(*left, *right, TestBoard(), collect); });
  EXPECT_EQ(e.code(), ErrorCode::kValidation);
  EXPECT_NE(std::string(e.what()).find("frame_0001.png"), std::string::npos) << e.what();
}

TEST(StereoCalibrationTest, AutomaticStepLooksAtAboutSixtyFramesOfTheRange) {
  std::vector<cv::Mat> frames(300, cv::Mat(48, 64, CV_8U, cv::Scalar(0)));
  MemoryFrameSource left("left", frames), right("right", frames);
  CalibrationCollectOptions collect;  // frame_step 0: automatic
  collect.first_frame = 10;
  collect.last_frame = 249;  // 240 frames: every 4th
  const CalibrationViewSet set = CollectCalibrationViews(left, right, TestBoard(), collect);
  ASSERT_EQ(set.views.size(), 60u);
  EXPECT_EQ(set.views[1].frame, 14);
  collect.frame_step = -1;
  EXPECT_NE(ExpectError([&] { CollectCalibrationViews(left, right, TestBoard(), collect); })
                .message()
                .find("frame_step"),
            std::string::npos);
}

TEST(StereoCalibrationTest, StopsWhenAsked) {
  const StereoRig truth = MakeTestRig();
  const BoardSpec board = TestBoard();
  const CalibrationViewSet set =
      CornerViews(truth, board, RandomBoardPoses(truth, board, 8, 30, 6), 0.1, 3);
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(CalibrateStereo(set, OptionsFor(board), {}, stop).status, RunStatus::kCancelled);
  std::vector<cv::Mat> frames(20, cv::Mat(48, 64, CV_8U, cv::Scalar(0)));
  MemoryFrameSource left("left", frames), right("right", frames);
  RunStatus status = RunStatus::kSuccess;
  const CalibrationViewSet partial =
      CollectCalibrationViews(left, right, board, {}, {}, stop, &status);
  EXPECT_EQ(status, RunStatus::kCancelled);
  EXPECT_TRUE(partial.views.empty());
}

TEST(ScaleCheckTest, MeasuresAKnownLength) {
  const StereoRig rig = MakeTestRig();
  std::vector<ScaleObservation> observations;
  Random random(3);
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d a(random.Uniform(-0.2, 0.2), random.Uniform(-0.1, 0.1), 1.5);
    const Eigen::Vector3d b = a + Eigen::Vector3d(0.3, 0.4, 0.0);  // 0.5 m away
    observations.push_back(
        {rig.left.Project(a), rig.right.Project(a), rig.left.Project(b), rig.right.Project(b)});
  }
  ScaleReport report = CheckScale(rig, observations, 0.5);
  EXPECT_EQ(report.observations, 10);
  EXPECT_NEAR(report.mean_length, 0.5, 1e-6);
  EXPECT_LT(std::abs(report.mean_error_percent), 1e-3);
  // A rig 2 % too large measures 2 % too long.
  StereoRig scaled = rig;
  scaled.left.t *= 1.02;  // every camera centre scaled about the origin: the world scales
  scaled.right.t *= 1.02;
  scaled.UpdateFundamental();
  report = CheckScale(scaled, observations, 0.5);
  EXPECT_NEAR(report.mean_error_percent, 2.0, 0.05);
  EXPECT_NE(report.ToText("m").find("error 2.0"), std::string::npos) << report.ToText("m");

  EXPECT_EQ(ExpectError([&] { CheckScale(rig, {}, 0.5); }).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(ExpectError([&] { CheckScale(rig, observations, 0); }).code(),
            ErrorCode::kInvalidArgument);
  StereoRig weak = rig;
  weak.weak = true;
  EXPECT_NE(ExpectError([&] { CheckScale(weak, observations, 0.5); }).message().find("metric"),
            std::string::npos);
}

}  // namespace
}  // namespace swarmtrack
