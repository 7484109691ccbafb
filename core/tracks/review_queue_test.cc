#include "core/tracks/review_queue.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"

#include <gtest/gtest.h>

#include <functional>

namespace swarmtrack {
namespace {

constexpr FrameIndex kFrames = 50;

Track MakeTrack(const StereoRig& rig, TrackId id, FrameIndex first, FrameIndex last,
                const std::function<Eigen::Vector3d(FrameIndex)>& path) {
  Track track{id, "", {}};
  for (FrameIndex f = first; f <= last; ++f) {
    TrackPoint point;
    point.frame = f;
    point.position = path(f);
    point.left = rig.left.Project(point.position);
    point.right = rig.right.Project(point.position);
    track.points.push_back(point);
  }
  return track;
}

class ReviewQueueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_ = MakeProtocolRig();
    const double s = 0.8 / (kFrames - 1);
    // Spans the volume (0.1..0.9 on every axis) for the whole sequence.
    tracks_.Add(MakeTrack(rig_, 1, 0, kFrames - 1,
                          [&](FrameIndex f) { return Eigen::Vector3d::Constant(0.1 + s * f); }));
    // Appears from nowhere at frame 20, 0.35 from the nearest face (7 margins).
    tracks_.Add(MakeTrack(rig_, 2, 20, kFrames - 1, [](FrameIndex f) {
      return Eigen::Vector3d(0.5 + 0.002 * (f - 20), 0.55, 0.5);
    }));
    // Jumps 0.3 (6 x eps_k) at frame 30.
    tracks_.Add(MakeTrack(rig_, 3, 0, kFrames - 1, [](FrameIndex f) {
      return Eigen::Vector3d(f < 30 ? 0.5 : 0.8, 0.8, 0.2 + 0.002 * f);
    }));
    // Tracks 4 and 5 cross at frame 40, 0.005 apart (4 x closer than 0.02).
    tracks_.Add(MakeTrack(rig_, 4, 0, kFrames - 1,
                          [](FrameIndex f) { return Eigen::Vector3d(0.3, 0.1 + 0.01 * f, 0.7); }));
    tracks_.Add(MakeTrack(rig_, 5, 0, kFrames - 1, [](FrameIndex f) {
      return Eigen::Vector3d(0.305, 0.9 - 0.01 * f, 0.7);
    }));
    // Short (4 of 10 points), on the volume's face so its end is expected.
    tracks_.Add(MakeTrack(rig_, 6, 0, 3,
                          [](FrameIndex f) { return Eigen::Vector3d(0.1, 0.5, 0.5 + 0.001 * f); }));
    // Its left image position at frame 10 is 10 px off (5 x 2 px).
    Track seven = MakeTrack(rig_, 7, 0, kFrames - 1, [](FrameIndex f) {
      return Eigen::Vector3d(0.7, 0.3, 0.3 + 0.005 * f);
    });
    seven.At(10)->left += Eigen::Vector2d(6.0, 8.0);
    tracks_.Add(seven);
  }

  StereoRig rig_;
  TrackSet tracks_;
};

TEST_F(ReviewQueueTest, FindsAndRanksThePlantedSituations) {
  const std::vector<ReviewItem> items = BuildReviewQueue(tracks_, &rig_, ReviewOptions());
  ASSERT_EQ(items.size(), 5u);
  EXPECT_EQ(items[0].kind, ReviewKind::kTrackStart);
  EXPECT_EQ(items[0].frame, 20);
  EXPECT_EQ(items[0].track_ids, (std::vector<TrackId>{2}));
  EXPECT_NEAR(items[0].score, 7.0, 1e-9);

  EXPECT_EQ(items[1].kind, ReviewKind::kKineticOutlier);
  EXPECT_EQ(items[1].frame, 30);  // frames 30 and 31 deviate equally: one item
  EXPECT_EQ(items[1].track_ids, (std::vector<TrackId>{3}));
  EXPECT_NEAR(items[1].score, 6.0, 1e-9);

  EXPECT_EQ(items[2].kind, ReviewKind::kReprojectionError);
  EXPECT_EQ(items[2].frame, 10);
  EXPECT_EQ(items[2].track_ids, (std::vector<TrackId>{7}));
  EXPECT_NEAR(items[2].score, 5.0, 1e-9);

  EXPECT_EQ(items[3].kind, ReviewKind::kCloseApproach);
  EXPECT_EQ(items[3].frame, 40);
  EXPECT_EQ(items[3].track_ids, (std::vector<TrackId>{4, 5}));
  EXPECT_NEAR(items[3].score, 4.0, 1e-6);
  EXPECT_NE(items[3].description.find("tracks 4 and 5"), std::string::npos);

  EXPECT_EQ(items[4].kind, ReviewKind::kShortTrack);
  EXPECT_EQ(items[4].track_ids, (std::vector<TrackId>{6}));
  EXPECT_NEAR(items[4].score, 2.5, 1e-12);
  for (const ReviewItem& item : items) EXPECT_FALSE(item.description.empty());
}

TEST_F(ReviewQueueTest, ThresholdsAndLimitsChangeTheQueue) {
  ReviewOptions options;
  options.eps_k = 0.5;               // the 0.3 jump is now normal
  options.min_track_length = 4;      // track 6 is long enough
  options.max_reprojection_px = 20;  // 10 px is tolerated
  std::vector<ReviewItem> items = BuildReviewQueue(tracks_, &rig_, options);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].kind, ReviewKind::kTrackStart);
  EXPECT_EQ(items[1].kind, ReviewKind::kCloseApproach);

  options.max_items = 1;
  EXPECT_EQ(BuildReviewQueue(tracks_, &rig_, options).size(), 1u);

  // The nearest-neighbour model sees the jump at frame 30 only.
  options = ReviewOptions();
  options.kinetic_model = ReviewKineticModel::kNearestNeighbor;
  items = BuildReviewQueue(tracks_, &rig_, options);
  int jumps = 0;
  for (const ReviewItem& item : items) {
    if (item.kind == ReviewKind::kKineticOutlier) {
      ++jumps;
      EXPECT_EQ(item.frame, 30);
    }
  }
  EXPECT_EQ(jumps, 1);
}

TEST_F(ReviewQueueTest, ImageOnlyTracksUseTheImageThresholds) {
  TrackSet weak;
  for (const Track& track : tracks_.tracks()) {
    Track copy = track;
    for (TrackPoint& point : copy.points) point.position.setConstant(ReviewOptions::kNaN);
    weak.Add(copy);
  }
  ReviewOptions options;
  options.close_distance_px = 10;
  const std::vector<ReviewItem> items = BuildReviewQueue(weak, &rig_, options);
  bool close = false, jump = false;
  for (const ReviewItem& item : items) {
    close |=
        item.kind == ReviewKind::kCloseApproach && item.track_ids == std::vector<TrackId>{4, 5};
    jump |= item.kind == ReviewKind::kKineticOutlier && item.track_ids == std::vector<TrackId>{3};
    EXPECT_NE(item.kind, ReviewKind::kReprojectionError);
  }
  EXPECT_TRUE(close);
  EXPECT_TRUE(jump);
}

TEST_F(ReviewQueueTest, StopTokenCancelsElseGivesTheSameQueue) {
  const std::vector<ReviewItem> expected = BuildReviewQueue(tracks_, &rig_, ReviewOptions());
  std::vector<ReviewItem> items(3);  // replaced, not appended to
  StopToken stop;
  EXPECT_EQ(BuildReviewQueue(tracks_, &rig_, ReviewOptions(), stop, &items), RunStatus::kSuccess);
  ASSERT_EQ(items.size(), expected.size());
  for (size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i].kind, expected[i].kind);
    EXPECT_EQ(items[i].frame, expected[i].frame);
    EXPECT_EQ(items[i].track_ids, expected[i].track_ids);
    EXPECT_EQ(items[i].description, expected[i].description);
  }
  stop.RequestStop();
  EXPECT_EQ(BuildReviewQueue(tracks_, &rig_, ReviewOptions(), stop, &items), RunStatus::kCancelled);
  EXPECT_TRUE(items.empty());
}

TEST(ReviewOptions, ValidateNamesEachProblem) {
  EXPECT_TRUE(ReviewOptions().Validate().empty());
  ReviewOptions options;
  options.eps_k = 0;
  options.close_distance = -1;
  options.min_track_length = -2;
  options.volume_min = Eigen::Vector3d::Zero();
  const std::vector<std::string> problems = options.Validate();
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("eps_k"), std::string::npos);
  EXPECT_NE(problems[1].find("close_distance"), std::string::npos);
  EXPECT_NE(problems[2].find("min_track_length"), std::string::npos);
  EXPECT_NE(problems[3].find("volume_min"), std::string::npos);
  EXPECT_THROW(BuildReviewQueue(TrackSet(), nullptr, options), Error);
}

}  // namespace
}  // namespace swarmtrack
