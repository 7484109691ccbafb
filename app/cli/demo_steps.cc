#include "app/cli/demo_steps.h"

#include "core/base/error.h"
#include "core/pipeline/reconstruction_run.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <unistd.h>

namespace swarmtrack::cli {

TrackSet ReconstructDemo(const StereoRig& rig, const DetectionSequence& left,
                         const DetectionSequence& right, double* frames_per_second) {
  const bool terminal = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  TrackSet tracks;
  // The same call as the GUI's Reconstruct with default options.
  const RunStatus status =
      ReconstructDetections(rig, left, right, ReconstructionRunOptions(), &tracks,
                            [terminal](const Progress& report) {
                              if (terminal) {
                                std::cerr << "\rreconstruct " << report.done << "/"
                                          << report.total << "   ";
                              }
                            });
  if (terminal) std::cerr << "\r" << std::string(40, ' ') << "\r" << std::flush;
  if (status == RunStatus::kCancelled) throw Error(ErrorCode::kCancelled, "reconstruction stopped");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const size_t frames = std::max(left.frames.size(), right.frames.size());
  *frames_per_second = static_cast<double>(frames) / std::max(seconds, 1e-9);
  return tracks;
}

}  // namespace swarmtrack::cli
