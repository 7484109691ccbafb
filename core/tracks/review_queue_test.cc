#include "core/tracks/review_queue.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"

#include <gtest/gtest.h>

#include <algorithm>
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
    // Appears from nowhere at frame 20, 0.3 from the nearest face (6 margins).
    tracks_.Add(MakeTrack(rig_, 2, 20, kFrames - 1, [](FrameIndex f) {
      return Eigen::Vector3d(0.5 + 0.002 * (f - 20), 0.6, 0.5);
    }));
    // Jumps 0.3 (6 x eps_k) at frame 30.
    tracks_.Add(MakeTrack(rig_, 3, 0, kFrames - 1, [](FrameIndex f) {
      return Eigen::Vector3d(f < 30 ? 0.5 : 0.8, 0.8, 0.2 + 0.002 * f);
    }));
    // Tracks 4 and 5 cross at frame 40, 0.005 apart (8 x closer than 0.04).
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

const ReviewItem* FindItem(const std::vector<ReviewItem>& items, ReviewKind kind) {
  for (const ReviewItem& item : items) {
    if (item.kind == kind) return &item;
  }
  return nullptr;
}

TEST_F(ReviewQueueTest, FindsThePlantedSituationsRankedByProbability) {
  const std::vector<ReviewItem> items = BuildReviewQueue(tracks_, &rig_, ReviewOptions());
  ASSERT_EQ(items.size(), 5u);
  for (size_t i = 0; i < items.size(); ++i) {
    EXPECT_GT(items[i].score, 0);
    EXPECT_LT(items[i].score, 1);
    EXPECT_DOUBLE_EQ(items[i].score, ReviewErrorProbability(items[i].kind, items[i].measure));
    if (i > 0) {
      EXPECT_GE(items[i - 1].score, items[i].score);
    }
    EXPECT_FALSE(items[i].description.empty());
  }
  const ReviewItem* start = FindItem(items, ReviewKind::kTrackStart);
  ASSERT_NE(start, nullptr);
  EXPECT_EQ(start->frame, 20);
  EXPECT_EQ(start->track_ids, (std::vector<TrackId>{2}));
  EXPECT_NEAR(start->measure, 6.0, 1e-9);  // 0.3 from the nearest face, 6 margins of 0.05

  const ReviewItem* jump = FindItem(items, ReviewKind::kKineticOutlier);
  ASSERT_NE(jump, nullptr);
  EXPECT_EQ(jump->frame, 30);  // frames 30 and 31 deviate equally: one item
  EXPECT_EQ(jump->last_frame, 31);
  EXPECT_EQ(jump->track_ids, (std::vector<TrackId>{3}));
  EXPECT_NEAR(jump->measure, 6.0, 1e-9);

  const ReviewItem* reprojection = FindItem(items, ReviewKind::kReprojectionError);
  ASSERT_NE(reprojection, nullptr);
  EXPECT_EQ(reprojection->frame, 10);
  EXPECT_EQ(reprojection->track_ids, (std::vector<TrackId>{7}));
  EXPECT_NEAR(reprojection->measure, 5.0, 1e-9);

  const ReviewItem* close = FindItem(items, ReviewKind::kCloseApproach);
  ASSERT_NE(close, nullptr);
  EXPECT_EQ(close->frame, 40);
  EXPECT_EQ(close->track_ids, (std::vector<TrackId>{4, 5}));
  EXPECT_NEAR(close->measure, 0.125, 1e-6);  // 0.005 of 0.04

  const ReviewItem* short_track = FindItem(items, ReviewKind::kShortTrack);
  ASSERT_NE(short_track, nullptr);
  EXPECT_EQ(short_track->track_ids, (std::vector<TrackId>{6}));
  EXPECT_EQ(short_track->value, 4);
}

TEST_F(ReviewQueueTest, ReasonsArePlainWordsWithUnitsAndPlurals) {
  Track single{9, "", {}};
  TrackPoint point;
  point.frame = 12;
  point.position = Eigen::Vector3d(0.45, 0.62, 0.33);
  point.left = rig_.left.Project(point.position);
  point.right = rig_.right.Project(point.position);
  single.points.push_back(point);
  tracks_.Add(single);
  const std::vector<ReviewItem> items = BuildReviewQueue(tracks_, &rig_, ReviewOptions());
  std::vector<std::string> reasons;
  for (const ReviewItem& item : items) reasons.push_back(item.description);
  const auto listed = [&](const std::string& text) {
    return std::find(reasons.begin(), reasons.end(), text) != reasons.end();
  };
  EXPECT_TRUE(listed("tracks 4 and 5 come within 5.0 mm at frame 40"));
  EXPECT_TRUE(listed("track 6 has only 4 points"));
  EXPECT_TRUE(listed("track 9 has only 1 point"));
  EXPECT_TRUE(listed("track 3 jumps 300 mm at frame 30 (6.0 times the jump limit)"));
  EXPECT_TRUE(listed("track 7 reprojects 10 px from its image positions at frame 10"));
  EXPECT_TRUE(
      listed("track 2 starts at frame 20, 300 mm inside the volume, with no track "
             "ending just before"));
  for (const std::string& reason : reasons) {
    EXPECT_EQ(reason.find("margins"), std::string::npos) << reason;
    EXPECT_EQ(reason.find("1 points"), std::string::npos) << reason;
  }
}

TEST_F(ReviewQueueTest, BrokenTrackIsOneItem) {
  // One object in two tracks: 8 ends at frame 29, 9 picks it up at frame 31.
  const auto path = [](FrameIndex f) { return Eigen::Vector3d(0.6, 0.6, 0.4 + 0.002 * f); };
  tracks_.Add(MakeTrack(rig_, 8, 0, 29, path));
  tracks_.Add(MakeTrack(rig_, 9, 31, kFrames - 1, path));
  const std::vector<ReviewItem> items = BuildReviewQueue(tracks_, &rig_, ReviewOptions());
  int broken = 0;
  for (const ReviewItem& item : items) {
    for (TrackId id : item.track_ids) {
      if (id != 8 && id != 9) continue;
      ASSERT_EQ(item.kind, ReviewKind::kBrokenTrack) << item.description;
      ++broken;
      EXPECT_EQ(item.track_ids, (std::vector<TrackId>{8, 9}));
      EXPECT_EQ(item.ended, 8);
      EXPECT_EQ(item.started, 9);
      EXPECT_EQ(item.frame, 29);
      EXPECT_EQ(item.last_frame, 31);
      EXPECT_LT(item.measure, 0.01);  // where constant velocity puts it
      EXPECT_EQ(item.description,
                "track 8 ends at frame 29; track 9 starts 2 frames later 4.0 mm away");
      break;
    }
  }
  EXPECT_EQ(broken, 1);

  // One frame apart the words say so; a start far from the end is no continuation.
  TrackSet apart;
  apart.Add(MakeTrack(rig_, 1, 0, kFrames - 1,
                      [](FrameIndex f) { return Eigen::Vector3d(0.1, 0.1, 0.1 + 0.016 * f); }));
  apart.Add(MakeTrack(rig_, 2, 0, kFrames - 1,
                      [](FrameIndex f) { return Eigen::Vector3d(0.9, 0.9, 0.9 - 0.016 * f); }));
  apart.Add(MakeTrack(rig_, 8, 0, 29, path));
  apart.Add(MakeTrack(rig_, 9, 30, kFrames - 1, path));
  apart.Add(MakeTrack(rig_, 10, 32, kFrames - 1,
                      [](FrameIndex f) { return Eigen::Vector3d(0.3, 0.45, 0.3 + 0.002 * f); }));
  const std::vector<ReviewItem> more = BuildReviewQueue(apart, &rig_, ReviewOptions());
  const ReviewItem* item = FindItem(more, ReviewKind::kBrokenTrack);
  ASSERT_NE(item, nullptr);
  EXPECT_EQ(item->description,
            "track 8 ends at frame 29; track 9 starts 1 frame later 2.0 mm away");
  const ReviewItem* start = FindItem(more, ReviewKind::kTrackStart);
  ASSERT_NE(start, nullptr);
  EXPECT_EQ(start->track_ids, (std::vector<TrackId>{10}));
}

TEST_F(ReviewQueueTest, StartsAndEndsAtBordersOrTheRecordingsEndsAreNotListed) {
  TrackSet tracks;
  // Spans the volume and the recording.
  tracks.Add(MakeTrack(rig_, 1, 0, kFrames - 1, [](FrameIndex f) {
    return Eigen::Vector3d::Constant(0.1 + 0.8 * f / (kFrames - 1));
  }));
  tracks.Add(MakeTrack(rig_, 2, 0, kFrames - 1, [](FrameIndex f) {
    return Eigen::Vector3d(0.9 - 0.8 * f / (kFrames - 1), 0.2, 0.8);
  }));
  // Enters through a face of the volume at frame 15 and leaves through one at frame 40.
  tracks.Add(MakeTrack(rig_, 3, 15, 40, [](FrameIndex f) {
    return Eigen::Vector3d(0.1 + 0.032 * (f - 15), 0.5, 0.5);
  }));
  // Inside from the first frame, to the last: there all along.
  tracks.Add(MakeTrack(rig_, 4, 0, kFrames - 1,
                       [](FrameIndex f) { return Eigen::Vector3d(0.5, 0.7, 0.3 + 0.001 * f); }));
  EXPECT_TRUE(BuildReviewQueue(tracks, &rig_, ReviewOptions()).empty());

  // The same entry 5 margins inside is listed.
  tracks.Add(MakeTrack(rig_, 5, 15, kFrames - 1, [](FrameIndex f) {
    return Eigen::Vector3d(0.35 + 0.001 * (f - 15), 0.4, 0.6);
  }));
  const std::vector<ReviewItem> items = BuildReviewQueue(tracks, &rig_, ReviewOptions());
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].kind, ReviewKind::kTrackStart);
  EXPECT_EQ(items[0].track_ids, (std::vector<TrackId>{5}));
}

TEST(ReviewFormat, LengthsAndCounts) {
  EXPECT_EQ(FormatLength(0.0008, "m"), "0.8 mm");
  EXPECT_EQ(FormatLength(0.015, "m"), "15 mm");
  EXPECT_EQ(FormatLength(1.25, "m"), "1.2 m");
  EXPECT_EQ(FormatLength(0.5, "cm"), "0.5 cm");
  EXPECT_EQ(FormatLength(0.0042, ""), "0.0042");
  EXPECT_EQ(CountWords(1, "point", "points"), "1 point");
  EXPECT_EQ(CountWords(0, "point", "points"), "0 points");
  EXPECT_EQ(CountWords(2, "frame", "frames"), "2 frames");
}

TEST_F(ReviewQueueTest, ThresholdsAndLimitsChangeTheQueue) {
  ReviewOptions options;
  options.eps_k = 0.5;               // the 0.3 jump is now normal
  options.min_track_length = 4;      // track 6 is long enough
  options.max_reprojection_px = 20;  // 10 px is tolerated
  std::vector<ReviewItem> items = BuildReviewQueue(tracks_, &rig_, options);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_NE(FindItem(items, ReviewKind::kTrackStart), nullptr);
  EXPECT_NE(FindItem(items, ReviewKind::kCloseApproach), nullptr);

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
