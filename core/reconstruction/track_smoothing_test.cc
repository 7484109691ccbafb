#include "core/reconstruction/track_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

// A straight line at 0.02 per frame with Gaussian noise of `sigma` per axis.
std::vector<TrackPoint> NoisyLine(int frames, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<TrackPoint> track;
  for (int t = 0; t < frames; ++t) {
    track.push_back(Point(t, Eigen::Vector3d(0.02 * t + noise(rng), noise(rng), noise(rng))));
  }
  return track;
}

double MeanError(const std::vector<TrackPoint>& track) {
  double sum = 0;
  for (const TrackPoint& point : track) {
    sum += (point.position - Eigen::Vector3d(0.02 * point.frame, 0, 0)).norm();
  }
  return sum / track.size();
}

TEST(TrackSmoothingTest, WeightFollowsNoiseAgainstMotion) {
  // Pure noise: -C1 / C0 = 4/6; the estimate is near it (clamped to 2/3).
  EXPECT_NEAR(SmoothingWeight(NoisyLine(400, 0.003, 1)), 2.0 / 3.0, 0.07);
  // Exact points on a parabola: second differences are all equal, C1 = C0 > 0: w = 0.
  std::vector<TrackPoint> parabola;
  for (int t = 0; t < 30; ++t) parabola.push_back(Point(t, Eigen::Vector3d(0.001 * t * t, 0, 0)));
  EXPECT_EQ(SmoothingWeight(parabola), 0.0);
  // Too few pairs of second differences.
  EXPECT_EQ(SmoothingWeight(NoisyLine(9, 0.003, 2)), 0.0);
  EXPECT_GT(SmoothingWeight(NoisyLine(9, 0.003, 2), 6), 0.0);
}

TEST(TrackSmoothingTest, SmoothingLowersTheErrorOfANoisyTrack) {
  std::vector<TrackPoint> track = NoisyLine(200, 0.003, 3);
  const std::vector<TrackPoint> original = track;
  const double w = SmoothingWeight(track);
  SmoothTrackPositions(&track);
  EXPECT_LT(MeanError(track), 0.85 * MeanError(original));
  EXPECT_EQ(track.front().position, original.front().position);  // ends keep theirs
  EXPECT_EQ(track.back().position, original.back().position);
  for (size_t i = 1; i + 1 < track.size(); ++i) {
    const Eigen::Vector3d d =
        original[i - 1].position - 2.0 * original[i].position + original[i + 1].position;
    EXPECT_LT((track[i].position - (original[i].position + 0.5 * w * d)).norm(), 1e-15);
    EXPECT_EQ(track[i].left, original[i].left);  // image positions stay
  }
}

TEST(TrackSmoothingTest, KeepsPointsNextToGapsInterpolationsAndUnknowns) {
  std::vector<TrackPoint> track = NoisyLine(40, 0.003, 4);
  track.erase(track.begin() + 20);                      // a gap between frames 19 and 21
  track[30].flags = kFlagInterpolated;                  // frame 31
  track[35].position = Eigen::Vector3d::Constant(NAN);  // frame 36 unknown
  const std::vector<TrackPoint> original = track;
  ASSERT_GT(SmoothingWeight(track), 0.0);
  SmoothTrackPositions(&track);
  EXPECT_NE(track[10].position, original[10].position);  // an inner point moves
  for (int i : {19, 20, 29, 30, 31, 34, 36}) {
    EXPECT_EQ(track[i].position, original[i].position) << "frame " << track[i].frame;
  }
  EXPECT_TRUE(track[35].position.hasNaN());
}

}  // namespace
}  // namespace swarmtrack
