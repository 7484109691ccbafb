#include "core/reconstruction/local_refiner.h"

#include "core/reconstruction/cost_terms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

namespace swarmtrack {
namespace {

// A frame whose blob i of each view sees object i at `points[i]`; pairing
// (i, j) exists for every listed pair and lies at the point of its left blob
// unless `ghost_points` gives another one.
struct FrameSpec {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::pair<int, int>> pairs;
  std::vector<Eigen::Vector3d> pair_points;  // empty: the left blob's point
  int right_blobs = -1;                      // -1: as many as points
};

std::shared_ptr<const FramePairings> MakeFrame(int64_t index, const FrameSpec& spec) {
  auto frame = std::make_shared<FramePairings>();
  frame->frame = index;
  const size_t right_blobs = spec.right_blobs < 0 ? spec.points.size() : spec.right_blobs;
  for (size_t i = 0; i < spec.points.size(); ++i) {
    const Detection blob{100.0 + 10.0 * i, 50.0};
    frame->left.push_back(blob);
    frame->left_ideal.emplace_back(blob.x, blob.y);
    if (i >= right_blobs) continue;
    frame->right.push_back(blob);
    frame->right_ideal.emplace_back(blob.x, blob.y);
  }
  for (size_t k = 0; k < spec.pairs.size(); ++k) {
    Pairing pairing;
    pairing.left = spec.pairs[k].first;
    pairing.right = spec.pairs[k].second;
    pairing.cost = 0.5;
    pairing.point = spec.pair_points.empty() ? spec.points[pairing.left] : spec.pair_points[k];
    frame->pairings.push_back(pairing);
  }
  // FramePairings keeps its pairings sorted by (left, right).
  std::stable_sort(frame->pairings.begin(), frame->pairings.end(),
                   [](const Pairing& a, const Pairing& b) {
                     return std::make_pair(a.left, a.right) < std::make_pair(b.left, b.right);
                   });
  return frame;
}

// Slots holding the pairings of the given (left, right) blobs; {-1, -1} is absent.
SlotPairings SlotsOf(const FramePairings& frame, const std::vector<std::pair<int, int>>& blobs) {
  SlotPairings slots;
  for (const auto& [left, right] : blobs) {
    int32_t found = kDummy;
    for (size_t p = 0; p < frame.pairings.size(); ++p) {
      if (frame.pairings[p].left == left && frame.pairings[p].right == right) found = p;
    }
    EXPECT_TRUE(left < 0 || found != kDummy) << "no pairing (" << left << ", " << right << ")";
    slots.push_back(found);
  }
  return slots;
}

constexpr std::pair<int, int> kAbsent{-1, -1};

CostParameters TestParameters() {
  CostParameters parameters;
  parameters.model = KineticModel::kSmoothMotion;
  parameters.epipolar_threshold = 5.0;
  parameters.kinetic_threshold = 0.1;
  parameters.switch_penalty = 0.15;
  parameters.alpha = 0.05;
  parameters.beta1 = 1.7;
  parameters.beta2 = 1.0;
  parameters.gamma = 10.0;
  return parameters;
}

// Sum of Delta E over a configuration sequence, by cost_terms; with
// `feasible`, whether every gate holds (else each frame must keep them).
double TotalCost(const CostParameters& parameters,
                 const std::vector<std::shared_ptr<const FramePairings>>& frames,
                 const std::vector<SlotPairings>& slots, bool* feasible = nullptr) {
  if (feasible != nullptr) *feasible = true;
  double total = 0;
  for (size_t t = 0; t < frames.size(); ++t) {
    ConfigurationHistory history;
    if (t >= 1) history = {frames[t - 1].get(), &slots[t - 1], nullptr, nullptr};
    if (t >= 2) {
      history.before_previous_frame = frames[t - 2].get();
      history.before_previous_slots = &slots[t - 2];
    }
    const FrameCost cost = EvaluateFrameCost(parameters, *frames[t], slots[t], history);
    if (feasible != nullptr) {
      *feasible = *feasible && cost.feasible;
    } else {
      EXPECT_TRUE(cost.feasible) << "frame " << t;
    }
    total += cost.total;
  }
  return total;
}

struct RefinedRun {
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> emitted;
  int64_t moves = 0;
  double reduction = 0;
  int64_t most_buffered = 0;
};

RefinedRun Refine(const std::vector<std::shared_ptr<const FramePairings>>& frames,
                  const std::vector<SlotPairings>& input, RefinerSettings settings) {
  RefinedRun run;
  run.frames = frames;
  LocalRefiner refiner(TestParameters(), settings,
                       [&](const FramePairings& frame, const SlotPairings& slots) {
                         EXPECT_EQ(frame.frame, static_cast<int64_t>(run.emitted.size()));
                         run.emitted.push_back(slots);
                       });
  for (size_t t = 0; t < frames.size(); ++t) {
    refiner.Push(frames[t], input[t]);
    run.most_buffered = std::max(run.most_buffered, refiner.BufferedFrames());
  }
  refiner.Finish();
  run.moves = refiner.AcceptedMoves();
  run.reduction = refiner.CostReduction();
  return run;
}

// Refines `input` and expects every frame to end up with the pairings of
// `expected` (blob pairs per slot), a lower total cost, and the cost removed
// equal to the cost_terms difference.
void ExpectRefinedTo(const std::vector<std::shared_ptr<const FramePairings>>& frames,
                     const std::vector<SlotPairings>& input,
                     const std::vector<std::pair<int, int>>& expected) {
  const RefinedRun run = Refine(frames, input, RefinerSettings());
  ASSERT_EQ(run.emitted.size(), frames.size());
  for (size_t t = 0; t < frames.size(); ++t) {
    EXPECT_EQ(run.emitted[t], SlotsOf(*frames[t], expected)) << "frame " << t;
  }
  const double before = TotalCost(TestParameters(), frames, input);
  const double after = TotalCost(TestParameters(), frames, run.emitted);
  EXPECT_LT(after, before);
  EXPECT_NEAR(run.reduction, before - after, 1e-9);
}

TEST(LocalRefinerTest, UndoesAnIdentitySwapOfTwoCrossingObjects) {
  // A and B fly side by side 0.03 apart; the input swaps their slots from
  // frame 5 on, which the smooth-motion term pays at frames 5 and 6.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 12; ++t) {
    FrameSpec spec;
    spec.points = {Eigen::Vector3d(0.1 * t, 0, 0), Eigen::Vector3d(0.1 * t, 0.03, 0)};
    spec.pairs = {{0, 0}, {1, 1}};
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t < 5 ? SlotPairings{0, 1} : SlotPairings{1, 0});
  }
  const RefinedRun run = Refine(frames, input, RefinerSettings());
  ASSERT_EQ(run.emitted.size(), frames.size());
  for (size_t t = 0; t < frames.size(); ++t) {
    EXPECT_EQ(SlotAt(run.emitted[t], 0), 0) << "frame " << t;
    EXPECT_EQ(SlotAt(run.emitted[t], 1), 1) << "frame " << t;
  }
  const double before = TotalCost(TestParameters(), frames, input);
  const double after = TotalCost(TestParameters(), frames, run.emitted);
  // alpha rho at every frame, and at frame 1 the nearest-neighbour step 0.1 of both.
  EXPECT_NEAR(after, 0.05 * 0.5 * frames.size() + 10.0 * 0.1, 1e-12);
  EXPECT_LT(after, before);
  EXPECT_NEAR(run.reduction, before - after, 1e-9);
  EXPECT_EQ(run.moves, 1);
}

TEST(LocalRefinerTest, LaterFramesFollowTheSwap) {
  // The swap is found while later frames still arrive in the old numbering:
  // the slot permutation must carry it over to them.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 40; ++t) {
    FrameSpec spec;
    spec.points = {Eigen::Vector3d(0.1 * t, 0, 0), Eigen::Vector3d(0.1 * t, 0.03, 0)};
    spec.pairs = {{0, 0}, {1, 1}};
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t < 5 ? SlotPairings{0, 1} : SlotPairings{1, 0});
  }
  RefinerSettings settings;
  settings.depth = 2;
  settings.hold = 0;
  const RefinedRun run = Refine(frames, input, settings);
  for (size_t t = 0; t < frames.size(); ++t) EXPECT_EQ(run.emitted[t], (SlotPairings{0, 1}));
  EXPECT_LE(run.most_buffered, settings.depth + settings.hold + 5);  // bounded window
}

TEST(LocalRefinerTest, ReplacesAOneFrameGhostPairing) {
  // Object 0 takes the ghost pairing (0, 1), 0.04 off its path, at frame 4;
  // the blob-sharing pairing (0, 0) is its true position.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 10; ++t) {
    FrameSpec spec;
    spec.points = {Eigen::Vector3d(0.05 * t, 0, 0), Eigen::Vector3d(0.05 * t, 0.5, 0)};
    spec.pairs = {{0, 0}, {0, 1}, {1, 1}};
    spec.pair_points = {spec.points[0], spec.points[0] + Eigen::Vector3d(0, 0.04, 0),
                        spec.points[1]};
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t == 4 ? SlotPairings{1, 2} : SlotPairings{0, 2});
  }
  const RefinedRun run = Refine(frames, input, RefinerSettings());
  for (size_t t = 0; t < frames.size(); ++t) EXPECT_EQ(run.emitted[t], (SlotPairings{0, 2}));
  const double before = TotalCost(TestParameters(), frames, input);
  EXPECT_NEAR(run.reduction, before - TotalCost(TestParameters(), frames, run.emitted), 1e-9);
}

TEST(LocalRefinerTest, UndoesABlobExchangeInOneViewOverSeveralFrames) {
  // A and B fly side by side; their crossed pairings (0, 1) and (1, 0) lie
  // 0.03 beside them (the right blobs exchanged). The input exchanges the
  // right blobs at frames 5 to 7: undoing one frame of it alone leaves the
  // others and does not pay, undoing all three does.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 14; ++t) {
    FrameSpec spec;
    const Eigen::Vector3d a(0.05 * t, 0, 0), b(0.05 * t, 0.2, 0), shift(0, 0, 0.03);
    spec.points = {a, b};
    spec.pairs = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
    spec.pair_points = {a, b, a + shift, b + shift};
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t >= 5 && t <= 7 ? SlotsOf(*frames.back(), {{0, 1}, {1, 0}})
                                     : SlotsOf(*frames.back(), {{0, 0}, {1, 1}}));
  }
  ExpectRefinedTo(frames, input, {{0, 0}, {1, 1}});
}

TEST(LocalRefinerTest, LinksATrackEndToTheBirthNextToIt) {
  // The input breaks one straight trajectory into two slots at frame 6.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 12; ++t) {
    FrameSpec spec;
    spec.points = {Eigen::Vector3d(0.05 * t, 0, 0)};
    spec.pairs = {{0, 0}};
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t < 6 ? SlotPairings{0, kDummy} : SlotPairings{kDummy, 0});
  }
  const RefinedRun run = Refine(frames, input, RefinerSettings());
  ASSERT_EQ(run.emitted.size(), frames.size());
  // Either slot may hold the joined track (a tail swap or a birth extension).
  const int slot = SlotAt(run.emitted[0], 0) == 0 ? 0 : 1;
  for (size_t t = 0; t < frames.size(); ++t) {
    const bool in_one_slot =
        (SlotAt(run.emitted[t], slot) == 0 && SlotAt(run.emitted[t], 1 - slot) == kDummy);
    EXPECT_TRUE(in_one_slot) << "frame " << t;
  }
}

TEST(LocalRefinerTest, ExtendsBirthsBackOverCrossedGhosts) {
  // A (blob 0 in both views) and B (blob 1) are far apart in 3D, but their
  // crossed pairings (0, 1) and (1, 0) also pass the epipolar gate. The input
  // starts with the two crossed ghosts, which zig-zag, and lets A and B be
  // born only at frame 4, when the ghosts end.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 14; ++t) {
    FrameSpec spec;
    spec.points = {Eigen::Vector3d(0.05 * t, 0, 0), Eigen::Vector3d(0.05 * t, 0.5, 0)};
    spec.pairs = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
    const double zig = 0.04 * (t % 2);
    spec.pair_points = {spec.points[0], spec.points[1], Eigen::Vector3d(0.05 * t, 0.25 + zig, 0.3),
                        Eigen::Vector3d(0.05 * t, 0.25 - zig, -0.3)};
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t < 4 ? SlotsOf(*frames.back(), {kAbsent, kAbsent, {0, 1}, {1, 0}})
                          : SlotsOf(*frames.back(), {{0, 0}, {1, 1}, kAbsent, kAbsent}));
  }
  const RefinedRun run = Refine(frames, input, RefinerSettings());
  ASSERT_EQ(run.emitted.size(), frames.size());
  for (size_t t = 0; t < frames.size(); ++t) {
    EXPECT_EQ(run.emitted[t], SlotsOf(*frames[t], {{0, 0}, {1, 1}, kAbsent, kAbsent}))
        << "frame " << t;
  }
  const double before = TotalCost(TestParameters(), frames, input);
  EXPECT_NEAR(run.reduction, before - TotalCost(TestParameters(), frames, run.emitted), 1e-9);
}

// A (blob 0 in both views) and B (blob 1), far apart, moving in parallel;
// with `ghosts`, also their crossed pairings (0, 1) and (1, 0), which move
// as smoothly as they do.
std::shared_ptr<const FramePairings> SmoothCrossedGhostFrame(int t, bool ghosts) {
  FrameSpec spec;
  spec.points = {Eigen::Vector3d(0.05 * t, 0, 0), Eigen::Vector3d(0.05 * t, 0.5, 0)};
  spec.pairs = {{0, 0}, {1, 1}};
  spec.pair_points = {spec.points[0], spec.points[1]};
  if (ghosts) {
    spec.pairs.insert(spec.pairs.end(), {{0, 1}, {1, 0}});
    spec.pair_points.insert(spec.pair_points.end(), {Eigen::Vector3d(0.05 * t, 0.25, 0.3),
                                                     Eigen::Vector3d(0.05 * t, 0.25, -0.3)});
  }
  return MakeFrame(t, spec);
}

TEST(LocalRefinerTest, RemovesSmoothCrossedGhostsWhole) {
  // As above, but the ghosts move as smoothly as A and B: moving one birth
  // back by one frame then costs what it saves, and only the extension over
  // all four frames, which removes the ghosts and their switches, pays.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 14; ++t) {
    frames.push_back(SmoothCrossedGhostFrame(t, t < 5));
    input.push_back(t < 4 ? SlotsOf(*frames.back(), {kAbsent, kAbsent, {0, 1}, {1, 0}})
                          : SlotsOf(*frames.back(), {{0, 0}, {1, 1}, kAbsent, kAbsent}));
  }
  ExpectRefinedTo(frames, input, {{0, 0}, {1, 1}, kAbsent, kAbsent});
}

TEST(LocalRefinerTest, CutsAGhostThatOutlivesTheBirthOfTheTrueTracks) {
  // The ghosts of the test above go on one frame past A's and B's births, on
  // the true tracks' blobs: the extension shortens them although they continue.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 14; ++t) {
    frames.push_back(SmoothCrossedGhostFrame(t, t < 6));
    if (t < 4) {
      input.push_back(SlotsOf(*frames.back(), {kAbsent, kAbsent, {0, 1}, {1, 0}}));
    } else if (t == 4) {
      input.push_back(SlotsOf(*frames.back(), {{0, 0}, {1, 1}, {0, 1}, {1, 0}}));
    } else {
      input.push_back(SlotsOf(*frames.back(), {{0, 0}, {1, 1}, kAbsent, kAbsent}));
    }
  }
  ExpectRefinedTo(frames, input, {{0, 0}, {1, 1}, kAbsent, kAbsent});
}

TEST(LocalRefinerTest, JoinsTracksAcrossCrossedGhostEnds) {
  // A and B take each other's right blobs at frames 5 to 7 (the crossed
  // pairings zig-zag), end there, and are born again at frame 8 in new slots:
  // the births are extended back over the crossed ends and continue A and B.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 16; ++t) {
    FrameSpec spec;
    const Eigen::Vector3d a(0.05 * t, 0, 0), b(0.05 * t, 0.1, 0);
    const double zig = 0.01 * (t % 2);
    spec.points = {a, b};
    spec.pairs = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
    spec.pair_points = {a, b, Eigen::Vector3d(0.05 * t, 0.03 + zig, 0.03),
                        Eigen::Vector3d(0.05 * t, 0.07 - zig, -0.03)};
    frames.push_back(MakeFrame(t, spec));
    const FramePairings& frame = *frames.back();
    if (t < 5) {
      input.push_back(SlotsOf(frame, {{0, 0}, {1, 1}, kAbsent, kAbsent}));
    } else if (t < 8) {
      input.push_back(SlotsOf(frame, {{0, 1}, {1, 0}, kAbsent, kAbsent}));
    } else {
      input.push_back(SlotsOf(frame, {kAbsent, kAbsent, {0, 0}, {1, 1}}));
    }
  }
  ExpectRefinedTo(frames, input, {{0, 0}, {1, 1}, kAbsent, kAbsent});
}

TEST(LocalRefinerTest, AccountsExactlyAndNeverRaisesTheCost) {
  // Random swarms with ghost pairings and a perturbed truth as input: the
  // cost removed must equal the cost difference computed by cost_terms.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int64_t moves = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const int objects = 12;
    std::vector<Eigen::Vector3d> position(objects), velocity(objects);
    for (int i = 0; i < objects; ++i) {
      position[i] = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      velocity[i] = 0.02 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    }
    std::vector<std::shared_ptr<const FramePairings>> frames;
    std::vector<SlotPairings> input;
    for (int t = 0; t < 30; ++t) {
      FrameSpec spec;
      for (int i = 0; i < objects; ++i) spec.points.push_back(position[i] + t * velocity[i]);
      for (int l = 0; l < objects; ++l) {
        for (int r = 0; r < objects; ++r) {
          if (l != r && (spec.points[l] - spec.points[r]).norm() > 0.15) continue;
          spec.pairs.push_back({l, r});
          spec.pair_points.push_back(spec.points[l] + 0.2 * (spec.points[r] - spec.points[l]));
        }
      }
      frames.push_back(MakeFrame(t, spec));
      SlotPairings slots(objects + trial % 3, kDummy);  // slot counts that differ
      for (int i = 0; i < objects; ++i) {
        // The true pairing (i, i); sometimes a ghost that shares blob i.
        int32_t chosen = kDummy;
        for (size_t k = 0; k < frames.back()->pairings.size(); ++k) {
          const Pairing& p = frames.back()->pairings[k];
          if (p.left == i && p.right == i) chosen = static_cast<int32_t>(k);
        }
        if (t > 0 && t % 7 == i % 7) {
          for (size_t k = 0; k < frames.back()->pairings.size(); ++k) {
            const Pairing& p = frames.back()->pairings[k];
            if (p.left == i && p.right != i) {
              chosen = static_cast<int32_t>(k);
            }
          }
        }
        if (t > 3 && t % 11 == i % 11) chosen = kDummy;  // a gap that splits the track
        slots[i] = chosen;
      }
      input.push_back(slots);
    }
    const CostParameters parameters = TestParameters();
    const RefinedRun run = Refine(frames, input, RefinerSettings());
    ASSERT_EQ(run.emitted.size(), frames.size());
    const double before = TotalCost(parameters, frames, input);
    const double after = TotalCost(parameters, frames, run.emitted);
    EXPECT_LE(after, before + 1e-12) << "trial " << trial;
    EXPECT_NEAR(run.reduction, before - after, 1e-9) << "trial " << trial;
    moves += run.moves;
  }
  EXPECT_GT(moves, 10);
}

// Random swarms whose input has the mistakes the moves undo (ghost pairings,
// gaps, identity swaps, splits into new slots, late births after a ghost,
// blob exchanges in one view over a few frames), refined with several
// settings: the output keeps every gate, never costs more than the input,
// and the cost removed equals the difference computed by cost_terms.
void ExpectExactAccounting(KineticModel model, uint32_t seed, int trials) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto pairing_of = [](const FramePairings& frame, int left, int right) {
    for (size_t k = 0; k < frame.pairings.size(); ++k) {
      if (frame.pairings[k].left == left && frame.pairings[k].right == right) {
        return static_cast<int32_t>(k);
      }
    }
    return kDummy;
  };
  CostParameters parameters = TestParameters();
  parameters.model = model;
  int done = 0;
  for (int attempt = 0; attempt < 50 * trials && done < trials; ++attempt) {
    const int objects = 6 + attempt % 4, length = 24;
    const double box = 0.25 + 0.1 * (attempt % 3);
    std::vector<Eigen::Vector3d> position(objects), velocity(objects), acceleration(objects);
    for (int i = 0; i < objects; ++i) {
      position[i] = box * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      velocity[i] = 0.03 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
      acceleration[i] = 0.002 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    }
    std::vector<std::shared_ptr<const FramePairings>> frames;
    for (int t = 0; t < length; ++t) {
      FrameSpec spec;
      for (int i = 0; i < objects; ++i) {
        spec.points.push_back(position[i] + t * velocity[i] + 0.5 * t * t * acceleration[i]);
      }
      for (int l = 0; l < objects; ++l) {
        for (int r = 0; r < objects; ++r) {
          if (l != r && (spec.points[l] - spec.points[r]).norm() > 0.2) continue;
          spec.pairs.push_back({l, r});
          const double w = l == r ? 0.0 : 0.1 + 0.3 * unit(rng);
          spec.pair_points.push_back(spec.points[l] + w * (spec.points[r] - spec.points[l]));
        }
      }
      frames.push_back(MakeFrame(t, spec));
    }
    const int num_slots = objects + 4;  // spare slots for splits and ghosts
    std::vector<SlotPairings> input(length, SlotPairings(num_slots, kDummy));
    for (int t = 0; t < length; ++t) {
      for (int i = 0; i < objects; ++i) input[t][i] = pairing_of(*frames[t], i, i);
    }
    int spare = objects;
    for (int k = 2 + static_cast<int>(unit(rng) * 6); k > 0; --k) {
      const int kind = static_cast<int>(unit(rng) * 6);
      const int i = static_cast<int>(unit(rng) * objects);
      const int t0 = 1 + static_cast<int>(unit(rng) * (length - 4));
      int j = -1;  // an object close to i at t0
      for (int o = 0; o < objects; ++o) {
        if (o != i && pairing_of(*frames[t0], i, o) != kDummy &&
            pairing_of(*frames[t0], o, i) != kDummy) {
          j = o;
        }
      }
      if (kind == 0) {  // a ghost pairing at one frame
        for (int o = 0; o < objects; ++o) {
          const int32_t q = pairing_of(*frames[t0], i, o);
          if (o != i && q != kDummy && unit(rng) < 0.5) input[t0][i] = q;
        }
      } else if (kind == 1) {  // a gap
        input[t0][i] = kDummy;
      } else if (kind == 2 && j >= 0) {  // an identity swap from t0 on
        for (int t = t0; t < length; ++t) std::swap(input[t][i], input[t][j]);
      } else if (kind == 3 && spare < num_slots) {  // a split into another slot
        const int s = spare++;
        for (int t = t0; t < length; ++t) std::swap(input[t][i], input[t][s]);
      } else if (kind == 4 && spare < num_slots) {  // a late birth after a ghost
        const int s = spare++;
        for (int t = 0, birth = 2 + static_cast<int>(unit(rng) * 5); t < birth; ++t) {
          for (int o = 0; o < objects; ++o) {
            const int32_t q = pairing_of(*frames[t], i, o);
            if (o != i && q != kDummy) input[t][s] = q;
          }
          input[t][i] = kDummy;
        }
      } else if (kind == 5 && j >= 0) {  // a blob exchange in one view over a few frames
        for (int t = t0, end = std::min(length, t0 + 1 + static_cast<int>(unit(rng) * 4)); t < end;
             ++t) {
          const int32_t a = pairing_of(*frames[t], i, j), b = pairing_of(*frames[t], j, i);
          if (a == kDummy || b == kDummy || input[t][i] == kDummy || input[t][j] == kDummy) break;
          input[t][i] = a;
          input[t][j] = b;
        }
      }
    }
    bool feasible = true;
    const double before = TotalCost(parameters, frames, input, &feasible);
    if (!feasible) continue;
    ++done;
    RefinerSettings settings;
    if (attempt % 4 == 1) settings.depth = 2, settings.hold = 0;
    if (attempt % 4 == 2) settings.depth = 5, settings.hold = 3;
    if (attempt % 4 == 3) settings.blob_sharing = BlobSharing::kNone;
    std::vector<SlotPairings> emitted;
    LocalRefiner refiner(
        parameters, settings,
        [&](const FramePairings&, const SlotPairings& slots) { emitted.push_back(slots); });
    for (int t = 0; t < length; ++t) refiner.Push(frames[t], input[t]);
    refiner.Finish();
    ASSERT_EQ(emitted.size(), frames.size());
    for (SlotPairings& slots : emitted) slots.resize(num_slots, kDummy);
    bool kept = true;
    const double after = TotalCost(parameters, frames, emitted, &kept);
    EXPECT_TRUE(kept) << "attempt " << attempt;
    EXPECT_LE(after, before + 1e-9) << "attempt " << attempt;
    EXPECT_NEAR(refiner.CostReduction(), before - after, 1e-9) << "attempt " << attempt;
  }
  EXPECT_EQ(done, trials);
}

// Seed 26 hits both ways a tail swap's nested moves once broke the exact
// accounting (an optimizer-slot mapping swapped in the wrong order, and
// moves reaching beyond the frames the swap was judged on).
TEST(LocalRefinerTest, RandomMistakesAreUndoneWithExactAccountingSmoothMotion) {
  ExpectExactAccounting(KineticModel::kSmoothMotion, 26, 20);
}

TEST(LocalRefinerTest, RandomMistakesAreUndoneWithExactAccountingNearestNeighbour) {
  ExpectExactAccounting(KineticModel::kNearestNeighbor, 26, 20);
}

TEST(LocalRefinerTest, SharingRuleIsKept) {
  // Object 1 leaves the right view at frame 5: from then on only the pairing
  // (1, 0), which shares object 0's right blob, could continue it. That pays
  // off (its left blob is explained) unless the rule forbids sharing.
  std::vector<std::shared_ptr<const FramePairings>> frames;
  std::vector<SlotPairings> input;
  for (int t = 0; t < 12; ++t) {
    FrameSpec spec;
    spec.points = {Eigen::Vector3d(0.05 * t, 0, 0), Eigen::Vector3d(0.05 * t, 0.01, 0)};
    spec.pairs = {{0, 0}, {1, 0}};
    if (t < 5) spec.pairs.push_back({1, 1});
    spec.pair_points = {spec.points[0], spec.points[1]};
    if (t < 5) spec.pair_points.push_back(spec.points[1]);
    spec.right_blobs = t < 5 ? 2 : 1;
    frames.push_back(MakeFrame(t, spec));
    input.push_back(t < 5 ? SlotPairings{0, 2} : SlotPairings{0, kDummy});
  }
  RefinerSettings strict;
  strict.blob_sharing = BlobSharing::kNone;
  const RefinedRun kept = Refine(frames, input, strict);
  for (size_t t = 0; t < frames.size(); ++t) EXPECT_EQ(kept.emitted[t], input[t]);
  const RefinedRun shared = Refine(frames, input, RefinerSettings());
  for (size_t t = 5; t < frames.size(); ++t) EXPECT_EQ(shared.emitted[t], (SlotPairings{0, 1}));
}

}  // namespace
}  // namespace swarmtrack
