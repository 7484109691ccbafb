// Per-call cost of the geometry that runs for every candidate pairing.
#include "core/geometry/epipolar.h"
#include "core/geometry/protocol_rig.h"
#include "core/geometry/triangulation.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace swarmtrack {
namespace {

StereoRig DistortedRig() {
  StereoRig rig = MakeProtocolRig();
  rig.left.dist << -0.35, 0.12, 0.0015, -0.001, -0.02;
  rig.right.dist << 0.22, -0.05, -0.0007, 0.0012, 0.01;
  rig.UpdateFundamental();
  return rig;
}

struct Pairs {
  std::vector<Eigen::Vector2d> left, right;
};

Pairs NoisyPairs(const StereoRig& rig, int count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  Pairs pairs;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d world(unit(rng), unit(rng), unit(rng));
    pairs.left.push_back(rig.left.Project(world) + Eigen::Vector2d(noise(rng), noise(rng)));
    pairs.right.push_back(rig.right.Project(world) + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  return pairs;
}

void BM_Triangulate(benchmark::State& state) {
  const StereoRig rig = state.range(0) ? DistortedRig() : MakeProtocolRig();
  const Pairs pairs = NoisyPairs(rig, 1024);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Triangulate(rig, pairs.left[i & 1023], pairs.right[i & 1023]));
    ++i;
  }
  state.SetLabel(state.range(0) ? "distorted" : "no distortion");
}
BENCHMARK(BM_Triangulate)->Arg(0)->Arg(1);

void BM_PairingCostIdeal(benchmark::State& state) {
  const StereoRig rig = MakeProtocolRig();
  const Pairs pairs = NoisyPairs(rig, 1024);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(PairingCostIdeal(rig.F, pairs.left[i & 1023], pairs.right[i & 1023]));
    ++i;
  }
}
BENCHMARK(BM_PairingCostIdeal);

void BM_UndistortPixel(benchmark::State& state) {
  const StereoRig rig = DistortedRig();
  const Pairs pairs = NoisyPairs(rig, 1024);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rig.left.UndistortPixel(pairs.left[i & 1023]));
    ++i;
  }
}
BENCHMARK(BM_UndistortPixel);

void BM_EpipolarCurve(benchmark::State& state) {
  const StereoRig rig = DistortedRig();
  const Pairs pairs = NoisyPairs(rig, 64);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(EpipolarCurve(rig, View::kLeft, pairs.left[i & 63]));
    ++i;
  }
}
BENCHMARK(BM_EpipolarCurve);

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
