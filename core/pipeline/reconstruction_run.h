#pragma once

#include "core/base/progress.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/pipeline/run_checks.h"
#include "core/reconstruction/baselines.h"
#include "core/reconstruction/reconstruction_controller.h"
#include "core/reconstruction/reconstruction_options.h"
#include "core/reconstruction/stereo_detection_source.h"
#include "core/tracks/track_set.h"

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// The paper's joint method or one of the baselines it compares with. The
// command line, the GUI and the benchmark all reconstruct through
// ReconstructStream (or ReconstructDetections, its in-memory form): this is
// the one dispatch by method.
enum class ReconstructionMethod {
  kJoint,  // joint stereo matching and tracking (ReconstructionController)
  kRt,     // reconstruction, then tracking (ReconstructRt)
  kTr,     // tracking, then reconstruction (ReconstructTr)
  kTrs,    // tracking, reconstruction, stitching (ReconstructTrs)
};

// "joint", "rt", "tr", "trs".
const char* ReconstructionMethodName(ReconstructionMethod method);
std::optional<ReconstructionMethod> ParseReconstructionMethod(const std::string& name);

// Everything a reconstruction run needs besides its input.
struct ReconstructionRunOptions {
  // Which method reconstructs.
  ReconstructionMethod method = ReconstructionMethod::kJoint;
  // Options of the joint method (ignored by the baselines).
  ReconstructionOptions joint;
  // Options of the baselines (each used by its method only).
  RtOptions rt;
  TrOptions tr;
  TrsOptions trs;
  // Thresholds of the checks after the run (run_checks.h), for any method.
  RunCheckOptions checks;

  // Problems of the chosen method's options and of the checks; empty when valid.
  std::vector<std::string> Validate() const;
};

// Problems of running `options` on `rig`: the options' own problems, then
// those of ValidateRigForRun.
std::vector<std::string> ValidateReconstructionRun(const ReconstructionRunOptions& options,
                                                   const StereoRig& rig);
// The rig's part alone: a method or kinetic model that needs 3D on a weak
// (F only) rig.
std::vector<std::string> ValidateRigForRun(const ReconstructionRunOptions& options,
                                           const StereoRig& rig);

// Reconstructs two cameras' detections. Progress: stage "reconstruct", done
// = frames solved of total (the baselines report only start and end). The
// stop token is checked before every frame; a stopped run returns kCancelled
// and leaves *tracks as it was. Throws Error(kInvalidArgument) for what
// ValidateReconstructionRun finds, and the controller's error when it fails.
RunStatus ReconstructDetections(const StereoRig& rig, const DetectionSequence& left,
                                const DetectionSequence& right,
                                const ReconstructionRunOptions& options, TrackSet* tracks,
                                const ProgressCallback& progress = {},
                                const StopToken& stop = StopToken());

// Reconstructs the frames of `source` and hands every finished track to
// `sink`, ids increasing. The joint method streams: a track goes out as soon
// as it is final, so memory does not grow with the recording. The baselines
// solve the whole recording at once: they read every frame first and hand
// their tracks over at the end. Progress and stop as ReconstructDetections.
// *stats (optional) gets the controller's figures; for a baseline only
// frames, blobs, tracks and the times. Throws as ReconstructDetections; a
// stopped run returns kCancelled (the sink may have had some tracks).
RunStatus ReconstructStream(const StereoRig& rig, StereoDetectionSource* source,
                            const ReconstructionRunOptions& options, const TrackCallback& sink,
                            ReconstructionStats* stats = nullptr,
                            const ProgressCallback& progress = {},
                            const StopToken& stop = StopToken());

// The figures of a run as "key value" lines (frames, seconds, frames_per_second,
// ..., pairings_per_blob, slots, ..., interpolated_points, then
// peak_memory_mib), as `swarmtrack reconstruct --stats` prints them.
std::string FormatReconstructionStats(const ReconstructionStats& stats, double peak_memory_mib);

}  // namespace swarmtrack
