#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/demo_steps.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/detection/detection_controller.h"
#include "core/evaluation/evaluation.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"
#include "core/project/rig_fit.h"
#include "core/simulation/demo_dataset.h"
#include "core/tracks/tracks_csv.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <unistd.h>

namespace swarmtrack::cli {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One progress line that rewrites itself on a terminal.
ProgressCallback TerminalProgress() {
  const bool terminal = isatty(STDERR_FILENO);
  return [terminal](const Progress& progress) {
    if (!terminal) return;
    std::cerr << "\r" << progress.stage << " " << progress.done << "/" << progress.total
              << "        " << std::flush;
  };
}

void EndProgressLine() {
  if (isatty(STDERR_FILENO)) std::cerr << "\r" << std::string(40, ' ') << "\r" << std::flush;
}

}  // namespace

int RunDemoCommand(int argc, char** argv) {
  DemoDatasetOptions demo;
  std::string dir = DefaultDemoDirectory();
  bool headless = false;
  ArgParser args("demo",
                 "Run the main job on the built-in demo: a simulated swarm of 150 objects over "
                 "200 frames, rendered on first use. Detects the blobs in the rendered frames, "
                 "reconstructs (joint, defaults), writes DIR/tracks.csv, and prints the metrics "
                 "against DIR/truth.csv and the timings.");
  args.Add("--dir", &dir, "DIR", "demo folder (generated when missing or incomplete)");
  args.AddFlag("--headless", &headless,
               "no window: the command line always runs without one; the flag is accepted so "
               "scripts can say so (./run --headless)");
  args.Add("--objects", &demo.num_objects, "N", "objects of the demo swarm (tests use fewer)");
  args.Add("--frames", &demo.frames, "N", "frames of the demo (tests use fewer)");
  args.Add("--seed", &demo.seed, "S", "seed of the demo scenario");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;
  const std::vector<std::string> problems = demo.Validate();
  if (!problems.empty()) {
    for (const std::string& problem : problems) std::cerr << "swarmtrack demo: " << problem << "\n";
    return kExitUsage;
  }

  const auto total_start = std::chrono::steady_clock::now();
  auto start = total_start;
  DemoDataset dataset;
  if (EnsureDemoDataset(dir, demo, &dataset, TerminalProgress()) != RunStatus::kSuccess) {
    throw Error(ErrorCode::kCancelled, "demo generation stopped");
  }
  EndProgressLine();
  const double generate_seconds = SecondsSince(start);
  std::cout << "demo: " << dir << (dataset.generated ? " (generated)" : " (reused)") << "\n";

  start = std::chrono::steady_clock::now();
  const StereoRig rig = ReadRig(dataset.rig_path);
  StereoSource stereo(OpenImageSequence(dataset.left_frames_dir),
                      OpenImageSequence(dataset.right_frames_dir));
  CheckRigFitsImages(rig, dataset.rig_path, &stereo.left(), &stereo.right());
  DetectionController detection{DetectionOptions()};
  detection.SetProgressCallback(TerminalProgress());
  const RunStatus detected = detection.Run(stereo);
  EndProgressLine();
  if (detected == RunStatus::kFailed) throw *detection.error();
  if (detected == RunStatus::kCancelled) throw Error(ErrorCode::kCancelled, "detection stopped");
  const DetectionSequence& left = detection.detections()[0];
  const DetectionSequence& right = detection.detections()[1];
  const std::filesystem::path root(dir);
  WriteDetectionsCsv((root / "detected-left.csv").string(), left);
  WriteDetectionsCsv((root / "detected-right.csv").string(), right);
  const double detect_seconds = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  double frames_per_second = 0;
  const TrackSet tracks = ReconstructDemo(rig, left, right, &frames_per_second);
  const std::string tracks_path = (root / "tracks.csv").string();
  WriteTracksCsv(tracks_path, tracks);
  const double reconstruct_seconds = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  const TrackSet truth = ReadTracksCsv(dataset.truth_path);
  const EvaluationResult result = Evaluate(truth, tracks, EvaluationOptions());
  const double evaluate_seconds = SecondsSince(start);

  std::cout << "detections: " << left.TotalCount() << " left, " << right.TotalCount()
            << " right over " << stereo.FrameCount() << " frames\n"
            << "tracks: " << tracks.size() << " -> " << tracks_path << "\n\n"
            << FormatEvaluationSummary(result) << "\n\n"
            << FormatEvaluationTable(result) << "\n"
            << std::fixed << std::setprecision(2)
            << "timings (s): " << (dataset.generated ? "generate " : "check ") << generate_seconds
            << ", detect " << detect_seconds << ", reconstruct " << reconstruct_seconds << " ("
            << std::setprecision(1) << frames_per_second << " frames/s), evaluate "
            << std::setprecision(2) << evaluate_seconds << ", total " << SecondsSince(total_start)
            << "\n";
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
