#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/calibration/rig_io.h"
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
  args.Add("--blob-diameter", &options.blob_diameter_px, "PX",
           "objects whose projections lie closer than this merge into one blob");
  args.Add("--hide-rate", &options.hide_rate, "R",
           "per camera and frame, probability that a visible object starts a hidden spell "
           "(behind another, or too faint)");
  args.Add("--hide-min-frames", &options.hide_min_frames, "F", "shortest hidden spell, frames");
  args.Add("--hide-max-frames", &options.hide_max_frames, "F", "longest hidden spell, frames");
  args.Add("--border-miss", &options.border_miss_px, "PX",
           "objects within this many pixels of an image edge are not detected");
  args.Add("--saccade-rate", &options.saccade_rate, "R",
           "per frame, probability that an object starts a saccade (a sharp turn)");
  args.Add("--saccade-min-deg", &options.saccade_min_deg, "DEG", "smallest saccade turn");
  args.Add("--saccade-max-deg", &options.saccade_max_deg, "DEG", "largest saccade turn");
  args.Add("--saccade-min-frames", &options.saccade_min_frames, "F",
           "fewest frames a saccade turn is spread over");
  args.Add("--saccade-max-frames", &options.saccade_max_frames, "F",
           "most frames a saccade turn is spread over");
  args.Add("--saccade-min-speed", &options.saccade_min_speed_ratio, "RATIO",
           "after a saccade the cruise speed is the object's own times at least this");
  args.Add("--saccade-max-speed", &options.saccade_max_speed_ratio, "RATIO",
           "... and at most this");
  args.Add("--speed-spread", &options.speed_spread, "S",
           "each object cruises at v times a factor drawn from [1 - S, 1 + S]");
  std::string rig_path;
  args.Add("--rig", &rig_path, "FILE",
           "simulate on this metric rig (any file swarmtrack reads) instead of the protocol's; "
           "the objects fly in the unit cube, so place the cameras around it");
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

  // A rig that cannot be read, or is not metric, is reported by the command runner.
  const SimulationResult result =
      rig_path.empty() ? Simulate(options) : Simulate(options, ReadRig(rig_path));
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
