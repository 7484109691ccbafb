#pragma once

#include "core/tracks/track_set.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// Where distances between a reconstructed point and a ground-truth point are
// measured.
enum class EvaluationSpace {
  kWorld,  // 3D Euclidean distance of `position` (world units)
  kImage,  // pixels: the LARGER of the left-image and right-image distances
};

const char* EvaluationSpaceName(EvaluationSpace space);  // "world" / "image"

struct EvaluationOptions {
  // Distance used for every metric.
  EvaluationSpace space = EvaluationSpace::kWorld;
  // Match threshold in world units for kWorld: 1.5 object diameters (protocol).
  double kappa = 0.015;
  // Match threshold in pixels for kImage, applied to both views (max distance).
  double kappa_px = 3.0;

  // The threshold of the chosen space.
  double Threshold() const { return space == EvaluationSpace::kWorld ? kappa : kappa_px; }
  std::vector<std::string> Validate() const;
};

// kWorld when every point of both sets has a 3D position, else kImage.
EvaluationSpace ChooseEvaluationSpace(const TrackSet& truth, const TrackSet& tracks);

// What a reconstructed track is, by the paper's definitions.
enum class TrackVerdict {
  kComplete,   // correct, and its frames are exactly its ground truth's frames
  kCorrect,    // within kappa of one ground-truth track on every frame, incomplete
  kDuplicate,  // would be correct, but some of its frames were already credited
  kFalse,      // no ground-truth track is within kappa on all of its frames
};

const char* TrackVerdictName(TrackVerdict verdict);

// What goes wrong with a track that is not correct, in words a biologist
// uses: where the verdict says "false", this says whether the track jumps
// to another object, leaves its object for some frames, or never had one.
enum class TrackFault {
  kNone,       // complete or correct: on one object on every frame
  kDuplicate,  // on one object, on frames another track already holds (duplicate_of)
  kSwitch,     // on one object, then on another from fault_frame (switch_from -> switch_to)
  kStray,      // on one object, but near no object on stray_frames frames from fault_frame
  kGhost,      // near no object on any frame
};

const char* TrackFaultName(TrackFault fault);

// Per reconstructed track, for the GUI: which truth it follows, where it fails.
struct TrackDiagnosis {
  TrackId track_id = 0;                         // the reconstructed track
  std::optional<TrackId> truth_id;              // matched truth; for false tracks the truth
                                                // with most frames within kappa; none if 0
  TrackVerdict verdict = TrackVerdict::kFalse;  // the paper's verdict
  int64_t length = 0;                           // frames of the track
  int64_t matched_frames = 0;                   // frames within kappa of truth_id
  // First frame where the track is not credited: beyond kappa of truth_id,
  // truth_id absent, or (duplicates) already credited to another track.
  std::optional<FrameIndex> first_error_frame;
  double mean_distance = 0;  // over matched_frames, 0 when none
  int64_t truth_length = 0;  // frames of truth_id, 0 without one

  // The same verdict in words (TrackFault). An object is a ground-truth
  // track; on a frame the track is "on" the object within kappa, the one it
  // was on before while it stays within kappa (as CLEAR-MOT keeps a match),
  // else the nearest.
  TrackFault fault = TrackFault::kNone;
  std::optional<FrameIndex> fault_frame;  // the first frame of the switch, stray or duplicate
  std::optional<TrackId> switch_from;     // kSwitch: the object before fault_frame
  std::optional<TrackId> switch_to;       // kSwitch: the object at fault_frame
  int switches = 0;                       // changes of object over the whole track
  int64_t stray_frames = 0;               // frames near no object
  std::optional<TrackId> duplicate_of;    // kDuplicate: the track credited with that frame
};

// What happened to one ground-truth track, the worst first.
enum class TruthOutcome {
  kComplete,     // one correct track has exactly its frames
  kSwitch,       // a wrong track follows it and, on other frames, another truth
  kGhostFrames,  // a wrong track follows it with frames beyond kappa of every truth
  kFragmented,   // only correct tracks follow it, several of them
  kPartial,      // one correct track follows it, frames are missing
  kMissed,       // no track follows it
};

const char* TruthOutcomeName(TruthOutcome outcome);

// Per ground-truth track: why it is not complete. A track "follows" a truth
// when that truth is its TrackDiagnosis::truth_id.
struct TruthDiagnosis {
  TrackId truth_id = 0;
  TruthOutcome outcome = TruthOutcome::kMissed;
  int64_t length = 0;    // frames of the truth track
  int pieces = 0;        // correct (credited) tracks following it
  int wrong_tracks = 0;  // false or duplicate tracks following it
  // Frames credited to no correct track, by where their run lies: before the
  // first credited frame, between two, after the last (a truth without any
  // credited frame counts all as start).
  int64_t missing_start = 0;
  int64_t missing_middle = 0;
  int64_t missing_end = 0;
  int64_t middle_runs = 0;  // interruptions between credited frames
};

// Every figure of one evaluation. A ratio whose denominator is 0 is 1 (there
// was nothing to get wrong); MOTA divides by max(truth_points, 1).
struct EvaluationResult {
  EvaluationSpace space = EvaluationSpace::kWorld;  // where distances were measured
  double kappa = 0;                                 // threshold used, in the space's unit

  // The paper's metrics (benchmark-protocol.md, "Metrics").
  int64_t truth_tracks = 0;      // n_g
  int64_t tracks = 0;            // reconstructed tracks
  int64_t correct_tracks = 0;    // correct, including complete
  int64_t complete_tracks = 0;   // n_c
  int64_t duplicate_tracks = 0;  // correct-looking tracks on already-credited frames
  int64_t false_tracks = 0;      // neither correct nor duplicate
  int64_t truth_length = 0;      // L_g, frames summed over ground-truth tracks
  int64_t track_length = 0;      // L_r, frames summed over reconstructed tracks
  int64_t correct_length = 0;    // L_c, frames summed over correct tracks
  double ct = 1;                 // correctness L_c / L_g
  double cp = 1;                 // completeness n_c / n_g
  double pr = 1;                 // precision L_c / L_r

  // CLEAR-MOT with the same distance and threshold.
  int64_t truth_points = 0;     // ground-truth objects summed over frames (GT)
  int64_t matches = 0;          // matched (truth, track) pairs over frames
  int64_t misses = 0;           // FN: truth points without a match
  int64_t false_positives = 0;  // FP: track points without a match
  int64_t id_switches = 0;      // a truth matched to another track than last time
  int64_t fragmentations = 0;   // tracked -> untracked -> tracked again, per truth
  double mota = 1;              // 1 - (FN + FP + IDSW) / GT
  double motp = 0;              // mean distance of the matches, 0 without matches

  // Identity metrics through the optimal one-to-one track matching.
  int64_t idtp = 0;  // frames within kappa of the matched partner
  int64_t idfp = 0;  // L_r - IDTP
  int64_t idfn = 0;  // L_g - IDTP
  double idf1 = 1;   // 2 IDTP / (L_g + L_r)
  double idp = 1;    // IDTP / L_r
  double idr = 1;    // IDTP / L_g

  std::vector<TrackDiagnosis> diagnoses;        // one per reconstructed track, by id
  std::vector<TruthDiagnosis> truth_diagnoses;  // one per ground-truth track, by id
};

// Scores `tracks` against `truth`.
//
// The paper's rule "each ground-truth frame is credited to at most one
// correct track" is applied in this deterministic order: every track that
// lies within kappa of some truth g on all of its frames (the truth with the
// smallest mean distance, then the lowest id, when several qualify) claims
// g's frames, longest track first, then lowest track id. A track finding any
// of its frames already claimed is a duplicate and counts as false in L_c and
// PR (its frames still count in L_r).
//
// CLEAR-MOT: frame by frame, a match of the previous frame is kept while
// both are present and within kappa; the remaining points are matched by an
// optimal assignment that first maximises the number of matches within
// kappa, then minimises their total distance. An ID switch is a truth
// matched to a different track than at its last match. A fragmentation is
// counted each time a truth that was matched becomes unmatched on one of its
// frames and is matched again later.
//
// IDF1: one-to-one matching of truth tracks to tracks maximising the frames
// within kappa (equivalently minimising frames not matched within kappa).
//
// Throws Error(kInvalidArgument) for invalid options or sets whose invariants
// are broken, and Error(kValidation) when a point lacks the coordinates the
// space needs (a 3D position for kWorld, both image positions for kImage).
EvaluationResult Evaluate(const TrackSet& truth, const TrackSet& tracks,
                          const EvaluationOptions& options);

// "CT 0.912 CP 0.640 PR 0.955 | MOTA ... | 50 truth, 57 tracks, kappa 0.015 (world)"
std::string FormatEvaluationSummary(const EvaluationResult& result);
// A short multi-line table of every figure and count.
std::string FormatEvaluationTable(const EvaluationResult& result);
// Every figure, count and diagnosis.
nlohmann::json EvaluationToJson(const EvaluationResult& result);
// The ground-truth tracks counted by outcome, with the missing frames by
// where they lie (start / middle / end): where completeness is lost.
std::string FormatTruthDiagnosisTable(const EvaluationResult& result);

// Reads a tracks CSV for scoring. Stricter than ReadTracksCsv: any column
// that formats.md does not define is rejected (a typo such as "fame" would
// otherwise be silently ignored). Throws Error(kParse) naming the file.
TrackSet ReadTracksForEvaluation(const std::string& path);

}  // namespace swarmtrack
