#pragma once

#include "core/project/project.h"

#include <optional>
#include <string>

namespace swarmtrack::cli {

// The project a command is pointed at with --project P (or --project=P),
// read before the other options are bound, so that they default to the
// project's and the flags given override it for this run. nullopt without
// --project. Throws the reader's located Error for a bad project file.
struct ProjectArg {
  std::string path;  // as given
  Project project;   // paths absolute
};
std::optional<ProjectArg> ReadProjectArg(int argc, char** argv);

// Where a command writes the project's tracks: the tracks file it names, or
// <folder>/<name>.tracks.csv beside it (as File > Save Project does).
std::string ProjectTracksPath(const ProjectArg& project);

}  // namespace swarmtrack::cli
