#include "core/reconstruction/reconstruction_controller.h"

#include "core/evaluation/evaluation.h"
#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

TrackSet Reconstruct(const SimulationResult& sim, const ReconstructionOptions& options,
                     const StereoRig& rig) {
  DetectionSequenceSource source(sim.left, sim.right);
  ReconstructionController controller(rig, options, &source);
  EXPECT_EQ(controller.Run(), RunStatus::kSuccess) << controller.error_message();
  return controller.TakeTracks();
}

TEST(ReconstructionControllerTest, ThirtyObjectsPaperProtocol) {
  SimulationOptions sim_options;
  sim_options.num_objects = 30;
  sim_options.speed = 0.02;
  sim_options.smoothness = 0.7;
  sim_options.frames = 60;
  sim_options.seed = 7;
  const SimulationResult sim = Simulate(sim_options);
  ReconstructionOptions options;
  const TrackSet tracks = Reconstruct(sim, options, sim.rig);
  const EvaluationResult result = Evaluate(sim.truth, tracks, EvaluationOptions());
  std::cout << FormatEvaluationSummary(result) << "\n";
  EXPECT_GE(result.ct, 0.95);
  EXPECT_GE(result.pr, 0.95);
}

}  // namespace
}  // namespace swarmtrack
