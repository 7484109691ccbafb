#pragma once

#include "core/benchmark/benchmark_suite.h"

#include <string>
#include <vector>

namespace swarmtrack::cli {

// Renders the metric curves of a sweep as PNG files in `out_dir` and returns
// their paths; throws swarmtrack::Error on failure. The CLI is Qt-free, so
// the GUI build supplies the plotter (Qt Charts) through SetBenchPlotter.
using BenchPlotter = std::vector<std::string> (*)(const std::vector<BenchmarkSummary>& summaries,
                                                  const std::string& out_dir);

// Called once by main() in a GUI build; without it `swarmtrack bench` writes
// only the CSV files.
void SetBenchPlotter(BenchPlotter plotter);

}  // namespace swarmtrack::cli
