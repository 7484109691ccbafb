#include "app/cli/detection_args.h"

#include "app/cli/terminal_progress.h"
#include "core/base/error.h"

#include <algorithm>
#include <iostream>

namespace swarmtrack::cli {

void DetectionArgs::Bind(ArgParser* args) {
  flag_names.clear();
  const auto named = [this](const char* name) {
    flag_names.push_back(name);
    return name;
  };
  // The words and flags start from `options` (a project's, or the defaults).
  polarity = PolarityName(options.polarity);
  threshold = options.threshold_mode == ThresholdMode::kAbsolute ? options.threshold : 0;
  no_merged = !options.mark_merged;
  args->Add(named("--first"), &options.first_frame, "N", "first frame to process");
  args->Add(named("--last"), &options.last_frame, "N",
            "last frame to process, inclusive (-1 = the end)");
  args->AddChoice(named("--polarity"), &polarity, {"dark", "bright"},
                  "objects darker (dark) or brighter (bright) than the background");
  args->Add(named("--threshold"), &threshold, "LEVELS",
            "absolute threshold in grey levels; 0 = automatic from the noise");
  args->Add(named("--noise-factor"), &options.noise_factor, "K",
            "automatic threshold = K x robust noise sigma");
  args->Add(named("--background-frames"), &options.background_frames, "N",
            "frames sampled over the sequence for the median background");
  args->Add(named("--opening"), &options.opening_radius, "R",
            "morphological opening radius in pixels (0 = none)");
  args->Add(named("--min-area"), &options.min_area, "PX", "smallest blob kept, pixels");
  args->Add(named("--max-area"), &options.max_area, "PX", "largest blob kept, pixels");
  args->Add(named("--merged-factor"), &options.merged_area_factor, "F",
            "blobs with area >= F x the typical area are marked merged");
  args->Add(named("--typical-area"), &options.typical_area, "PX",
            "typical blob area for the merged test (0 = median of all blobs)");
  args->AddFlag(named("--no-merged"), &no_merged, "do not mark merged blobs");
  bad_frames = BadFramePolicyName(options.bad_frames);
  args->AddChoice(named("--bad-frames"), &bad_frames, {"fail", "skip"},
                  "a frame that cannot be read (corrupt, video ends early): fail, or skip it "
                  "with a warning (no detections in that camera's frame)");
  args->Add(named("--left-offset"), &left_source.frame_offset, "N",
            "leading left frames to skip, for synchronization");
  args->Add(named("--right-offset"), &right_source.frame_offset, "N",
            "leading right frames to skip, for synchronization");
  args->Add(named("--cache-frames"), &left_source.cache_frames, "N",
            "decoded frames cached per camera");
}

std::vector<std::string> DetectionArgs::GivenFlags(const ArgParser& args) const {
  std::vector<std::string> given;
  for (const std::string& name : flag_names) {
    if (args.Given(name)) given.push_back(name);
  }
  return given;
}

std::vector<std::string> DetectionArgs::Resolve() {
  options.polarity = polarity == "bright" ? Polarity::kBrightOnDark : Polarity::kDarkOnBright;
  // Both ways, so that ArgParser::NameOptions can resolve again.
  options.threshold_mode = threshold != 0 ? ThresholdMode::kAbsolute : ThresholdMode::kAutomatic;
  if (threshold != 0) options.threshold = threshold;
  options.mark_merged = !no_merged;
  options.bad_frames = bad_frames == "skip" ? BadFramePolicy::kSkip : BadFramePolicy::kFail;
  right_source.cache_frames = left_source.cache_frames;
  std::vector<std::string> problems = options.Validate();
  for (const auto& problem : left_source.Validate()) problems.push_back("left: " + problem);
  for (const auto& problem : right_source.Validate()) problems.push_back("right: " + problem);
  return problems;
}

StereoSource OpenStereo(const DetectionArgs& args, const std::string& left_path,
                        const std::string& right_path, const std::string& command) {
  StereoSource stereo(OpenFrameSource(left_path, args.left_source),
                      OpenFrameSource(right_path, args.right_source));
  for (const std::string& warning : stereo.warnings()) {
    std::cerr << "swarmtrack " << command << ": warning: " << warning << "\n";
  }
  return stereo;
}

RunStatus RunDetection(StereoSource* stereo, DetectionController* controller,
                       const std::string& command) {
  TerminalProgress progress;
  StopToken stop;
  RunStatus status;
  {
    const ScopedInterruptStop interrupt(stop);
    controller->SetStopToken(stop);
    controller->SetProgressCallback([&](const Progress& report) { progress.Report(report); });
    status = controller->Run(*stereo);
  }
  progress.Finish();
  if (status == RunStatus::kFailed) throw *controller->error();
  // A video that ends early skips every later frame: show the first few.
  constexpr size_t kShown = 10;
  const std::vector<SkippedFrame>& skipped = controller->skipped_frames();
  for (size_t k = 0; k < std::min(skipped.size(), kShown); ++k) {
    std::cerr << "swarmtrack " << command << ": warning: skipped " << skipped[k].reason << "\n";
  }
  if (skipped.size() > kShown) {
    std::cerr << "swarmtrack " << command << ": warning: skipped " << skipped.size() - kShown
              << " more unreadable frames (" << skipped.size() << " in all)\n";
  }
  return status;
}

}  // namespace swarmtrack::cli
