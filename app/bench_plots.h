#pragma once

#include "core/benchmark/benchmark_suite.h"

#include <string>
#include <vector>

namespace swarmtrack {

// Draws the metric curves of a benchmark sweep with Qt Charts, in the
// paper's layout: one PNG per experiment (and variant), panels side by side
// (CT, CP, PR; scale adds frames/s; length shows memory and frames/s) against
// the swept parameter, one line per method / kinetic model. Writes
// OUT_DIR/bench-<experiment>[-<variant>].png and returns the paths. Creates a
// QApplication when there is none, on the offscreen platform when no display
// is set. Throws Error(kIo) when an image cannot be written.
std::vector<std::string> RenderBenchPlots(const std::vector<BenchmarkSummary>& summaries,
                                          const std::string& out_dir);

}  // namespace swarmtrack
