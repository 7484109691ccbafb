// Reconstruction quality and speed on the paper protocol (docs/benchmarks.md,
// "Reconstruction"). Each case simulates a scenario (not timed), reconstructs
// it once per iteration and reports CT, CP, PR, frames/s and peak nodes.
//
// Options can be overridden for tuning without rebuilding:
//   SWARMTRACK_RECON_OPTIONS="Kt=20,L=10,rk=1.2,eta=1.5,depth=3,hold=8,gap=2,bgate=1"
//   bench_reconstruction
#include "core/evaluation/evaluation.h"
#include "core/reconstruction/reconstruction_controller.h"
#include "core/simulation/simulator.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

namespace swarmtrack {
namespace {

ReconstructionOptions BenchmarkOptions() {
  ReconstructionOptions options;
  const char* text = std::getenv("SWARMTRACK_RECON_OPTIONS");
  if (text == nullptr) return options;
  std::map<std::string, double*> doubles = {{"eps_e", &options.epipolar_threshold_px},
                                            {"eps_k", &options.kinetic_threshold},
                                            {"rk", &options.kinetic_threshold_ratio},
                                            {"eta", &options.switch_penalty_ratio},
                                            {"alpha", &options.epipolar_weight},
                                            {"beta1", &options.missing_match_weight},
                                            {"beta2", &options.duplicate_match_weight},
                                            {"gamma", &options.kinetic_weight},
                                            {"phi_c", &options.match_normalizer},
                                            {"price", &options.sharing_price},
                                            {"bgate", &options.bridge_gate_ratio},
                                            {"merged_margin", &options.merged_epipolar_margin_px}};
  std::map<std::string, int*> ints = {{"K", &options.num_assignments},
                                      {"Kp", &options.num_recompositions},
                                      {"Kt", &options.num_configurations},
                                      {"K0", &options.num_initial_assignments},
                                      {"L", &options.commit_delay},
                                      {"threads", &options.num_threads},
                                      {"N", &options.num_slots},
                                      {"rounds", &options.pricing_rounds},
                                      {"depth", &options.refine_depth},
                                      {"hold", &options.refine_hold},
                                      {"gap", &options.bridge_max_gap},
                                      {"bmin", &options.bridge_min_length},
                                      {"rev", &options.reverse_start_frames}};
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (doubles.count(key)) *doubles[key] = std::stod(value);
    if (ints.count(key)) *ints[key] = std::stoi(value);
    if (key == "kinetic") options.kinetic_model = ParseKineticModel(value).value();
    if (key == "smooth") options.smooth_positions = value != "0";
    if (key == "sharing") options.blob_sharing = ParseBlobSharing(value).value();
  }
  return options;
}

// Protocol scenario: N objects, v = 0.02, theta = 0.7.
void BM_ReconstructProtocol(benchmark::State& state) {
  SimulationOptions simulation;
  simulation.num_objects = static_cast<int>(state.range(0));
  simulation.frames = static_cast<int>(state.range(1));
  simulation.seed = state.range(2);
  simulation.speed = 0.02;
  simulation.smoothness = 0.7;
  const SimulationResult sim = Simulate(simulation);
  const ReconstructionOptions options = BenchmarkOptions();
  EvaluationResult evaluation;
  ReconstructionStats stats;
  for (auto _ : state) {
    DetectionSequenceSource source(sim.left, sim.right);
    ReconstructionController controller(sim.rig, options, &source);
    if (controller.Run() != RunStatus::kSuccess) {
      state.SkipWithError(controller.error_message().c_str());
      return;
    }
    stats = controller.stats();
    state.PauseTiming();
    evaluation = Evaluate(sim.truth, controller.tracks(), EvaluationOptions());
    state.ResumeTiming();
  }
  state.counters["CT"] = evaluation.ct;
  state.counters["CP"] = evaluation.cp;
  state.counters["PR"] = evaluation.pr;
  state.counters["MOTA"] = evaluation.mota;
  state.counters["IDF1"] = evaluation.idf1;
  state.counters["IDSW"] = static_cast<double>(evaluation.id_switches);
  state.counters["refine_moves"] = static_cast<double>(stats.refine_moves);
  state.counters["bridges"] = static_cast<double>(stats.bridges);
  state.counters["fps_wall"] = stats.frames / stats.seconds;
  // The machine is shared: CPU time is the fair single-core figure.
  state.counters["fps_cpu"] = stats.frames / stats.cpu_seconds;
  state.counters["eps_k"] = stats.kinetic_threshold;
  state.counters["pairings_per_frame"] = static_cast<double>(stats.pairings) / stats.frames;
  state.counters["peak_nodes"] = static_cast<double>(stats.peak_live_nodes);
  state.counters["forced"] = static_cast<double>(stats.forced_commits);
}

BENCHMARK(BM_ReconstructProtocol)
    ->ArgNames({"N", "frames", "seed"})
    ->ArgsProduct({{150}, {100}, {1, 2, 3}})
    ->ArgsProduct({{30}, {60}, {1, 2, 3, 7}})
    ->Args({50, 100, 1})
    ->Args({300, 100, 1})
    ->Args({500, 50, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
