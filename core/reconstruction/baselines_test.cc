#include "core/reconstruction/baselines.h"

#include "core/base/error.h"
#include "core/evaluation/evaluation.h"
#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace swarmtrack {
namespace {

const SimulationResult& Scenario() {
  static const SimulationResult result = [] {
    SimulationOptions options;
    options.num_objects = 20;
    options.frames = 40;
    options.speed = 0.02;
    options.smoothness = 0.7;
    options.seed = 3;
    return Simulate(options);
  }();
  return result;
}

// The tracks are well-formed, in 3D, and refer to the detections they
// were made from; filled-in points are flagged and refer to none.
void ExpectValidTracks(const TrackSet& tracks, const SimulationResult& scenario) {
  EXPECT_TRUE(tracks.CheckInvariants().empty());
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Track& track = tracks.tracks()[i];
    ASSERT_FALSE(track.empty());
    EXPECT_EQ(track.id, static_cast<TrackId>(i));
    if (i > 0) {
      EXPECT_LE(tracks.tracks()[i - 1].FirstFrame(), track.FirstFrame());
    }
    for (const TrackPoint& p : track.points) {
      ASSERT_TRUE(p.position.allFinite()) << "track " << track.id << " frame " << p.frame;
      ASSERT_TRUE(p.left.allFinite() && p.right.allFinite());
      ASSERT_LT(p.frame, static_cast<FrameIndex>(scenario.left.frames.size()));
      EXPECT_EQ(p.HasFlag(kFlagInterpolated), p.left_index < 0 || p.right_index < 0);
      if (p.left_index >= 0) {
        ASSERT_LT(p.left_index, static_cast<int>(scenario.left.frames[p.frame].size()));
        const Detection& d = scenario.left.frames[p.frame][p.left_index];
        EXPECT_EQ(p.left, Eigen::Vector2d(d.x, d.y));
      }
      if (p.right_index >= 0) {
        ASSERT_LT(p.right_index, static_cast<int>(scenario.right.frames[p.frame].size()));
        const Detection& d = scenario.right.frames[p.frame][p.right_index];
        EXPECT_EQ(p.right, Eigen::Vector2d(d.x, d.y));
      }
    }
  }
  // No left detection is used twice in a frame.
  std::vector<std::vector<int>> left_uses(scenario.left.frames.size());
  for (const Track& track : tracks.tracks()) {
    for (const TrackPoint& p : track.points) {
      if (p.left_index < 0) continue;
      for (int used : left_uses[p.frame]) EXPECT_NE(used, p.left_index);
      left_uses[p.frame].push_back(p.left_index);
    }
  }
}

EvaluationResult Score(const TrackSet& tracks, const char* name) {
  const EvaluationResult r = Evaluate(Scenario().truth, tracks, EvaluationOptions());
  std::cout << name << ": " << FormatEvaluationSummary(r) << "\n";
  return r;
}

// Floors, about 0.1 below what each baseline measured on this fixed scenario
// (Debug build, 2026-12-12): RT CT 0.829 CP 0.550 PR 0.825; TR CT 0.501
// CP 0.350 PR 0.804; TRS CT 0.681 CP 0.150 PR 0.896. The simulation is
// identical on every machine, so only a change of behaviour moves them; a
// drop of 0.1 in CT is about two of the 20 ground-truth tracks lost.
TEST(BaselinesTest, RtProducesValidTracks) {
  const TrackSet tracks =
      ReconstructRt(Scenario().left, Scenario().right, Scenario().rig, RtOptions());
  ExpectValidTracks(tracks, Scenario());
  const EvaluationResult r = Score(tracks, "RT");
  EXPECT_GT(r.ct, 0.7);
  EXPECT_GT(r.cp, 0.45);
  EXPECT_GT(r.pr, 0.7);
}

TEST(BaselinesTest, TrProducesValidTracks) {
  const TrackSet tracks =
      ReconstructTr(Scenario().left, Scenario().right, Scenario().rig, TrOptions());
  ExpectValidTracks(tracks, Scenario());
  const EvaluationResult r = Score(tracks, "TR");
  EXPECT_GT(r.ct, 0.4);
  EXPECT_GT(r.cp, 0.25);
  EXPECT_GT(r.pr, 0.7);
}

TEST(BaselinesTest, TrsProducesValidTracks) {
  const TrackSet tracks =
      ReconstructTrs(Scenario().left, Scenario().right, Scenario().rig, TrsOptions());
  ExpectValidTracks(tracks, Scenario());
  const EvaluationResult r = Score(tracks, "TRS");
  EXPECT_GT(r.ct, 0.58);
  EXPECT_GT(r.cp, 0.05);
  EXPECT_GT(r.pr, 0.8);
}

TEST(BaselinesTest, InvalidOptionsWeakRigAndStopAreErrors) {
  const SimulationResult& s = Scenario();
  RtOptions rt;
  rt.epipolar_gate_px = -1;
  rt.tracker.max_cost = 2;
  EXPECT_EQ(rt.Validate().size(), 2u);
  EXPECT_THROW(ReconstructRt(s.left, s.right, s.rig, rt), Error);
  TrOptions tr;
  tr.min_overlap = 0;
  EXPECT_EQ(tr.Validate().size(), 1u);
  TrsOptions trs;
  trs.max_gap = -1;
  trs.min_segment_length = 1;
  EXPECT_EQ(trs.Validate().size(), 2u);
  EXPECT_TRUE(RtOptions().Validate().empty());
  EXPECT_TRUE(TrOptions().Validate().empty());
  EXPECT_TRUE(TrsOptions().Validate().empty());

  StereoRig weak = s.rig;
  weak.weak = true;
  const auto expect_code = [](const std::function<void()>& run, ErrorCode code) {
    try {
      run();
      ADD_FAILURE() << "expected an error";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), code) << error.what();
    }
  };
  expect_code([&] { ReconstructTr(s.left, s.right, weak, TrOptions()); },
              ErrorCode::kInvalidArgument);
  StopToken stop;
  stop.RequestStop();
  expect_code([&] { ReconstructRt(s.left, s.right, s.rig, RtOptions(), stop); },
              ErrorCode::kCancelled);
  expect_code([&] { ReconstructTr(s.left, s.right, s.rig, TrOptions(), stop); },
              ErrorCode::kCancelled);
  expect_code([&] { ReconstructTrs(s.left, s.right, s.rig, TrsOptions(), stop); },
              ErrorCode::kCancelled);
}

TEST(BaselinesTest, EmptyDetectionsGiveNoTracks) {
  const DetectionSequence none;
  const StereoRig& rig = Scenario().rig;
  EXPECT_TRUE(ReconstructRt(none, none, rig, RtOptions()).empty());
  EXPECT_TRUE(ReconstructTr(none, none, rig, TrOptions()).empty());
  EXPECT_TRUE(ReconstructTrs(none, none, rig, TrsOptions()).empty());
}

TEST(GoaTest, SmoothMotionCost) {
  const Eigen::Vector3d step(1, 0, 0);
  EXPECT_DOUBLE_EQ(SmoothMotionCost(step, step, 0.1), 0.0);
  // Reversal: direction term 0.1 * (1 - (-1)) / 2, same speed.
  EXPECT_DOUBLE_EQ(SmoothMotionCost(step, -step, 0.1), 0.1);
  // Double speed, same direction: 0.9 * (1 - 2 sqrt(2) / 3).
  EXPECT_NEAR(SmoothMotionCost(step, 2 * step, 0.1), 0.9 * (1 - 2 * std::sqrt(2.0) / 3), 1e-12);
}

TEST(GoaTest, CrossingStraightLinesKeepTheirIdentity) {
  // Two points cross at frame 5 on straight lines: a nearest-neighbour rule
  // is ambiguous there, the smooth-motion cost is not.
  std::vector<std::vector<Eigen::Vector3d>> points(11);
  for (int f = 0; f <= 10; ++f) {
    points[f].emplace_back(f, f, 0);
    points[f].emplace_back(f, 10 - f, 0);
  }
  points[7].erase(points[7].begin());  // one missing point, interpolated
  GoaOptions options;
  options.max_displacement = 2.0;
  const std::vector<GoaTrack> tracks = TrackGoa(points, options);
  ASSERT_EQ(tracks.size(), 2u);
  for (const GoaTrack& track : tracks) {
    ASSERT_EQ(track.size(), 11u);
    const double slope = track.back().position.y() - track.front().position.y();
    for (const GoaPoint& p : track) {
      EXPECT_NEAR(p.position.y(), track.front().position.y() + slope * p.frame / 10, 1e-12);
    }
  }
  EXPECT_EQ(tracks[0][7].index, -1);
}

}  // namespace
}  // namespace swarmtrack
