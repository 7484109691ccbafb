#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/detection_args.h"
#include "app/cli/input_args.h"
#include "app/cli/project_args.h"
#include "app/cli/reconstruction_args.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/atomic_file.h"
#include "core/io/process_memory.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/pipeline/stereo_pipeline.h"
#include "core/project/rig_fit.h"
#include "core/tracks/tracks_csv.h"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

namespace swarmtrack::cli {

int RunReconstructCommand(int argc, char** argv) {
  // With --project, the inputs, the options and the output come from the
  // project; the flags given override them for this run.
  const std::optional<ProjectArg> project = ReadProjectArg(argc, argv);
  std::string project_path, out_path;
  InputArgs inputs;
  DetectionArgs detection;
  ReconstructionArgs reconstruction;
  if (project) {
    const Project& p = project->project;
    inputs.rig = p.rig;
    detection.options = p.detection;
    detection.left_source.frame_offset = p.left.frame_offset;
    detection.right_source.frame_offset = p.right.frame_offset;
    reconstruction.run = p.reconstruction;
  }
  bool progress = false, stats = false, no_checks = false;
  ArgParser args("reconstruct",
                 "Reconstruct trajectories from two cameras' detections by joint stereo "
                 "matching and tracking (Zou & Chen). Tracks are written as they finish.");
  args.Add("--project", &project_path, "FILE",
           "a .swarmproj: its rig, detections (or videos, detected first), options and tracks "
           "file; the options below override it for this run");
  inputs.Bind(&args, "calibration (rig.yml, OpenCV stereo, P1/P2 or F); required without --project",
              "instead of --left/--right: detect first, in this left video or image folder "
              "(with the detection options of `swarmtrack detect`)");
  args.Add("--out", &out_path, "CSV",
           "output tracks; required without --project (with it: the project's tracks file, "
           "which the project then names)");
  reconstruction.Bind(&args);
  args.AddFlag("--progress", &progress, "show progress on the terminal (stderr)");
  args.AddFlag("--stats", &stats, "print time per frame and peak memory");
  args.AddFlag("--no-checks", &no_checks,
               "do not check the run for signs that it went wrong (warnings on stderr)");
  detection.Bind(&args);
  args.SetEpilog(
      "Input: --left and --right detection CSVs, or --left-video and --right-video to\n"
      "detect first (--first ... --cache-frames are the options of `swarmtrack detect`\n"
      "and apply only then). With --project and neither, the project's detections,\n"
      "or else its videos.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  const auto print_problems = [](const std::vector<std::string>& problems) {
    for (const std::string& problem : problems) {
      std::cerr << "swarmtrack reconstruct: " << problem << "\n";
    }
    return kExitUsage;
  };
  const RunInput input = ResolveRunInput(&args, inputs, project, !out_path.empty(), &detection);
  if (!input.problems.empty()) return print_problems(input.problems);
  const auto validate = [&] { return reconstruction.Resolve(); };
  const std::vector<std::string> problems = validate();
  if (!problems.empty()) return print_problems(args.NameOptions(problems, validate));

  const ReconstructionRunOptions& run = reconstruction.run;
  const bool write_project = project && out_path.empty() && project->project.tracks.empty();
  if (project && out_path.empty()) out_path = ProjectTracksPath(*project);
  const StereoRig rig = ReadRig(input.rig);
  if (IsMetricModel(run.joint.kinetic_model) && !rig.HasMetric()) {
    std::cerr << "swarmtrack reconstruct: " << input.rig
              << " holds only F (weak calibration); --kinetic "
              << KineticModelName(run.joint.kinetic_model)
              << " needs 3D: use --kinetic imnn or imsm\n";
    return kExitUsage;
  }
  std::unique_ptr<StereoDetectionSource> source;
  // Detections from the videos, detected here; the source reads them.
  std::vector<DetectionSequence> detected;
  if (input.videos) {
    StereoSource stereo = OpenStereo(detection, input.left, input.right, "reconstruct");
    CheckRigFitsImages(rig, input.rig, &stereo.left(), &stereo.right());
    DetectionController detector(detection.options);
    if (RunDetection(&stereo, &detector, "reconstruct") == RunStatus::kCancelled) {
      std::cerr << "swarmtrack reconstruct: cancelled while detecting; nothing written\n";
      return kExitFailure;
    }
    detected = detector.detections();
    std::cout << "detected " << detected[0].TotalCount() << " left and " << detected[1].TotalCount()
              << " right blobs in " << detector.frames_done() << " frames\n";
    source = std::make_unique<DetectionSequenceSource>(detected[0], detected[1]);
  } else {
    source = std::make_unique<DetectionCsvSource>(input.left, input.right);
  }
  const bool terminal = isatty(STDERR_FILENO);
  ProgressCallback report;
  if (progress) {
    report = [terminal](const Progress& step) {
      std::cerr << "frame " << step.done << "  " << step.message << (terminal ? "   \r" : "\n");
    };
  }
  CheckedReconstruction result;
  WriteFileAtomically(out_path, [&](std::ostream& out) {
    TracksCsvWriter writer(out, out_path);
    result = ReconstructAndCheck(
        rig, source.get(), run, [&writer](Track&& track) { writer.Write(track); }, report);
    // A stopped run leaves no output file behind (a failed one throws).
    if (result.status == RunStatus::kCancelled) throw Error(ErrorCode::kCancelled, "stopped");
  });
  if (progress && terminal) std::cerr << "\n";
  std::cout << "reconstructed " << result.stats.tracks << " tracks from " << result.stats.frames
            << " frames";
  if (run.method != ReconstructionMethod::kJoint)
    std::cout << " (" << reconstruction.method() << ")";
  std::cout << " -> " << out_path << "\n";
  if (stats) std::cout << FormatReconstructionStats(result.stats, PeakResidentMiB());
  if (write_project) {
    // The project now names its tracks, so the GUI opens them with it.
    Project updated = project->project;
    updated.tracks = out_path;
    WriteProject(project->path, updated);
    std::cout << "the project " << project->path << " now names " << out_path << "\n";
  }
  // Signs that the run went wrong (issue 25, docs/user-guide.md).
  if (!no_checks) {
    for (const RunWarning& warning : result.warnings) {
      std::cerr << "swarmtrack reconstruct: warning: " << warning.message << "\n";
    }
  }
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
