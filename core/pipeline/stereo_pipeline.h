#pragma once

#include "core/base/progress.h"
#include "core/detection/detection_controller.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/pipeline/run_checks.h"
#include "core/tracks/range_rerun.h"
#include "core/tracks/track_set.h"

#include <string>
#include <vector>

namespace swarmtrack {

// One run of the pipeline as the GUI's Detect and Reconstruct actions start
// it: detection in both cameras' images (optional), then a reconstruction
// of a frame range (optional) that keeps verified tracks (range_rerun.h),
// then the checks for signs that the run went wrong (run_checks.h).
struct PipelineRequest {
  bool detect = false;  // detect in the images first (needs images)
  DetectionOptions detection;
  bool reconstruct = false;  // reconstruct (needs a rig)
  ReconstructionRunOptions reconstruction;
  RangeRerunOptions range;  // the whole recording by default
  // (The thresholds of the checks are reconstruction.checks, for either step.)

  // Problems of the steps asked for; empty when valid.
  std::vector<std::string> Validate() const;
};

// What the run produced.
struct PipelineResult {
  bool detected = false;
  DetectionSequence left, right;      // the detections, when detected
  std::vector<SkippedFrame> skipped;  // unreadable frames (BadFramePolicy::kSkip)
  bool reconstructed = false;
  TrackSet tracks;                  // all tracks after the run, when reconstructed
  int64_t excluded_detections = 0;  // left out because verified tracks use them
  std::vector<RunWarning> warnings;
};

// The inputs of a run. The detections and tracks are the current ones (used
// when the run does not detect, and kept outside the range).
struct PipelineInput {
  const StereoRig* rig = nullptr;  // needed to reconstruct
  StereoSource* images = nullptr;  // needed to detect
  const DetectionSequence* left = nullptr;
  const DetectionSequence* right = nullptr;
  const TrackSet* tracks = nullptr;
};

// Detects blobs in both cameras. Progress: the detector's stages
// ("background", "detect"). Returns kCancelled when stopped; throws the
// detector's Error when it fails.
RunStatus DetectStereo(StereoSource& images, const DetectionOptions& options,
                       PipelineResult* result, const ProgressCallback& progress = {},
                       const StopToken& stop = StopToken());

// What ReconstructAndCheck reports.
struct CheckedReconstruction {
  RunStatus status = RunStatus::kSuccess;
  ReconstructionStats stats;         // the run's figures, as ReconstructStream gives them
  std::vector<RunWarning> warnings;  // RunChecker::ReconstructionWarnings, after a successful run
};

// ReconstructStream with the checks, as `swarmtrack reconstruct` runs it:
// every frame of `source` and every track pass through a RunChecker (gate
// options.joint.epipolar_threshold_px, thresholds options.checks) on their
// way, the tracks then to `sink`, so memory does not grow with the
// recording. Progress, stop and errors as ReconstructStream.
CheckedReconstruction ReconstructAndCheck(const StereoRig& rig, StereoDetectionSource* source,
                                          const ReconstructionRunOptions& options,
                                          const TrackCallback& sink,
                                          const ProgressCallback& progress = {},
                                          const StopToken& stop = StopToken());

// Runs the request. Throws Error(kInvalidArgument) for an invalid request or
// missing input, and the steps' errors; *result is complete only on kSuccess.
RunStatus RunPipeline(const PipelineRequest& request, const PipelineInput& input,
                      PipelineResult* result, const ProgressCallback& progress = {},
                      const StopToken& stop = StopToken());

}  // namespace swarmtrack
