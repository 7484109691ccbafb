#include "app/cli/reconstruction_args.h"

#include "app/cli/options_args.h"

namespace swarmtrack::cli {

void ReconstructionArgs::Bind(ArgParser* args) {
  BindOptionsTable(args, ReconstructionRunOptionsTable(), &run);  // --method
  BindOptionsTable(args, ReconstructionOptionsTable(), &run.joint);
  BindOptionsTable(args, RunCheckOptionsTable(), &run.checks);
}

}  // namespace swarmtrack::cli
