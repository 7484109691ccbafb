#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/detection_args.h"
#include "app/cli/project_args.h"
#include "app/cli/reconstruction_args.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/atomic_file.h"
#include "core/io/process_memory.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/pipeline/run_checks.h"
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
  std::string project_path, rig_path, left_path, right_path, out_path, left_video, right_video;
  DetectionArgs detection;
  ReconstructionArgs reconstruction;
  if (project) {
    const Project& p = project->project;
    rig_path = p.rig;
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
  args.Add("--rig", &rig_path, "FILE",
           "calibration (rig.yml, OpenCV stereo, P1/P2 or F); required without --project");
  args.Add("--left", &left_path, "CSV", "left camera detections");
  args.Add("--right", &right_path, "CSV", "right camera detections");
  args.Add("--left-video", &left_video, "PATH",
           "instead of --left/--right: detect first, in this left video or image folder "
           "(with the detection options of `swarmtrack detect`)");
  args.Add("--right-video", &right_video, "PATH", "the right video or image folder");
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

  std::vector<std::string> input_problems;
  bool csv_input = args.Given("--left") || args.Given("--right");
  bool video_input = args.Given("--left-video") || args.Given("--right-video");
  if (project && !csv_input && !video_input) {
    const Project& p = project->project;
    if (!p.left_detections.empty() && !p.right_detections.empty()) {
      left_path = p.left_detections;
      right_path = p.right_detections;
      csv_input = true;
    } else if (!p.left.path.empty() && !p.right.path.empty()) {
      left_video = p.left.path;
      right_video = p.right.path;
      video_input = true;
    } else {
      input_problems.push_back(project->path +
                               ": the project names neither both cameras' detections nor both "
                               "videos; give --left and --right");
    }
  }
  if (!project) {
    if (rig_path.empty()) input_problems.push_back("--rig is required (or give --project)");
    if (out_path.empty()) input_problems.push_back("--out is required (or give --project)");
  } else if (rig_path.empty()) {
    input_problems.push_back(project->path + ": the project names no calibration; give --rig");
  }
  if (input_problems.empty()) {
    if (csv_input == video_input) {
      input_problems.push_back("give either --left and --right, or --left-video and --right-video");
    } else if (csv_input && (left_path.empty() || right_path.empty())) {
      input_problems.push_back("--left and --right go together");
    } else if (video_input && (left_video.empty() || right_video.empty())) {
      input_problems.push_back("--left-video and --right-video go together");
    }
  }
  if (video_input) {
    const std::vector<std::string> problems = detection.Resolve();
    for (const std::string& problem :
         args.NameOptions(problems, [&] { return detection.Resolve(); })) {
      input_problems.push_back(problem);
    }
  } else {
    for (const std::string& name : detection.GivenFlags(args)) {
      input_problems.push_back(name + " needs --left-video and --right-video");
    }
  }
  if (!input_problems.empty()) {
    for (const std::string& problem : input_problems) {
      std::cerr << "swarmtrack reconstruct: " << problem << "\n";
    }
    return kExitUsage;
  }

  const auto validate = [&] { return reconstruction.Resolve(); };
  const std::vector<std::string> problems = validate();
  if (!problems.empty()) {
    for (const std::string& problem : args.NameOptions(problems, validate)) {
      std::cerr << "swarmtrack reconstruct: " << problem << "\n";
    }
    return kExitUsage;
  }
  const ReconstructionOptions& options = reconstruction.run.joint;
  const std::string method = reconstruction.method();
  const std::string kinetic = KineticModelName(options.kinetic_model);
  const bool write_project = project && out_path.empty() && project->project.tracks.empty();
  if (project && out_path.empty()) out_path = ProjectTracksPath(*project);
  const StereoRig rig = ReadRig(rig_path);
  // Signs that the run went wrong, printed after it (issue 25, docs/user-guide.md).
  const auto print_warnings = [&](const std::vector<RunWarning>& warnings) {
    if (no_checks) return;
    for (const RunWarning& warning : warnings) {
      std::cerr << "swarmtrack reconstruct: warning: " << warning.message << "\n";
    }
  };
  if (IsMetricModel(options.kinetic_model) && !rig.HasMetric()) {
    std::cerr << "swarmtrack reconstruct: " << rig_path
              << " holds only F (weak calibration); --kinetic " << kinetic
              << " needs 3D: use --kinetic imnn or imsm\n";
    return kExitUsage;
  }
  // Detections from the videos, detected here; empty with CSV input.
  std::vector<DetectionSequence> detected;
  if (video_input) {
    StereoSource stereo = OpenStereo(detection, left_video, right_video, "reconstruct");
    CheckRigFitsImages(rig, rig_path, &stereo.left(), &stereo.right());
    DetectionController detector(detection.options);
    if (RunDetection(&stereo, &detector, "reconstruct") == RunStatus::kCancelled) {
      std::cerr << "swarmtrack reconstruct: cancelled while detecting; nothing written\n";
      return kExitFailure;
    }
    detected = detector.detections();
    std::cout << "detected " << detected[0].TotalCount() << " left and " << detected[1].TotalCount()
              << " right blobs in " << detector.frames_done() << " frames\n";
  }
  std::unique_ptr<StereoDetectionSource> source;
  if (video_input) {
    source = std::make_unique<DetectionSequenceSource>(detected[0], detected[1]);
  } else {
    source = std::make_unique<DetectionCsvSource>(left_path, right_path);
  }
  const ReconstructionRunOptions& run = reconstruction.run;
  RunChecker checker(&rig, options.epipolar_threshold_px, reconstruction.run.checks,
                     source->FrameCount());
  CheckedDetectionSource checked(source.get(), &checker);
  const bool terminal = isatty(STDERR_FILENO);
  ProgressCallback report;
  if (progress) {
    report = [terminal](const Progress& step) {
      std::cerr << "frame " << step.done << "  " << step.message << (terminal ? "   \r" : "\n");
    };
  }
  ReconstructionStats figures;
  WriteFileAtomically(out_path, [&](std::ostream& out) {
    TracksCsvWriter writer(out, out_path);
    const RunStatus status = ReconstructStream(
        rig, &checked, run,
        [&writer, &checker](Track&& track) {
          checker.AddTrack(track);
          writer.Write(track);
        },
        &figures, report);
    // A stopped run leaves no output file behind (a failed one throws).
    if (status == RunStatus::kCancelled) throw Error(ErrorCode::kCancelled, "stopped");
  });
  if (progress && terminal) std::cerr << "\n";
  const double pairings_per_blob =
      2.0 * static_cast<double>(figures.pairings) / std::max<double>(1.0, figures.blobs);
  std::cout << "reconstructed " << figures.tracks << " tracks from " << figures.frames
            << " frames";
  if (run.method != ReconstructionMethod::kJoint) std::cout << " (" << method << ")";
  std::cout << " -> " << out_path << "\n";
  if (stats) {
    const double frames = std::max<int64_t>(1, figures.frames);
    std::cout << "frames " << figures.frames << "\n"
              << "seconds " << figures.seconds << "\n"
              << "frames_per_second " << figures.frames / std::max(1e-9, figures.seconds) << "\n"
              << "cpu_seconds " << figures.cpu_seconds << "\n"
              << "frames_per_cpu_second " << figures.frames / std::max(1e-9, figures.cpu_seconds)
              << "\n"
              << "ms_per_frame " << 1000.0 * figures.seconds / frames << "\n"
              << "max_ms_per_frame " << 1000.0 * figures.max_frame_seconds << "\n"
              << "pairings_per_frame " << figures.pairings / frames << "\n"
              << "pairings_per_blob " << pairings_per_blob << "\n"
              << "slots " << figures.num_slots << "\n"
              << "kinetic_threshold " << figures.kinetic_threshold << "\n"
              << "peak_live_nodes " << figures.peak_live_nodes << "\n"
              << "forced_commits " << figures.forced_commits << "\n"
              << "peak_open_track_points " << figures.peak_open_points << "\n"
              << "refine_moves " << figures.refine_moves << "\n"
              << "bridges " << figures.bridges << "\n"
              << "interpolated_points " << figures.interpolated_points << "\n"
              << "peak_memory_mib " << PeakResidentMiB() << "\n";
  }
  if (write_project) {
    // The project now names its tracks, so the GUI opens them with it.
    Project updated = project->project;
    updated.tracks = out_path;
    WriteProject(project->path, updated);
    std::cout << "the project " << project->path << " now names " << out_path << "\n";
  }
  print_warnings(checker.ReconstructionWarnings());
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
