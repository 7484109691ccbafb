#pragma once

#include "core/base/progress.h"
#include "core/calibration/board.h"
#include "core/geometry/stereo_rig.h"

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

class FrameSource;

// One synchronized frame pair, with the board points each camera saw.
struct CalibrationView {
  int frame = 0;                                  // synchronized frame index
  std::optional<std::vector<cv::Point2f>> left;   // board points, when the whole board was found
  std::optional<std::vector<cv::Point2f>> right;  // same for the right camera
  bool included = true;                           // the user's choice (the wizard's check box)
};

struct CalibrationViewSet {
  cv::Size left_size, right_size;  // image sizes in pixels
  std::vector<CalibrationView> views;
};

// Frames looked at when the frame step is automatic: enough for a good fit, and quick.
constexpr int kAutomaticViewCount = 60;

struct CalibrationCollectOptions {
  int frame_step = 0;   // look at every k-th frame; 0 = about kAutomaticViewCount frames
  int first_frame = 0;  // first synchronized frame looked at
  int last_frame = -1;  // last one, inclusive; -1 = the end of the shorter source
  BoardDetectionOptions detection;  // corner finding and refinement

  std::vector<std::string> Validate() const;
};

// Finds the board in every frame_step-th frame of both sources (frames of
// image sequences in parallel). Throws Error for unreadable frames or image
// sizes that change within a camera. `status` (optional) tells whether the
// stop token ended the scan early; the views found until then are returned.
CalibrationViewSet CollectCalibrationViews(FrameSource& left, FrameSource& right,
                                           const BoardSpec& board,
                                           const CalibrationCollectOptions& options,
                                           const ProgressCallback& progress = {},
                                           const StopToken& stop = {}, RunStatus* status = nullptr);

enum class WorldFrame {
  kLeftCamera,  // the left camera's frame: x right, y down, z along its optical axis
  kBoardPose,   // the board in one chosen view
};

struct StereoCalibrationOptions {
  BoardSpec board;                // the target that was filmed
  int min_views = 5;              // fewer usable views per camera or pair is an error
  double outlier_factor = 3;      // a view whose RMS exceeds this times the median is dropped
  double outlier_floor_px = 0.3;  // ... unless its RMS is below this (all views are good)
  int max_rejection_rounds = 3;   // recalibrations after dropping outliers
  double holdout_fraction = 0.2;  // share of stereo views kept out for the epipolar check
  bool fix_k3 = true;             // k3 is rarely identifiable from a flat board
  bool zero_tangential = false;   // assume p1 = p2 = 0
  WorldFrame world_frame = WorldFrame::kLeftCamera;  // where the rig's origin is
  int world_view = -1;         // view index for kBoardPose; -1 = the first stereo view used
  bool board_as_floor = true;  // kBoardPose: z points up out of the board, toward the cameras

  std::vector<std::string> Validate() const;
};

// Why a view took no part in the final calibration (kUsed when it did).
enum class ViewUse {
  kUsed,
  kHeldOut,         // kept for the epipolar check
  kExcludedByUser,  // unchecked in the wizard
  kBoardNotFound,   // not found in one or both cameras
  kLeftOutlier,     // error far above the median in the left calibration
  kRightOutlier,    // same, right camera
  kStereoOutlier,   // same, stereo calibration
};
const char* ViewUseName(ViewUse use);

struct ViewReport {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int view = 0;   // index in CalibrationViewSet::views
  int frame = 0;  // synchronized frame
  ViewUse use = ViewUse::kUsed;
  // RMS reprojection errors in pixels; NaN where the view was not part of that step.
  double left_rms = kNaN, right_rms = kNaN, stereo_rms = kNaN;
};

struct CalibrationReport {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int views_total = 0;
  int views_left_found = 0, views_right_found = 0, views_both_found = 0;
  int views_left_used = 0, views_right_used = 0, views_stereo_used = 0, views_held_out = 0;
  double left_rms = kNaN, right_rms = kNaN, stereo_rms = kNaN;  // pixels, the final fits
  std::vector<ViewReport> views;
  // Symmetric epipolar distance (pixels) of the held-out views' corner pairs.
  int holdout_pairs = 0;
  double holdout_epipolar_mean = kNaN, holdout_epipolar_median = kNaN, holdout_epipolar_max = kNaN;
  // Board lengths (outer corner to outer corner) triangulated from the held-out
  // views against their true length: the mean and the largest error in percent.
  double holdout_scale_error_mean_percent = kNaN, holdout_scale_error_max_percent = kNaN;
  std::vector<std::string> warnings;

  std::string ToText() const;  // the table `swarmtrack calibrate` prints
  nlohmann::json ToJson() const;
};

struct StereoCalibrationResult {
  RunStatus status = RunStatus::kFailed;
  StereoRig rig;  // valid when status is kSuccess
  CalibrationReport report;
};

// Intrinsics per camera, then the stereo pose with fixed intrinsics, each
// with outlier rejection; reports the errors and the held-out checks. Throws
// Error(kValidation) when the board is nowhere found, when too few views
// remain, or when the fit fails; returns kCancelled when stopped.
StereoCalibrationResult CalibrateStereo(const CalibrationViewSet& views,
                                        const StereoCalibrationOptions& options,
                                        const ProgressCallback& progress = {},
                                        const StopToken& stop = {});

// Scale check: pairs of stereo observations of two points a known distance
// apart (two clicked points, or a wand's two ends in many frames).
struct ScaleObservation {
  Eigen::Vector2d left_a, right_a;  // point A, distorted pixels
  Eigen::Vector2d left_b, right_b;  // point B
};

struct ScaleReport {
  int observations = 0;
  double known_length = 0;
  double mean_length = 0, std_length = 0;  // triangulated A-B distances
  double mean_error_percent = 0;           // (mean - known) / known * 100
  double max_abs_error_percent = 0;        // worst single observation
  std::string ToText(const std::string& units) const;
};

// Throws Error(kInvalidArgument) for a weak rig, no observations or a
// non-positive length, and Error(kValidation) when a point triangulates behind a camera.
ScaleReport CheckScale(const StereoRig& rig, const std::vector<ScaleObservation>& observations,
                       double known_length);

}  // namespace swarmtrack
