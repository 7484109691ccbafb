#pragma once

#include "app/cli/arg_parser.h"
#include "core/detection/detection_controller.h"
#include "core/io/video_source.h"

#include <string>
#include <vector>

namespace swarmtrack::cli {

// The detection options of `swarmtrack detect`, shared by every command that
// detects blobs in two videos (or image folders) before it goes on.
struct DetectionArgs {
  DetectionOptions options;             // the detector's options
  FrameSourceOptions left_source;       // left offset and frame cache
  FrameSourceOptions right_source;      // right offset (the cache follows the left)
  double threshold = 0;                 // absolute threshold in grey levels; 0 = automatic
  std::vector<std::string> flag_names;  // the options Bind() registered

  // Binds --first, --last, --polarity, ... (the flags of the detection options
  // table, core/project/options_json.h), --threshold and the sources' options.
  void Bind(ArgParser* args);
  // The options of Bind() that appeared on the command line.
  std::vector<std::string> GivenFlags(const ArgParser& args) const;
  // Applies the words and flags to `options`; returns the problems in words.
  std::vector<std::string> Resolve();
};

// Opens the two videos or image folders with the args' source options and
// prints their warnings, prefixed with "swarmtrack <command>".
StereoSource OpenStereo(const DetectionArgs& args, const std::string& left_path,
                        const std::string& right_path, const std::string& command);

// Detects in both cameras with progress on a terminal (stderr) and Ctrl-C as
// a stop request. Prints a warning per skipped frame (the first few, then
// their count), prefixed with "swarmtrack <command>". Returns kSuccess or
// kCancelled; throws the controller's error when it failed.
RunStatus RunDetection(StereoSource* stereo, DetectionController* controller,
                       const std::string& command);

}  // namespace swarmtrack::cli
