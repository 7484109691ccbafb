#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/detection_args.h"
#include "app/cli/project_args.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/detection/detection_controller.h"
#include "core/io/atomic_file.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"
#include "core/project/rig_fit.h"

#include <filesystem>
#include <iostream>
#include <string>

namespace swarmtrack::cli {
namespace {

int PrintProblems(const std::vector<std::string>& problems) {
  for (const std::string& problem : problems) std::cerr << "swarmtrack detect: " << problem << "\n";
  return kExitUsage;
}

}  // namespace

int RunDetectCommand(int argc, char** argv) {
  // With --project: its videos, offsets, rig and detection options; the
  // detections go where it names them (or beside it, and it then names them).
  const std::optional<ProjectArg> project = ReadProjectArg(argc, argv);
  DetectionArgs detection;
  std::string project_path;
  std::string left_path;
  std::string right_path;
  std::string rig_path;
  std::string out_dir;
  if (project) {
    const Project& p = project->project;
    left_path = p.left.path;
    right_path = p.right.path;
    rig_path = p.rig;
    detection.options = p.detection;
    detection.left_source.frame_offset = p.left.frame_offset;
    detection.right_source.frame_offset = p.right.frame_offset;
  }

  ArgParser args("detect",
                 "Detect blobs in two synchronized videos or image folders; writes "
                 "DIR/left.csv and DIR/right.csv.");
  args.Add("--project", &project_path, "FILE",
           "a .swarmproj: its videos, rig and detection options (the options below override "
           "them); writes the detections files it names, or <name>.left-detections.csv "
           "and <name>.right-detections.csv beside it, which it then names");
  args.Add("--left", &left_path, "PATH",
           "left video (.avi .mp4 .mkv .mov) or image folder (required without --project)");
  args.Add("--right", &right_path, "PATH", "right video or image folder");
  args.Add("--rig", &rig_path, "FILE", "rig file: the image sizes must match its cameras");
  args.Add("--out", &out_dir, "DIR",
           "output folder (created if missing), for left.csv and right.csv; required without "
           "--project");
  detection.Bind(&args);
  args.SetEpilog(
      "Detection frame indices are synchronized indices: row frame f of left.csv is\n"
      "file frame f + left offset. Progress is shown when stderr is a terminal;\n"
      "Ctrl-C stops after the frames in flight and writes nothing.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  std::vector<std::string> input_problems;
  if (left_path.empty() || right_path.empty()) {
    input_problems.push_back(project ? project->path +
                                           ": the project names no videos or image folders for "
                                           "both cameras; give --left and --right"
                                     : "--left and --right are required (or give --project)");
  }
  if (!project && out_dir.empty())
    input_problems.push_back("--out is required (or give --project)");
  if (!input_problems.empty()) return PrintProblems(input_problems);
  const std::vector<std::string> problems = detection.Resolve();
  if (!problems.empty()) {
    return PrintProblems(args.NameOptions(problems, [&] { return detection.Resolve(); }));
  }

  StereoSource stereo = OpenStereo(detection, left_path, right_path, "detect");
  if (!rig_path.empty()) {
    const StereoRig rig = ReadRig(rig_path);
    CheckRigFitsImages(rig, rig_path, &stereo.left(), &stereo.right());
  }

  // Where the two files go: DIR/left.csv and DIR/right.csv, or the project's.
  std::string paths[2];
  bool name_in_project = false;
  if (!out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) {
      throw Error(ErrorCode::kIo, "cannot create the output folder: " + error.message(),
                  {out_dir, 0, ""});
    }
    paths[0] = (std::filesystem::path(out_dir) / "left.csv").string();
    paths[1] = (std::filesystem::path(out_dir) / "right.csv").string();
  } else {
    const Project& p = project->project;
    // The same files as File > Save Project writes (core's ProjectSidecarPath).
    paths[0] = p.left_detections.empty()
                   ? ProjectSidecarPath(project->path, ProjectSidecar::kLeftDetections)
                   : p.left_detections;
    paths[1] = p.right_detections.empty()
                   ? ProjectSidecarPath(project->path, ProjectSidecar::kRightDetections)
                   : p.right_detections;
    name_in_project = p.left_detections.empty() || p.right_detections.empty();
  }

  DetectionController controller(detection.options);
  const RunStatus status = RunDetection(&stereo, &controller, "detect");
  if (status == RunStatus::kCancelled) {
    std::cerr << "swarmtrack detect: cancelled after " << controller.frames_done()
              << " frames; nothing written\n";
    return kExitFailure;
  }

  const char* names[] = {"left", "right"};
  // Both files or neither: a failure on right.csv puts the old left.csv back.
  FileGroupReplacement files;
  for (int camera = 0; camera < 2; ++camera) {
    files.Keep(paths[camera]);
    WriteDetectionsCsv(paths[camera], controller.detections()[camera]);
  }
  files.Commit();
  for (int camera = 0; camera < 2; ++camera) {
    const std::string& path = paths[camera];
    const CameraDetectionSummary& summary = controller.summaries()[camera];
    std::cout << names[camera] << ": " << summary.detection_count << " detections ("
              << summary.merged_count << " merged) in " << controller.frames_done() << " frames; "
              << summary.threshold_explanation << " -> " << path << "\n";
  }
  if (name_in_project) {
    Project updated = project->project;
    updated.left_detections = paths[0];
    updated.right_detections = paths[1];
    WriteProject(project->path, updated);
    std::cout << "the project " << project->path << " now names them\n";
  }
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
