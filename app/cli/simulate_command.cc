#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/simulation/board_images.h"
#include "core/simulation/simulation_folder.h"
#include "core/simulation/simulator.h"

#include <filesystem>
#include <iostream>

namespace swarmtrack::cli {

int RunSimulateCommand(int argc, char** argv) {
  SimulationOptions options;
  std::string out_dir;
  ArgParser args("simulate",
                 "Generate a simulated swarm seen by the two-camera rig of "
                 "docs/benchmark-protocol.md: rig.yml, left.csv, right.csv, truth.csv and "
                 "scenario.json, and with --render the PNG frames.");
  args.Add("--objects", &options.num_objects, "N", "number of objects");
  args.Add("--speed", &options.speed, "V", "speed v, metres per frame");
  args.Add("--smoothness", &options.smoothness, "THETA", "direction smoothness theta in [0,1]");
  args.Add("--frames", &options.frames, "F", "number of frames");
  args.Add("--seed", &options.seed, "S", "random seed; the same seed gives the same files");
  args.Add("--noise", &options.noise_px, "PX", "detection noise sigma, pixels");
  args.Add("--miss", &options.miss_fraction, "P", "fraction of detections dropped");
  args.Add("--clutter", &options.clutter_per_frame, "C",
           "mean number of false detections per frame and camera");
  args.AddFlag("--render", &options.render, "also write left/ and right/ PNG frames");
  int board_views = 0;
  args.Add("--board-views", &board_views, "N",
           "also write calibration/left and calibration/right: N views of a 9x6 chessboard "
           "(0.08 m squares) seen by the same rig, for swarmtrack calibrate");
  args.Required("--out", &out_dir, "DIR", "output folder (created if missing)");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  std::vector<std::string> problems =
      args.NameOptions(options.Validate(), [&] { return options.Validate(); });
  if (board_views < 0 || board_views > 1000) {
    problems.push_back("--board-views must be between 0 and 1000");
  }
  if (!problems.empty()) {
    for (const std::string& problem : problems) {
      std::cerr << "swarmtrack simulate: " << problem << "\n";
    }
    return kExitUsage;
  }

  const SimulationResult result = Simulate(options);
  bool rendering = false;
  const RunStatus status =
      WriteSimulationFolder(out_dir, result, options, [&](const Progress& progress) {
        if (progress.stage != "render") return;
        rendering = true;
        std::cerr << "\rrendering frames: " << progress.done << "/" << progress.total << std::flush;
      });
  if (rendering) std::cerr << "\n";
  if (status != RunStatus::kSuccess) {
    std::cerr << "swarmtrack simulate: " << RunStatusName(status) << "\n";
    return kExitFailure;
  }
  if (board_views > 0) {
    BoardSpec board;
    board.square_size = 0.08;
    const std::vector<BoardPose> poses =
        RandomBoardPoses(result.rig, board, board_views, 25, options.seed);
    const std::string folder = (std::filesystem::path(out_dir) / "calibration").string();
    WriteBoardImageFolders(folder, result.rig, board, poses, BoardImageOptions{}, options.seed);
    std::cout << "wrote " << folder << ": " << board_views
              << " views of a 9x6 chessboard with 0.08 m squares\n";
  }
  std::cout << "wrote " << out_dir << ": " << options.num_objects << " objects, " << options.frames
            << " frames, " << result.truth.size() << " ground-truth tracks, "
            << result.left.TotalCount() << " left and " << result.right.TotalCount()
            << " right detections\n";
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
