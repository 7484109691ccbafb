#pragma once

#include "core/evaluation/baselines.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/io/progress.h"
#include "core/reconstruction/reconstruction_options.h"
#include "core/tracks/track_set.h"

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// The paper's joint method or one of the baselines it compares with. The
// command line and the GUI both reconstruct through ReconstructDetections.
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

  // Problems of the chosen method's options; empty when valid.
  std::vector<std::string> Validate() const;
};

// Problems of running `options` on `rig`: the options' own problems, and a
// method or kinetic model that needs 3D on a weak (F only) rig.
std::vector<std::string> ValidateReconstructionRun(const ReconstructionRunOptions& options,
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

}  // namespace swarmtrack
