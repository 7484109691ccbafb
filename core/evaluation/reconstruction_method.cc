#include "core/evaluation/reconstruction_method.h"

#include "core/io/error.h"
#include "core/reconstruction/reconstruction_controller.h"
#include "core/reconstruction/stereo_detection_source.h"

#include <algorithm>
#include <utility>

namespace swarmtrack {

const char* ReconstructionMethodName(ReconstructionMethod method) {
  switch (method) {
    case ReconstructionMethod::kJoint:
      return "joint";
    case ReconstructionMethod::kRt:
      return "rt";
    case ReconstructionMethod::kTr:
      return "tr";
    case ReconstructionMethod::kTrs:
      return "trs";
  }
  return "?";
}

std::optional<ReconstructionMethod> ParseReconstructionMethod(const std::string& name) {
  for (ReconstructionMethod method : {ReconstructionMethod::kJoint, ReconstructionMethod::kRt,
                                      ReconstructionMethod::kTr, ReconstructionMethod::kTrs}) {
    if (name == ReconstructionMethodName(method)) return method;
  }
  return std::nullopt;
}

std::vector<std::string> ReconstructionRunOptions::Validate() const {
  switch (method) {
    case ReconstructionMethod::kJoint:
      return joint.Validate();
    case ReconstructionMethod::kRt:
      return rt.Validate();
    case ReconstructionMethod::kTr:
      return tr.Validate();
    case ReconstructionMethod::kTrs:
      return trs.Validate();
  }
  return {};
}

std::vector<std::string> ValidateReconstructionRun(const ReconstructionRunOptions& options,
                                                   const StereoRig& rig) {
  std::vector<std::string> problems = options.Validate();
  if (rig.HasMetric()) return problems;
  if (options.method != ReconstructionMethod::kJoint) {
    problems.push_back(std::string("the ") + ReconstructionMethodName(options.method) +
                       " method triangulates, so it needs a metric calibration; this one "
                       "holds only F (weak calibration)");
  } else if (IsMetricModel(options.joint.kinetic_model)) {
    problems.push_back(std::string("the kinetic model ") +
                       KineticModelName(options.joint.kinetic_model) +
                       " works in 3D, but the calibration holds only F (weak calibration): "
                       "choose imnn or imsm");
  }
  return problems;
}

RunStatus ReconstructDetections(const StereoRig& rig, const DetectionSequence& left,
                                const DetectionSequence& right,
                                const ReconstructionRunOptions& options, TrackSet* tracks,
                                const ProgressCallback& progress, const StopToken& stop) {
  const std::vector<std::string> problems = ValidateReconstructionRun(options, rig);
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  const int64_t frames = static_cast<int64_t>(std::max(left.frames.size(), right.frames.size()));
  const auto report = [&](int64_t done, const std::string& message) {
    if (progress) progress({"reconstruct", done, frames, message});
  };
  if (options.method != ReconstructionMethod::kJoint) {
    report(0, std::string("method ") + ReconstructionMethodName(options.method));
    TrackSet result;
    try {
      switch (options.method) {
        case ReconstructionMethod::kRt:
          result = ReconstructRt(left, right, rig, options.rt, stop);
          break;
        case ReconstructionMethod::kTr:
          result = ReconstructTr(left, right, rig, options.tr, stop);
          break;
        default:
          result = ReconstructTrs(left, right, rig, options.trs, stop);
          break;
      }
    } catch (const Error& error) {
      if (error.code() == ErrorCode::kCancelled) return RunStatus::kCancelled;
      throw;
    }
    report(frames, std::to_string(result.size()) + " tracks");
    *tracks = std::move(result);
    return RunStatus::kSuccess;
  }
  DetectionSequenceSource source(left, right);
  ReconstructionController controller(rig, options.joint, &source);
  controller.SetStopToken(stop);
  controller.SetProgressCallback([&](const ReconstructionProgress& step) {
    report(step.frame, std::to_string(step.live_configurations) + " configurations, " +
                           std::to_string(step.tracks) + " tracks finished");
  });
  const RunStatus status = controller.Run();
  if (status == RunStatus::kFailed) {
    throw Error(controller.error_code(), controller.error_message());
  }
  if (status == RunStatus::kSuccess) *tracks = controller.TakeTracks();
  return status;
}

}  // namespace swarmtrack
