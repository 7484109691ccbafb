#include "core/pipeline/reconstruction_run.h"

#include "core/base/error.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <sstream>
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
  std::vector<std::string> problems;
  switch (method) {
    case ReconstructionMethod::kJoint:
      problems = joint.Validate();
      break;
    case ReconstructionMethod::kRt:
      problems = rt.Validate();
      break;
    case ReconstructionMethod::kTr:
      problems = tr.Validate();
      break;
    case ReconstructionMethod::kTrs:
      problems = trs.Validate();
      break;
  }
  for (const std::string& problem : checks.Validate()) problems.push_back(problem);
  return problems;
}

std::vector<std::string> ValidateReconstructionRun(const ReconstructionRunOptions& options,
                                                   const StereoRig& rig) {
  std::vector<std::string> problems = options.Validate();
  for (const std::string& problem : ValidateRigForRun(options, rig)) problems.push_back(problem);
  return problems;
}

std::vector<std::string> ValidateRigForRun(const ReconstructionRunOptions& options,
                                           const StereoRig& rig) {
  std::vector<std::string> problems;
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

namespace {

int64_t FrameCount(const DetectionSequence& left, const DetectionSequence& right) {
  return static_cast<int64_t>(std::max(left.frames.size(), right.frames.size()));
}

// A baseline on the whole recording. Throws Error(kCancelled) when stopped.
TrackSet RunBaseline(const StereoRig& rig, const DetectionSequence& left,
                     const DetectionSequence& right, const ReconstructionRunOptions& options,
                     const StopToken& stop) {
  switch (options.method) {
    case ReconstructionMethod::kRt:
      return ReconstructRt(left, right, rig, options.rt, stop);
    case ReconstructionMethod::kTr:
      return ReconstructTr(left, right, rig, options.tr, stop);
    case ReconstructionMethod::kTrs:
      return ReconstructTrs(left, right, rig, options.trs, stop);
    case ReconstructionMethod::kJoint:
      break;
  }
  throw Error(ErrorCode::kInternal, "RunBaseline called for the joint method");
}

// Runs a baseline, reporting its start and end; returns kCancelled when stopped.
RunStatus RunBaselineReporting(const StereoRig& rig, const DetectionSequence& left,
                               const DetectionSequence& right,
                               const ReconstructionRunOptions& options, TrackSet* tracks,
                               const ProgressCallback& progress, const StopToken& stop) {
  const int64_t frames = FrameCount(left, right);
  if (progress) {
    progress({"reconstruct", 0, frames,
              std::string("method ") + ReconstructionMethodName(options.method)});
  }
  try {
    *tracks = RunBaseline(rig, left, right, options, stop);
  } catch (const Error& error) {
    if (error.code() == ErrorCode::kCancelled) return RunStatus::kCancelled;
    throw;
  }
  if (progress) {
    progress({"reconstruct", frames, frames, std::to_string(tracks->size()) + " tracks"});
  }
  return RunStatus::kSuccess;
}

// The joint method over `source`, its tracks to `sink`.
RunStatus RunJoint(const StereoRig& rig, StereoDetectionSource* source,
                   const ReconstructionOptions& options, const TrackCallback& sink,
                   ReconstructionStats* stats, const ProgressCallback& progress,
                   const StopToken& stop) {
  const int64_t frames = std::max<int64_t>(0, source->FrameCount());
  ReconstructionController controller(rig, options, source);
  controller.SetStopToken(stop);
  controller.SetTrackCallback(sink);
  if (progress) {
    // Before the read-ahead and the reverse start, which take a while: the
    // status must not go on showing the end of the previous stage.
    progress({"reconstruct", 0, frames, "starting"});
    controller.SetProgressCallback([&](const ReconstructionProgress& step) {
      progress({"reconstruct", step.frame, frames,
                std::to_string(step.live_configurations) + " configurations, " +
                    std::to_string(step.tracks) + " tracks finished"});
    });
  }
  const RunStatus status = controller.Run();
  if (stats) *stats = controller.stats();
  if (status == RunStatus::kFailed) {
    throw Error(controller.error_code(), controller.error_message());
  }
  return status;
}

void ThrowIfInvalid(const ReconstructionRunOptions& options, const StereoRig& rig) {
  const std::vector<std::string> problems = ValidateReconstructionRun(options, rig);
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
}

}  // namespace

RunStatus ReconstructDetections(const StereoRig& rig, const DetectionSequence& left,
                                const DetectionSequence& right,
                                const ReconstructionRunOptions& options, TrackSet* tracks,
                                const ProgressCallback& progress, const StopToken& stop) {
  ThrowIfInvalid(options, rig);
  if (options.method != ReconstructionMethod::kJoint) {
    return RunBaselineReporting(rig, left, right, options, tracks, progress, stop);
  }
  DetectionSequenceSource source(left, right);
  TrackSet result;
  const RunStatus status = RunJoint(
      rig, &source, options.joint, [&result](Track&& track) { result.Add(std::move(track)); },
      nullptr, progress, stop);
  if (status == RunStatus::kSuccess) *tracks = std::move(result);
  return status;
}

RunStatus ReconstructStream(const StereoRig& rig, StereoDetectionSource* source,
                            const ReconstructionRunOptions& options, const TrackCallback& sink,
                            ReconstructionStats* stats, const ProgressCallback& progress,
                            const StopToken& stop) {
  ThrowIfInvalid(options, rig);
  if (options.method == ReconstructionMethod::kJoint) {
    return RunJoint(rig, source, options.joint, sink, stats, progress, stop);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  DetectionSequence left, right;
  StereoFrame frame;
  int64_t blobs = 0;
  while (source->Next(&frame)) {
    if (stop.StopRequested()) return RunStatus::kCancelled;
    blobs += static_cast<int64_t>(frame.left.size() + frame.right.size());
    left.frames.push_back(std::move(frame.left));
    right.frames.push_back(std::move(frame.right));
    frame = StereoFrame();
  }
  TrackSet tracks;
  const RunStatus status =
      RunBaselineReporting(rig, left, right, options, &tracks, progress, stop);
  if (status != RunStatus::kSuccess) return status;
  if (stats) {
    *stats = ReconstructionStats();
    stats->frames = FrameCount(left, right);
    stats->blobs = blobs;
    stats->tracks = static_cast<int64_t>(tracks.size());
    stats->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  }
  for (const Track& track : tracks.tracks()) sink(Track(track));
  return RunStatus::kSuccess;
}

std::string FormatReconstructionStats(const ReconstructionStats& stats, double peak_memory_mib) {
  const double frames = std::max<int64_t>(1, stats.frames);
  const double pairings_per_blob =
      2.0 * static_cast<double>(stats.pairings) / std::max<double>(1.0, stats.blobs);
  std::ostringstream out;
  out << "frames " << stats.frames << "\n"
      << "seconds " << stats.seconds << "\n"
      << "frames_per_second " << stats.frames / std::max(1e-9, stats.seconds) << "\n"
      << "cpu_seconds " << stats.cpu_seconds << "\n"
      << "frames_per_cpu_second " << stats.frames / std::max(1e-9, stats.cpu_seconds) << "\n"
      << "ms_per_frame " << 1000.0 * stats.seconds / frames << "\n"
      << "max_ms_per_frame " << 1000.0 * stats.max_frame_seconds << "\n"
      << "pairings_per_frame " << stats.pairings / frames << "\n"
      << "pairings_per_blob " << pairings_per_blob << "\n"
      << "slots " << stats.num_slots << "\n"
      << "kinetic_threshold " << stats.kinetic_threshold << "\n"
      << "peak_live_nodes " << stats.peak_live_nodes << "\n"
      << "forced_commits " << stats.forced_commits << "\n"
      << "peak_open_track_points " << stats.peak_open_points << "\n"
      << "refine_moves " << stats.refine_moves << "\n"
      << "bridges " << stats.bridges << "\n"
      << "interpolated_points " << stats.interpolated_points << "\n"
      << "peak_memory_mib " << peak_memory_mib << "\n";
  return out.str();
}

}  // namespace swarmtrack
