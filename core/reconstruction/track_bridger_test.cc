#include "core/reconstruction/track_bridger.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmtrack {
namespace {

// Points of a trajectory x(t) = start + velocity t + 0.5 acceleration t^2 over
// [first, last], image positions 100 x the 3D x and y.
std::vector<TrackPoint> Piece(int first, int last, const Eigen::Vector3d& start,
                              const Eigen::Vector3d& velocity,
                              const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero()) {
  std::vector<TrackPoint> points;
  for (int t = first; t <= last; ++t) {
    TrackPoint point;
    point.frame = t;
    point.position = start + velocity * t + 0.5 * acceleration * t * t;
    point.left = 100.0 * point.position.head<2>();
    point.right = 100.0 * point.position.tail<2>();
    point.left_index = t;
    point.right_index = t;
    points.push_back(point);
  }
  return points;
}

struct BridgeRun {
  std::vector<std::vector<TrackPoint>> emitted;
  TrackBridger bridger;
  explicit BridgeRun(BridgeSettings settings)
      : bridger(settings, [this](std::vector<TrackPoint>&& points) {
          emitted.push_back(std::move(points));
        }) {}
};

BridgeSettings Settings(int max_gap, double gate) {
  BridgeSettings settings;
  settings.max_gap = max_gap;
  settings.gate = gate;
  return settings;
}

TEST(TrackBridgerTest, DoesNotFillAGapWhereTheObjectLeftAnImage) {
  // Left image x = 100 (0.01 (t - 5)^2 - 0.01) + shift px: 0 at frames 4 and
  // 6, and at the missing frame 5 the interpolation (tangents -4 px/frame,
  // the slope over frames 2-4, and 3) gives -1.75 px, past the image's left
  // edge at -0.5 (the object left the view), unless shifted in.
  const Eigen::Vector3d velocity(-0.1, 0, 0.01), acceleration(0.02, 0, 0);
  for (const double shift : {0.0, 5.0}) {
    const Eigen::Vector3d start(0.24 + shift / 100, 0.2, 0.3);
    BridgeSettings settings = Settings(2, 0.05);
    settings.left_width = settings.right_width = 800;
    settings.left_height = settings.right_height = 800;
    BridgeRun run(settings);
    run.bridger.Ended(Piece(0, 4, start, velocity, acceleration));
    run.bridger.Advance(5);
    std::vector<TrackPoint> born = Piece(6, 7, start, velocity, acceleration);
    const bool inside = shift > 0;
    ASSERT_EQ(run.bridger.Continue(&born), inside) << "shift " << shift;
    EXPECT_EQ(run.bridger.Bridges(), inside ? 1 : 0);
    if (inside) EXPECT_NEAR(born[5].left.x(), shift - 1.75, 1e-9);
  }
}

TEST(TrackBridgerTest, JoinsAcrossAGapAndInterpolatesIt) {
  // x = 0.02 t + 0.001 t^2: frames 5 and 6 are missing.
  const Eigen::Vector3d start(0.1, 0.2, 0.3), velocity(0.02, 0, 0.01), acceleration(0.002, 0, 0);
  BridgeRun run(Settings(2, 0.01));
  run.bridger.Ended(Piece(0, 4, start, velocity, acceleration));
  run.bridger.Advance(4);
  run.bridger.Advance(7);
  std::vector<TrackPoint> born = Piece(7, 8, start, velocity, acceleration);
  ASSERT_TRUE(run.bridger.Continue(&born));
  ASSERT_EQ(born.size(), 9u);
  for (int t = 0; t <= 8; ++t) {
    const TrackPoint& point = born[t];
    EXPECT_EQ(point.frame, t);
    const Eigen::Vector3d truth = start + velocity * t + 0.5 * acceleration * t * t;
    const bool filled = t == 5 || t == 6;
    EXPECT_EQ(point.HasFlag(kFlagInterpolated), filled) << t;
    EXPECT_EQ(point.left_index, filled ? -1 : t);
    // Hermite with the one-sided velocities: within 0.002 of the parabola.
    EXPECT_LT((point.position - truth).norm(), filled ? 2e-3 : 1e-12) << t;
    EXPECT_LT((point.left - 100.0 * truth.head<2>()).norm(), filled ? 0.2 : 1e-9) << t;
  }
  EXPECT_EQ(run.bridger.Bridges(), 1);
  EXPECT_EQ(run.bridger.FilledFrames(), 2);
  EXPECT_EQ(run.bridger.WaitingPoints(), 0);
  run.bridger.Finish();
  EXPECT_TRUE(run.emitted.empty());  // the joined trajectory is the caller's
}

TEST(TrackBridgerTest, KeepsApartWhatTheGateOrTheGapForbids) {
  const Eigen::Vector3d velocity(0.02, 0, 0);
  {
    // The new piece starts 0.05 off the extrapolation: mean error per step 0.025.
    BridgeRun run(Settings(2, 0.02));
    run.bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));
    std::vector<TrackPoint> born = Piece(6, 7, Eigen::Vector3d(0, 0.05, 0), velocity);
    EXPECT_FALSE(run.bridger.Continue(&born));
    EXPECT_EQ(born.size(), 2u);
    BridgeRun wider(Settings(2, 0.03));
    wider.bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));
    EXPECT_TRUE(wider.bridger.Continue(&born));
  }
  {
    // Three missing frames with max_gap 2; and a new piece overlapping the old one.
    BridgeRun run(Settings(2, 1.0));
    run.bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));
    std::vector<TrackPoint> late = Piece(8, 9, Eigen::Vector3d::Zero(), velocity);
    EXPECT_FALSE(run.bridger.Continue(&late));
    std::vector<TrackPoint> overlapping = Piece(4, 5, Eigen::Vector3d::Zero(), velocity);
    EXPECT_FALSE(run.bridger.Continue(&overlapping));
  }
  {
    // Too short to be continued; never joining with max_gap -1.
    BridgeSettings settings = Settings(2, 1.0);
    settings.min_length = 6;
    BridgeRun run(settings);
    run.bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));
    std::vector<TrackPoint> born = Piece(5, 6, Eigen::Vector3d::Zero(), velocity);
    EXPECT_FALSE(run.bridger.Continue(&born));
    BridgeRun never(Settings(-1, 1.0));
    never.bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));
    EXPECT_EQ(never.emitted.size(), 1u);  // out at once
    EXPECT_FALSE(never.bridger.Continue(&born));
  }
}

TEST(TrackBridgerTest, TakesTheNearestAndEmitsWhenNoJoinCanCome) {
  const Eigen::Vector3d velocity(0.02, 0, 0);
  BridgeRun run(Settings(1, 0.05));
  run.bridger.Ended(Piece(0, 4, Eigen::Vector3d(0, 0.01, 0), velocity));  // 0.01 off
  run.bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));      // exact
  run.bridger.Ended(Piece(0, 5, Eigen::Vector3d(0.5, 0, 0), velocity));
  run.bridger.Advance(6);  // the pieces ending at 4 can still be continued at frame 6
  EXPECT_TRUE(run.emitted.empty());
  std::vector<TrackPoint> born = Piece(5, 6, Eigen::Vector3d::Zero(), velocity);
  ASSERT_TRUE(run.bridger.Continue(&born));
  EXPECT_EQ(born.size(), 7u);
  EXPECT_EQ(born.front().position.y(), 0.0);  // the exact one
  EXPECT_EQ(run.bridger.WaitingPoints(), 11);
  run.bridger.Advance(7);
  ASSERT_EQ(run.emitted.size(), 1u);
  EXPECT_EQ(run.emitted[0].front().position.y(), 0.01);
  run.bridger.Advance(8);
  ASSERT_EQ(run.emitted.size(), 2u);
  EXPECT_EQ(run.emitted[1].front().position.x(), 0.5);
  EXPECT_EQ(run.bridger.WaitingPoints(), 0);
}

TEST(TrackBridgerTest, WeakRigComparesBothImages) {
  // No 3D positions: the image positions decide and are interpolated.
  BridgeSettings settings = Settings(1, 0.5);
  settings.metric = false;
  BridgeRun run(settings);
  std::vector<TrackPoint> ended =
      Piece(0, 4, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.02, 0.01, 0.03));
  std::vector<TrackPoint> born =
      Piece(6, 7, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.02, 0.01, 0.03));
  for (auto* piece : {&ended, &born}) {
    for (TrackPoint& point : *piece) point.position = Eigen::Vector3d::Constant(NAN);
  }
  born[0].right.x() += 0.4;  // 0.4 px off in one image: error (0.4 + 0.4) / 2 / 2 = 0.2
  born[1].right.x() += 0.4;
  run.bridger.Ended(std::move(ended));
  ASSERT_TRUE(run.bridger.Continue(&born));
  ASSERT_EQ(born.size(), 8u);
  EXPECT_TRUE(born[5].HasFlag(kFlagInterpolated));
  EXPECT_FALSE(born[5].HasPosition());
  EXPECT_NEAR(born[5].left.x(), 100.0 * 0.02 * 5, 1e-9);
}

TEST(TrackBridgerTest, DropsAGhostPointAtTheEndAndFillsItsFrame) {
  // The last point before the gap is 0.04 off the line (a wrong pairing made
  // when the object was lost in one view): untrimmed, the join misses the
  // gate; with one point trimmed it fits, and frames 9 and 10 are filled on
  // the line.
  const Eigen::Vector3d velocity(0.02, 0, 0);
  std::vector<TrackPoint> ended = Piece(0, 9, Eigen::Vector3d::Zero(), velocity);
  ended.back().position.y() += 0.04;
  ended.back().left.y() += 4;
  for (const int trim : {0, 1}) {
    BridgeSettings settings = Settings(2, 0.005);
    settings.max_trim = trim;
    BridgeRun run(settings);
    run.bridger.Ended(std::vector<TrackPoint>(ended));
    std::vector<TrackPoint> born = Piece(11, 13, Eigen::Vector3d::Zero(), velocity);
    ASSERT_EQ(run.bridger.Continue(&born), trim == 1) << "trim " << trim;
    if (trim == 0) continue;
    ASSERT_EQ(born.size(), 14u);
    for (int t = 0; t <= 13; ++t) {
      EXPECT_EQ(born[t].frame, t);
      EXPECT_LT((born[t].position - velocity * t).norm(), 1e-9) << t;
      EXPECT_EQ(born[t].HasFlag(kFlagInterpolated), t == 9 || t == 10) << t;
    }
    EXPECT_EQ(run.bridger.TrimmedPoints(), 1);
    EXPECT_EQ(run.bridger.FilledFrames(), 2);
  }
}

TEST(TrackBridgerTest, LeavesAnAmbiguousJoinUnmade) {
  // Two waiting pieces continue into the new one almost equally well: with
  // an ambiguity ratio of 2 neither is joined; with 1 the nearer is.
  const Eigen::Vector3d velocity(0.02, 0, 0);
  for (const double ratio : {2.0, 1.0}) {
    BridgeSettings settings = Settings(1, 0.05);
    settings.ambiguity_ratio = ratio;
    BridgeRun run(settings);
    run.bridger.Ended(Piece(0, 4, Eigen::Vector3d(0, 0.004, 0), velocity));
    run.bridger.Ended(Piece(0, 4, Eigen::Vector3d(0, -0.006, 0), velocity));
    std::vector<TrackPoint> born = Piece(6, 8, Eigen::Vector3d::Zero(), velocity);
    ASSERT_EQ(run.bridger.Continue(&born), ratio == 1.0) << "ratio " << ratio;
    if (ratio == 1.0) EXPECT_EQ(born.front().position.y(), 0.004);
  }
}

TEST(TrackBridgerTest, EvidenceMayPlaceAFilledPoint) {
  // The callback sees every filled point of the join made, and only of it
  // (it marks the blobs it takes), with the point a trim removed there.
  const Eigen::Vector3d velocity(0.02, 0, 0);
  std::vector<FrameIndex> seen;
  BridgeSettings settings = Settings(2, 0.01);
  std::vector<std::vector<TrackPoint>> emitted;
  TrackBridger bridger(
      settings, [&](std::vector<TrackPoint>&& points) { emitted.push_back(points); },
      [&](TrackPoint* point, const TrackPoint* trimmed) {
        EXPECT_EQ(trimmed, nullptr);
        seen.push_back(point->frame);
        point->flags = kFlagOneView;
        return true;
      });
  bridger.Ended(Piece(0, 4, Eigen::Vector3d(0, 0.003, 0), velocity));  // passes the gate too
  bridger.Ended(Piece(0, 4, Eigen::Vector3d::Zero(), velocity));
  std::vector<TrackPoint> born = Piece(7, 9, Eigen::Vector3d::Zero(), velocity);
  ASSERT_TRUE(bridger.Continue(&born));
  EXPECT_EQ(born.front().position.y(), 0.0);
  EXPECT_EQ(seen, (std::vector<FrameIndex>{5, 6}));
  EXPECT_TRUE(born[5].HasFlag(kFlagOneView));
  EXPECT_EQ(bridger.OneViewFrames(), 2);
}

}  // namespace
}  // namespace swarmtrack
