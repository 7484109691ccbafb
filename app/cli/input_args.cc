#include "app/cli/input_args.h"

namespace swarmtrack::cli {
namespace {

const char* const kUnpairedDetections = "--left and --right go together";
const char* const kUnpairedVideos = "--left-video and --right-video go together";

}  // namespace

void InputArgs::Bind(ArgParser* args, const std::string& rig_help,
                     const std::string& left_video_help) {
  args->Add("--rig", &rig, "FILE", rig_help);
  args->Add("--left", &left, "CSV", "left camera detections");
  args->Add("--right", &right, "CSV", "right camera detections");
  args->Add("--left-video", &left_video, "PATH", left_video_help);
  args->Add("--right-video", &right_video, "PATH", "the right video or image folder");
}

std::vector<std::string> InputArgs::UnpairedProblems() const {
  std::vector<std::string> problems;
  if (left.empty() != right.empty()) problems.push_back(kUnpairedDetections);
  if (left_video.empty() != right_video.empty()) problems.push_back(kUnpairedVideos);
  return problems;
}

RunInput ResolveRunInput(ArgParser* args, const InputArgs& inputs,
                         const std::optional<ProjectArg>& project, bool has_out,
                         DetectionArgs* detection) {
  RunInput input;
  input.rig = inputs.rig;
  std::vector<std::string>& problems = input.problems;
  bool csv_input = args->Given("--left") || args->Given("--right");
  bool video_input = args->Given("--left-video") || args->Given("--right-video");
  std::string left = inputs.left, right = inputs.right;
  std::string left_video = inputs.left_video, right_video = inputs.right_video;
  if (project && !csv_input && !video_input) {
    const Project& p = project->project;
    if (!p.left_detections.empty() && !p.right_detections.empty()) {
      left = p.left_detections;
      right = p.right_detections;
      csv_input = true;
    } else if (!p.left.path.empty() && !p.right.path.empty()) {
      left_video = p.left.path;
      right_video = p.right.path;
      video_input = true;
    } else {
      problems.push_back(project->path +
                         ": the project names neither both cameras' detections nor both "
                         "videos; give --left and --right");
    }
  }
  if (!project) {
    if (input.rig.empty()) problems.push_back("--rig is required (or give --project)");
    if (!has_out) problems.push_back("--out is required (or give --project)");
  } else if (input.rig.empty()) {
    problems.push_back(project->path + ": the project names no calibration; give --rig");
  }
  // Which input, only once the rest is known to be there.
  if (problems.empty()) {
    if (csv_input == video_input) {
      problems.push_back("give either --left and --right, or --left-video and --right-video");
    } else if (csv_input && (left.empty() || right.empty())) {
      problems.push_back(kUnpairedDetections);
    } else if (video_input && (left_video.empty() || right_video.empty())) {
      problems.push_back(kUnpairedVideos);
    }
  }
  if (video_input) {
    const auto validate = [detection] { return detection->Resolve(); };
    for (const std::string& problem : args->NameOptions(validate(), validate)) {
      problems.push_back(problem);
    }
  } else {
    for (const std::string& name : detection->GivenFlags(*args)) {
      problems.push_back(name + " needs --left-video and --right-video");
    }
  }
  input.videos = video_input;
  input.left = video_input ? left_video : left;
  input.right = video_input ? right_video : right;
  return input;
}

}  // namespace swarmtrack::cli
