#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/calibration/stereo_calibration.h"
#include "core/io/atomic_file.h"
#include "core/io/video_source.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

namespace swarmtrack::cli {
namespace {

int PrintProblems(const std::vector<std::string>& problems) {
  for (const std::string& problem : problems) {
    std::cerr << "swarmtrack calibrate: " << problem << "\n";
  }
  return kExitUsage;
}

}  // namespace

int RunCalibrateCommand(int argc, char** argv) {
  std::string left_path, right_path, out_path, report_path;
  std::string board_size = "9x6";
  std::string pattern = "chessboard";
  std::string world = "left";
  StereoCalibrationOptions options;
  CalibrationCollectOptions collect;
  bool board_axes = false;
  bool fit_k3 = false;

  ArgParser args("calibrate",
                 "Calibrate two cameras from synchronized videos or image folders of a "
                 "calibration board; writes a rig file and prints the report.");
  args.Required("--left", &left_path, "PATH", "left video or image folder");
  args.Required("--right", &right_path, "PATH", "right video or image folder");
  args.Add("--board", &board_size, "CxR",
           "inner corners (or circles) per row x per column, e.g. 9x6 for 10 x 7 squares");
  args.Add("--square", &options.board.square_size, "LENGTH", "corner (or circle) spacing");
  args.Add("--units", &options.board.units, "UNIT", "unit of --square, hence of the rig");
  args.AddChoice("--pattern", &pattern, {"chessboard", "circles", "acircles"},
                 "board pattern: chessboard, symmetric or asymmetric circle grid");
  args.Required("--out", &out_path, "FILE", "rig file to write (.yml, .xml or .json)");
  args.Add("--step", &collect.frame_step, "K",
           "use every K-th frame; 0 = about " + std::to_string(kAutomaticViewCount) +
               " frames spread over the range");
  args.Add("--first", &collect.first_frame, "N", "first frame looked at");
  args.Add("--last", &collect.last_frame, "N", "last frame looked at; -1 = the end");
  args.Add("--min-views", &options.min_views, "N", "fewest usable views per camera and pair");
  args.Add("--outlier-factor", &options.outlier_factor, "F",
           "drop views whose error is above F times the median");
  args.Add("--holdout", &options.holdout_fraction, "P",
           "share of stereo views kept out for the epipolar check");
  args.AddChoice("--world", &world, {"left", "board"},
                 "world frame: the left camera, or the board in --world-view");
  args.Add("--world-view", &options.world_view, "N",
           "view index for --world board; -1 = the first view used");
  args.AddFlag("--board-axes", &board_axes,
               "with --world board, keep the board's own axes (z into the board) instead "
               "of z up out of it");
  args.AddFlag("--fit-k3", &fit_k3, "also fit the third radial distortion coefficient");
  args.AddFlag("--zero-tangential", &options.zero_tangential,
               "assume no tangential distortion (p1 = p2 = 0)");
  args.Add("--report", &report_path, "FILE", "also write the report as JSON");
  args.SetEpilog(
      "Exit codes: 0 done, 1 failed or cancelled (Ctrl-C), 2 bad options or input\n"
      "(no board found, too few views). The rig file is written only on success.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  try {
    ParseBoardSize(board_size, &options.board.columns, &options.board.rows);
  } catch (const Error& error) {
    return PrintProblems({"--board: " + error.message()});
  }
  options.board.pattern = ParseBoardPattern(pattern);
  options.world_frame = world == "board" ? WorldFrame::kBoardPose : WorldFrame::kLeftCamera;
  options.board_as_floor = !board_axes;
  options.fix_k3 = !fit_k3;

  std::unique_ptr<FrameSource> left = OpenFrameSource(left_path);
  std::unique_ptr<FrameSource> right = OpenFrameSource(right_path);
  std::vector<std::string> problems = options.Validate();
  for (const std::string& problem : collect.Validate()) problems.push_back(problem);
  if (!problems.empty()) return PrintProblems(problems);

  TerminalProgress progress;
  StopToken stop;
  const ScopedInterruptStop interrupt(stop);
  RunStatus status = RunStatus::kSuccess;
  const CalibrationViewSet views = CollectCalibrationViews(
      *left, *right, options.board, collect,
      [&](const Progress& report) { progress.Report(report); }, stop, &status);
  StereoCalibrationResult result;
  if (status == RunStatus::kSuccess) {
    result = CalibrateStereo(
        views, options, [&](const Progress& report) { progress.Report(report); }, stop);
    status = result.status;
  }
  progress.Finish();
  if (status == RunStatus::kCancelled) {
    std::cerr << "swarmtrack calibrate: cancelled; nothing written\n";
    return kExitFailure;
  }

  std::cout << result.report.ToText();
  WriteRig(out_path, result.rig);
  if (!report_path.empty()) {
    WriteFileAtomically(report_path,
                        [&](std::ostream& out) { out << result.report.ToJson().dump(2) << "\n"; });
  }
  std::cout << "wrote " << out_path << ": baseline " << result.rig.Baseline() << " "
            << result.rig.units << ", focal lengths " << result.rig.left.K(0, 0) << " and "
            << result.rig.right.K(0, 0) << " px\n";
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
