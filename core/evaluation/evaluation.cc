#include "core/evaluation/evaluation.h"

#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"
#include "core/io/csv.h"
#include "core/tracks/tracks_csv.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace swarmtrack {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double Ratio(int64_t numerator, int64_t denominator) {
  return denominator == 0 ? 1.0 : static_cast<double>(numerator) / denominator;
}

// One point of one track present at a frame.
struct FramePoint {
  int track = 0;  // index into TrackSet::tracks()
  const TrackPoint* point = nullptr;
};

// A (truth, track) pair of points within kappa at one frame.
struct ClosePair {
  int truth = 0;  // truth track index
  int track = 0;  // reconstructed track index
  double distance = 0;
};

class Distance {
 public:
  Distance(EvaluationSpace space, double kappa) : space_(space), kappa_(kappa) {}

  double operator()(const TrackPoint& a, const TrackPoint& b) const {
    if (space_ == EvaluationSpace::kWorld) return (a.position - b.position).norm();
    return std::max((a.left - b.left).norm(), (a.right - b.right).norm());
  }

  // Grid cell of a point: cells of size kappa on the position (world) or on
  // the left image (image space: max distance < kappa implies left distance < kappa).
  Eigen::Vector3i Cell(const TrackPoint& p) const {
    Eigen::Vector3d v = space_ == EvaluationSpace::kWorld
                            ? p.position
                            : Eigen::Vector3d(p.left.x(), p.left.y(), 0.0);
    return (v / kappa_).array().floor().cast<int>();
  }

 private:
  EvaluationSpace space_;
  double kappa_;
};

int64_t CellKey(const Eigen::Vector3i& c) {
  // 21 bits per axis: unique for |c| < 2^20, and a fine hash beyond.
  const auto part = [](int v) { return static_cast<int64_t>(v) & 0x1FFFFF; };
  return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
}

void CheckCoordinates(const TrackSet& set, const char* what, EvaluationSpace space) {
  for (const Track& track : set.tracks()) {
    for (const TrackPoint& p : track.points) {
      const bool ok = space == EvaluationSpace::kWorld
                          ? p.position.allFinite()
                          : (p.left.allFinite() && p.right.allFinite());
      if (!ok) {
        throw Error(ErrorCode::kValidation,
                    std::string(what) + " track " + std::to_string(track.id) + " at frame " +
                        std::to_string(p.frame) +
                        (space == EvaluationSpace::kWorld
                             ? " has no 3D position; evaluate in image space instead"
                             : " lacks a left or right image position, which image-space "
                               "evaluation needs"));
      }
    }
  }
}

std::vector<std::vector<FramePoint>> PointsByFrame(const TrackSet& set, FrameIndex frames) {
  std::vector<std::vector<FramePoint>> by_frame(frames);
  for (int t = 0; t < static_cast<int>(set.size()); ++t) {
    for (const TrackPoint& p : set.tracks()[t].points) by_frame[p.frame].push_back({t, &p});
  }
  return by_frame;
}

// Every (truth, track) pair within kappa at one frame, via a hash grid.
std::vector<ClosePair> ClosePairs(const std::vector<FramePoint>& truth,
                                  const std::vector<FramePoint>& tracks, const Distance& distance,
                                  double kappa) {
  std::vector<ClosePair> pairs;
  if (truth.empty() || tracks.empty()) return pairs;
  std::unordered_map<int64_t, std::vector<int>> grid;
  grid.reserve(truth.size() * 2);
  for (int i = 0; i < static_cast<int>(truth.size()); ++i) {
    grid[CellKey(distance.Cell(*truth[i].point))].push_back(i);
  }
  for (const FramePoint& r : tracks) {
    const Eigen::Vector3i cell = distance.Cell(*r.point);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(CellKey(cell + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (int i : it->second) {
            const double d = distance(*truth[i].point, *r.point);
            if (d < kappa) pairs.push_back({truth[i].track, r.track, d});
          }
        }
      }
    }
  }
  return pairs;
}

// Frames within kappa of one truth track, for one reconstructed track.
struct PairStats {
  int truth = 0;
  int64_t frames = 0;
  double distance_sum = 0;
};

// The paper's CT / CP / PR with the credit rule, and the diagnoses.
void ScorePaperMetrics(const TrackSet& truth, const TrackSet& tracks,
                       const std::vector<std::vector<PairStats>>& stats, const Distance& distance,
                       double kappa, EvaluationResult* result) {
  const auto& truth_tracks = truth.tracks();
  const auto& rec_tracks = tracks.tracks();
  const int num_tracks = static_cast<int>(rec_tracks.size());

  // The truth each track would be correct for, if any.
  std::vector<int> correct_for(num_tracks, -1);
  for (int r = 0; r < num_tracks; ++r) {
    const int64_t length = static_cast<int64_t>(rec_tracks[r].size());
    double best_mean = kInfinity;
    for (const PairStats& s : stats[r]) {
      if (s.frames != length || length == 0) continue;
      const double mean = s.distance_sum / s.frames;
      // Stats are in truth order, so a tie keeps the lowest id.
      if (mean < best_mean) {
        best_mean = mean;
        correct_for[r] = s.truth;
      }
    }
  }

  // Claim order: longest first, then lowest id (tracks are sorted by id).
  std::vector<int> order;
  for (int r = 0; r < num_tracks; ++r) {
    if (correct_for[r] >= 0) order.push_back(r);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return rec_tracks[a].size() > rec_tracks[b].size(); });
  std::vector<std::vector<char>> credited(truth_tracks.size());
  std::vector<std::vector<int>> holder(truth_tracks.size());  // the track credited per frame
  for (size_t g = 0; g < truth_tracks.size(); ++g) {
    credited[g].assign(truth_tracks[g].size(), 0);
    holder[g].assign(truth_tracks[g].size(), -1);
  }
  const auto truth_point_index = [&](int g, FrameIndex frame) {
    const auto& points = truth_tracks[g].points;
    return static_cast<size_t>(
        std::lower_bound(points.begin(), points.end(), frame,
                         [](const TrackPoint& p, FrameIndex f) { return p.frame < f; }) -
        points.begin());
  };

  result->diagnoses.assign(num_tracks, TrackDiagnosis());
  for (int r : order) {
    const int g = correct_for[r];
    TrackDiagnosis& diagnosis = result->diagnoses[r];
    for (const TrackPoint& p : rec_tracks[r].points) {
      const size_t i = truth_point_index(g, p.frame);
      if (credited[g][i]) {
        diagnosis.first_error_frame = p.frame;
        diagnosis.duplicate_of = rec_tracks[holder[g][i]].id;
        break;
      }
    }
    if (diagnosis.first_error_frame) {
      diagnosis.verdict = TrackVerdict::kDuplicate;
      continue;
    }
    for (const TrackPoint& p : rec_tracks[r].points) {
      const size_t i = truth_point_index(g, p.frame);
      credited[g][i] = 1;
      holder[g][i] = r;
    }
    const bool complete = rec_tracks[r].size() == truth_tracks[g].size();
    diagnosis.verdict = complete ? TrackVerdict::kComplete : TrackVerdict::kCorrect;
  }

  for (int r = 0; r < num_tracks; ++r) {
    const Track& track = rec_tracks[r];
    TrackDiagnosis& diagnosis = result->diagnoses[r];
    diagnosis.track_id = track.id;
    diagnosis.length = static_cast<int64_t>(track.size());
    result->track_length += diagnosis.length;
    // The followed truth: the correct one, else the one with most close frames.
    int g = correct_for[r];
    const PairStats* best = nullptr;
    for (const PairStats& s : stats[r]) {
      if (g >= 0 ? s.truth == g
                 : (!best || s.frames > best->frames ||
                    (s.frames == best->frames &&
                     s.distance_sum / s.frames < best->distance_sum / best->frames))) {
        best = &s;
      }
    }
    if (best) {
      g = best->truth;
      diagnosis.truth_id = truth_tracks[g].id;
      diagnosis.truth_length = static_cast<int64_t>(truth_tracks[g].size());
      diagnosis.matched_frames = best->frames;
      diagnosis.mean_distance = best->distance_sum / best->frames;
    }
    if (correct_for[r] < 0) {
      diagnosis.verdict = TrackVerdict::kFalse;
      diagnosis.first_error_frame =
          track.points.empty() ? std::nullopt : std::optional(track.FirstFrame());
      if (g >= 0) {
        for (const TrackPoint& p : track.points) {
          const TrackPoint* q = truth_tracks[g].At(p.frame);
          if (!q || !(distance(p, *q) < kappa)) {
            diagnosis.first_error_frame = p.frame;
            break;
          }
        }
      }
    }
    switch (diagnosis.verdict) {
      case TrackVerdict::kComplete:
        ++result->complete_tracks;
        [[fallthrough]];
      case TrackVerdict::kCorrect:
        ++result->correct_tracks;
        result->correct_length += diagnosis.length;
        break;
      case TrackVerdict::kDuplicate:
        ++result->duplicate_tracks;
        break;
      case TrackVerdict::kFalse:
        ++result->false_tracks;
        break;
    }
  }
  result->ct = Ratio(result->correct_length, result->truth_length);
  result->cp = Ratio(result->complete_tracks, result->truth_tracks);
  result->pr = Ratio(result->correct_length, result->track_length);

  // Per truth: the tracks that follow it and the frames no correct track holds.
  result->truth_diagnoses.assign(truth_tracks.size(), TruthDiagnosis());
  std::vector<char> switched(truth_tracks.size(), 0), ghost(truth_tracks.size(), 0);
  std::vector<char> complete(truth_tracks.size(), 0);
  std::unordered_map<TrackId, int> truth_index;
  for (size_t g = 0; g < truth_tracks.size(); ++g) truth_index[truth_tracks[g].id] = g;
  for (int r = 0; r < num_tracks; ++r) {
    const TrackDiagnosis& diagnosis = result->diagnoses[r];
    if (!diagnosis.truth_id) continue;
    const int g = truth_index.at(*diagnosis.truth_id);
    TruthDiagnosis& truth_diagnosis = result->truth_diagnoses[g];
    switch (diagnosis.verdict) {
      case TrackVerdict::kComplete:
        complete[g] = 1;
        [[fallthrough]];
      case TrackVerdict::kCorrect:
        ++truth_diagnosis.pieces;
        break;
      case TrackVerdict::kDuplicate:
        ++truth_diagnosis.wrong_tracks;
        break;
      case TrackVerdict::kFalse:
        // Close to two truths: it switched; else its other frames are ghosts.
        ++truth_diagnosis.wrong_tracks;
        (stats[r].size() > 1 ? switched : ghost)[g] = 1;
        break;
    }
  }
  for (size_t g = 0; g < truth_tracks.size(); ++g) {
    TruthDiagnosis& d = result->truth_diagnoses[g];
    d.truth_id = truth_tracks[g].id;
    d.length = static_cast<int64_t>(truth_tracks[g].size());
    const std::vector<char>& done = credited[g];
    const auto first = std::find(done.begin(), done.end(), 1);
    if (first == done.end()) {
      d.missing_start = d.length;
    } else {
      const auto last = std::find(done.rbegin(), done.rend(), 1).base() - 1;
      d.missing_start = first - done.begin();
      d.missing_end = done.end() - 1 - last;
      for (auto it = first; it != last; ++it) {
        if (*it) continue;
        ++d.missing_middle;
        if (*(it - 1)) ++d.middle_runs;
      }
    }
    d.outcome = complete[g]     ? TruthOutcome::kComplete
                : switched[g]   ? TruthOutcome::kSwitch
                : ghost[g]      ? TruthOutcome::kGhostFrames
                : d.pieces > 1  ? TruthOutcome::kFragmented
                : d.pieces == 1 ? TruthOutcome::kPartial
                                : TruthOutcome::kMissed;
  }
}

// The verdicts in words (TrackFault): each track's object frame by frame,
// then what its changes and gaps say. Needs the verdicts and truth_id.
void DescribeTracks(const TrackSet& truth, const TrackSet& tracks,
                    const std::vector<std::vector<FramePoint>>& tracks_at,
                    const std::vector<std::vector<ClosePair>>& pairs_at,
                    const std::vector<std::vector<PairStats>>& stats, EvaluationResult* result) {
  const int num_tracks = static_cast<int>(tracks.size());
  struct Walk {
    int object = -1;  // truth index the track is on, -1 before the first
    int switches = 0;
    int64_t stray_frames = 0;
    std::optional<FrameIndex> first_switch, first_stray;
    int switch_from = -1, switch_to = -1;
  };
  std::vector<Walk> walks(num_tracks);
  // This frame's choice per track; reset for the tracks present each frame.
  std::vector<char> on_object(num_tracks, 0);
  std::vector<int> nearest(num_tracks, -1);
  std::vector<double> nearest_distance(num_tracks, kInfinity);
  for (FrameIndex f = 0; f < static_cast<FrameIndex>(tracks_at.size()); ++f) {
    for (const ClosePair& pair : pairs_at[f]) {
      if (pair.truth == walks[pair.track].object) on_object[pair.track] = 1;
      if (pair.distance < nearest_distance[pair.track] ||
          (pair.distance == nearest_distance[pair.track] && pair.truth < nearest[pair.track])) {
        nearest_distance[pair.track] = pair.distance;
        nearest[pair.track] = pair.truth;
      }
    }
    for (const FramePoint& point : tracks_at[f]) {
      const int r = point.track;
      Walk& walk = walks[r];
      const int object = on_object[r] ? walk.object : nearest[r];
      if (object < 0) {
        ++walk.stray_frames;
        if (!walk.first_stray) walk.first_stray = f;
      } else {
        if (walk.object >= 0 && object != walk.object) {
          ++walk.switches;
          if (!walk.first_switch) {
            walk.first_switch = f;
            walk.switch_from = walk.object;
            walk.switch_to = object;
          }
        }
        walk.object = object;
      }
      on_object[r] = 0;
      nearest[r] = -1;
      nearest_distance[r] = kInfinity;
    }
  }
  for (int r = 0; r < num_tracks; ++r) {
    TrackDiagnosis& d = result->diagnoses[r];
    const Walk& walk = walks[r];
    switch (d.verdict) {
      case TrackVerdict::kComplete:
      case TrackVerdict::kCorrect:
        d.fault = TrackFault::kNone;
        break;
      case TrackVerdict::kDuplicate:
        d.fault = TrackFault::kDuplicate;
        d.fault_frame = d.first_error_frame;
        break;
      case TrackVerdict::kFalse:
        d.switches = walk.switches;
        d.stray_frames = walk.stray_frames;
        if (stats[r].empty()) {
          d.fault = TrackFault::kGhost;
          d.fault_frame = d.first_error_frame;
        } else if (walk.first_switch) {
          d.fault = TrackFault::kSwitch;
          d.fault_frame = walk.first_switch;
          d.switch_from = truth.tracks()[walk.switch_from].id;
          d.switch_to = truth.tracks()[walk.switch_to].id;
        } else {
          // On one object and within kappa of it wherever it is near one, so
          // its other frames are near none.
          d.fault = TrackFault::kStray;
          d.fault_frame = walk.first_stray ? walk.first_stray : d.first_error_frame;
        }
        break;
    }
  }
}

void ScoreClearMot(const std::vector<std::vector<FramePoint>>& truth_at,
                   const std::vector<std::vector<FramePoint>>& tracks_at,
                   const std::vector<std::vector<ClosePair>>& pairs_at, int num_truth,
                   int num_tracks, double kappa, EvaluationResult* result) {
  // A track's last match and its frame: kept only if made in the previous frame.
  std::vector<int> previous_truth_of_track(num_tracks, -1);
  std::vector<int> previous_match_frame(num_tracks, -1);
  std::vector<int> last_track_of_truth(num_truth, -1);  // last match ever
  std::vector<char> interrupted(num_truth, 0);          // matched before, unmatched since
  // This frame's matches; only the entries of present points are set, and
  // they are cleared again at the end of the frame (cost per frame, not per track).
  std::vector<int> truth_of_track(num_tracks, -1);
  std::vector<char> truth_matched(num_truth, 0);
  std::vector<double> match_distance(num_tracks, 0);
  double distance_sum = 0;

  for (int frame = 0; frame < static_cast<int>(truth_at.size()); ++frame) {
    const auto& truth = truth_at[frame];
    const auto& tracks = tracks_at[frame];
    const auto& pairs = pairs_at[frame];

    // Keep the previous frame's matches that are still within kappa.
    for (const ClosePair& pair : pairs) {
      if (previous_match_frame[pair.track] == frame - 1 &&
          previous_truth_of_track[pair.track] == pair.truth) {
        truth_of_track[pair.track] = pair.truth;
        truth_matched[pair.truth] = 1;
        match_distance[pair.track] = pair.distance;
      }
    }
    // Optimal assignment for the rest: most matches first, then least distance.
    std::unordered_map<int, int> row_of_truth, col_of_track;
    std::vector<int> truth_of_row, track_of_col;
    std::vector<const ClosePair*> candidates;
    for (const ClosePair& pair : pairs) {
      if (truth_matched[pair.truth] || truth_of_track[pair.track] >= 0) continue;
      if (row_of_truth.emplace(pair.truth, static_cast<int>(truth_of_row.size())).second) {
        truth_of_row.push_back(pair.truth);
      }
      if (col_of_track.emplace(pair.track, static_cast<int>(track_of_col.size())).second) {
        track_of_col.push_back(pair.track);
      }
      candidates.push_back(&pair);
    }
    if (!candidates.empty()) {
      const int rows = static_cast<int>(truth_of_row.size());
      AssignmentProblem problem(rows, static_cast<int>(track_of_col.size()));
      for (const ClosePair* pair : candidates) {
        problem.AddCandidate(row_of_truth[pair->truth], col_of_track[pair->track], pair->distance);
      }
      // Leaving a row unmatched costs more than any full set of matches.
      const double miss_cost = kappa * (rows + 1);
      for (int row = 0; row < rows; ++row) problem.SetMissCost(row, miss_cost);
      const auto assignment = SolveAssignment(problem);
      ST_CHECK(assignment.has_value(), "a problem with miss costs always has a solution");
      for (int row = 0; row < rows; ++row) {
        const int col = assignment->row_to_col[row];
        if (col < 0) continue;
        const int g = truth_of_row[row];
        const int r = track_of_col[col];
        truth_of_track[r] = g;
        truth_matched[g] = 1;
      }
      for (const ClosePair* pair : candidates) {
        if (truth_of_track[pair->track] == pair->truth) {
          match_distance[pair->track] = pair->distance;
        }
      }
    }

    int64_t frame_matches = 0;
    for (const FramePoint& r : tracks) {
      const int g = truth_of_track[r.track];
      if (g < 0) continue;
      ++frame_matches;
      previous_truth_of_track[r.track] = g;
      previous_match_frame[r.track] = frame;
      distance_sum += match_distance[r.track];
      if (last_track_of_truth[g] >= 0 && last_track_of_truth[g] != r.track) {
        ++result->id_switches;
      }
      last_track_of_truth[g] = r.track;
      if (interrupted[g]) {
        ++result->fragmentations;
        interrupted[g] = 0;
      }
    }
    for (const FramePoint& g : truth) {
      if (!truth_matched[g.track] && last_track_of_truth[g.track] >= 0) {
        interrupted[g.track] = 1;
      }
    }
    result->truth_points += static_cast<int64_t>(truth.size());
    result->matches += frame_matches;
    result->misses += static_cast<int64_t>(truth.size()) - frame_matches;
    result->false_positives += static_cast<int64_t>(tracks.size()) - frame_matches;
    for (const FramePoint& r : tracks) truth_of_track[r.track] = -1;
    for (const FramePoint& g : truth) truth_matched[g.track] = 0;
  }
  const int64_t errors = result->misses + result->false_positives + result->id_switches;
  result->mota = 1.0 - static_cast<double>(errors) / std::max<int64_t>(result->truth_points, 1);
  result->motp = result->matches == 0 ? 0.0 : distance_sum / result->matches;
}

void ScoreIdentity(const std::vector<std::vector<PairStats>>& stats, int num_truth,
                   EvaluationResult* result) {
  const int num_tracks = static_cast<int>(stats.size());
  int64_t most = 0;
  for (const auto& row : stats) {
    for (const PairStats& s : row) most = std::max(most, s.frames);
  }
  result->idtp = 0;
  if (most > 0) {
    // Rows are truths. Every row pays `most` whether matched or not, minus the
    // frames it shares with its partner: minimising maximises IDTP.
    AssignmentProblem problem(num_truth, num_tracks);
    for (int r = 0; r < num_tracks; ++r) {
      for (const PairStats& s : stats[r]) {
        problem.AddCandidate(s.truth, r, static_cast<double>(most - s.frames));
      }
    }
    for (int g = 0; g < num_truth; ++g) problem.SetMissCost(g, static_cast<double>(most));
    const auto assignment = SolveAssignment(problem);
    ST_CHECK(assignment.has_value(), "a problem with miss costs always has a solution");
    for (int g = 0; g < num_truth; ++g) {
      const int r = assignment->row_to_col[g];
      if (r < 0) continue;
      for (const PairStats& s : stats[r]) {
        if (s.truth == g) result->idtp += s.frames;
      }
    }
  }
  result->idfp = result->track_length - result->idtp;
  result->idfn = result->truth_length - result->idtp;
  result->idf1 = Ratio(2 * result->idtp, result->truth_length + result->track_length);
  result->idp = Ratio(result->idtp, result->track_length);
  result->idr = Ratio(result->idtp, result->truth_length);
}

void CheckInvariants(const TrackSet& set, const char* what) {
  const std::vector<std::string> problems = set.CheckInvariants();
  if (!problems.empty()) {
    throw Error(ErrorCode::kInvalidArgument, std::string(what) + ": " + problems.front());
  }
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

}  // namespace

const char* TrackFaultName(TrackFault fault) {
  switch (fault) {
    case TrackFault::kNone:
      return "none";
    case TrackFault::kDuplicate:
      return "duplicate";
    case TrackFault::kSwitch:
      return "switch";
    case TrackFault::kStray:
      return "stray";
    case TrackFault::kGhost:
      return "ghost";
  }
  return "?";
}

const char* EvaluationSpaceName(EvaluationSpace space) {
  return space == EvaluationSpace::kWorld ? "world" : "image";
}

const char* TruthOutcomeName(TruthOutcome outcome) {
  switch (outcome) {
    case TruthOutcome::kComplete:
      return "complete";
    case TruthOutcome::kSwitch:
      return "switch";
    case TruthOutcome::kGhostFrames:
      return "ghost frames";
    case TruthOutcome::kFragmented:
      return "fragmented";
    case TruthOutcome::kPartial:
      return "partial";
    case TruthOutcome::kMissed:
      return "missed";
  }
  return "?";
}

std::string FormatTruthDiagnosisTable(const EvaluationResult& r) {
  // Per outcome, then the sum: tracks, missing start, middle, middle runs, end.
  constexpr int kOutcomes = 6;
  int64_t rows[kOutcomes + 1][5] = {};
  for (const TruthDiagnosis& d : r.truth_diagnoses) {
    for (int64_t* row : {rows[static_cast<int>(d.outcome)], rows[kOutcomes]}) {
      row[0] += 1;
      row[1] += d.missing_start;
      row[2] += d.missing_middle;
      row[3] += d.middle_runs;
      row[4] += d.missing_end;
    }
  }
  std::ostringstream out;
  out << "truth outcome   tracks  missing frames: start  middle (runs)  end\n";
  for (int o = 0; o <= kOutcomes; ++o) {
    const int64_t* row = rows[o];
    char line[128];
    std::snprintf(line, sizeof(line), "  %-13s %6lld  %21lld  %6lld (%4lld)  %3lld\n",
                  o < kOutcomes ? TruthOutcomeName(static_cast<TruthOutcome>(o)) : "all",
                  static_cast<long long>(row[0]), static_cast<long long>(row[1]),
                  static_cast<long long>(row[2]), static_cast<long long>(row[3]),
                  static_cast<long long>(row[4]));
    out << line;
  }
  return out.str();
}

const char* TrackVerdictName(TrackVerdict verdict) {
  switch (verdict) {
    case TrackVerdict::kComplete:
      return "complete";
    case TrackVerdict::kCorrect:
      return "correct";
    case TrackVerdict::kDuplicate:
      return "duplicate";
    case TrackVerdict::kFalse:
      return "false";
  }
  return "?";
}

std::vector<std::string> EvaluationOptions::Validate() const {
  std::vector<std::string> problems;
  if (!(std::isfinite(kappa) && kappa > 0)) {
    problems.push_back("kappa must be a positive number of world units, got " +
                       FormatDouble(kappa));
  }
  if (!(std::isfinite(kappa_px) && kappa_px > 0)) {
    problems.push_back("kappa_px must be a positive number of pixels, got " +
                       FormatDouble(kappa_px));
  }
  return problems;
}

EvaluationSpace ChooseEvaluationSpace(const TrackSet& truth, const TrackSet& tracks) {
  for (const TrackSet* set : {&truth, &tracks}) {
    for (const Track& track : set->tracks()) {
      for (const TrackPoint& p : track.points) {
        if (!p.position.allFinite()) return EvaluationSpace::kImage;
      }
    }
  }
  return EvaluationSpace::kWorld;
}

EvaluationResult Evaluate(const TrackSet& truth, const TrackSet& tracks,
                          const EvaluationOptions& options) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  CheckInvariants(truth, "ground truth");
  CheckInvariants(tracks, "tracks");
  CheckCoordinates(truth, "ground-truth", options.space);
  CheckCoordinates(tracks, "reconstructed", options.space);

  EvaluationResult result;
  result.space = options.space;
  result.kappa = options.Threshold();
  const double kappa = result.kappa;
  const Distance distance(options.space, kappa);
  const int num_truth = static_cast<int>(truth.size());
  const int num_tracks = static_cast<int>(tracks.size());
  result.truth_tracks = num_truth;
  result.tracks = num_tracks;
  for (const Track& g : truth.tracks()) result.truth_length += static_cast<int64_t>(g.size());

  const FrameIndex frames = std::max(truth.MaxFrame(), tracks.MaxFrame()) + 1;
  const auto truth_at = PointsByFrame(truth, frames);
  const auto tracks_at = PointsByFrame(tracks, frames);
  std::vector<std::vector<ClosePair>> pairs_at(frames);
  for (FrameIndex f = 0; f < frames; ++f) {
    pairs_at[f] = ClosePairs(truth_at[f], tracks_at[f], distance, kappa);
  }

  // Frames within kappa per (track, truth), shared by the paper metrics and IDF1.
  std::vector<std::vector<PairStats>> stats(num_tracks);
  {
    std::vector<std::unordered_map<int, int>> slot(num_tracks);
    for (const auto& pairs : pairs_at) {
      for (const ClosePair& pair : pairs) {
        auto [it, inserted] =
            slot[pair.track].emplace(pair.truth, static_cast<int>(stats[pair.track].size()));
        if (inserted) stats[pair.track].push_back({pair.truth, 0, 0.0});
        PairStats& s = stats[pair.track][it->second];
        ++s.frames;
        s.distance_sum += pair.distance;
      }
    }
    // Truth order makes ties deterministic.
    for (auto& row : stats) {
      std::sort(row.begin(), row.end(),
                [](const PairStats& a, const PairStats& b) { return a.truth < b.truth; });
    }
  }

  ScorePaperMetrics(truth, tracks, stats, distance, kappa, &result);
  DescribeTracks(truth, tracks, tracks_at, pairs_at, stats, &result);
  ScoreClearMot(truth_at, tracks_at, pairs_at, num_truth, num_tracks, kappa, &result);
  ScoreIdentity(stats, num_truth, &result);
  return result;
}

std::string FormatEvaluationSummary(const EvaluationResult& r) {
  std::ostringstream out;
  out << "CT " << Fixed(r.ct, 3) << " CP " << Fixed(r.cp, 3) << " PR " << Fixed(r.pr, 3)
      << " | MOTA " << Fixed(r.mota, 3) << " MOTP " << Fixed(r.motp, 4) << " IDF1 "
      << Fixed(r.idf1, 3) << " IDSW " << r.id_switches << " FRAG " << r.fragmentations << " | "
      << r.truth_tracks << " truth, " << r.tracks << " tracks, kappa " << FormatDouble(r.kappa)
      << " (" << EvaluationSpaceName(r.space) << ")";
  return out.str();
}

std::string FormatEvaluationTable(const EvaluationResult& r) {
  std::ostringstream out;
  const auto row = [&](const char* name, const std::string& value, const std::string& detail) {
    std::string padded_name = name;
    padded_name.resize(6, ' ');
    std::string padded_value = value;
    padded_value.resize(8, ' ');
    out << "  " << padded_name << padded_value << detail << "\n";
  };
  const auto n = [](int64_t v) { return std::to_string(v); };
  out << "metric value   counts\n";
  row("CT", Fixed(r.ct, 3), "L_c " + n(r.correct_length) + " / L_g " + n(r.truth_length));
  row("CP", Fixed(r.cp, 3), "n_c " + n(r.complete_tracks) + " / n_g " + n(r.truth_tracks));
  row("PR", Fixed(r.pr, 3), "L_c " + n(r.correct_length) + " / L_r " + n(r.track_length));
  row("MOTA", Fixed(r.mota, 3),
      "FN " + n(r.misses) + ", FP " + n(r.false_positives) + ", IDSW " + n(r.id_switches) +
          " / GT " + n(r.truth_points));
  row("MOTP", Fixed(r.motp, 4), n(r.matches) + " matches, FRAG " + n(r.fragmentations));
  row("IDF1", Fixed(r.idf1, 3),
      "IDTP " + n(r.idtp) + ", IDFP " + n(r.idfp) + ", IDFN " + n(r.idfn) + " (IDP " +
          Fixed(r.idp, 3) + ", IDR " + Fixed(r.idr, 3) + ")");
  out << "tracks: " << r.tracks << " = " << r.complete_tracks << " complete + "
      << (r.correct_tracks - r.complete_tracks) << " incomplete correct + " << r.duplicate_tracks
      << " duplicate + " << r.false_tracks << " false\n";
  return out.str();
}

nlohmann::json EvaluationToJson(const EvaluationResult& r) {
  nlohmann::json diagnoses = nlohmann::json::array();
  for (const TrackDiagnosis& d : r.diagnoses) {
    diagnoses.push_back({
        {"track_id", d.track_id},
        {"truth_id", d.truth_id ? nlohmann::json(*d.truth_id) : nlohmann::json(nullptr)},
        {"verdict", TrackVerdictName(d.verdict)},
        {"length", d.length},
        {"matched_frames", d.matched_frames},
        {"first_error_frame",
         d.first_error_frame ? nlohmann::json(*d.first_error_frame) : nlohmann::json(nullptr)},
        {"mean_distance", d.mean_distance},
        {"fault", TrackFaultName(d.fault)},
        {"fault_frame", d.fault_frame ? nlohmann::json(*d.fault_frame) : nlohmann::json(nullptr)},
    });
  }
  return {
      {"space", EvaluationSpaceName(r.space)},
      {"kappa", r.kappa},
      {"ct", r.ct},
      {"cp", r.cp},
      {"pr", r.pr},
      {"truth_tracks", r.truth_tracks},
      {"tracks", r.tracks},
      {"correct_tracks", r.correct_tracks},
      {"complete_tracks", r.complete_tracks},
      {"duplicate_tracks", r.duplicate_tracks},
      {"false_tracks", r.false_tracks},
      {"truth_length", r.truth_length},
      {"track_length", r.track_length},
      {"correct_length", r.correct_length},
      {"mota", r.mota},
      {"motp", r.motp},
      {"truth_points", r.truth_points},
      {"matches", r.matches},
      {"misses", r.misses},
      {"false_positives", r.false_positives},
      {"id_switches", r.id_switches},
      {"fragmentations", r.fragmentations},
      {"idf1", r.idf1},
      {"idp", r.idp},
      {"idr", r.idr},
      {"idtp", r.idtp},
      {"idfp", r.idfp},
      {"idfn", r.idfn},
      {"diagnoses", diagnoses},
  };
}

TrackSet ReadTracksForEvaluation(const std::string& path) {
  static const std::vector<std::string> kKnownColumns = {
      "track_id", "frame",   "x",     "y",     "z",          "left_x",     "left_y",
      "right_x",  "right_y", "label", "flags", "left_index", "right_index"};
  {
    CsvReader csv(path);
    const auto& header = csv.header();
    for (size_t i = 0; i < header.size(); ++i) {
      if (std::find(kKnownColumns.begin(), kKnownColumns.end(), header[i]) == kKnownColumns.end()) {
        throw Error(ErrorCode::kParse,
                    "unknown column '" + header[i] +
                        "'; a tracks file has the columns track_id,frame,x,y,z,left_x,left_y,"
                        "right_x,right_y,label,flags,left_index,right_index",
                    {path, 1, header[i]});
      }
      if (std::find(header.begin(), header.begin() + i, header[i]) != header.begin() + i) {
        throw Error(ErrorCode::kParse, "column '" + header[i] + "' appears twice",
                    {path, 1, header[i]});
      }
    }
  }
  return ReadTracksCsv(path);
}

}  // namespace swarmtrack
