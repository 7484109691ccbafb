#include "core/tracks/track_retriangulation.h"

#include "core/geometry/protocol_rig.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmtrack {
namespace {

TrackPoint Seen(const StereoRig& rig, FrameIndex frame, const Eigen::Vector3d& position) {
  TrackPoint point;
  point.frame = frame;
  point.position = position;
  point.left = rig.left.Project(position);
  point.right = rig.right.Project(position);
  point.left_index = frame;
  point.right_index = frame + 1;
  point.flags = kFlagVerified;
  return point;
}

// The protocol rig in a world 1.1 times larger (both translations scaled):
// the same pixels see the points at 1.1 times their old position.
constexpr double kScale = 1.1;
StereoRig ScaledRig() {
  StereoRig rig = MakeProtocolRig();
  rig.left.t *= kScale;
  rig.right.t *= kScale;
  rig.UpdateFundamental();
  return rig;
}

TEST(TrackRetriangulationTest, PointsWithBothPixelsArePlacedByTheNewRig) {
  const StereoRig old_rig = MakeProtocolRig();
  const StereoRig new_rig = ScaledRig();
  TrackSet tracks;
  Track track{7, "fly", {}};
  for (FrameIndex f = 0; f < 5; ++f) {
    track.points.push_back(Seen(old_rig, f, Eigen::Vector3d(0.4 + 0.02 * f, 0.5, 0.5)));
  }
  // An imported 3D point without image positions keeps its position.
  TrackPoint only_3d;
  only_3d.frame = 5;
  only_3d.position = Eigen::Vector3d(0.5, 0.5, 0.5);
  track.points.push_back(only_3d);
  tracks.Add(track);

  const Retriangulation result = RetriangulateTracks(tracks, new_rig);
  EXPECT_EQ(result.triangulated, 5);
  EXPECT_EQ(result.kept, 1);
  EXPECT_EQ(result.failed, 0);
  const Track& moved = *result.tracks.Find(7);
  EXPECT_EQ(moved.label, "fly");
  ASSERT_EQ(moved.points.size(), 6u);
  for (int i = 0; i < 5; ++i) {
    const TrackPoint& before = track.points[i];
    const TrackPoint& after = moved.points[i];
    EXPECT_EQ(after.left, before.left);
    EXPECT_EQ(after.right, before.right);
    EXPECT_EQ(after.left_index, before.left_index);
    EXPECT_EQ(after.flags, before.flags);
    // Where the new rig sees the pixels, no longer where the old rig put them.
    EXPECT_LT((after.position - kScale * before.position).norm(), 1e-6);
    EXPECT_LT((new_rig.left.Project(after.position) - after.left).norm(), 1e-6);
  }
  EXPECT_EQ(moved.points[5], only_3d);

  // The same rig gives the same positions back.
  const Retriangulation same = RetriangulateTracks(tracks, old_rig);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT((same.tracks.Find(7)->points[i].position - track.points[i].position).norm(), 1e-6);
  }
}

TEST(TrackRetriangulationTest, AWeakRigLeavesThePositionsUnknown) {
  const StereoRig rig = MakeProtocolRig();
  StereoRig weak = rig;
  weak.weak = true;
  TrackSet tracks;
  tracks.Add(Track{1, "", {Seen(rig, 0, Eigen::Vector3d(0.5, 0.5, 0.5))}});
  const Retriangulation result = RetriangulateTracks(tracks, weak);
  EXPECT_EQ(result.failed, 1);
  EXPECT_EQ(result.triangulated, 0);
  EXPECT_FALSE(result.tracks.Find(1)->points[0].HasPosition());
  EXPECT_TRUE(result.tracks.Find(1)->points[0].HasLeft());
}

}  // namespace
}  // namespace swarmtrack
