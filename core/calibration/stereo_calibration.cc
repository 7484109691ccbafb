#include "core/calibration/stereo_calibration.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/geometry/epipolar.h"
#include "core/geometry/triangulation.h"
#include "core/io/video_source.h"

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>

namespace swarmtrack {

std::vector<std::string> CalibrationCollectOptions::Validate() const {
  std::vector<std::string> problems = detection.Validate();
  if (frame_step < 0) problems.push_back("frame_step must be 0 (automatic) or at least 1");
  if (first_frame < 0) problems.push_back("first_frame must not be negative");
  if (last_frame != -1 && last_frame < first_frame) {
    problems.push_back("last_frame must be -1 (the end) or not before first_frame");
  }
  return problems;
}

namespace {

void ThrowIfInvalid(const std::vector<std::string>& problems, const std::string& what) {
  if (problems.empty()) return;
  std::string text = "invalid " + what + ": ";
  for (size_t i = 0; i < problems.size(); ++i) text += (i ? "; " : "") + problems[i];
  throw Error(ErrorCode::kInvalidArgument, text);
}

void Report(const ProgressCallback& progress, const std::string& stage, int64_t done, int64_t total,
            const std::string& message = {}) {
  if (progress) progress(Progress{stage, done, total, message});
}

}  // namespace

CalibrationViewSet CollectCalibrationViews(FrameSource& left, FrameSource& right,
                                           const BoardSpec& board,
                                           const CalibrationCollectOptions& options,
                                           const ProgressCallback& progress, const StopToken& stop,
                                           RunStatus* status) {
  ThrowIfInvalid(board.Validate(), "board");
  ThrowIfInvalid(options.Validate(), "calibration frame options");
  const int frame_count = std::min(left.FrameCount(), right.FrameCount());
  const int last =
      options.last_frame < 0 ? frame_count - 1 : std::min(options.last_frame, frame_count - 1);
  if (options.first_frame > last) {
    throw Error(ErrorCode::kInvalidArgument,
                "first_frame " + std::to_string(options.first_frame) + " is past the last frame " +
                    std::to_string(frame_count - 1) + " of the shorter source");
  }
  std::vector<int> frames;
  const int step = options.frame_step > 0
                       ? options.frame_step
                       : std::max(1, (last - options.first_frame + 1) / kAutomaticViewCount);
  for (int frame = options.first_frame; frame <= last; frame += step) {
    frames.push_back(frame);
  }

  CalibrationViewSet result;
  result.left_size = left.FrameSize();
  result.right_size = right.FrameSize();
  if (status) *status = RunStatus::kSuccess;
  // Chunks keep memory small and let the stop token and progress act often;
  // decoding stays serial because video decoders are not thread-safe.
  constexpr int kChunk = 8;
  for (size_t begin = 0; begin < frames.size(); begin += kChunk) {
    if (stop.StopRequested()) {
      if (status) *status = RunStatus::kCancelled;
      return result;
    }
    const size_t end = std::min(frames.size(), begin + kChunk);
    std::vector<cv::Mat> images;
    for (size_t i = begin; i < end; ++i) {
      images.push_back(left.Frame(frames[i]));
      images.push_back(right.Frame(frames[i]));
    }
    std::vector<std::optional<std::vector<cv::Point2f>>> found(images.size());
    tbb::parallel_for(size_t{0}, images.size(), [&](size_t i) {
      found[i] = DetectBoard(images[i], board, options.detection);
    });
    for (size_t i = begin; i < end; ++i) {
      CalibrationView view;
      view.frame = frames[i];
      view.left = std::move(found[2 * (i - begin)]);
      view.right = std::move(found[2 * (i - begin) + 1]);
      result.views.push_back(std::move(view));
    }
    Report(progress, "find board", static_cast<int64_t>(end), static_cast<int64_t>(frames.size()));
  }
  return result;
}

std::vector<std::string> StereoCalibrationOptions::Validate() const {
  std::vector<std::string> problems = board.Validate();
  if (min_views < 3) problems.push_back("min_views must be at least 3");
  if (!(outlier_factor > 1)) problems.push_back("outlier_factor must be greater than 1");
  if (!(outlier_floor_px >= 0)) problems.push_back("outlier_floor_px must not be negative");
  if (max_rejection_rounds < 0) problems.push_back("max_rejection_rounds must not be negative");
  if (!(holdout_fraction >= 0 && holdout_fraction <= 0.5)) {
    problems.push_back("holdout_fraction must be between 0 and 0.5");
  }
  if (world_view < -1)
    problems.push_back("world_view must be -1 (first used view) or a view index");
  return problems;
}

const char* ViewUseName(ViewUse use) {
  switch (use) {
    case ViewUse::kUsed:
      return "used";
    case ViewUse::kHeldOut:
      return "held out";
    case ViewUse::kExcludedByUser:
      return "excluded";
    case ViewUse::kBoardNotFound:
      return "board not found";
    case ViewUse::kLeftOutlier:
      return "left outlier";
    case ViewUse::kRightOutlier:
      return "right outlier";
    case ViewUse::kStereoOutlier:
      return "stereo outlier";
  }
  return "used";
}

namespace {

using PointList = std::vector<cv::Point2f>;

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  double median = values[middle];
  if (values.size() % 2 == 0) {
    median = (median + *std::max_element(values.begin(), values.begin() + middle)) / 2;
  }
  return median;
}

double ViewRms(const std::vector<cv::Point3f>& object, const PointList& image, const cv::Mat& K,
               const cv::Mat& D, const cv::Mat& rvec, const cv::Mat& tvec) {
  PointList projected;
  cv::projectPoints(object, rvec, tvec, K, D, projected);
  double sum = 0;
  for (size_t i = 0; i < image.size(); ++i) {
    const cv::Point2f d = projected[i] - image[i];
    sum += d.x * d.x + d.y * d.y;
  }
  return std::sqrt(sum / image.size());
}

struct MonoFit {
  cv::Mat K, D;
  double rms = 0;
  std::vector<double> view_rms;  // per fitted view, in the order given
};

MonoFit FitCamera(const std::string& camera, const std::vector<cv::Point3f>& object,
                  const std::vector<PointList>& images, cv::Size size, int flags) {
  MonoFit fit;
  std::vector<std::vector<cv::Point3f>> objects(images.size(), object);
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    fit.rms = cv::calibrateCamera(
        objects, images, size, fit.K, fit.D, rvecs, tvecs, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::kValidation,
                "the " + camera + " camera's calibration failed (" + e.err +
                    "); the board views may all be nearly parallel: film the board tilted "
                    "in several directions");
  }
  if (!std::isfinite(fit.rms) || !cv::checkRange(fit.K) || !cv::checkRange(fit.D)) {
    throw Error(ErrorCode::kValidation, "the " + camera + " camera's calibration did not converge");
  }
  for (size_t i = 0; i < images.size(); ++i) {
    fit.view_rms.push_back(ViewRms(object, images[i], fit.K, fit.D, rvecs[i], tvecs[i]));
  }
  return fit;
}

std::string Plural(int count, const std::string& word) {
  return std::to_string(count) + " " + word + (count == 1 ? "" : "s");
}

// Views (indices into the set) whose error is far above the median: those
// the next round drops. Keeps at least `min_views`.
std::vector<size_t> Outliers(const std::vector<double>& errors,
                             const StereoCalibrationOptions& options) {
  const double threshold =
      std::max(options.outlier_factor * Median(errors), options.outlier_floor_px);
  std::vector<size_t> outliers;
  for (size_t i = 0; i < errors.size(); ++i) {
    if (errors[i] > threshold) outliers.push_back(i);
  }
  if (errors.size() - outliers.size() < static_cast<size_t>(options.min_views)) return {};
  return outliers;
}

template <typename T>
void EraseIndices(std::vector<T>* values, const std::vector<size_t>& sorted_indices) {
  for (auto it = sorted_indices.rbegin(); it != sorted_indices.rend(); ++it) {
    values->erase(values->begin() + static_cast<std::ptrdiff_t>(*it));
  }
}

// Fits one camera on the given views, dropping outliers round by round;
// marks the dropped views and stores each used view's RMS.
MonoFit CalibrateOneCamera(int camera_index, const CalibrationViewSet& set, std::vector<int> views,
                           const StereoCalibrationOptions& options, CalibrationReport* report) {
  const std::string camera = camera_index == 0 ? "left" : "right";
  const std::vector<cv::Point3f> object = options.board.ObjectPoints();
  const cv::Size size = camera_index == 0 ? set.left_size : set.right_size;
  int flags = 0;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  if (options.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  auto points_of = [&](int view) -> const PointList& {
    return camera_index == 0 ? *set.views[view].left : *set.views[view].right;
  };
  for (int round = 0;; ++round) {
    if (views.size() < static_cast<size_t>(options.min_views)) {
      throw Error(ErrorCode::kValidation,
                  "only " + Plural(static_cast<int>(views.size()), "view") + " of the " + camera +
                      " camera show the whole board; at least " +
                      std::to_string(options.min_views) +
                      " are needed: film the board in more positions, or use a smaller frame step");
    }
    std::vector<PointList> images;
    for (int view : views) images.push_back(points_of(view));
    MonoFit fit = FitCamera(camera, object, images, size, flags);
    const std::vector<size_t> outliers = round < options.max_rejection_rounds
                                             ? Outliers(fit.view_rms, options)
                                             : std::vector<size_t>{};
    if (outliers.empty()) {
      for (size_t i = 0; i < views.size(); ++i) {
        ViewReport& view = report->views[views[i]];
        (camera_index == 0 ? view.left_rms : view.right_rms) = fit.view_rms[i];
      }
      (camera_index == 0 ? report->left_rms : report->right_rms) = fit.rms;
      (camera_index == 0 ? report->views_left_used : report->views_right_used) =
          static_cast<int>(views.size());
      return fit;
    }
    for (size_t i : outliers) {
      ViewReport& view = report->views[views[i]];
      view.use = camera_index == 0 ? ViewUse::kLeftOutlier : ViewUse::kRightOutlier;
      (camera_index == 0 ? view.left_rms : view.right_rms) = fit.view_rms[i];
    }
    EraseIndices(&views, outliers);
  }
}

Camera MakeCamera(const std::string& name, cv::Size size, const cv::Mat& K, const cv::Mat& D) {
  Camera camera;
  camera.name = name;
  camera.width = size.width;
  camera.height = size.height;
  cv::cv2eigen(K, camera.K);
  cv::Mat d = D.reshape(1, 1);
  for (int i = 0; i < 5; ++i) camera.dist[i] = i < d.cols ? d.at<double>(0, i) : 0.0;
  return camera;
}

// The right camera's point order agrees with the left's: for boards that look
// the same turned by 180 degrees, OpenCV may report them in reverse order.
PointList AlignToLeft(const PointList& left, PointList right) {
  const cv::Point2f left_axis = left.back() - left.front();
  const cv::Point2f right_axis = right.back() - right.front();
  if (left_axis.dot(right_axis) < 0) std::reverse(right.begin(), right.end());
  return right;
}

void FillHoldoutChecks(const StereoRig& rig, const CalibrationViewSet& set,
                       const std::vector<int>& held_out, const BoardSpec& board,
                       CalibrationReport* report) {
  std::vector<double> distances;
  std::vector<double> scale_errors;
  const std::vector<cv::Point3f> object = board.ObjectPoints();
  const int n = board.PointCount();
  const std::vector<int> outer = {0, board.columns - 1, n - board.columns, n - 1};
  for (int view : held_out) {
    const PointList& left = *set.views[view].left;
    const PointList right = AlignToLeft(left, *set.views[view].right);
    for (int i = 0; i < n; ++i) {
      distances.push_back(PairingCost(rig, Eigen::Vector2d(left[i].x, left[i].y),
                                      Eigen::Vector2d(right[i].x, right[i].y)));
    }
    std::vector<Eigen::Vector3d> corners;
    for (int i : outer) {
      corners.push_back(Triangulate(rig, Eigen::Vector2d(left[i].x, left[i].y),
                                    Eigen::Vector2d(right[i].x, right[i].y))
                            .point);
    }
    for (size_t a = 0; a < outer.size(); ++a) {
      for (size_t b = a + 1; b < outer.size(); ++b) {
        const double truth = cv::norm(object[outer[a]] - object[outer[b]]);
        const double measured = (corners[a] - corners[b]).norm();
        if (std::isfinite(measured)) {
          scale_errors.push_back(std::abs(measured - truth) / truth * 100.0);
        }
      }
    }
  }
  report->holdout_pairs = static_cast<int>(distances.size());
  if (!distances.empty()) {
    report->holdout_epipolar_mean =
        std::accumulate(distances.begin(), distances.end(), 0.0) / distances.size();
    report->holdout_epipolar_median = Median(distances);
    report->holdout_epipolar_max = *std::max_element(distances.begin(), distances.end());
  }
  if (!scale_errors.empty()) {
    report->holdout_scale_error_mean_percent =
        std::accumulate(scale_errors.begin(), scale_errors.end(), 0.0) / scale_errors.size();
    report->holdout_scale_error_max_percent =
        *std::max_element(scale_errors.begin(), scale_errors.end());
  }
}

// Moves the rig's origin onto the board of `view`: the left camera's pose
// from PnP, then both cameras expressed relative to it.
void PlaceWorldOnBoard(const CalibrationViewSet& set, int view,
                       const StereoCalibrationOptions& options, StereoRig* rig) {
  cv::Mat K, D, rvec, tvec;
  cv::eigen2cv(rig->left.K, K);
  cv::eigen2cv(Eigen::Matrix<double, 1, 5>(rig->left.dist.transpose()), D);
  if (!cv::solvePnP(options.board.ObjectPoints(), *set.views[view].left, K, D, rvec, tvec)) {
    throw Error(ErrorCode::kValidation,
                "the board pose of view " + std::to_string(view) + " could not be found");
  }
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d left_from_board;
  Eigen::Vector3d left_t;
  cv::cv2eigen(rotation, left_from_board);
  cv::cv2eigen(tvec, left_t);
  // Board axes: x along rows, y down the columns, z into the board. As a
  // floor, z must point up out of it toward the cameras: flip y and z.
  Eigen::Matrix3d board_from_world = Eigen::Matrix3d::Identity();
  if (options.board_as_floor) board_from_world.diagonal() << 1, -1, -1;
  const Eigen::Matrix3d right_from_left = rig->RelativeRotation();
  const Eigen::Vector3d right_t_rel = rig->RelativeTranslation();
  rig->left.R = left_from_board * board_from_world;
  rig->left.t = left_t;
  rig->right.R = right_from_left * rig->left.R;
  rig->right.t = right_from_left * left_t + right_t_rel;
  rig->UpdateFundamental();
}

}  // namespace

StereoCalibrationResult CalibrateStereo(const CalibrationViewSet& set,
                                        const StereoCalibrationOptions& options,
                                        const ProgressCallback& progress, const StopToken& stop) {
  ThrowIfInvalid(options.Validate(), "calibration options");
  const BoardSpec& board = options.board;
  StereoCalibrationResult result;
  CalibrationReport& report = result.report;
  report.views_total = static_cast<int>(set.views.size());
  if (set.left_size.area() <= 0 || set.right_size.area() <= 0) {
    throw Error(ErrorCode::kInvalidArgument, "the image sizes of both cameras must be known");
  }

  std::vector<int> left_views, right_views;
  for (size_t i = 0; i < set.views.size(); ++i) {
    const CalibrationView& view = set.views[i];
    for (const auto* points : {&view.left, &view.right}) {
      if (*points && static_cast<int>((*points)->size()) != board.PointCount()) {
        throw Error(ErrorCode::kInvalidArgument,
                    "view " + std::to_string(i) + " has " + std::to_string((*points)->size()) +
                        " board points, but a " + std::to_string(board.columns) + "x" +
                        std::to_string(board.rows) + " board has " +
                        std::to_string(board.PointCount()));
      }
    }
    ViewReport row;
    row.view = static_cast<int>(i);
    row.frame = view.frame;
    report.views_left_found += view.left.has_value();
    report.views_right_found += view.right.has_value();
    report.views_both_found += view.left && view.right;
    if (!view.left || !view.right) row.use = ViewUse::kBoardNotFound;
    if (!view.included) row.use = ViewUse::kExcludedByUser;
    report.views.push_back(row);
    if (!view.included) continue;
    if (view.left) left_views.push_back(static_cast<int>(i));
    if (view.right) right_views.push_back(static_cast<int>(i));
  }
  const std::string board_name = std::to_string(board.columns) + "x" + std::to_string(board.rows) +
                                 " " + BoardPatternName(board.pattern);
  for (int camera = 0; camera < 2; ++camera) {
    if ((camera == 0 ? report.views_left_found : report.views_right_found) == 0) {
      throw Error(ErrorCode::kValidation,
                  "the " + board_name + " board was not found in any of the " +
                      Plural(report.views_total, "view") + " of the " +
                      (camera == 0 ? "left" : "right") +
                      " camera; check the board size (it counts inner corners: a board of "
                      "10 x 7 squares is 9x6) and that the whole board is in view");
    }
  }

  const int steps = 4;
  Report(progress, "calibrate", 0, steps, "left camera");
  const MonoFit left = CalibrateOneCamera(0, set, left_views, options, &report);
  if (stop.StopRequested()) {
    result.status = RunStatus::kCancelled;
    return result;
  }
  Report(progress, "calibrate", 1, steps, "right camera");
  const MonoFit right = CalibrateOneCamera(1, set, right_views, options, &report);
  if (stop.StopRequested()) {
    result.status = RunStatus::kCancelled;
    return result;
  }
  Report(progress, "calibrate", 2, steps, "stereo");

  std::vector<int> stereo_views;
  for (size_t i = 0; i < set.views.size(); ++i) {
    if (report.views[i].use == ViewUse::kUsed) stereo_views.push_back(static_cast<int>(i));
  }
  std::vector<int> held_out;
  const int needed = options.min_views;
  if (options.holdout_fraction > 0 && static_cast<int>(stereo_views.size()) >= needed + 2) {
    const int every = std::max(2, static_cast<int>(std::lround(1.0 / options.holdout_fraction)));
    std::vector<int> training;
    for (size_t i = 0; i < stereo_views.size(); ++i) {
      const bool hold = static_cast<int>(i % every) == every - 1 &&
                        static_cast<int>(stereo_views.size() - held_out.size()) > needed;
      (hold ? held_out : training).push_back(stereo_views[i]);
    }
    stereo_views = training;
  } else {
    report.warnings.push_back(
        "too few stereo views to keep some out: the epipolar and scale "
        "checks on held-out views are missing");
  }
  for (int view : held_out) report.views[view].use = ViewUse::kHeldOut;
  report.views_held_out = static_cast<int>(held_out.size());

  const std::vector<cv::Point3f> object = board.ObjectPoints();
  cv::Mat K1 = left.K.clone(), D1 = left.D.clone(), K2 = right.K.clone(), D2 = right.D.clone();
  cv::Mat R, T;
  int reversed = 0;
  for (int round = 0;; ++round) {
    if (stereo_views.size() < static_cast<size_t>(needed)) {
      throw Error(ErrorCode::kValidation,
                  "only " + Plural(static_cast<int>(stereo_views.size()), "view") +
                      " show the whole board in both cameras; at least " + std::to_string(needed) +
                      " are needed");
    }
    std::vector<std::vector<cv::Point3f>> objects(stereo_views.size(), object);
    std::vector<PointList> left_points, right_points;
    reversed = 0;
    for (int view : stereo_views) {
      left_points.push_back(*set.views[view].left);
      right_points.push_back(AlignToLeft(left_points.back(), *set.views[view].right));
      reversed += right_points.back() != *set.views[view].right;
    }
    cv::Mat E, F, per_view;
    double rms = 0;
    try {
      rms = cv::stereoCalibrate(
          objects, left_points, right_points, K1, D1, K2, D2, set.left_size, R, T, E, F, per_view,
          cv::CALIB_FIX_INTRINSIC,
          cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
    } catch (const cv::Exception& e) {
      throw Error(ErrorCode::kValidation, "the stereo calibration failed (" + e.err + ")");
    }
    if (!std::isfinite(rms) || !cv::checkRange(R) || !cv::checkRange(T)) {
      throw Error(ErrorCode::kValidation, "the stereo calibration did not converge");
    }
    std::vector<double> errors;
    for (int i = 0; i < per_view.rows; ++i) {
      const double a = per_view.at<double>(i, 0), b = per_view.at<double>(i, 1);
      errors.push_back(std::sqrt((a * a + b * b) / 2));
    }
    const std::vector<size_t> outliers =
        round < options.max_rejection_rounds ? Outliers(errors, options) : std::vector<size_t>{};
    if (outliers.empty()) {
      for (size_t i = 0; i < stereo_views.size(); ++i) {
        report.views[stereo_views[i]].stereo_rms = errors[i];
      }
      report.stereo_rms = rms;
      break;
    }
    for (size_t i : outliers) {
      report.views[stereo_views[i]].use = ViewUse::kStereoOutlier;
      report.views[stereo_views[i]].stereo_rms = errors[i];
    }
    EraseIndices(&stereo_views, outliers);
  }
  report.views_stereo_used = static_cast<int>(stereo_views.size());
  if (reversed > 0) {
    report.warnings.push_back(
        "the board looks the same turned by 180 degrees; the right camera's corner order was "
        "reversed in " +
        Plural(reversed, "view") + " to agree with the left");
  }

  StereoRig& rig = result.rig;
  rig.units = board.units;
  rig.left = MakeCamera("left", set.left_size, K1, D1);
  rig.right = MakeCamera("right", set.right_size, K2, D2);
  cv::cv2eigen(R, rig.right.R);
  cv::cv2eigen(T.reshape(1, 3), rig.right.t);
  rig.UpdateFundamental();
  FillHoldoutChecks(rig, set, held_out, board, &report);
  if (options.world_frame == WorldFrame::kBoardPose) {
    const int view = options.world_view >= 0 ? options.world_view : stereo_views.front();
    if (view >= static_cast<int>(set.views.size()) || !set.views[view].left) {
      throw Error(ErrorCode::kInvalidArgument,
                  "world_view " + std::to_string(view) +
                      " does not show the whole board in the left camera");
    }
    PlaceWorldOnBoard(set, view, options, &rig);
  }
  const std::vector<std::string> problems = ValidateRig(rig);
  if (!problems.empty()) {
    throw Error(ErrorCode::kValidation, "the calibrated rig is not valid: " + problems.front());
  }
  Report(progress, "calibrate", steps, steps, "done");
  result.status = RunStatus::kSuccess;
  return result;
}

namespace {

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

std::string CalibrationReport::ToText() const {
  std::ostringstream out;
  out << "views: " << views_total << " looked at; board found left " << views_left_found
      << ", right " << views_right_found << ", both " << views_both_found << "\n";
  out << "left camera:  RMS " << Fixed(left_rms, 3) << " px over " << views_left_used << " views\n";
  out << "right camera: RMS " << Fixed(right_rms, 3) << " px over " << views_right_used
      << " views\n";
  out << "stereo:       RMS " << Fixed(stereo_rms, 3) << " px over " << views_stereo_used
      << " views\n";
  if (holdout_pairs > 0) {
    out << "held out:     " << views_held_out << " views, " << holdout_pairs
        << " corner pairs: epipolar distance mean " << Fixed(holdout_epipolar_mean, 3)
        << " px, median " << Fixed(holdout_epipolar_median, 3) << " px, max "
        << Fixed(holdout_epipolar_max, 3) << " px\n";
    out << "              board length error mean " << Fixed(holdout_scale_error_mean_percent, 3)
        << " %, max " << Fixed(holdout_scale_error_max_percent, 3) << " %\n";
  }
  for (const std::string& warning : warnings) out << "warning: " << warning << "\n";
  out << "per view (RMS px):\n  view  frame  left    right   stereo  use\n";
  for (const ViewReport& view : views) {
    out << "  " << std::setw(4) << view.view << "  " << std::setw(5) << view.frame << "  "
        << std::setw(6) << Fixed(view.left_rms, 3) << "  " << std::setw(6)
        << Fixed(view.right_rms, 3) << "  " << std::setw(6) << Fixed(view.stereo_rms, 3) << "  "
        << ViewUseName(view.use) << "\n";
  }
  return out.str();
}

nlohmann::json CalibrationReport::ToJson() const {
  nlohmann::json json;
  json["views_total"] = views_total;
  json["views_found"] = {
      {"left", views_left_found}, {"right", views_right_found}, {"both", views_both_found}};
  json["views_used"] = {{"left", views_left_used},
                        {"right", views_right_used},
                        {"stereo", views_stereo_used},
                        {"held_out", views_held_out}};
  json["rms_px"] = {
      {"left", Number(left_rms)}, {"right", Number(right_rms)}, {"stereo", Number(stereo_rms)}};
  json["holdout"] = {{"corner_pairs", holdout_pairs},
                     {"epipolar_mean_px", Number(holdout_epipolar_mean)},
                     {"epipolar_median_px", Number(holdout_epipolar_median)},
                     {"epipolar_max_px", Number(holdout_epipolar_max)},
                     {"scale_error_mean_percent", Number(holdout_scale_error_mean_percent)},
                     {"scale_error_max_percent", Number(holdout_scale_error_max_percent)}};
  json["warnings"] = warnings;
  nlohmann::json rows = nlohmann::json::array();
  for (const ViewReport& view : views) {
    rows.push_back({{"view", view.view},
                    {"frame", view.frame},
                    {"use", ViewUseName(view.use)},
                    {"left_rms_px", Number(view.left_rms)},
                    {"right_rms_px", Number(view.right_rms)},
                    {"stereo_rms_px", Number(view.stereo_rms)}});
  }
  json["views"] = rows;
  return json;
}

ScaleReport CheckScale(const StereoRig& rig, const std::vector<ScaleObservation>& observations,
                       double known_length) {
  if (!rig.HasMetric()) {
    throw Error(ErrorCode::kInvalidArgument,
                "a scale check needs a metric calibration; this rig only has F");
  }
  if (observations.empty()) {
    throw Error(ErrorCode::kInvalidArgument, "a scale check needs at least one pair of points");
  }
  if (!(known_length > 0) || !std::isfinite(known_length)) {
    throw Error(ErrorCode::kInvalidArgument, "the known length must be positive");
  }
  ScaleReport report;
  report.observations = static_cast<int>(observations.size());
  report.known_length = known_length;
  std::vector<double> lengths;
  for (size_t i = 0; i < observations.size(); ++i) {
    const ScaleObservation& o = observations[i];
    const Triangulation a = Triangulate(rig, o.left_a, o.right_a);
    const Triangulation b = Triangulate(rig, o.left_b, o.right_b);
    if (!a.ok || !b.ok || a.behind_camera || b.behind_camera) {
      throw Error(ErrorCode::kValidation,
                  "observation " + std::to_string(i + 1) +
                      ": a point does not triangulate in front of both cameras; are the left "
                      "and right points the same physical point?");
    }
    lengths.push_back((a.point - b.point).norm());
  }
  report.mean_length = std::accumulate(lengths.begin(), lengths.end(), 0.0) / lengths.size();
  double squares = 0;
  for (double length : lengths) {
    squares += (length - report.mean_length) * (length - report.mean_length);
    report.max_abs_error_percent = std::max(report.max_abs_error_percent,
                                            std::abs(length - known_length) / known_length * 100);
  }
  report.std_length = lengths.size() > 1 ? std::sqrt(squares / (lengths.size() - 1)) : 0.0;
  report.mean_error_percent = (report.mean_length - known_length) / known_length * 100;
  return report;
}

std::string ScaleReport::ToText(const std::string& units) const {
  std::ostringstream out;
  out << "scale check: " << observations << (observations == 1 ? " observation" : " observations")
      << " of a known length " << known_length << " " << units << "\n";
  out << "  measured mean " << Fixed(mean_length, 6) << " " << units << " (std "
      << Fixed(std_length, 6) << "), error " << Fixed(mean_error_percent, 3) << " %, worst "
      << Fixed(max_abs_error_percent, 3) << " %\n";
  return out.str();
}

}  // namespace swarmtrack
