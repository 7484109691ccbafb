#include "core/reconstruction/track_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

TrackPoint Point(int frame, const Eigen::Vector3d& position) {
  TrackPoint point;
  point.frame = frame;
  point.position = position;
  point.left = Eigen::Vector2d(frame, 1.0);
  return point;
}

TEST(TrackSmoothingTest, AveragesInnerPointsOverTheirNeighbours) {
  // x = t^2 with alternating noise +-0.1: inner points become the (1, 2, 1) / 4
  // mean of the original positions, in which this noise cancels.
  std::vector<TrackPoint> track;
  for (int t = 0; t < 5; ++t) {
    track.push_back(Point(t, Eigen::Vector3d(t * t + (t % 2 ? 0.1 : -0.1), 0, 0)));
  }
  const std::vector<TrackPoint> original = track;
  SmoothTrackPositions(&track);
  EXPECT_EQ(track[0].position, original[0].position);
  EXPECT_EQ(track[4].position, original[4].position);
  for (int t = 1; t < 4; ++t) {
    const double expected = 0.25 * (original[t - 1].position.x() + 2 * original[t].position.x() +
                                    original[t + 1].position.x());
    EXPECT_DOUBLE_EQ(track[t].position.x(), expected) << t;
    // What is left is the bias: a quarter of the parabola's acceleration 2.
    EXPECT_NEAR(track[t].position.x(), t * t + 0.5, 1e-12) << t;
    EXPECT_EQ(track[t].left, original[t].left);  // image positions stay
  }
}

TEST(TrackSmoothingTest, KeepsPointsNextToGapsInterpolationsAndUnknowns) {
  std::vector<TrackPoint> track;
  for (int t : {0, 1, 2, 4, 5, 6, 7, 8}) track.push_back(Point(t, Eigen::Vector3d(0, t % 2, 0)));
  track[5].flags = kFlagInterpolated;                  // frame 6
  track[7].position = Eigen::Vector3d::Constant(NAN);  // frame 8 unknown
  const std::vector<TrackPoint> original = track;
  SmoothTrackPositions(&track);
  EXPECT_DOUBLE_EQ(track[1].position.y(), 0.5);        // frame 1, neighbours 0 and 2
  EXPECT_EQ(track[2].position, original[2].position);  // frame 2: gap after it
  EXPECT_EQ(track[3].position, original[3].position);  // frame 4: gap before it
  EXPECT_EQ(track[4].position, original[4].position);  // frame 5: interpolated neighbour
  EXPECT_EQ(track[5].position, original[5].position);  // frame 6: interpolated
  EXPECT_EQ(track[6].position, original[6].position);  // frame 7: unknown neighbour
  std::vector<TrackPoint> two = {Point(0, Eigen::Vector3d::Zero()),
                                 Point(1, Eigen::Vector3d::Ones())};
  SmoothTrackPositions(&two);
  EXPECT_EQ(two[1].position, Eigen::Vector3d::Ones());
}

}  // namespace
}  // namespace swarmtrack
