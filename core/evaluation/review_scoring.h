#pragma once

#include "core/evaluation/evaluation.h"
#include "core/tracks/review_queue.h"
#include "core/tracks/track_set.h"

#include <string>
#include <vector>

namespace swarmtrack {

// How well a review queue points at the known errors of a recording.
//
// A ground-truth track "has an error" when `evaluate --diagnose` does not call
// it complete. Its error places are, for every reconstructed track that
// follows it (TrackDiagnosis::truth_id): that track's first error frame, its
// first frame when it starts after the truth does and its last frame when it
// ends before the truth does (a break, a late start, an early loss). A queue
// item covers such a place when one of its tracks is that track and the frame
// lies within `window` frames of the item's frames. An item is "at an error"
// when it covers an error place or involves a track that follows no object.
struct ReviewQueueScore {
  int top = 0;                      // K: the places counted as "the top"
  int items = 0;                    // places in the queue
  int truth_tracks = 0;             // ground-truth tracks
  int error_truths = 0;             // ground-truth tracks with an error
  int findable_truths = 0;          // ... with an error place on some reconstructed track
  int ghost_tracks = 0;             // reconstructed tracks that follow no object
  int covered_truths = 0;           // error truths covered by some item of the queue
  int covered_truths_top = 0;       // ... by the top K
  int hits_top = 0;                 // places among the top K at an error
  int places_to_cover_all = 0;      // rank of the last place needed to cover what the queue covers
  double precision_top = 1;         // hits_top / min(K, items)
  double recall_top = 1;            // covered_truths_top / error_truths
  double recall = 1;                // covered_truths / error_truths
  std::vector<char> item_at_error;  // per queue item, in rank order
  // Per ground-truth track with an error: its id, outcome and the rank (from
  // 1) of the first place covering it, 0 when none does.
  struct Error {
    TrackId truth_id;
    TruthOutcome outcome;
    int first_rank = 0;
  };
  std::vector<Error> errors;

  // Per kind and calibration bin (ReviewCalibrationBins): places and those at an error.
  struct Bin {
    ReviewKind kind;
    double upper;
    int places = 0;
    int at_error = 0;
  };
  std::vector<Bin> bins;
};

ReviewQueueScore ScoreReviewQueue(const std::vector<ReviewItem>& queue, const TrackSet& tracks,
                                  const TrackSet& truth, const EvaluationResult& evaluation,
                                  int top, int window = 5);

// A few lines: K, precision and recall at K, the places needed, the counts.
std::string FormatReviewQueueScore(const ReviewQueueScore& score);

}  // namespace swarmtrack
