#pragma once

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/detection/blob_detector.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// What the controller learned about one camera.
struct CameraDetectionSummary {
  cv::Mat background;                 // median background, the source's size and depth
  double noise_sigma = 0;             // robust noise estimate, grey levels
  double threshold = 0;               // threshold used, grey levels
  std::string threshold_explanation;  // how the threshold was chosen, in words
  double brightness_change = 0;       // largest relative level change of the sampled frames
  double typical_area = 0;            // area the merged test compared against, pixels
  int64_t detection_count = 0;
  int64_t merged_count = 0;
};

// Turns one or two cameras' frames into detections: background, noise and
// threshold per camera, then all frames of the range through a TBB pipeline
// (videos read serially in order, image sequences decoded in parallel,
// parallel detection, in-order collection), so the output does not depend on
// the thread count. Progress is reported from one
// thread at a time: stage "background" per sampled frame, then "detect" per
// frame (pair). The stop token is checked before every frame is read.
// A frame that cannot be read fails the run, or with BadFramePolicy::kSkip
// is listed in skipped_frames() and has no detections.
class DetectionController {
 public:
  explicit DetectionController(DetectionOptions options);

  void SetProgressCallback(ProgressCallback callback) { progress_ = std::move(callback); }
  void SetStopToken(StopToken stop) { stop_ = std::move(stop); }

  // Detects in both cameras; detections() holds {left, right}.
  RunStatus Run(StereoSource& source);
  // Detects in one camera; detections() holds one sequence.
  RunStatus Run(FrameSource& source);

  RunStatus status() const { return status_; }
  // The error that made Run() fail (invalid options, unreadable frame, ...).
  const std::optional<Error>& error() const { return error_; }
  // One sequence per camera. frames.size() is last frame + 1; frames before
  // the first frame of the range are empty. Partial after a cancel.
  const std::vector<DetectionSequence>& detections() const { return detections_; }
  const std::vector<CameraDetectionSummary>& summaries() const { return summaries_; }
  // Frames of the range left out under BadFramePolicy::kSkip, in frame
  // order; each has no detections in its camera.
  const std::vector<SkippedFrame>& skipped_frames() const { return skipped_; }
  // Frames (pairs) detected, including those finished after a stop request.
  int frames_done() const { return frames_done_; }

 private:
  RunStatus RunCameras(const std::vector<FrameSource*>& sources, int frame_count);
  // Background, noise and threshold of one camera; false when stopped.
  // Camera `camera` of `cameras`: its background progress is part of one stage.
  bool PrepareCamera(FrameSource& source, CameraDetectionSummary* summary, int camera, int cameras);

  DetectionOptions options_;
  ProgressCallback progress_;
  StopToken stop_;
  RunStatus status_ = RunStatus::kSuccess;
  std::optional<Error> error_;
  std::vector<DetectionSequence> detections_;
  std::vector<CameraDetectionSummary> summaries_;
  std::vector<SkippedFrame> skipped_;
  int frames_done_ = 0;
};

}  // namespace swarmtrack
