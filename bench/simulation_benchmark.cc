// Speed of the swarm simulator: scenario generation, one rendered image, and
// the whole --render folder (100 frames x 2 cameras, PNG encoding included).
#include "core/geometry/stereo_rig.h"
#include "core/simulation/renderer.h"
#include "core/simulation/simulation_folder.h"
#include "core/simulation/simulator.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace swarmtrack {
namespace {

SimulationOptions ProtocolOptions(int objects, int frames) {
  SimulationOptions options;
  options.num_objects = objects;
  options.speed = 0.02;
  options.smoothness = 0.7;
  options.frames = frames;
  options.seed = 1;
  return options;
}

void BM_Simulate(benchmark::State& state) {
  const SimulationOptions options = ProtocolOptions(static_cast<int>(state.range(0)), 100);
  for (auto _ : state) benchmark::DoNotOptimize(Simulate(options));
  state.SetItemsProcessed(state.iterations() * 100);  // frames
}
BENCHMARK(BM_Simulate)->Arg(150)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_RenderFrame(benchmark::State& state) {
  const SimulationOptions options = ProtocolOptions(150, 1);
  const SimulationResult result = Simulate(options);
  for (auto _ : state) {
    benchmark::DoNotOptimize(RenderSimulationFrame(result, options, 0, View::kLeft));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

void BM_WriteRenderedFolder(benchmark::State& state) {
  SimulationOptions options = ProtocolOptions(150, 100);
  options.render = true;
  const SimulationResult result = Simulate(options);
  const std::string dir =
      (std::filesystem::temp_directory_path() / "swarmtrack_simulation_benchmark").string();
  for (auto _ : state) WriteSimulationFolder(dir, result, options);
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * 200);  // images
}
BENCHMARK(BM_WriteRenderedFolder)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
