#include "app/cli/project_args.h"

namespace swarmtrack::cli {

std::optional<ProjectArg> ReadProjectArg(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string path;
    if (arg == "--project" && i + 1 < argc) {
      path = argv[i + 1];
    } else if (arg.rfind("--project=", 0) == 0) {
      path = arg.substr(10);
    } else {
      continue;
    }
    return ProjectArg{path, ReadProject(path)};
  }
  return std::nullopt;
}

std::string ProjectTracksPath(const ProjectArg& project) {
  if (!project.project.tracks.empty()) return project.project.tracks;
  return ProjectSidecarPath(project.path, ProjectSidecar::kTracks);
}

}  // namespace swarmtrack::cli
