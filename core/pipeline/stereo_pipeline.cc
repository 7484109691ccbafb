#include "core/pipeline/stereo_pipeline.h"

#include "core/base/error.h"

#include <utility>

namespace swarmtrack {

std::vector<std::string> PipelineRequest::Validate() const {
  std::vector<std::string> problems;
  if (!detect && !reconstruct) problems.push_back("the run neither detects nor reconstructs");
  if (detect) {
    for (const std::string& problem : detection.Validate()) problems.push_back(problem);
  }
  if (reconstruct) {
    for (const std::string& problem : reconstruction.Validate()) problems.push_back(problem);
    for (const std::string& problem : range.Validate()) problems.push_back(problem);
  }
  if (!reconstruct) {
    for (const std::string& problem : reconstruction.checks.Validate()) problems.push_back(problem);
  }
  return problems;
}

RunStatus DetectStereo(StereoSource& images, const DetectionOptions& options,
                       PipelineResult* result, const ProgressCallback& progress,
                       const StopToken& stop) {
  DetectionController controller(options);
  controller.SetProgressCallback(progress);
  controller.SetStopToken(stop);
  const RunStatus status = controller.Run(images);
  if (status == RunStatus::kFailed) throw *controller.error();
  if (status != RunStatus::kSuccess) return status;
  result->left = controller.detections()[0];
  result->right = controller.detections()[1];
  result->skipped = controller.skipped_frames();
  result->detected = true;
  return status;
}

CheckedReconstruction ReconstructAndCheck(const StereoRig& rig, StereoDetectionSource* source,
                                          const ReconstructionRunOptions& options,
                                          const TrackCallback& sink,
                                          const ProgressCallback& progress, const StopToken& stop) {
  RunChecker checker(&rig, options.joint.epipolar_threshold_px, options.checks,
                     source->FrameCount());
  CheckedDetectionSource checked(source, &checker);
  CheckedReconstruction run;
  run.status = ReconstructStream(
      rig, &checked, options,
      [&checker, &sink](Track&& track) {
        checker.AddTrack(track);
        sink(std::move(track));
      },
      &run.stats, progress, stop);
  if (run.status == RunStatus::kSuccess) run.warnings = checker.ReconstructionWarnings();
  return run;
}

RunStatus RunPipeline(const PipelineRequest& request, const PipelineInput& input,
                      PipelineResult* result, const ProgressCallback& progress,
                      const StopToken& stop) {
  std::vector<std::string> problems = request.Validate();
  if (request.detect && !input.images) {
    problems.push_back("detection needs the left and right images");
  }
  if (!request.detect && (!input.left || !input.right)) {
    problems.push_back("the run needs detections or images to detect in");
  }
  if (request.reconstruct) {
    // The options' own problems are request.Validate()'s; here only the rig's.
    if (!input.rig) {
      problems.push_back("reconstruction needs a calibration");
    } else {
      for (const std::string& problem : ValidateRigForRun(request.reconstruction, *input.rig)) {
        problems.push_back(problem);
      }
    }
  }
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());

  *result = PipelineResult();
  if (request.detect) {
    const RunStatus status = DetectStereo(*input.images, request.detection, result, progress, stop);
    if (status != RunStatus::kSuccess) return status;
  }
  const DetectionSequence& left = request.detect ? result->left : *input.left;
  const DetectionSequence& right = request.detect ? result->right : *input.right;
  if (!request.reconstruct) {
    result->warnings = CheckDetections(left, right, nullptr, 0.0, request.reconstruction.checks);
    return RunStatus::kSuccess;
  }
  const TrackSet none;
  const TrackSet& tracks = input.tracks ? *input.tracks : none;
  const RangeRerunInput range = PrepareRangeRerun(tracks, left, right, request.range);
  TrackSet reconstructed;
  const RunStatus status = ReconstructDetections(*input.rig, range.left, range.right,
                                                 request.reconstruction, &reconstructed,
                                                 progress, stop);
  if (status != RunStatus::kSuccess) return status;
  result->tracks = MergeRangeRerun(tracks, range, reconstructed);
  result->excluded_detections = range.excluded_left + range.excluded_right;
  result->reconstructed = true;
  result->warnings =
      CheckReconstruction(left, right, result->tracks, *input.rig,
                          request.reconstruction.joint.epipolar_threshold_px,
                          request.reconstruction.checks);
  return RunStatus::kSuccess;
}

}  // namespace swarmtrack
