#include "core/tracks/range_rerun.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"
#include "core/tracks/reprojection_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

namespace swarmtrack {
namespace {

constexpr int kFrames = 20;

// Three tracks over 20 frames; every point is one detection per camera, so
// detection i of a frame belongs to track i (before any shuffling).
struct Scene {
  StereoRig rig = MakeProtocolRig();
  TrackSet tracks;
  DetectionSequence left, right;
};

Eigen::Vector3d PositionOf(TrackId id, FrameIndex frame) {
  return {0.2 + 0.3 * static_cast<double>(id), 0.3 + 0.02 * frame, 0.5};
}

Scene MakeScene() {
  Scene scene;
  scene.left.frames.assign(kFrames, {});
  scene.right.frames.assign(kFrames, {});
  for (TrackId id = 0; id < 3; ++id) {
    Track track{id, "t" + std::to_string(id), {}};
    for (FrameIndex f = 0; f < kFrames; ++f) {
      TrackPoint point;
      point.frame = f;
      point.position = PositionOf(id, f);
      point.left = scene.rig.left.Project(point.position);
      point.right = scene.rig.right.Project(point.position);
      point.left_index = static_cast<int>(scene.left.frames[f].size());
      point.right_index = static_cast<int>(scene.right.frames[f].size());
      scene.left.frames[f].push_back({point.left.x(), point.left.y(), 10, 0.5, false});
      scene.right.frames[f].push_back({point.right.x(), point.right.y(), 10, 0.5, false});
      track.points.push_back(point);
    }
    scene.tracks.Add(std::move(track));
  }
  return scene;
}

void Verify(TrackSet* tracks, TrackId id, FrameIndex frame) {
  tracks->Find(id)->At(frame)->flags |= kFlagVerified;
}

// A stand-in for a reconstruction: one track per input detection index of
// the left camera, pairing left i with right i, at input frames.
TrackSet ReconstructByIndex(const RangeRerunInput& input) {
  TrackSet result;
  size_t most = 0;
  for (const auto& frame : input.left.frames) most = std::max(most, frame.size());
  for (size_t i = 0; i < most; ++i) {
    Track track{static_cast<TrackId>(100 + i), "", {}};
    for (FrameIndex f = 0; f < static_cast<int>(input.left.frames.size()); ++f) {
      if (i >= input.left.frames[f].size() || i >= input.right.frames[f].size()) continue;
      TrackPoint point;
      point.frame = f;
      point.left = {input.left.frames[f][i].x, input.left.frames[f][i].y};
      point.right = {input.right.frames[f][i].x, input.right.frames[f][i].y};
      point.left_index = static_cast<int>(i);
      point.right_index = static_cast<int>(i);
      track.points.push_back(point);
    }
    if (!track.empty()) result.Add(std::move(track));
  }
  return result;
}

TEST(RangeRerun, VerifiedTrackIsNeverChangedAndItsDetectionsAreLeftOut) {
  Scene scene = MakeScene();
  Verify(&scene.tracks, 1, 12);  // one verified point makes the whole track verified
  const Track verified_before = *scene.tracks.Find(1);
  RangeRerunOptions options;
  options.first = 5;
  options.last = 14;
  const RangeRerunInput input = PrepareRangeRerun(scene.tracks, scene.left, scene.right, options);
  ASSERT_EQ(input.left.frames.size(), 10u);
  EXPECT_EQ(input.excluded_left, 10);
  EXPECT_EQ(input.excluded_right, 10);
  for (int f = 0; f < 10; ++f) {
    ASSERT_EQ(input.left.frames[f].size(), 2u) << "frame " << f;
    EXPECT_EQ(input.left_index[f], (std::vector<int>{0, 2}));
    EXPECT_EQ(input.right_index[f], (std::vector<int>{0, 2}));
    // Frame 0 of the input is frame 5 of the recording.
    EXPECT_DOUBLE_EQ(input.left.frames[f][1].x, scene.left.frames[5 + f][2].x);
  }

  const TrackSet merged = MergeRangeRerun(scene.tracks, input, ReconstructByIndex(input));
  EXPECT_TRUE(merged.CheckInvariants().empty());
  ASSERT_NE(merged.Find(1), nullptr);
  EXPECT_EQ(*merged.Find(1), verified_before);
}

TEST(RangeRerun, RangeIsRespectedAndNewTracksGetRecordingFramesAndIndices) {
  Scene scene = MakeScene();
  Verify(&scene.tracks, 1, 0);
  RangeRerunOptions options;
  options.first = 5;
  options.last = 14;
  const RangeRerunInput input = PrepareRangeRerun(scene.tracks, scene.left, scene.right, options);
  const TrackSet merged = MergeRangeRerun(scene.tracks, input, ReconstructByIndex(input));

  // Tracks 0 and 2 keep their points outside [5, 14] and nothing inside.
  for (TrackId id : {0, 2}) {
    const Track* track = merged.Find(id);
    ASSERT_NE(track, nullptr);
    ASSERT_EQ(track->size(), 10u);
    for (const TrackPoint& point : track->points) {
      EXPECT_TRUE(point.frame < 5 || point.frame > 14) << "track " << id << " " << point.frame;
      EXPECT_EQ(point, *scene.tracks.Find(id)->At(point.frame));
    }
  }
  // Two new tracks, ids after every kept id, inside the range only.
  ASSERT_EQ(merged.size(), 5u);
  const Track& first_new = merged.tracks()[3];
  const Track& second_new = merged.tracks()[4];
  EXPECT_EQ(first_new.id, 3);
  EXPECT_EQ(second_new.id, 4);
  for (const Track* track : {&first_new, &second_new}) {
    EXPECT_EQ(track->FirstFrame(), 5);
    EXPECT_EQ(track->LastFrame(), 14);
  }
  // Input detection 1 is recording detection 2 (detection 1 is verified).
  const TrackPoint& point = *second_new.At(9);
  EXPECT_EQ(point.left_index, 2);
  EXPECT_EQ(point.right_index, 2);
  EXPECT_DOUBLE_EQ(point.left.x(), scene.left.frames[9][2].x);
}

TEST(RangeRerun, NoDetectionIsUsedTwice) {
  Scene scene = MakeScene();
  Verify(&scene.tracks, 0, 3);
  Verify(&scene.tracks, 2, 3);
  const RangeRerunInput input =
      PrepareRangeRerun(scene.tracks, scene.left, scene.right, RangeRerunOptions());
  EXPECT_EQ(input.first, 0);
  EXPECT_EQ(input.last, kFrames - 1);
  const TrackSet merged = MergeRangeRerun(scene.tracks, input, ReconstructByIndex(input));
  std::set<std::pair<FrameIndex, int>> used_left, used_right;
  for (const Track& track : merged.tracks()) {
    for (const TrackPoint& point : track.points) {
      if (point.left_index >= 0) {
        EXPECT_TRUE(used_left.insert({point.frame, point.left_index}).second)
            << "left detection " << point.left_index << " of frame " << point.frame
            << " used twice (track " << track.id << ")";
      }
      if (point.right_index >= 0) {
        EXPECT_TRUE(used_right.insert({point.frame, point.right_index}).second);
      }
    }
  }
  EXPECT_EQ(used_left.size(), 3u * kFrames);
  // Track 1 (not verified) was replaced over the whole recording by new track 3.
  EXPECT_EQ(merged.Find(1), nullptr);
  ASSERT_NE(merged.Find(3), nullptr);
  EXPECT_EQ(merged.Find(3)->size(), static_cast<size_t>(kFrames));
}

TEST(RangeRerun, VerifiedPointsWithoutIndexUseTheNearestDetection) {
  Scene scene = MakeScene();
  Track& track = *scene.tracks.Find(0);
  for (TrackPoint& point : track.points) {
    point.left_index = -1;  // placed by hand
    point.right_index = 1;  // stale index: detection 1 is 15+ px away
    point.flags = kFlagVerified | kFlagManual;
  }
  const RangeRerunInput input =
      PrepareRangeRerun(scene.tracks, scene.left, scene.right, RangeRerunOptions());
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_EQ(input.left_index[f], (std::vector<int>{1, 2}));
    EXPECT_EQ(input.right_index[f], (std::vector<int>{1, 2}));
  }
}

TEST(RangeRerun, BadRangesAndResultsAreRefused) {
  Scene scene = MakeScene();
  RangeRerunOptions options;
  options.first = 8;
  options.last = 3;
  EXPECT_FALSE(options.Validate().empty());
  EXPECT_THROW(PrepareRangeRerun(scene.tracks, scene.left, scene.right, options), Error);
  options.first = 50;
  options.last = -1;
  EXPECT_THROW(PrepareRangeRerun(scene.tracks, scene.left, scene.right, options), Error);
  options.first = 0;
  options.match_radius_px = 0;
  EXPECT_FALSE(options.Validate().empty());

  options = RangeRerunOptions();
  options.first = 10;
  const RangeRerunInput input = PrepareRangeRerun(scene.tracks, scene.left, scene.right, options);
  TrackSet outside;
  TrackPoint point;
  point.frame = 10;  // input frames are 0..9
  outside.Add(Track{0, "", {point}});
  EXPECT_THROW(MergeRangeRerun(scene.tracks, input, outside), Error);
  TrackSet bad_index;
  point.frame = 2;
  point.left_index = 3;  // the input frame has three detections: 0..2
  bad_index.Add(Track{0, "", {point}});
  EXPECT_THROW(MergeRangeRerun(scene.tracks, input, bad_index), Error);
}

TEST(ReprojectionError, ExactProjectionsGiveZeroAndOffsetsTheirMean) {
  Scene scene = MakeScene();
  Track track = *scene.tracks.Find(0);
  EXPECT_NEAR(MeanReprojectionError(track, scene.rig), 0, 1e-9);
  track.points[0].left += Eigen::Vector2d(3, 4);  // 5 px left, 0 right: 2.5 for the point
  track.points[1].right = Eigen::Vector2d::Constant(NAN);
  track.points[1].left += Eigen::Vector2d(0, 2);  // only left: 2 for the point
  EXPECT_NEAR(PointReprojectionError(track.points[0], scene.rig), 2.5, 1e-9);
  EXPECT_NEAR(MeanReprojectionError(track, scene.rig), 4.5 / kFrames, 1e-9);
  track.points[2].position = Eigen::Vector3d::Constant(NAN);
  EXPECT_TRUE(std::isnan(PointReprojectionError(track.points[2], scene.rig)));
  StereoRig weak = scene.rig;
  weak.weak = true;
  EXPECT_TRUE(std::isnan(MeanReprojectionError(track, weak)));
}

}  // namespace
}  // namespace swarmtrack
