#pragma once

#include "app/cli/arg_parser.h"
#include "core/pipeline/reconstruction_run.h"

#include <string>
#include <vector>

namespace swarmtrack::cli {

// The reconstruction options of `swarmtrack reconstruct`, shared by every
// command that sets them (`project init` stores them in a project). The
// flags come from the options tables (core/project/options_json.h).
struct ReconstructionArgs {
  ReconstructionRunOptions run;  // the method and its options

  // Binds --method, --kinetic, --epipolar-threshold, ..., --expected-objects
  // and the other thresholds of the checks to `run`, with its
  // current values as the defaults (set `run` first, e.g. from a project,
  // and the flags given override it).
  void Bind(ArgParser* args);
  // The problems of `run` in words.
  std::vector<std::string> Resolve() const { return run.Validate(); }
  const char* method() const { return ReconstructionMethodName(run.method); }
};

}  // namespace swarmtrack::cli
