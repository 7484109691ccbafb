#include "core/simulation/demo_dataset.h"

#include "core/base/error.h"
#include "core/simulation/simulation_folder.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

// Written last: a generation that crashed mid-way never looks complete.
constexpr const char* kCompleteMarker = ".demo-complete";

std::string FrameName(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", frame);
  return name;
}

}  // namespace

SimulationOptions DemoDatasetOptions::Simulation() const {
  SimulationOptions simulation;
  simulation.num_objects = num_objects;
  simulation.frames = frames;
  simulation.seed = seed;
  simulation.render = true;
  return simulation;
}

std::vector<std::string> DemoDatasetOptions::Validate() const {
  std::vector<std::string> problems;
  if (num_objects < 1) {
    problems.push_back("the demo needs at least 1 object, got " + std::to_string(num_objects));
  }
  if (frames < 2)
    problems.push_back("the demo needs at least 2 frames, got " + std::to_string(frames));
  return problems;
}

std::string DefaultDemoDirectory() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  fs::path base;
  if (xdg && *xdg) {
    base = xdg;
  } else {
    const char* home = std::getenv("HOME");
    base = fs::path(home && *home ? home : ".") / ".local" / "share";
  }
  return (base / "SwarmTrack" / "demo").string();
}

DemoDataset DemoDatasetPaths(const std::string& dir) {
  const fs::path root(dir);
  DemoDataset dataset;
  dataset.dir = dir;
  dataset.rig_path = (root / "rig.yml").string();
  dataset.truth_path = (root / "truth.csv").string();
  dataset.left_frames_dir = (root / "left").string();
  dataset.right_frames_dir = (root / "right").string();
  dataset.scenario_path = (root / "scenario.json").string();
  return dataset;
}

bool IsDemoDatasetComplete(const std::string& dir, const DemoDatasetOptions& options) {
  const DemoDataset paths = DemoDatasetPaths(dir);
  std::ifstream in(paths.scenario_path);
  if (!in) return false;
  const nlohmann::json scenario = nlohmann::json::parse(in, nullptr, false);
  if (scenario.is_discarded() || !scenario.is_object()) return false;
  const nlohmann::json parameters = scenario.value("parameters", nlohmann::json::object());
  if (parameters.value("num_objects", -1) != options.num_objects ||
      parameters.value("frames", -1) != options.frames ||
      parameters.value("seed", int64_t{-1}) != options.seed || !parameters.value("render", false)) {
    return false;
  }
  if (!fs::is_regular_file(fs::path(dir) / kCompleteMarker) ||
      !fs::is_regular_file(paths.rig_path) || !fs::is_regular_file(paths.truth_path)) {
    return false;
  }
  for (int frame = 0; frame < options.frames; ++frame) {
    if (!fs::is_regular_file(fs::path(paths.left_frames_dir) / FrameName(frame)) ||
        !fs::is_regular_file(fs::path(paths.right_frames_dir) / FrameName(frame))) {
      return false;
    }
  }
  return true;
}

RunStatus EnsureDemoDataset(const std::string& dir, const DemoDatasetOptions& options,
                            DemoDataset* dataset, const ProgressCallback& progress,
                            const StopToken& stop) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, "demo: " + problems.front());
  *dataset = DemoDatasetPaths(dir);
  if (IsDemoDatasetComplete(dir, options)) return RunStatus::kSuccess;
  // A stale or half-written demo: regenerate it whole.
  std::error_code ignored;
  fs::remove(fs::path(dir) / kCompleteMarker, ignored);
  const SimulationOptions simulation = options.Simulation();
  const SimulationResult result = Simulate(simulation);
  const RunStatus status = WriteSimulationFolder(dir, result, simulation, progress, stop);
  if (status != RunStatus::kSuccess) return status;
  std::ofstream marker(fs::path(dir) / kCompleteMarker);
  marker << "complete\n";
  if (!marker.flush()) {
    throw Error(ErrorCode::kIo, "cannot write the demo's completion marker", {dir, 0, ""});
  }
  dataset->generated = true;
  return RunStatus::kSuccess;
}

}  // namespace swarmtrack
