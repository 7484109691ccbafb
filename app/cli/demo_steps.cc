#include "app/cli/demo_steps.h"

#include "core/io/error.h"
#include "core/reconstruction/stereo_detection_source.h"
#include "core/reconstruction/reconstruction_controller.h"

#include <algorithm>
#include <iostream>
#include <unistd.h>

namespace swarmtrack::cli {

TrackSet ReconstructDemo(const StereoRig& rig, const DetectionSequence& left,
                         const DetectionSequence& right, double* frames_per_second) {
  DetectionSequenceSource source(left, right);
  ReconstructionController reconstruction(rig, ReconstructionOptions(), &source);
  const bool terminal = isatty(STDERR_FILENO);
  reconstruction.SetProgressCallback([terminal](const ReconstructionProgress& report) {
    if (terminal) std::cerr << "\rreconstruct " << report.frame << "/" << report.total << "   ";
  });
  const RunStatus status = reconstruction.Run();
  if (terminal) std::cerr << "\r" << std::string(40, ' ') << "\r" << std::flush;
  if (status == RunStatus::kFailed)
    throw Error(ErrorCode::kInternal, reconstruction.error_message());
  if (status == RunStatus::kCancelled) throw Error(ErrorCode::kCancelled, "reconstruction stopped");
  const ReconstructionStats& stats = reconstruction.stats();
  *frames_per_second = stats.frames / std::max(stats.seconds, 1e-9);
  return reconstruction.TakeTracks();
}

}  // namespace swarmtrack::cli
