// Speed and accuracy of the paper's baselines (RT, TR, TRS) on the protocol
// scenario (v = 0.02, theta = 0.7, 100 frames), and of the evaluation itself.
// Arguments: N, seed. The counters CT, CP, PR, MOTA and IDF1 are the
// evaluation of that run (kappa 0.015), so one run gives both figures.
#include <benchmark/benchmark.h>

#include "core/evaluation/evaluation.h"
#include "core/reconstruction/baselines.h"
#include "core/simulation/simulator.h"

namespace swarmtrack {
namespace {

constexpr int kFrames = 100;

SimulationResult ProtocolScenario(int objects, int64_t seed) {
  SimulationOptions options;
  options.num_objects = objects;
  options.speed = 0.02;
  options.smoothness = 0.7;
  options.frames = kFrames;
  options.seed = seed;
  return Simulate(options);
}

template <typename Reconstruct>
void RunBaseline(benchmark::State& state, Reconstruct reconstruct) {
  const SimulationResult scenario =
      ProtocolScenario(static_cast<int>(state.range(0)), state.range(1));
  TrackSet tracks;
  for (auto _ : state) tracks = reconstruct(scenario);
  const EvaluationResult r = Evaluate(scenario.truth, tracks, EvaluationOptions());
  state.counters["CT"] = r.ct;
  state.counters["CP"] = r.cp;
  state.counters["PR"] = r.pr;
  state.counters["MOTA"] = r.mota;
  state.counters["IDF1"] = r.idf1;
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kFrames),
                         benchmark::Counter::kIsRate);
}

void BM_Rt(benchmark::State& state) {
  RunBaseline(state, [](const SimulationResult& s) {
    return ReconstructRt(s.left, s.right, s.rig, RtOptions());
  });
}

void BM_Tr(benchmark::State& state) {
  RunBaseline(state, [](const SimulationResult& s) {
    return ReconstructTr(s.left, s.right, s.rig, TrOptions());
  });
}

void BM_Trs(benchmark::State& state) {
  RunBaseline(state, [](const SimulationResult& s) {
    return ReconstructTrs(s.left, s.right, s.rig, TrsOptions());
  });
}

void ProtocolArguments(benchmark::internal::Benchmark* b) {
  for (int objects : {20, 50, 100, 150}) {
    for (int seed : {1, 2, 3}) b->Args({objects, seed});
  }
}

BENCHMARK(BM_Rt)->Apply(ProtocolArguments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Tr)->Apply(ProtocolArguments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Trs)->Apply(ProtocolArguments)->Unit(benchmark::kMillisecond);

// Scoring the ground truth against itself: the cost of Evaluate alone.
void BM_Evaluate(benchmark::State& state) {
  const SimulationResult scenario = ProtocolScenario(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(Evaluate(scenario.truth, scenario.truth, EvaluationOptions()));
  }
}
BENCHMARK(BM_Evaluate)->Arg(150)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
