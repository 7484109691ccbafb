#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/detection_args.h"
#include "app/cli/input_args.h"
#include "app/cli/reconstruction_args.h"
#include "app/version.h"
#include "core/base/error.h"
#include "core/project/options_json.h"
#include "core/project/project.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <string>

namespace swarmtrack::cli {
namespace {

std::string Absolute(const std::string& path) {
  return path.empty() ? path : std::filesystem::absolute(path).lexically_normal().string();
}

int PrintProblems(const std::vector<std::string>& problems) {
  for (const std::string& problem : problems) {
    std::cerr << "swarmtrack project init: " << problem << "\n";
  }
  return kExitUsage;
}

int RunInit(int argc, char** argv) {
  Project project;
  std::string out_path, tracks, truth;
  InputArgs inputs;
  bool force = false;
  DetectionArgs detection;
  ReconstructionArgs reconstruction;
  ArgParser args("project init",
                 "Write a new project (.swarmproj) from a calibration, detections or videos, and "
                 "the options of `swarmtrack detect` and `swarmtrack reconstruct`. Every file it "
                 "names is read and checked first.");
  args.Required("--out", &out_path, "FILE", "the project file to write (.swarmproj)");
  inputs.Bind(&args, "calibration (any format `swarmtrack reconstruct` reads)");
  args.Add("--tracks", &tracks, "CSV",
           "tracks file of the project (default: none; `reconstruct --project` then writes "
           "<name>.tracks.csv beside the project)");
  args.Add("--truth", &truth, "CSV", "ground-truth tracks, for evaluation");
  args.AddFlag("--force", &force, "replace an existing project file");
  reconstruction.Bind(&args);
  detection.Bind(&args);
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  std::vector<std::string> problems = inputs.UnpairedProblems();
  if (!force && std::filesystem::exists(out_path)) {
    problems.push_back(out_path + " exists; give --force to replace it");
  }
  const auto validate = [&] {
    std::vector<std::string> found = reconstruction.Resolve();
    for (const std::string& problem : detection.Resolve()) found.push_back(problem);
    return found;
  };
  for (const std::string& problem : args.NameOptions(validate(), validate)) {
    problems.push_back(problem);
  }
  if (!problems.empty()) return PrintProblems(problems);

  project.rig = Absolute(inputs.rig);
  project.left_detections = Absolute(inputs.left);
  project.right_detections = Absolute(inputs.right);
  project.left.path = Absolute(inputs.left_video);
  project.right.path = Absolute(inputs.right_video);
  project.left.frame_offset = detection.left_source.frame_offset;
  project.right.frame_offset = detection.right_source.frame_offset;
  project.tracks = Absolute(tracks);
  project.ground_truth = Absolute(truth);
  project.detection = detection.options;
  project.reconstruction = reconstruction.run;
  project.software_version = kSwarmTrackVersion;
  // All or nothing: every file is read as the GUI would open the project.
  const ProjectData data = LoadProjectData(project);
  if (data.rig_mismatch) {
    std::cerr << "swarmtrack project init: warning: " << data.rig_mismatch->what()
              << " (the GUI opens the project read-only until the calibration is replaced)\n";
  }
  WriteProject(out_path, project);
  std::cout << "wrote " << out_path << "\n";
  return kExitSuccess;
}

// "key = value" lines for every option, nested keys joined with dots.
void PrintOptions(const std::string& prefix, const nlohmann::ordered_json& object) {
  for (const auto& [key, value] : object.items()) {
    if (value.is_object()) {
      PrintOptions(prefix + key + ".", value);
    } else {
      std::cout << "  " << prefix << key << " = "
                << (value.is_string() ? value.get<std::string>() : value.dump()) << "\n";
    }
  }
}

int RunShow(int argc, char** argv) {
  std::string path;
  ArgParser args("project show", "Print a project's files and every option it holds.");
  args.Required("--project", &path, "FILE", "the project file (.swarmproj)");
  // `swarmtrack project show P` too: a lone path is the project.
  std::vector<char*> rewritten(argv, argv + argc);
  std::string flag = "--project";
  if (argc == 2 && std::string(argv[1]).rfind("-", 0) != 0) {
    rewritten = {argv[0], flag.data(), argv[1]};
  }
  if (auto exit_code = args.Parse(static_cast<int>(rewritten.size()), rewritten.data(), std::cout,
                                  std::cerr)) {
    return *exit_code;
  }
  const Project project = ReadProject(path);
  const auto line = [](const char* name, const std::string& value) {
    std::cout << "  " << name << " = " << (value.empty() ? "(none)" : value) << "\n";
  };
  std::cout << "project " << path << " (written by SwarmTrack "
            << (project.software_version.empty() ? "?" : project.software_version) << ")\n"
            << "files:\n";
  line("rig", project.rig);
  line("left_video", project.left.path);
  std::cout << "  left_frame_offset = " << project.left.frame_offset << "\n";
  line("right_video", project.right.path);
  std::cout << "  right_frame_offset = " << project.right.frame_offset << "\n";
  line("left_detections", project.left_detections);
  line("right_detections", project.right_detections);
  line("tracks", project.tracks);
  line("ground_truth", project.ground_truth);
  std::cout << "options:\n";
  PrintOptions("detection.", DetectionOptionsTable().ToJson(project.detection));
  PrintOptions("reconstruction.", ReconstructionRunOptionsTable().ToJson(project.reconstruction));
  return kExitSuccess;
}

}  // namespace

int RunProjectCommand(int argc, char** argv) {
  const std::string usage =
      "Usage: swarmtrack project init --out P.swarmproj [--rig R] [--left L --right R2]\n"
      "                              [--left-video V --right-video V2] [options]\n"
      "       swarmtrack project show P.swarmproj\n"
      "Projects are the contract between the GUI and the command line: `reconstruct`\n"
      "and `evaluate` take --project P. See `swarmtrack project init --help`.\n";
  if (argc < 2) {
    std::cerr << usage;
    return kExitUsage;
  }
  const std::string action = argv[1];
  if (action == "-h" || action == "--help") {
    std::cout << usage;
    return kExitSuccess;
  }
  if (action == "init") return RunInit(argc - 1, argv + 1);
  if (action == "show") return RunShow(argc - 1, argv + 1);
  std::cerr << "swarmtrack project: unknown action '" << action << "' (init or show)\n" << usage;
  return kExitUsage;
}

}  // namespace swarmtrack::cli
