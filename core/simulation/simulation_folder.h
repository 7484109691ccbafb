#pragma once

#include "core/base/progress.h"
#include "core/simulation/simulator.h"

#include <nlohmann/json.hpp>

#include <string>

namespace swarmtrack {

// The files of a simulation folder (formats.md), by name inside the folder.
struct SimulationFolderLayout {
  static constexpr const char* kRig = "rig.yml";
  static constexpr const char* kLeftDetections = "left.csv";
  static constexpr const char* kRightDetections = "right.csv";
  static constexpr const char* kTruth = "truth.csv";
  static constexpr const char* kScenario = "scenario.json";
  static constexpr const char* kLeftFrames = "left";    // folder of left/%06d.png
  static constexpr const char* kRightFrames = "right";  // folder of right/%06d.png
};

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
