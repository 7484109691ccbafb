#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/detection_args.h"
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
  DetectionArgs detection;
  std::string left_path;
  std::string right_path;
  std::string rig_path;
  std::string out_dir;

  ArgParser args("detect",
                 "Detect blobs in two synchronized videos or image folders; writes "
                 "DIR/left.csv and DIR/right.csv.");
  args.Required("--left", &left_path, "PATH", "left video (.avi .mp4 .mkv .mov) or image folder");
  args.Required("--right", &right_path, "PATH", "right video or image folder");
  args.Add("--rig", &rig_path, "FILE", "rig file: the image sizes must match its cameras");
  args.Required("--out", &out_dir, "DIR", "output folder (created if missing)");
  detection.Bind(&args);
  args.SetEpilog(
      "Detection frame indices are synchronized indices: row frame f of left.csv is\n"
      "file frame f + left offset. Progress is shown when stderr is a terminal;\n"
      "Ctrl-C stops after the frames in flight and writes nothing.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  const std::vector<std::string> problems = detection.Resolve();
  if (!problems.empty()) {
    return PrintProblems(args.NameOptions(problems, [&] { return detection.Resolve(); }));
  }

  StereoSource stereo = OpenStereo(detection, left_path, right_path, "detect");
  if (!rig_path.empty()) {
    const StereoRig rig = ReadRig(rig_path);
    CheckRigFitsImages(rig, rig_path, &stereo.left(), &stereo.right());
  }

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw Error(ErrorCode::kIo, "cannot create the output folder: " + error.message(),
                {out_dir, 0, ""});
  }

  DetectionController controller(detection.options);
  const RunStatus status = RunDetection(&stereo, &controller, "detect");
  if (status == RunStatus::kCancelled) {
    std::cerr << "swarmtrack detect: cancelled after " << controller.frames_done()
              << " frames; nothing written\n";
    return kExitFailure;
  }

  const std::filesystem::path out(out_dir);
  const char* names[] = {"left", "right"};
  std::string paths[2];
  // Both files or neither: a failure on right.csv puts the old left.csv back.
  FileGroupReplacement files;
  for (int camera = 0; camera < 2; ++camera) {
    paths[camera] = (out / (std::string(names[camera]) + ".csv")).string();
    files.Keep(paths[camera]);
    WriteDetectionsCsv(paths[camera], controller.detections()[camera]);
  }
  files.Commit();
  for (int camera = 0; camera < 2; ++camera) {
    const std::string& path = paths[camera];
    const CameraDetectionSummary& summary = controller.summaries()[camera];
    std::cout << names[camera] << ": " << summary.detection_count << " detections ("
              << summary.merged_count << " merged) in " << controller.frames_done()
              << " frames; " << summary.threshold_explanation << " -> " << path << "\n";
  }
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
