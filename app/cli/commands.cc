#include "app/cli/commands.h"

#include <iostream>

#include "core/base/error.h"

namespace swarmtrack::cli {

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      {"version", "print the versions of SwarmTrack and its libraries", &RunVersionCommand},
      {"simulate", "simulate a swarm: rig, detections, ground truth", &RunSimulateCommand},
      {"evaluate", "score tracks against ground truth (CT, CP, PR, MOTA, IDF1)", &RunEvaluateCommand},
      {"calibrate", "calibrate two cameras from videos or images of a chessboard or circle grid", &RunCalibrateCommand},
      {"check-scale", "check a rig's scale with two points a known distance apart", &RunCheckScaleCommand},
      {"project", "create a project from the command line, or show one's files and options", &RunProjectCommand},
      {"detect", "detect blobs in stereo videos or image folders", &RunDetectCommand},
      {"reconstruct", "reconstruct 3D trajectories from stereo detections (joint matching and tracking)", &RunReconstructCommand},
      {"review", "list the places most likely to hold a tracking error; with --truth, score them", &RunReviewCommand},
      {"export", "export tracks as tracks CSV, DLTdv8 xypts/xyzpts or JSON", &RunExportCommand},
      {"bench", "run the paper's experiments on simulated swarms: CSV tables and plots", &RunBenchCommand},
      {"demo", "run detection, reconstruction and evaluation on the built-in demo swarm", &RunDemoCommand},
  };
  return commands;
}

const Command* FindCommand(const std::string& name) {
  for (const Command& command : Commands()) {
    if (name == command.name) return &command;
  }
  return nullptr;
}

int RunCommand(const Command& command, int argc, char** argv) {
  try {
    return command.run(argc, argv);
  } catch (const Error& error) {
    std::cerr << "swarmtrack " << command.name << ": error: " << error.what() << "\n";
    switch (error.code()) {
      case ErrorCode::kInvalidArgument:
      case ErrorCode::kFileNotFound:
      case ErrorCode::kParse:
      case ErrorCode::kValidation:
      case ErrorCode::kUnsupportedVersion:
        return 2;
      default:
        return 1;
    }
  } catch (const std::exception& error) {
    std::cerr << "swarmtrack " << command.name << ": error: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace swarmtrack::cli
