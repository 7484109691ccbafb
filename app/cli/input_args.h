#pragma once

#include "app/cli/arg_parser.h"
#include "app/cli/detection_args.h"
#include "app/cli/project_args.h"

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack::cli {

// The input flags of the commands that read a rig and two cameras'
// detections or videos, or name them in a project: --rig, --left, --right,
// --left-video, --right-video.
struct InputArgs {
  std::string rig;                      // calibration file
  std::string left, right;              // detections CSVs
  std::string left_video, right_video;  // videos or image folders

  // Binds the five flags, with the current values as the defaults (set them
  // first, e.g. from a project). The help of --rig and --left-video says
  // what they are to the command.
  void Bind(ArgParser* args, const std::string& rig_help,
            const std::string& left_video_help = "the left video or image folder");
  // "--left and --right go together" (and the videos'), for a pair with one
  // path only.
  std::vector<std::string> UnpairedProblems() const;
};

// The input a run reads: two detections CSVs, or two videos (or image
// folders) to detect in first.
struct RunInput {
  bool videos = false;  // left and right are videos, else detections CSVs
  std::string rig, left, right;
  std::vector<std::string> problems;  // in words; empty when the run can start
};

// The input of `swarmtrack reconstruct`: the CSVs or the videos given, or
// with neither and a project, the project's detections, else its videos
// (`inputs` start from the project's rig). Without a project, --rig and
// an output (`has_out`) are required. With videos, the detection options'
// problems (named by flag, so `detection` is resolved); without, each
// detection flag given is one. `args` must have parsed the flags.
RunInput ResolveRunInput(ArgParser* args, const InputArgs& inputs,
                         const std::optional<ProjectArg>& project, bool has_out,
                         DetectionArgs* detection);

}  // namespace swarmtrack::cli
