#pragma once

#include "app/cli/arg_parser.h"
#include "core/pipeline/reconstruction_run.h"

#include <string>
#include <vector>

namespace swarmtrack::cli {

// The reconstruction options of `swarmtrack reconstruct`, shared by every
// command that sets them (`project init` stores them in a project).
struct ReconstructionArgs {
  ReconstructionRunOptions run;  // the method and its options
  std::string method;            // "joint", "rt", "tr", "trs"
  std::string kinetic;           // "nn", "sm", "imnn", "imsm"
  std::string sharing;           // "any", "merged", "none"
  bool no_smoothing = false;     // keep each point's own triangulation

  // Binds --method, --kinetic, --epipolar-threshold, ... to the fields, with
  // the current values of `run` as the defaults (set `run` first, e.g. from a
  // project, and the flags given override it).
  void Bind(ArgParser* args);
  // Applies the words and flags to `run`; returns the problems in words.
  std::vector<std::string> Resolve();
};

}  // namespace swarmtrack::cli
