#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/project_args.h"
#include "core/base/error.h"
#include "core/evaluation/evaluation.h"
#include "core/io/atomic_file.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <optional>
#include <string>

namespace swarmtrack::cli {

int RunEvaluateCommand(int argc, char** argv) {
  EvaluationOptions options;
  std::string truth_path;
  std::string tracks_path;
  std::optional<std::string> json_path;
  std::string space = "auto";
  // With --project, the tracks and the ground truth the project names.
  const std::optional<ProjectArg> project = ReadProjectArg(argc, argv);
  std::string project_path;
  if (project) {
    truth_path = project->project.ground_truth;
    tracks_path = ProjectTracksPath(*project);
  }
  ArgParser args("evaluate",
                 "Score reconstructed tracks against ground truth: the paper's CT, CP, PR, "
                 "CLEAR-MOT and IDF1.");
  args.Add("--project", &project_path, "FILE",
           "a .swarmproj: its ground truth and tracks (the flags below override them)");
  args.Add("--truth", &truth_path, "FILE", "ground-truth tracks CSV (required without --project)");
  args.Add("--tracks", &tracks_path, "FILE", "reconstructed tracks CSV (required without --project)");
  args.Add("--kappa", &options.kappa, "M", "match threshold in world units (3D)");
  args.Add("--kappa-px", &options.kappa_px, "PX",
           "match threshold in pixels, on both images (image space)");
  args.AddChoice("--space", &space, {"auto", "world", "image"},
                 "distance: 3D, or the larger of the two image distances; auto = world when "
                 "every point has a 3D position");
  args.Add("--json", &json_path, "FILE", "also write every figure and per-track diagnosis");
  bool diagnose = false;
  args.AddFlag("--diagnose", &diagnose,
               "also print the ground-truth tracks by outcome (complete, switch, ghost frames, "
               "fragmented, partial, missed) with their missing frames");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  if (truth_path.empty() || tracks_path.empty()) {
    if (project && truth_path.empty()) {
      std::cerr << "swarmtrack evaluate: " << project->path
                << ": the project names no ground truth; give --truth\n";
    } else {
      std::cerr << "swarmtrack evaluate: give --truth and --tracks, or --project\n";
    }
    return kExitUsage;
  }
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    for (const std::string& problem :
         args.NameOptions(problems, [&] { return options.Validate(); })) {
      std::cerr << "swarmtrack evaluate: " << problem << "\n";
    }
    return kExitUsage;
  }
  const TrackSet truth = ReadTracksForEvaluation(truth_path);
  const TrackSet tracks = ReadTracksForEvaluation(tracks_path);
  if (space == "auto") {
    options.space = ChooseEvaluationSpace(truth, tracks);
  } else {
    options.space = space == "world" ? EvaluationSpace::kWorld : EvaluationSpace::kImage;
  }
  const EvaluationResult result = Evaluate(truth, tracks, options);
  std::cout << FormatEvaluationSummary(result) << "\n\n" << FormatEvaluationTable(result);
  if (diagnose) std::cout << "\n" << FormatTruthDiagnosisTable(result);
  if (json_path) {
    const nlohmann::json json = EvaluationToJson(result);
    WriteFileAtomically(*json_path, [&](std::ostream& out) { out << json.dump(2) << "\n"; });
  }
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
