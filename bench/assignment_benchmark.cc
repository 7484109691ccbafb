// K-best assignment speed (core/assignment). Figures and commands are in
// docs/benchmarks.md, section "K-best assignment".
#include "core/assignment/assignment_problem.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace swarmtrack {
namespace {

// 200 rows x 200 columns, each row gated to 8 random columns, every row may miss.
AssignmentProblem SparseProblem(int rows, int cols, int per_row, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  AssignmentProblem p(rows, cols);
  std::vector<int> all(cols);
  std::iota(all.begin(), all.end(), 0);
  for (int r = 0; r < rows; ++r) {
    std::shuffle(all.begin(), all.end(), rng);
    for (int i = 0; i < per_row; ++i) p.AddCandidate(r, all[i], unit(rng));
    p.SetMissCost(r, 0.8);
  }
  p.Finalize();
  return p;
}

// A full n x n cost matrix, no miss options.
AssignmentProblem DenseProblem(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  AssignmentProblem p(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) p.AddCandidate(r, c, unit(rng));
  }
  p.Finalize();
  return p;
}

// Rows and columns fall into clusters of 1 to 8 (as gating leaves them);
// within a cluster a row sees each column with probability 0.8. Every row may
// miss. Returns the number of clusters through *clusters.
AssignmentProblem ClusteredProblem(int n, uint32_t seed, int* clusters) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> size_dist(1, 8);
  AssignmentProblem p(n, n);
  *clusters = 0;
  for (int start = 0; start < n;) {
    const int size = std::min(size_dist(rng), n - start);
    for (int r = start; r < start + size; ++r) {
      for (int c = start; c < start + size; ++c) {
        if (unit(rng) < 0.8) p.AddCandidate(r, c, unit(rng));
      }
      p.SetMissCost(r, 0.7);
    }
    start += size;
    ++*clusters;
  }
  p.Finalize();
  return p;
}

void BM_SolveSparse200(benchmark::State& state) {
  const AssignmentProblem p = SparseProblem(200, 200, 8, 1);
  AssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Solve(p));
}
BENCHMARK(BM_SolveSparse200)->Unit(benchmark::kMillisecond);

void BM_SolveDense100(benchmark::State& state) {
  const AssignmentProblem p = DenseProblem(100, 2);
  AssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Solve(p));
}
BENCHMARK(BM_SolveDense100)->Unit(benchmark::kMillisecond);

// K = 100 on a dense 100 x 100; the argument selects the variant, each adding
// one speed-up to the previous: 0 from scratch, 1 inheritance, 2 bounded
// queue with early stop, 3 slack order.
void BM_RankDense100K100(benchmark::State& state) {
  const AssignmentProblem p = DenseProblem(100, 2);
  const int variant = static_cast<int>(state.range(0));
  RankOptions options;
  options.use_components = false;
  options.inherit_duals = variant >= 1;
  options.bounded_queue = variant >= 2;
  options.slack_order = variant >= 3;
  AssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Rank(p, 100, options));
  static const char* const kNames[] = {"from_scratch", "inheritance", "+bounded_queue",
                                       "+slack_order"};
  state.SetLabel(kNames[variant]);
}
BENCHMARK(BM_RankDense100K100)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// K = 100 on 200 x 200 split into about 45 components of up to 8 rows:
// argument 0 ranks the whole problem, 1 ranks components and merges.
void BM_RankClustered200K100(benchmark::State& state) {
  int clusters = 0;
  const AssignmentProblem p = ClusteredProblem(200, 3, &clusters);
  RankOptions options;
  options.use_components = state.range(0) == 1;
  AssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Rank(p, 100, options));
  state.counters["clusters"] = clusters;
  state.SetLabel(options.use_components ? "components" : "whole_problem");
}
BENCHMARK(BM_RankClustered200K100)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

// The reconstruction's per-configuration call: 150 objects in clusters, K = 6;
// argument 0 ranks the whole problem, 1 ranks components.
void BM_RankClustered150K6(benchmark::State& state) {
  int clusters = 0;
  const AssignmentProblem p = ClusteredProblem(150, 4, &clusters);
  RankOptions options;
  options.use_components = state.range(0) == 1;
  AssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Rank(p, 6, options));
  state.counters["clusters"] = clusters;
  state.SetLabel(options.use_components ? "components" : "whole_problem");
}
BENCHMARK(BM_RankClustered150K6)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

// A beam: 50 configurations (150 x 150 clustered problems, priors spread over
// 0..2), the joint K = 6 best. Argument 0 ranks each configuration's K best
// and keeps the K smallest totals; 1 uses RankHypotheses.
void BM_RankHypotheses50x150K6(benchmark::State& state) {
  std::vector<AssignmentProblem> problems;
  std::vector<const AssignmentProblem*> pointers;
  std::vector<double> priors;
  int clusters = 0;
  for (int h = 0; h < 50; ++h) {
    problems.push_back(ClusteredProblem(150, 100 + h, &clusters));
    priors.push_back(2.0 * h / 50.0);
  }
  for (const AssignmentProblem& p : problems) pointers.push_back(&p);
  AssignmentSolver solver;
  const bool joint = state.range(0) == 1;
  for (auto _ : state) {
    if (joint) {
      benchmark::DoNotOptimize(solver.RankHypotheses(pointers, priors, 6));
    } else {
      std::vector<double> totals;
      for (size_t h = 0; h < problems.size(); ++h) {
        for (const Assignment& a : solver.Rank(problems[h], 6))
          totals.push_back(priors[h] + a.cost);
      }
      std::partial_sort(totals.begin(), totals.begin() + 6, totals.end());
      benchmark::DoNotOptimize(totals);
    }
  }
  state.SetLabel(joint ? "RankHypotheses" : "per_configuration");
}
BENCHMARK(BM_RankHypotheses50x150K6)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

// The sparse 200 x 200 problem of the single solve, K = 100 (one big component).
void BM_RankSparse200K100(benchmark::State& state) {
  const AssignmentProblem p = SparseProblem(200, 200, 8, 1);
  AssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.Rank(p, 100));
}
BENCHMARK(BM_RankSparse200K100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
