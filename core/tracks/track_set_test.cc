#include "core/tracks/track_set.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

Track MakeTrack(TrackId id, std::initializer_list<FrameIndex> frames) {
  Track track;
  track.id = id;
  for (FrameIndex frame : frames) {
    TrackPoint point;
    point.frame = frame;
    point.position = Eigen::Vector3d(frame, id, 0);
    track.points.push_back(point);
  }
  return track;
}

TEST(Track, LookupInsertAndRemoveKeepOrder) {
  Track track = MakeTrack(1, {2, 5, 9});
  EXPECT_EQ(track.FirstFrame(), 2);
  EXPECT_EQ(track.LastFrame(), 9);
  ASSERT_NE(track.At(5), nullptr);
  EXPECT_EQ(track.At(5)->position.x(), 5);
  EXPECT_EQ(track.At(4), nullptr);
  EXPECT_EQ(track.At(10), nullptr);
  TrackPoint point;
  point.frame = 4;
  track.SetPoint(point);
  point.frame = 5;
  point.flags = kFlagManual;
  track.SetPoint(point);
  ASSERT_EQ(track.size(), 4u);
  EXPECT_EQ(track.points[1].frame, 4);
  EXPECT_TRUE(track.At(5)->HasFlag(kFlagManual));
  EXPECT_FALSE(track.At(5)->HasPosition());
  EXPECT_TRUE(track.RemovePoint(2));
  EXPECT_FALSE(track.RemovePoint(2));
  EXPECT_EQ(track.FirstFrame(), 4);
  EXPECT_TRUE(track.CheckInvariants().empty());
  EXPECT_THROW(Track().FirstFrame(), Error);
}

TEST(Track, VerifiedPointsSaysNoneSomeOrAll) {
  EXPECT_EQ(Track().VerifiedPoints(), Verification::kNone);  // nothing to have checked
  Track track = MakeTrack(1, {2, 5, 9});
  EXPECT_EQ(track.VerifiedPoints(), Verification::kNone);
  track.points[1].flags = kFlagManual;  // other flags do not count
  EXPECT_EQ(track.VerifiedPoints(), Verification::kNone);
  track.points[1].flags |= kFlagVerified;
  EXPECT_EQ(track.VerifiedPoints(), Verification::kSome);
  track.points[0].flags = kFlagVerified;
  EXPECT_EQ(track.VerifiedPoints(), Verification::kSome);
  track.points[2].flags = kFlagVerified | kFlagInterpolated;
  EXPECT_EQ(track.VerifiedPoints(), Verification::kAll);
  track.points[0].flags = 0;
  EXPECT_EQ(track.VerifiedPoints(), Verification::kSome);
}

TEST(TrackSet, KeepsIdsSortedAndRejectsDuplicates) {
  TrackSet set;
  EXPECT_EQ(set.NextFreeId(), 0);
  EXPECT_EQ(set.MaxFrame(), -1);
  set.Add(MakeTrack(5, {0, 1}));
  set.Add(MakeTrack(2, {3}));
  set.Add(MakeTrack(9, {7, 8, 12}));
  EXPECT_THROW(set.Add(MakeTrack(2, {})), Error);
  EXPECT_THROW(set.Add(MakeTrack(3, {4, 4})), Error);
  EXPECT_THROW(set.Add(MakeTrack(4, {5, 1})), Error);
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set.tracks()[0].id, 2);
  EXPECT_EQ(set.tracks()[1].id, 5);
  EXPECT_EQ(set.tracks()[2].id, 9);
  EXPECT_EQ(set.NextFreeId(), 10);
  EXPECT_EQ(set.MaxFrame(), 12);
  EXPECT_EQ(set.PointCount(), 6);
  ASSERT_NE(set.Find(5), nullptr);
  EXPECT_EQ(set.Find(5)->size(), 2u);
  EXPECT_EQ(set.Find(6), nullptr);
  EXPECT_TRUE(set.Remove(5));
  EXPECT_FALSE(set.Remove(5));
  EXPECT_EQ(set.size(), 2u);
  EXPECT_TRUE(set.CheckInvariants().empty());
}

TEST(TrackSet, CheckInvariantsFindsBrokenPointOrder) {
  TrackSet set;
  set.Add(MakeTrack(1, {1, 2, 3}));
  set.Find(1)->points[2].frame = 2;  // a careless edit through the mutable pointer
  const auto problems = set.CheckInvariants();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("track 1"), std::string::npos);
}

TEST(TrackSet, EqualityTreatsNaNAsEqualAndSeesEveryField) {
  TrackSet a;
  a.Add(MakeTrack(1, {1, 2}));
  TrackSet b = a;
  EXPECT_EQ(a, b);  // unknown left/right are NaN in both
  b.Find(1)->points[0].left_index = 3;
  EXPECT_NE(a, b);
  b = a;
  b.Find(1)->label = "x";
  EXPECT_NE(a, b);
  b = a;
  b.Find(1)->points[1].right.x() = 1;
  EXPECT_NE(a, b);
}

TEST(PointFlags, FormatsWords) {
  EXPECT_EQ(FormatPointFlags(0), "");
  EXPECT_EQ(FormatPointFlags(kFlagManual | kFlagVerified), "manual|verified");
  EXPECT_EQ(FormatPointFlags(kFlagInterpolated), "interpolated");
}

}  // namespace
}  // namespace swarmtrack
