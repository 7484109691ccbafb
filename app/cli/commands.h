#pragma once

#include <string>
#include <vector>

namespace swarmtrack::cli {

// One swarmtrack subcommand: a thin layer over a tested core function.
struct Command {
  const char* name;
  const char* summary;
  // argv[0] is the subcommand name; returns the process exit code.
  int (*run)(int argc, char** argv);
};

// All subcommands, in the order `swarmtrack --help` lists them.
const std::vector<Command>& Commands();
const Command* FindCommand(const std::string& name);

// Runs argv[0] as a subcommand. Errors escaping the command are printed and
// turned into exit codes (2 for bad input, 1 for failures).
int RunCommand(const Command& command, int argc, char** argv);

// The subcommands. Each lives in <name>_command.cc.
int RunVersionCommand(int argc, char** argv);
int RunSimulateCommand(int argc, char** argv);
int RunEvaluateCommand(int argc, char** argv);
int RunDetectCommand(int argc, char** argv);
int RunReconstructCommand(int argc, char** argv);
int RunExportCommand(int argc, char** argv);
int RunBenchCommand(int argc, char** argv);
int RunDemoCommand(int argc, char** argv);
int RunCalibrateCommand(int argc, char** argv);
int RunCheckScaleCommand(int argc, char** argv);
int RunProjectCommand(int argc, char** argv);
int RunReviewCommand(int argc, char** argv);

}  // namespace swarmtrack::cli
