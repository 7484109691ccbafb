#include <iostream>

#include <opencv2/core/version.hpp>

#include <Eigen/Core>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/version.h"

namespace swarmtrack::cli {

int RunVersionCommand(int argc, char** argv) {
  ArgParser args("version", "Print the versions of SwarmTrack and of the libraries it was built with.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;
  std::cout << "SwarmTrack " << kSwarmTrackVersion << "\n"
            << "OpenCV " << CV_VERSION << "\n"
            << "Eigen " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.'
            << EIGEN_MINOR_VERSION << "\n";
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
