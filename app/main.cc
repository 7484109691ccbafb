// swarmtrack: the GUI without a subcommand, the command line with one.
#include "app/cli/commands.h"

#include <cstring>
#include <iostream>
#include <string>
#ifndef SWARMTRACK_WITHOUT_GUI
#include "app/bench_plots.h"
#include "app/cli/bench_command.h"
#include "app/gui_main.h"
#endif
#include "app/version.h"

namespace {

void PrintHelp() {
  std::cout << "Usage: swarmtrack [GUI options]\n"
               "       swarmtrack <command> [options]\n\n"
               "Without a command, opens the SwarmTrack window.\n\nCommands:\n";
  for (const auto& command : swarmtrack::cli::Commands()) {
    std::string name = command.name;
    name.resize(14, ' ');
    std::cout << "  " << name << command.summary << "\n";
  }
  std::cout << "\nRun 'swarmtrack <command> --help' for a command's options.\n"
               "GUI options: --open-demo, --reconstruct-demo, --project FILE, --lang NAME,\n"
               "--exit-after MS; --help-gui lists them all.\n";
}

}  // namespace

int main(int argc, char** argv) {
#ifndef SWARMTRACK_WITHOUT_GUI
  swarmtrack::cli::SetBenchPlotter(&swarmtrack::RenderBenchPlots);
#endif
  if (argc > 1) {
    const std::string first = argv[1];
    if (const auto* command = swarmtrack::cli::FindCommand(first)) {
      return swarmtrack::cli::RunCommand(*command, argc - 1, argv + 1);
    }
    if (first == "-h" || first == "--help" || first == "help") {
      PrintHelp();
      return 0;
    }
    if (first == "--version") {
      std::cout << "swarmtrack " << swarmtrack::kSwarmTrackVersion << "\n";
      return 0;
    }
    if (first == "--help-gui") {
      argv[1] = const_cast<char*>("--help");
    } else if (first[0] != '-') {
      std::cerr << "swarmtrack: unknown command '" << first << "'. Try 'swarmtrack --help'.\n";
      return 2;
    }
  }
#ifdef SWARMTRACK_WITHOUT_GUI
  std::cerr << "swarmtrack: this build has no GUI; use a command (swarmtrack --help).\n";
  return 2;
#else
  return swarmtrack::RunGui(argc, argv);
#endif
}
