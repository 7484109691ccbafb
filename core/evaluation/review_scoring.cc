#include "core/evaluation/review_scoring.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

namespace swarmtrack {
namespace {

constexpr ReviewKind kKinds[] = {ReviewKind::kBrokenTrack,    ReviewKind::kCloseApproach,
                                 ReviewKind::kTrackStart,     ReviewKind::kTrackEnd,
                                 ReviewKind::kKineticOutlier, ReviewKind::kReprojectionError,
                                 ReviewKind::kShortTrack};

}  // namespace

ReviewQueueScore ScoreReviewQueue(const std::vector<ReviewItem>& queue, const TrackSet& tracks,
                                  const TrackSet& truth, const EvaluationResult& evaluation,
                                  int top, int window) {
  ReviewQueueScore score;
  score.top = top;
  score.items = static_cast<int>(queue.size());
  score.truth_tracks = static_cast<int>(truth.size());
  std::set<TrackId> error_truths;
  for (const TruthDiagnosis& d : evaluation.truth_diagnoses) {
    if (d.outcome != TruthOutcome::kComplete) error_truths.insert(d.truth_id);
  }
  score.error_truths = static_cast<int>(error_truths.size());

  // Error places by reconstructed track: (frame, truth).
  std::map<TrackId, std::vector<std::pair<FrameIndex, TrackId>>> places;
  std::set<TrackId> ghosts;
  for (const TrackDiagnosis& d : evaluation.diagnoses) {
    if (!d.truth_id) {
      ghosts.insert(d.track_id);
      continue;
    }
    if (!error_truths.count(*d.truth_id)) continue;
    const Track* track = tracks.Find(d.track_id);
    const Track* object = truth.Find(*d.truth_id);
    if (!track || track->empty() || !object || object->empty()) continue;
    auto& list = places[d.track_id];
    if (d.first_error_frame) list.emplace_back(*d.first_error_frame, *d.truth_id);
    if (track->FirstFrame() > object->FirstFrame()) {
      list.emplace_back(track->FirstFrame(), *d.truth_id);
    }
    if (track->LastFrame() < object->LastFrame()) {
      list.emplace_back(track->LastFrame(), *d.truth_id);
    }
  }
  score.ghost_tracks = static_cast<int>(ghosts.size());
  std::set<TrackId> findable;
  for (const auto& [id, list] : places) {
    for (const auto& place : list) findable.insert(place.second);
  }
  score.findable_truths = static_cast<int>(findable.size());

  std::map<std::pair<ReviewKind, size_t>, ReviewQueueScore::Bin> bins;
  for (ReviewKind kind : kKinds) {
    std::vector<double> edges;
    ReviewCalibrationBins(kind, &edges);
    for (size_t i = 0; i < edges.size(); ++i) bins[{kind, i}] = {kind, edges[i]};
  }
  std::map<TrackId, int> first_rank;
  std::set<TrackId> covered, covered_top;
  score.item_at_error.assign(queue.size(), 0);
  for (size_t rank = 0; rank < queue.size(); ++rank) {
    const ReviewItem& item = queue[rank];
    bool at_error = false;
    for (TrackId id : item.track_ids) {
      if (ghosts.count(id)) at_error = true;
      const auto it = places.find(id);
      if (it == places.end()) continue;
      for (const auto& [frame, object] : it->second) {
        if (frame < item.frame - window || frame > item.last_frame + window) continue;
        at_error = true;
        if (covered.insert(object).second) {
          score.places_to_cover_all = static_cast<int>(rank) + 1;
          first_rank[object] = static_cast<int>(rank) + 1;
        }
        if (static_cast<int>(rank) < top) covered_top.insert(object);
      }
    }
    score.item_at_error[rank] = at_error;
    if (static_cast<int>(rank) < top) score.hits_top += at_error;
    std::vector<double> edges;
    ReviewCalibrationBins(item.kind, &edges);
    size_t bin = 0;
    while (bin + 1 < edges.size() && item.measure > edges[bin]) ++bin;
    ReviewQueueScore::Bin& b = bins[{item.kind, bin}];
    ++b.places;
    b.at_error += at_error;
  }
  score.covered_truths = static_cast<int>(covered.size());
  score.covered_truths_top = static_cast<int>(covered_top.size());
  const int shown = std::min(top, score.items);
  score.precision_top = shown > 0 ? static_cast<double>(score.hits_top) / shown : 1.0;
  if (score.error_truths > 0) {
    score.recall_top = static_cast<double>(score.covered_truths_top) / score.error_truths;
    score.recall = static_cast<double>(score.covered_truths) / score.error_truths;
  }
  for (const auto& [key, bin] : bins) score.bins.push_back(bin);
  for (const TruthDiagnosis& d : evaluation.truth_diagnoses) {
    if (d.outcome == TruthOutcome::kComplete) continue;
    const auto it = first_rank.find(d.truth_id);
    score.errors.push_back({d.truth_id, d.outcome, it == first_rank.end() ? 0 : it->second});
  }
  return score;
}

std::string FormatReviewQueueScore(const ReviewQueueScore& s) {
  char buffer[1024];
  std::snprintf(buffer, sizeof(buffer),
                "queue: %d places; truth: %d tracks, %d with an error (%d findable on a "
                "reconstructed track), %d ghost tracks\n"
                "top %d: precision %.3f (%d at an error), recall %.3f (%d of %d truth tracks "
                "with an error)\n"
                "whole queue: recall %.3f (%d); the last place needed is number %d\n",
                s.items, s.truth_tracks, s.error_truths, s.findable_truths, s.ghost_tracks, s.top,
                s.precision_top, s.hits_top, s.recall_top, s.covered_truths_top, s.error_truths,
                s.recall, s.covered_truths, s.places_to_cover_all);
  return buffer;
}

}  // namespace swarmtrack
