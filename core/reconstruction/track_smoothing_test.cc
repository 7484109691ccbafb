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
  // Pure noise: s^2 fits C1 and C2, 12 s^2 / C0 = 2/3; the estimate is near it.
  EXPECT_NEAR(SmoothingWeight(NoisyLine(400, 0.003, 1)), 2.0 / 3.0, 0.07);
  // Exact points on a parabola: second differences are all equal, C1 = C0 > 0: w = 0.
  std::vector<TrackPoint> parabola;
  for (int t = 0; t < 30; ++t) parabola.push_back(Point(t, Eigen::Vector3d(0.001 * t * t, 0, 0)));
  EXPECT_EQ(SmoothingWeight(parabola), 0.0);
  // Too few pairs of second differences two frames apart (5 of 8).
  EXPECT_EQ(SmoothingWeight(NoisyLine(9, 0.003, 2)), 0.0);
  EXPECT_GT(SmoothingWeight(NoisyLine(9, 0.003, 2), {}, 4, 0.0), 0.0);
}

// Random accelerations of `accel` per axis and frame (velocity a random walk
// around 0.02 per frame in x); `truth` receives the exact positions.
std::vector<TrackPoint> Manoeuvring(int frames, double accel, double sigma, unsigned seed,
                                    std::vector<Eigen::Vector3d>* truth) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity(0.02, 0, 0);
  std::vector<TrackPoint> track;
  truth->clear();
  for (int t = 0; t < frames; ++t) {
    truth->push_back(position);
    const Eigen::Vector3d noise(unit(rng), unit(rng), unit(rng));
    track.push_back(Point(t, position + sigma * noise));
    velocity += accel * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    position += velocity;
  }
  return track;
}

double MeanError(const std::vector<TrackPoint>& track, const std::vector<Eigen::Vector3d>& truth) {
  double sum = 0;
  for (size_t i = 0; i < track.size(); ++i) sum += (track[i].position - truth[i]).norm();
  return sum / track.size();
}

TEST(TrackSmoothingTest, LeavesAccurateManoeuvringTracksAlone) {
  // Noise 0.03 mm against accelerations of 5 mm per frame^2 (the rendered
  // demo): smoothing could only add bias, so the weight is 0 on every seed.
  for (unsigned seed = 10; seed < 30; ++seed) {
    std::vector<Eigen::Vector3d> truth;
    std::vector<TrackPoint> track = Manoeuvring(200, 0.005, 0.00003, seed, &truth);
    const double raw = MeanError(track, truth);
    EXPECT_EQ(SmoothingWeight(track), 0.0) << "seed " << seed;
    SmoothTrackPositions(&track);
    EXPECT_LE(MeanError(track, truth), raw) << "seed " << seed;
  }
}

TEST(TrackSmoothingTest, SmoothsNoisyManoeuvringTracks) {
  // Noise 2 mm against accelerations of 2 mm per frame^2 (the fast path):
  // the weight is near 12 s^2 / (18 s^2 + 3 a^2) = 1/2 and the error falls.
  for (unsigned seed = 30; seed < 40; ++seed) {
    std::vector<Eigen::Vector3d> truth;
    std::vector<TrackPoint> track = Manoeuvring(100, 0.002, 0.002, seed, &truth);
    const double raw = MeanError(track, truth);
    EXPECT_NEAR(SmoothingWeight(track), 0.5, 0.2) << "seed " << seed;
    SmoothTrackPositions(&track);
    EXPECT_LT(MeanError(track, truth), 0.9 * raw) << "seed " << seed;
  }
}

TEST(TrackSmoothingTest, MarkedOutliersAreRepairedButNotSpreadToTheirNeighbours) {
  // Exact points with a 20 mm outlier every 15 frames (merged blobs): as white
  // noise they would call for smoothing, which would move the exact
  // neighbours; marked, they leave the weight at 0 and only they move,
  // towards the truth.
  std::vector<Eigen::Vector3d> truth;
  std::vector<TrackPoint> track = Manoeuvring(200, 0.005, 0.0, 50, &truth);
  std::vector<bool> merged(track.size(), false);
  for (size_t i = 7; i < track.size(); i += 15) {
    track[i].position += Eigen::Vector3d(0.012, -0.012, 0.012);
    merged[i] = true;
  }
  EXPECT_GT(SmoothingWeight(track), 0.0);
  EXPECT_EQ(SmoothingWeight(track, merged), 0.0);
  const double w_outlier = OutlierWeight(track, merged);
  EXPECT_GT(w_outlier, 0.5);
  EXPECT_LE(w_outlier, 1.0);
  const std::vector<TrackPoint> original = track;
  SmoothTrackPositions(&track, merged);
  double before = 0, after = 0;
  for (size_t i = 0; i < track.size(); ++i) {
    if (!merged[i]) {
      EXPECT_EQ(track[i].position, original[i].position) << "frame " << i;
      continue;
    }
    before += (original[i].position - truth[i]).norm();
    after += (track[i].position - truth[i]).norm();
  }
  EXPECT_LT(after, 0.7 * before);
  // Too few marked points for an estimate: nothing moves.
  std::vector<bool> one(track.size(), false);
  one[7] = true;
  EXPECT_EQ(OutlierWeight(original, one), 0.0);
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
