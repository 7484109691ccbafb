#include "app/cli/detection_args.h"

#include "app/cli/options_args.h"
#include "app/cli/terminal_progress.h"
#include "core/base/error.h"

#include <algorithm>
#include <iostream>

namespace swarmtrack::cli {

void DetectionArgs::Bind(ArgParser* args) {
  flag_names = BindOptionsTable(args, DetectionOptionsTable(), &options);
  // One flag for two fields: a level sets the absolute threshold, 0 the
  // automatic one (the words start from `options`: a project's, or the defaults).
  threshold = options.threshold_mode == ThresholdMode::kAbsolute ? options.threshold : 0;
  const auto named = [this](const char* name) {
    flag_names.push_back(name);
    return name;
  };
  args->Add(named("--threshold"), &threshold, "LEVELS",
            "absolute threshold in grey levels; 0 = automatic from the noise");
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
  // Both ways, so that ArgParser::NameOptions can resolve again.
  options.threshold_mode = threshold != 0 ? ThresholdMode::kAbsolute : ThresholdMode::kAutomatic;
  if (threshold != 0) options.threshold = threshold;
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
