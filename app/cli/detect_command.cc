#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/calibration/rig_io.h"
#include "core/detection/detection_controller.h"
#include "core/io/detections.h"
#include "core/io/error.h"
#include "core/io/video_source.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>

namespace swarmtrack::cli {
namespace {

// Ctrl-C asks the controller to stop after the frames in flight.
std::atomic<StopToken*> interrupt_token{nullptr};
void RequestStopOnSignal(int) {
  if (StopToken* token = interrupt_token.load()) token->RequestStop();
}

// "\r" progress on a terminal; nothing when stderr is a file or a pipe.
class TerminalProgress {
 public:
  TerminalProgress() : enabled_(isatty(STDERR_FILENO) == 1) {}
  ~TerminalProgress() { Finish(); }

  void Report(const Progress& progress) {
    if (!enabled_) return;
    const int percent =
        progress.total > 0 ? static_cast<int>(100 * progress.done / progress.total) : 0;
    if (progress.stage == stage_ && percent == percent_ && progress.done != progress.total) return;
    stage_ = progress.stage;
    percent_ = percent;
    // "\033[K" clears what a longer previous line left behind.
    std::cerr << "\r" << progress.stage << ": " << progress.done << "/" << progress.total << " ("
              << percent << "%)\033[K" << std::flush;
    shown_ = true;
  }

  void Finish() {
    if (shown_) std::cerr << "\n";
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::string stage_;
  int percent_ = -1;
};

int PrintProblems(const std::vector<std::string>& problems) {
  for (const std::string& problem : problems) std::cerr << "swarmtrack detect: " << problem << "\n";
  return kExitUsage;
}

}  // namespace

int RunDetectCommand(int argc, char** argv) {
  DetectionOptions options;
  FrameSourceOptions left_source;
  FrameSourceOptions right_source;
  std::string left_path;
  std::string right_path;
  std::string rig_path;
  std::string out_dir;
  std::string polarity = PolarityName(options.polarity);
  double threshold = 0;
  bool no_merged = false;

  ArgParser args("detect",
                 "Detect blobs in two synchronized videos or image folders; writes "
                 "DIR/left.csv and DIR/right.csv.");
  args.Required("--left", &left_path, "PATH", "left video (.avi .mp4 .mkv .mov) or image folder");
  args.Required("--right", &right_path, "PATH", "right video or image folder");
  args.Add("--rig", &rig_path, "FILE", "rig file: the image sizes must match its cameras");
  args.Required("--out", &out_dir, "DIR", "output folder (created if missing)");
  args.Add("--first", &options.first_frame, "N", "first frame to process");
  args.Add("--last", &options.last_frame, "N", "last frame to process, inclusive (-1 = the end)");
  args.AddChoice("--polarity", &polarity, {"dark", "bright"},
                 "objects darker (dark) or brighter (bright) than the background");
  args.Add("--threshold", &threshold, "LEVELS",
           "absolute threshold in grey levels; 0 = automatic from the noise");
  args.Add("--noise-factor", &options.noise_factor, "K",
           "automatic threshold = K x robust noise sigma");
  args.Add("--background-frames", &options.background_frames, "N",
           "frames sampled over the sequence for the median background");
  args.Add("--opening", &options.opening_radius, "R",
           "morphological opening radius in pixels (0 = none)");
  args.Add("--min-area", &options.min_area, "PX", "smallest blob kept, pixels");
  args.Add("--max-area", &options.max_area, "PX", "largest blob kept, pixels");
  args.Add("--merged-factor", &options.merged_area_factor, "F",
           "blobs with area >= F x the typical area are marked merged");
  args.Add("--typical-area", &options.typical_area, "PX",
           "typical blob area for the merged test (0 = median of all blobs)");
  args.AddFlag("--no-merged", &no_merged, "do not mark merged blobs");
  args.Add("--left-offset", &left_source.frame_offset, "N",
           "leading left frames to skip, for synchronization");
  args.Add("--right-offset", &right_source.frame_offset, "N",
           "leading right frames to skip, for synchronization");
  args.Add("--cache-frames", &left_source.cache_frames, "N", "decoded frames cached per camera");
  args.SetEpilog(
      "Detection frame indices are synchronized indices: row frame f of left.csv is\n"
      "file frame f + left offset. Progress is shown when stderr is a terminal;\n"
      "Ctrl-C stops after the frames in flight and writes nothing.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  options.polarity = polarity == "bright" ? Polarity::kBrightOnDark : Polarity::kDarkOnBright;
  if (threshold != 0) {
    options.threshold_mode = ThresholdMode::kAbsolute;
    options.threshold = threshold;
  }
  options.mark_merged = !no_merged;
  right_source.cache_frames = left_source.cache_frames;
  std::vector<std::string> problems = options.Validate();
  for (const auto& problem : left_source.Validate()) problems.push_back("left: " + problem);
  for (const auto& problem : right_source.Validate()) problems.push_back("right: " + problem);
  if (!problems.empty()) return PrintProblems(problems);

  StereoSource stereo(OpenFrameSource(left_path, left_source),
                      OpenFrameSource(right_path, right_source));
  for (const std::string& warning : stereo.warnings()) {
    std::cerr << "swarmtrack detect: warning: " << warning << "\n";
  }
  if (!rig_path.empty()) {
    const StereoRig rig = ReadRig(rig_path);
    stereo.CheckImageSizes({rig.left.width, rig.left.height}, {rig.right.width, rig.right.height},
                           rig_path);
  }

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw Error(ErrorCode::kIo, "cannot create the output folder: " + error.message(),
                {out_dir, 0, ""});
  }

  TerminalProgress progress;
  StopToken stop;
  interrupt_token = &stop;
  const auto previous_handler = std::signal(SIGINT, RequestStopOnSignal);
  DetectionController controller(options);
  controller.SetStopToken(stop);
  controller.SetProgressCallback([&](const Progress& report) { progress.Report(report); });
  const RunStatus status = controller.Run(stereo);
  std::signal(SIGINT, previous_handler);
  interrupt_token = nullptr;
  progress.Finish();

  if (status == RunStatus::kCancelled) {
    std::cerr << "swarmtrack detect: cancelled after " << controller.frames_done()
              << " frames; nothing written\n";
    return kExitFailure;
  }
  if (status == RunStatus::kFailed) throw *controller.error();

  const std::filesystem::path out(out_dir);
  const char* names[] = {"left", "right"};
  for (int camera = 0; camera < 2; ++camera) {
    const std::string path = (out / (std::string(names[camera]) + ".csv")).string();
    WriteDetectionsCsv(path, controller.detections()[camera]);
    const CameraDetectionSummary& summary = controller.summaries()[camera];
    std::cout << names[camera] << ": " << summary.detection_count << " detections ("
              << summary.merged_count << " merged) in " << controller.frames_done()
              << " frames; noise sigma " << summary.noise_sigma << ", threshold "
              << summary.threshold << " grey levels -> " << path << "\n";
  }
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
