#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/project_args.h"
#include "core/calibration/rig_io.h"
#include "core/evaluation/evaluation.h"
#include "core/evaluation/review_scoring.h"
#include "core/io/atomic_file.h"
#include "core/tracks/review_queue.h"
#include "core/tracks/tracks_csv.h"

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

namespace swarmtrack::cli {

// The command-line twin of the GUI's review queue (Tools > Review Queue):
// the same BuildReviewQueue with its default thresholds; with --truth, how
// well it points at the known errors (ScoreReviewQueue).
int RunReviewCommand(int argc, char** argv) {
  const std::optional<ProjectArg> project = ReadProjectArg(argc, argv);
  std::string project_path, tracks_path, truth_path;
  std::optional<std::string> rig_path, calibration_csv;
  int list = 20;
  int top = 100;
  int window = 5;
  ReviewOptions options;
  EvaluationOptions evaluation_options;
  if (project) {
    tracks_path = ProjectTracksPath(*project);
    truth_path = project->project.ground_truth;
    if (!project->project.rig.empty()) rig_path = project->project.rig;
  }
  ArgParser args("review",
                 "The review queue: the places most likely to hold a tracking error, best "
                 "first, as the GUI's review dock lists them. With --truth, its precision and "
                 "recall against the errors that `evaluate --diagnose` finds.");
  args.Add("--project", &project_path, "FILE",
           "a .swarmproj: its tracks, rig and ground truth (the flags below override them)");
  args.Add("--tracks", &tracks_path, "FILE", "tracks CSV (required without --project)");
  args.Add("--rig", &rig_path, "FILE",
           "calibration: image borders, reprojection errors and the world unit");
  args.Add("--truth", &truth_path, "FILE", "ground truth: score the queue against its errors");
  args.Add("--list", &list, "N", "print the first N places (0 = none, -1 = all)");
  args.Add("--top", &top, "K", "with --truth: precision and recall of the first K places");
  args.Add("--window", &window, "FRAMES",
           "with --truth: a place covers an error this many frames away");
  args.Add("--kappa", &evaluation_options.kappa, "M", "with --truth: match threshold (world)");
  args.Add("--min-score", &options.min_score, "P",
           "leave out places whose error probability is below P (0..1)");
  args.Add("--calibration-csv", &calibration_csv, "FILE",
           "with --truth: write places and places at an error per kind and bin of the score's "
           "table, over every place (also those below --min-score); bench/review_queue.sh sums "
           "them over the training seeds");
  bool missed = false;
  args.AddFlag("--missed", &missed,
               "with --truth: list the truth tracks with an error that the top K miss");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;
  if (tracks_path.empty()) {
    std::cerr << "swarmtrack review: --tracks is required (or give --project)\n";
    return kExitUsage;
  }
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    for (const std::string& problem : problems)
      std::cerr << "swarmtrack review: " << problem << "\n";
    return kExitUsage;
  }
  std::optional<StereoRig> rig;
  if (rig_path) rig = ReadRig(*rig_path);
  const TrackSet tracks = ReadTracksCsv(tracks_path);
  const std::vector<ReviewItem> queue = BuildReviewQueue(tracks, rig ? &*rig : nullptr, options);

  std::cout << queue.size() << " places for " << tracks.size() << " tracks\n";
  const size_t shown = list < 0 ? queue.size() : std::min(queue.size(), static_cast<size_t>(list));
  for (size_t rank = 0; rank < shown; ++rank) {
    const ReviewItem& item = queue[rank];
    std::printf("%4zu  %3.0f %%  %-18s %s\n", rank + 1, item.score * 100, ReviewKindName(item.kind),
                item.description.c_str());
  }
  std::fflush(stdout);
  if (truth_path.empty()) return kExitSuccess;

  const TrackSet truth = ReadTracksForEvaluation(truth_path);
  evaluation_options.space = ChooseEvaluationSpace(truth, tracks);
  const EvaluationResult evaluation = Evaluate(truth, tracks, evaluation_options);
  const ReviewQueueScore score = ScoreReviewQueue(queue, tracks, truth, evaluation, top, window);
  std::cout << "\n" << FormatReviewQueueScore(score);
  if (missed) {
    for (const ReviewQueueScore::Error& error : score.errors) {
      if (error.first_rank > 0 && error.first_rank <= top) continue;
      std::cout << "not in the top " << top << ": truth " << error.truth_id << " ("
                << TruthOutcomeName(error.outcome) << "), "
                << (error.first_rank > 0 ? "first at place " + std::to_string(error.first_rank)
                                         : std::string("in no place"))
                << "\n";
    }
  }
  if (calibration_csv) {
    // Every place, whatever its current probability, so that the table does
    // not depend on the --min-score it sets.
    ReviewOptions all = options;
    all.min_score = 0;
    const ReviewQueueScore every =
        ScoreReviewQueue(BuildReviewQueue(tracks, rig ? &*rig : nullptr, all), tracks, truth,
                         evaluation, top, window);
    WriteFileAtomically(*calibration_csv, [&](std::ostream& out) {
      out << "kind,upper,places,at_error\n";
      for (const ReviewQueueScore::Bin& bin : every.bins) {
        out << ReviewKindName(bin.kind) << "," << bin.upper << "," << bin.places << ","
            << bin.at_error << "\n";
      }
    });
  }
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
