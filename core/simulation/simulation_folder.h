#pragma once

#include "core/base/progress.h"
#include "core/simulation/simulator.h"

#include <nlohmann/json.hpp>

#include <string>

namespace swarmtrack {

// The scenario.json content: every option, the seed, the software version,
// the random-number scheme and the counts of what was generated.
nlohmann::json ScenarioJson(const SimulationResult& result, const SimulationOptions& options);

// Writes the simulation folder of formats.md: DIR/rig.yml, DIR/left.csv,
// DIR/right.csv, DIR/truth.csv, DIR/scenario.json and, when options.render
// is set, DIR/left/000000.png ... and DIR/right/000000.png ... Creates DIR.
// Rendering runs in parallel with deterministic output; progress reports
// stage "write" and then "render" (frames done of total) from the calling
// thread, and the stop token is checked for every image. Returns kCancelled
// when stopped (files written so far stay). Throws Error(kIo) when a file
// cannot be written.
RunStatus WriteSimulationFolder(const std::string& dir, const SimulationResult& result,
                                const SimulationOptions& options,
                                const ProgressCallback& progress = {},
                                const StopToken& stop = StopToken());

}  // namespace swarmtrack
