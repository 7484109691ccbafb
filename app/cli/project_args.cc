#include "app/cli/project_args.h"

#include <filesystem>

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
  const std::filesystem::path file = std::filesystem::absolute(project.path);
  return (file.parent_path() / (file.stem().string() + ".tracks.csv")).string();
}

}  // namespace swarmtrack::cli
