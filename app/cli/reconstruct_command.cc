#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/detection_args.h"
#include "core/calibration/rig_io.h"
#include "core/evaluation/reconstruction_method.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/error.h"
#include "core/io/process_memory.h"
#include "core/pipeline/run_checks.h"
#include "core/project/rig_fit.h"
#include "core/reconstruction/reconstruction_controller.h"
#include "core/reconstruction/stereo_detection_source.h"
#include "core/tracks/tracks_csv.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

namespace swarmtrack::cli {
namespace {

void WriteGroup(CsvWriter& csv, const double* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (std::isnan(values[i])) {
      csv.EmptyField();
    } else {
      csv.Field(values[i]);
    }
  }
}

// One track's rows in the column order of core/tracks/tracks_csv.h, so the
// file can be written while later frames are still being solved.
void WriteTrackRows(CsvWriter& csv, const Track& track) {
  for (const TrackPoint& point : track.points) {
    csv.Field(track.id).Field(point.frame);
    WriteGroup(csv, point.position.data(), 3);
    WriteGroup(csv, point.left.data(), 2);
    WriteGroup(csv, point.right.data(), 2);
    csv.Field(track.label).Field(FormatPointFlags(point.flags));
    if (point.left_index < 0) {
      csv.EmptyField();
    } else {
      csv.Field(point.left_index);
    }
    if (point.right_index < 0) {
      csv.EmptyField();
    } else {
      csv.Field(point.right_index);
    }
    csv.EndRow();
  }
}

}  // namespace

int RunReconstructCommand(int argc, char** argv) {
  ReconstructionOptions options;
  std::string rig_path, left_path, right_path, out_path, left_video, right_video;
  DetectionArgs detection;
  std::string kinetic = KineticModelName(options.kinetic_model);
  std::string sharing = BlobSharingName(options.blob_sharing);
  std::string method = "joint";
  bool progress = false, stats = false, no_checks = false;
  RunCheckOptions checks;
  ArgParser args("reconstruct",
                 "Reconstruct trajectories from two cameras' detections by joint stereo "
                 "matching and tracking (Zou & Chen). Tracks are written as they finish.");
  args.Required("--rig", &rig_path, "FILE", "calibration (rig.yml, OpenCV stereo, P1/P2 or F)");
  args.Add("--left", &left_path, "CSV", "left camera detections");
  args.Add("--right", &right_path, "CSV", "right camera detections");
  args.Add("--left-video", &left_video, "PATH",
           "instead of --left/--right: detect first, in this left video or image folder "
           "(with the detection options of `swarmtrack detect`)");
  args.Add("--right-video", &right_video, "PATH", "the right video or image folder");
  args.Required("--out", &out_path, "CSV", "output tracks");
  args.AddChoice("--method", &method, {"joint", "rt", "tr", "trs"},
                 "joint (the paper's method) or a baseline of core/evaluation with its "
                 "default options: rt, tr, trs (metric rigs only; reconstruction options "
                 "are ignored)");
  args.AddChoice("--kinetic", &kinetic, {"nn", "sm", "imnn", "imsm"},
                 "kinetic model: nn/sm in 3D, imnn/imsm on the image planes (F only)");
  args.Add("--epipolar-threshold", &options.epipolar_threshold_px, "PX",
           "eps_e: pairing gate on (L1+L2)/2, also phi_e");
  args.Add("--kinetic-threshold", &options.kinetic_threshold, "D",
           "eps_k: kinetic gate (world units or px); <= 0 = automatic");
  args.Add("--kinetic-threshold-ratio", &options.kinetic_threshold_ratio, "R",
           "r_k: automatic eps_k = r_k * mean nearest-pairing distance");
  args.Add("--estimation-frames", &options.estimation_frames, "N",
           "frames read ahead to estimate eps_k and N");
  args.Add("--switch-penalty-ratio", &options.switch_penalty_ratio, "R",
           "eta / eps_k: visibility switching penalty");
  args.Add("--epipolar-weight", &options.epipolar_weight, "W", "alpha~, weight of f_E");
  args.Add("--missing-match-weight", &options.missing_match_weight, "W",
           "beta1~, weight of f_C1 (blobs without correspondence)");
  args.Add("--duplicate-match-weight", &options.duplicate_match_weight, "W",
           "beta2~, weight of f_C2 (blobs with several correspondences)");
  args.Add("--kinetic-weight", &options.kinetic_weight, "W", "gamma~, weight of f_K");
  args.Add("--match-normalizer", &options.match_normalizer, "X", "phi_c, normalizer of f_C");
  args.Add("--slots", &options.num_slots, "N", "configuration slots N; 0 = estimated");
  args.Add("--slot-margin-ratio", &options.slot_margin_ratio, "R",
           "relative margin on the estimated N");
  args.Add("--slot-margin", &options.slot_margin, "N", "absolute margin on the estimated N");
  args.Add("--assignments", &options.num_assignments, "K",
           "K: assignments ranked per configuration");
  args.Add("--recompositions", &options.num_recompositions, "K'",
           "K': recompositions of unmatched blobs per assignment");
  args.Add("--configurations", &options.num_configurations, "K~",
           "K~: configurations kept per frame");
  args.Add("--initial-assignments", &options.num_initial_assignments, "K", "K at the first frame");
  args.Add("--reverse-start", &options.reverse_start_frames, "N",
           "the first frame's pairings come from solving the first N frames backwards; "
           "0 = the paper's start (best epipolar assignments)");
  args.Add("--commit-delay", &options.commit_delay, "L",
           "L: frames after which a frame is committed at the latest");
  args.AddChoice("--blob-sharing", &sharing, {"any", "merged", "none"},
                 "blobs that may serve two objects: any (paper), merged (marked by the "
                 "detector), none");
  args.Add("--merged-epipolar-margin", &options.merged_epipolar_margin_px, "PX",
           "a blob marked merged may lie this far from its objects: its pairings are "
           "scored with rho x eps_e / (eps_e + PX)");
  args.Add("--sharing-price", &options.sharing_price, "X",
           "blob price of the proposals, relative to gamma eta; 0 = plain assignment");
  args.Add("--pricing-rounds", &options.pricing_rounds, "N", "re-solves raising blob prices");
  args.Add("--refine-depth", &options.refine_depth, "N",
           "frames revisited by the cost-lowering local moves per new frame; 0 = off");
  args.Add("--refine-hold", &options.refine_hold, "N",
           "frames held after refinement so short ghost tracks can be removed whole");
  args.Add("--bridge-max-gap", &options.bridge_max_gap, "G",
           "join trajectories interrupted for at most G frames, interpolating the gap; "
           "-1 = never");
  args.Add("--bridge-gate-ratio", &options.bridge_gate_ratio, "R",
           "largest extrapolation error of a join per gap frame + 1, relative to eps_k");
  args.Add("--bridge-min-length", &options.bridge_min_length, "N",
           "fewest points a trajectory needs to be continued by a join");
  bool no_smoothing = false;
  args.AddFlag("--no-smoothing", &no_smoothing,
               "keep each point's own triangulation (no smoothing of 3D positions over frames)");
  args.Add("--threads", &options.num_threads, "N", "worker threads, 0 = all cores");
  args.AddFlag("--progress", &progress, "show progress on the terminal (stderr)");
  args.AddFlag("--stats", &stats, "print time per frame and peak memory");
  args.Add("--expected-objects", &checks.expected_objects, "N",
           "objects you expect in view, for the checks after the run; 0 = unknown (the tracks "
           "stand in)");
  args.AddFlag("--no-checks", &no_checks,
               "do not check the run for signs that it went wrong (warnings on stderr)");
  detection.Bind(&args);
  args.SetEpilog(
      "Input: --left and --right detection CSVs, or --left-video and --right-video to\n"
      "detect first (--first ... --cache-frames are the options of `swarmtrack detect`\n"
      "and apply only then).");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  const bool csv_input = args.Given("--left") || args.Given("--right");
  const bool video_input = args.Given("--left-video") || args.Given("--right-video");
  std::vector<std::string> input_problems;
  if (csv_input == video_input) {
    input_problems.push_back("give either --left and --right, or --left-video and --right-video");
  } else if (csv_input && (left_path.empty() || right_path.empty())) {
    input_problems.push_back("--left and --right go together");
  } else if (video_input && (left_video.empty() || right_video.empty())) {
    input_problems.push_back("--left-video and --right-video go together");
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

  const auto validate = [&] {
    options.kinetic_model = *ParseKineticModel(kinetic);
    options.blob_sharing = *ParseBlobSharing(sharing);
    options.smooth_positions = !no_smoothing;
    return options.Validate();
  };
  const std::vector<std::string> problems = validate();
  if (!problems.empty()) {
    for (const std::string& problem : args.NameOptions(problems, validate)) {
      std::cerr << "swarmtrack reconstruct: " << problem << "\n";
    }
    return kExitUsage;
  }
  const std::vector<std::string> check_problems = checks.Validate();
  if (!check_problems.empty()) {
    const auto validate_checks = [&] { return checks.Validate(); };
    for (const std::string& problem : args.NameOptions(check_problems, validate_checks)) {
      std::cerr << "swarmtrack reconstruct: " << problem << "\n";
    }
    return kExitUsage;
  }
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
  if (method != "joint") {
    const DetectionSequence left = video_input ? detected[0] : ReadDetectionsCsv(left_path);
    const DetectionSequence right = video_input ? detected[1] : ReadDetectionsCsv(right_path);
    ReconstructionRunOptions run;  // the baselines with their defaults
    run.method = *ParseReconstructionMethod(method);
    TrackSet tracks;
    ReconstructDetections(rig, left, right, run, &tracks);
    WriteTracksCsv(out_path, tracks);
    std::cout << "reconstructed " << tracks.size() << " tracks (" << method << ") -> " << out_path
              << "\n";
    print_warnings(CheckReconstruction(left, right, tracks, rig, options.epipolar_threshold_px,
                                       checks));
    return kExitSuccess;
  }
  std::unique_ptr<StereoDetectionSource> source;
  if (video_input) {
    source = std::make_unique<DetectionSequenceSource>(detected[0], detected[1]);
  } else {
    source = std::make_unique<DetectionCsvSource>(left_path, right_path);
  }
  RunChecker checker(&rig, options.epipolar_threshold_px, checks, source->FrameCount());
  CheckedDetectionSource checked(source.get(), &checker);
  ReconstructionController controller(rig, options, &checked);
  const bool terminal = isatty(STDERR_FILENO);
  if (progress) {
    controller.SetProgressCallback([terminal](const ReconstructionProgress& report) {
      std::cerr << "frame " << report.frame << "  configurations " << report.live_configurations
                << "  tracks " << report.tracks << (terminal ? "   \r" : "\n");
    });
  }
  RunStatus status = RunStatus::kFailed;
  WriteFileAtomically(out_path, [&](std::ostream& out) {
    CsvWriter csv(out);
    for (const char* name : {"track_id", "frame", "x", "y", "z", "left_x", "left_y", "right_x",
                             "right_y", "label", "flags", "left_index", "right_index"}) {
      csv.Field(name);
    }
    csv.EndRow();
    controller.SetTrackCallback([&csv, &checker](Track&& track) {
      checker.AddTrack(track);
      WriteTrackRows(csv, track);
    });
    status = controller.Run();
    // A failed or stopped run leaves no output file behind.
    if (status == RunStatus::kFailed) {
      throw Error(controller.error_code(), controller.error_message());
    }
    if (status == RunStatus::kCancelled) throw Error(ErrorCode::kCancelled, "stopped");
  });
  if (progress && terminal) std::cerr << "\n";
  const ReconstructionStats& figures = controller.stats();
  const double pairings_per_blob =
      2.0 * static_cast<double>(figures.pairings) / std::max<double>(1.0, figures.blobs);
  std::cout << "reconstructed " << figures.tracks << " tracks from " << figures.frames
            << " frames -> " << out_path << "\n";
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
  print_warnings(checker.ReconstructionWarnings());
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
