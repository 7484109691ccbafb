#include "core/evaluation/evaluation.h"
#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace swarmtrack {
namespace {

SimulationResult SmallScenario() {
  SimulationOptions options;
  options.num_objects = 20;
  options.frames = 40;
  options.seed = 7;
  return Simulate(options);
}

TEST(EvaluationSimulatedTest, GroundTruthAgainstItselfScoresOne) {
  const TrackSet truth = SmallScenario().truth;
  ASSERT_GE(truth.size(), 20u);
  for (const EvaluationSpace space : {EvaluationSpace::kWorld, EvaluationSpace::kImage}) {
    EvaluationOptions options;
    options.space = space;
    const EvaluationResult r = Evaluate(truth, truth, options);
    EXPECT_EQ(r.ct, 1);
    EXPECT_EQ(r.cp, 1);
    EXPECT_EQ(r.pr, 1);
    EXPECT_EQ(r.mota, 1);
    EXPECT_EQ(r.motp, 0);
    EXPECT_EQ(r.idf1, 1);
    EXPECT_EQ(r.id_switches, 0);
    EXPECT_EQ(r.fragmentations, 0);
    EXPECT_EQ(r.complete_tracks, static_cast<int64_t>(truth.size()));
    EXPECT_EQ(r.truth_points, truth.PointCount());
  }
}

bool IsFarFromEveryOtherTrack(const TrackSet& truth, const Track& track, double distance) {
  for (const Track& other : truth.tracks()) {
    if (other.id == track.id) continue;
    for (const TrackPoint& p : track.points) {
      const TrackPoint* q = other.At(p.frame);
      if (q && (q->position - p.position).norm() < distance) return false;
    }
  }
  return true;
}

TEST(EvaluationSimulatedTest, OnePlantedSwapMovesTheFiguresByTheHandComputedAmount) {
  const TrackSet truth = SmallScenario().truth;
  const double kappa = EvaluationOptions().kappa;
  // Two tracks that share at least 10 frames and stay well apart from every
  // other track, so that only the swap changes the figures.
  const Track* g1 = nullptr;
  const Track* g2 = nullptr;
  for (const Track& a : truth.tracks()) {
    for (const Track& b : truth.tracks()) {
      if (g1 || a.id >= b.id) continue;
      const FrameIndex first = std::max(a.FirstFrame(), b.FirstFrame());
      const FrameIndex last = std::min(a.LastFrame(), b.LastFrame());
      if (last - first >= 10 && IsFarFromEveryOtherTrack(truth, a, 3 * kappa) &&
          IsFarFromEveryOtherTrack(truth, b, 3 * kappa)) {
        g1 = &a;
        g2 = &b;
      }
    }
  }
  ASSERT_NE(g1, nullptr);
  const FrameIndex swap = std::max(g1->FirstFrame(), g2->FirstFrame()) + 5;

  // r1 = g1 before the swap frame, then g2; r2 the other way round.
  TrackSet swapped;
  Track r1, r2;
  r1.id = g1->id;
  r2.id = g2->id;
  int64_t a1 = 0, b1 = 0, a2 = 0, b2 = 0;  // frames of g1 / g2 before / from `swap`
  for (const TrackPoint& p : g1->points) {
    (p.frame < swap ? r1 : r2).points.push_back(p);
    ++(p.frame < swap ? a1 : b1);
  }
  for (const TrackPoint& p : g2->points) {
    (p.frame < swap ? r2 : r1).points.push_back(p);
    ++(p.frame < swap ? a2 : b2);
  }
  for (Track* r : {&r1, &r2}) {
    std::sort(r->points.begin(), r->points.end(),
              [](const TrackPoint& x, const TrackPoint& y) { return x.frame < y.frame; });
  }
  for (const Track& g : truth.tracks()) {
    if (g.id == g1->id) {
      swapped.Add(r1);
    } else if (g.id == g2->id) {
      swapped.Add(r2);
    } else {
      swapped.Add(g);
    }
  }

  const EvaluationResult r = Evaluate(truth, swapped, EvaluationOptions());
  const int64_t n = static_cast<int64_t>(truth.size());
  const int64_t length = truth.PointCount();  // L_g = L_r = GT
  const int64_t swapped_length = a1 + b1 + a2 + b2;
  // Paper: both swapped tracks leave their truth, so they are false; every
  // other track stays complete.
  EXPECT_EQ(r.false_tracks, 2);
  EXPECT_EQ(r.complete_tracks, n - 2);
  EXPECT_DOUBLE_EQ(r.ct, static_cast<double>(length - swapped_length) / length);
  EXPECT_DOUBLE_EQ(r.pr, static_cast<double>(length - swapped_length) / length);
  EXPECT_DOUBLE_EQ(r.cp, static_cast<double>(n - 2) / n);
  // CLEAR-MOT: every point is still matched; both truths change track once.
  EXPECT_EQ(r.id_switches, 2);
  EXPECT_EQ(r.misses, 0);
  EXPECT_EQ(r.false_positives, 0);
  EXPECT_EQ(r.fragmentations, 0);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 2.0 / length);
  // IDF1: the best pairing of {g1, g2} with {r1, r2} keeps the larger side
  // of the swap: IDTP = (L_g - swapped) + max(a1 + a2, b1 + b2).
  const int64_t idtp = length - swapped_length + std::max(a1 + a2, b1 + b2);
  EXPECT_EQ(r.idtp, idtp);
  EXPECT_DOUBLE_EQ(r.idf1, static_cast<double>(idtp) / length);
  // The diagnosis follows the truth a swapped track shares most frames with
  // (the lower id on a tie: g1) and stops at the first frame off it.
  for (const TrackDiagnosis& d : r.diagnoses) {
    if (d.track_id != r1.id && d.track_id != r2.id) continue;
    const bool is_r1 = d.track_id == r1.id;
    const bool follows_own = is_r1 ? a1 >= b2 : a2 > b1;
    const Track& own = is_r1 ? *g1 : *g2;
    const Track& other = is_r1 ? *g2 : *g1;
    EXPECT_EQ(d.verdict, TrackVerdict::kFalse);
    EXPECT_EQ(d.truth_id, follows_own ? own.id : other.id);
    EXPECT_EQ(d.first_error_frame, follows_own ? swap : (is_r1 ? r1 : r2).FirstFrame());
  }
}

}  // namespace
}  // namespace swarmtrack
