#include "core/evaluation/review_scoring.h"

#include <gtest/gtest.h>

#include <functional>

namespace swarmtrack {
namespace {

Track MakeTrack(TrackId id, FrameIndex first, FrameIndex last,
                const std::function<Eigen::Vector3d(FrameIndex)>& path) {
  Track track{id, "", {}};
  for (FrameIndex f = first; f <= last; ++f) {
    TrackPoint point;
    point.frame = f;
    point.position = path(f);
    track.points.push_back(point);
  }
  return track;
}

// Objects 1 and 2 over 60 frames in [0.1, 0.9]^3; object 1 is broken into
// tracks 10 and 11 (frame 30 lost), track 12 is object 2, and track 13, two
// points far from both, follows no object.
class ReviewScoringTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto one = [](FrameIndex f) { return Eigen::Vector3d(0.5, 0.3 + 0.002 * f, 0.4); };
    const auto two = [](FrameIndex f) {
      return Eigen::Vector3d(0.1 + 0.8 * f / 59.0, 0.1 + 0.8 * f / 59.0, 0.9 - 0.8 * f / 59.0);
    };
    truth_.Add(MakeTrack(1, 0, 59, one));
    truth_.Add(MakeTrack(2, 0, 59, two));
    tracks_.Add(MakeTrack(10, 0, 29, one));
    tracks_.Add(MakeTrack(11, 31, 59, one));
    tracks_.Add(MakeTrack(12, 0, 59, two));
    tracks_.Add(MakeTrack(13, 40, 41, [](FrameIndex) { return Eigen::Vector3d(0.8, 0.2, 0.6); }));
    evaluation_ = Evaluate(truth_, tracks_, EvaluationOptions());
  }

  TrackSet truth_, tracks_;
  EvaluationResult evaluation_;
};

TEST_F(ReviewScoringTest, TheBrokenTrackCoversTheFragmentedObjectAndTheGhostIsAnError) {
  const std::vector<ReviewItem> queue = BuildReviewQueue(tracks_, nullptr, ReviewOptions());
  // The broken track, and track 13: short, starting and ending inside the volume.
  ASSERT_EQ(queue.size(), 4u);
  int broken_rank = 0;
  for (size_t rank = 0; rank < queue.size(); ++rank) {
    if (queue[rank].kind == ReviewKind::kBrokenTrack) broken_rank = static_cast<int>(rank) + 1;
  }
  ASSERT_GT(broken_rank, 0);
  const ReviewQueueScore score = ScoreReviewQueue(queue, tracks_, truth_, evaluation_, 4);
  EXPECT_EQ(score.items, 4);
  EXPECT_EQ(score.error_truths, 1);
  EXPECT_EQ(score.findable_truths, 1);
  EXPECT_EQ(score.ghost_tracks, 1);
  EXPECT_EQ(score.covered_truths, 1);
  EXPECT_EQ(score.places_to_cover_all, broken_rank);
  EXPECT_EQ(score.item_at_error, (std::vector<char>{1, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(score.precision_top, 1.0);
  EXPECT_DOUBLE_EQ(score.recall, 1.0);
  ASSERT_EQ(score.errors.size(), 1u);
  EXPECT_EQ(score.errors[0].truth_id, 1);
  EXPECT_EQ(score.errors[0].outcome, TruthOutcome::kFragmented);
  int places = 0;
  for (const ReviewQueueScore::Bin& bin : score.bins) places += bin.places;
  EXPECT_EQ(places, 4);
}

TEST_F(ReviewScoringTest, APlaceAwayFromTheErrorCoversNothing) {
  ReviewItem far;
  far.kind = ReviewKind::kCloseApproach;
  far.frame = far.last_frame = 5;  // the break is at frames 29-31
  far.track_ids = {10, 12};
  const ReviewQueueScore score = ScoreReviewQueue({far}, tracks_, truth_, evaluation_, 100);
  EXPECT_EQ(score.covered_truths, 0);
  EXPECT_EQ(score.hits_top, 0);
  EXPECT_DOUBLE_EQ(score.precision_top, 0.0);
  EXPECT_DOUBLE_EQ(score.recall_top, 0.0);
  EXPECT_EQ(score.errors[0].first_rank, 0);
}

}  // namespace
}  // namespace swarmtrack
