#pragma once

#include "core/base/progress.h"
#include "core/simulation/simulator.h"

#include <string>
#include <vector>

namespace swarmtrack {

// The built-in demo: a simulated swarm on the protocol rig, rendered to PNG
// frames, with its own rig.yml and truth.csv (a simulation folder, formats.md).
struct DemoDatasetOptions {
  int num_objects = 150;  // objects in the swarm
  int frames = 200;       // sequence length
  int64_t seed = 1;       // scenario seed

  // The simulation the demo is made of (protocol defaults, rendered).
  SimulationOptions Simulation() const;
  std::vector<std::string> Validate() const;
};

// The files of a demo folder.
struct DemoDataset {
  std::string dir;
  std::string rig_path;          // DIR/rig.yml
  std::string truth_path;        // DIR/truth.csv
  std::string left_frames_dir;   // DIR/left (000000.png, ...)
  std::string right_frames_dir;  // DIR/right
  std::string scenario_path;     // DIR/scenario.json
  bool generated = false;        // made by this call (else reused)
};

// $XDG_DATA_HOME/SwarmTrack/demo, or ~/.local/share/SwarmTrack/demo.
std::string DefaultDemoDirectory();

// The paths of a demo folder (whether or not it exists).
DemoDataset DemoDatasetPaths(const std::string& dir);

// True when DIR holds a finished demo made with `options`: scenario.json
// names the same objects, frames and seed with rendering on, the generation
// finished (marker DIR/.demo-complete), and rig.yml, truth.csv and every
// left/right frame exist.
bool IsDemoDatasetComplete(const std::string& dir, const DemoDatasetOptions& options);

// Generates the demo into DIR on first use, or reuses it when complete.
// Progress and stop as WriteSimulationFolder (stages "write", "render");
// returns kCancelled when stopped, and then the folder is not complete.
// Throws Error(kInvalidArgument) for bad options, Error(kIo) when writing fails.
RunStatus EnsureDemoDataset(const std::string& dir, const DemoDatasetOptions& options,
                            DemoDataset* dataset, const ProgressCallback& progress = {},
                            const StopToken& stop = StopToken());

}  // namespace swarmtrack
