#include "core/reconstruction/cost_terms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swarmtrack {
namespace {

Detection Blob(double x, double y, bool merged = false) {
  Detection detection;
  detection.x = x;
  detection.y = y;
  detection.merged = merged;
  return detection;
}

Pairing MakePairing(int left, int right, double cost, const Eigen::Vector3d& point) {
  Pairing pairing;
  pairing.left = left;
  pairing.right = right;
  pairing.cost = cost;
  pairing.point = point;
  return pairing;
}

// A frame whose ideal pixels equal the detections.
FramePairings MakeFrame(std::vector<Detection> left, std::vector<Detection> right,
                        std::vector<Pairing> pairings) {
  FramePairings frame;
  frame.left = std::move(left);
  frame.right = std::move(right);
  for (const Detection& d : frame.left) frame.left_ideal.emplace_back(d.x, d.y);
  for (const Detection& d : frame.right) frame.right_ideal.emplace_back(d.x, d.y);
  frame.pairings = std::move(pairings);
  return frame;
}

CostParameters Parameters(KineticModel model) {
  CostParameters parameters;
  parameters.model = model;
  parameters.epipolar_threshold = 5.0;
  parameters.kinetic_threshold = 1.0;
  parameters.switch_penalty = 2.0;
  parameters.alpha = 0.5;
  parameters.beta1 = 3.0;
  parameters.beta2 = 7.0;
  parameters.gamma = 11.0;
  return parameters;
}

TEST(CostTermsTest, ParametersAreNormalizedAsInThePaper) {
  ReconstructionOptions options;
  options.epipolar_threshold_px = 4.0;
  options.epipolar_weight = 2.0;
  options.missing_match_weight = 3.0;
  options.duplicate_match_weight = 5.0;
  options.kinetic_weight = 6.0;
  options.match_normalizer = 0.5;
  options.switch_penalty_ratio = 1.5;
  const CostParameters p = CostParameters::FromOptions(options, 0.2);
  EXPECT_DOUBLE_EQ(p.alpha, 0.5);   // alpha~ / phi_e, phi_e = eps_e
  EXPECT_DOUBLE_EQ(p.beta1, 6.0);   // beta1~ / phi_c
  EXPECT_DOUBLE_EQ(p.beta2, 10.0);  // beta2~ / phi_c
  EXPECT_DOUBLE_EQ(p.gamma, 30.0);  // gamma~ / phi_k, phi_k = eps_k
  EXPECT_DOUBLE_EQ(p.switch_penalty, 0.3);
  EXPECT_DOUBLE_EQ(p.kinetic_threshold, 0.2);
}

TEST(CostTermsTest, EpipolarTermIsTheMeanOverPresentObjects) {
  const FramePairings frame = MakeFrame(
      {Blob(0, 0), Blob(1, 0), Blob(2, 0)}, {Blob(0, 0), Blob(1, 0), Blob(2, 0)},
      {MakePairing(0, 0, 1.0, {}), MakePairing(1, 1, 2.0, {}), MakePairing(2, 2, 4.0, {})});
  EXPECT_DOUBLE_EQ(EpipolarTerm(frame, {0, kDummy, 2}), 2.5);
  EXPECT_DOUBLE_EQ(EpipolarTerm(frame, {kDummy, 1}), 2.0);
  // Only dummies: no present object, no cost.
  EXPECT_DOUBLE_EQ(EpipolarTerm(frame, {kDummy, kDummy}), 0.0);
}

TEST(CostTermsTest, OneToOneTermsCountMissingAndDuplicateCorrespondences) {
  // 3 left + 2 right blobs: |M_t| = 5.
  const FramePairings frame =
      MakeFrame({Blob(0, 0), Blob(1, 0), Blob(2, 0)}, {Blob(0, 0), Blob(1, 0)},
                {MakePairing(0, 0, 1, {}), MakePairing(1, 0, 1, {}), MakePairing(2, 1, 1, {})});
  double missing = 0, duplicate = 0;
  // Right blob 0 corresponds to two left blobs; left 2 and right 1 to none.
  OneToOneTerms(frame, {0, 1, kDummy}, &missing, &duplicate);
  EXPECT_DOUBLE_EQ(missing, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(duplicate, 1.0 / 5.0);
  // Everything explained once.
  OneToOneTerms(frame, {0, 2}, &missing, &duplicate);
  EXPECT_DOUBLE_EQ(missing, 1.0 / 5.0);  // left 1
  EXPECT_DOUBLE_EQ(duplicate, 0.0);
  // Two objects on the very same pairing: still one partner blob each.
  OneToOneTerms(frame, {0, 0}, &missing, &duplicate);
  EXPECT_DOUBLE_EQ(missing, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(duplicate, 0.0);
  // All dummies: every blob unexplained.
  OneToOneTerms(frame, {kDummy, kDummy}, &missing, &duplicate);
  EXPECT_DOUBLE_EQ(missing, 1.0);
  // No blobs at all.
  const FramePairings empty = MakeFrame({}, {}, {});
  OneToOneTerms(empty, {}, &missing, &duplicate);
  EXPECT_DOUBLE_EQ(missing, 0.0);
  EXPECT_DOUBLE_EQ(duplicate, 0.0);
}

TEST(CostTermsTest, KineticDeviationsOfTheFourModels) {
  const KineticPosition before(0, 0, 0, 0), last(1, 0, 0, 0), now(2, 1, 0, 0);
  // NN: |s_t - s_{t-1}| = |(1, 1, 0)|.
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kNearestNeighbor, 2, now, last, before),
                   std::sqrt(2.0));
  // SM: |2 s_{t-1} - s_{t-2} - s_t| = |(2,0,0) - (2,1,0)| = 1.
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kSmoothMotion, 2, now, last, before), 1.0);
  // Initial-time rule: one previous position -> f^<1> (NN); none -> f^<0> = 0.
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kSmoothMotion, 1, now, last, before),
                   std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kSmoothMotion, 0, now, last, before), 0.0);
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kNearestNeighbor, 0, now, last, before), 0.0);
  // Image planes: the sum of the left and the right distances.
  const KineticPosition a(0, 0, 10, 10), b(3, 4, 10, 12), c(6, 8, 10, 14);
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kImageNearestNeighbor, 2, b, a, a), 5.0 + 2.0);
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kImageSmoothMotion, 2, c, b, a), 0.0);
  const KineticPosition off(6, 9, 11, 14);
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kImageSmoothMotion, 2, off, b, a), 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(KineticDeviation(KineticModel::kImageSmoothMotion, 1, off, b, a),
                   std::hypot(3.0, 5.0) + std::hypot(1.0, 2.0));
}

TEST(CostTermsTest, KineticTermWithVisibilitySwitchesAndInitialTime) {
  const CostParameters parameters = Parameters(KineticModel::kSmoothMotion);
  // Three frames of points on the x axis; pairings index the points.
  const auto frame_with = [](std::vector<double> xs) {
    std::vector<Detection> blobs;
    std::vector<Pairing> pairings;
    for (size_t i = 0; i < xs.size(); ++i) {
      blobs.push_back(Blob(i, 0));
      pairings.push_back(MakePairing(i, i, 1.0, Eigen::Vector3d(xs[i], 0, 0)));
    }
    return MakeFrame(blobs, blobs, pairings);
  };
  const FramePairings f0 = frame_with({0.0, 5.0, 9.0});
  const FramePairings f1 = frame_with({0.1, 5.2, 9.0});
  const FramePairings f2 = frame_with({0.3, 5.5, 7.0});
  // Slot 0: present at t-2, t-1, t (SM: |2*0.1 - 0 - 0.3| = 0.1).
  // Slot 1: new at t-1, present at t (f^<1>: |5.5 - 5.2| = 0.3).
  // Slot 2: present at t-1, absent at t (switch). Slot 3: appears at t (switch).
  // Slot 4: absent throughout (not active).
  const SlotPairings x0 = {0, kDummy, kDummy, kDummy, kDummy};
  const SlotPairings x1 = {0, 1, 2, kDummy, kDummy};
  const SlotPairings x2 = {0, 1, kDummy, 2, kDummy};
  bool feasible = true;
  const double kinetic = KineticTerm(parameters, f2, x2, {&f1, &x1, &f0, &x0}, &feasible);
  EXPECT_TRUE(feasible);
  EXPECT_NEAR(kinetic, (0.1 + 0.3 + 2.0 * parameters.switch_penalty) / 4.0, 1e-12);
  // First frame: no history, no kinetic term.
  EXPECT_DOUBLE_EQ(KineticTerm(parameters, f0, x0, {}, &feasible), 0.0);
  // Nothing active: 0.
  const SlotPairings empty = {kDummy, kDummy};
  EXPECT_DOUBLE_EQ(KineticTerm(parameters, f1, empty, {&f0, &empty, nullptr, nullptr}, &feasible),
                   0.0);
  // The eps_k gate: slot 0 jumps from 0.1 to 7.0.
  const SlotPairings jump = {2, 1, kDummy, kDummy, kDummy};
  feasible = true;
  KineticTerm(parameters, f2, jump, {&f1, &x1, &f0, &x0}, &feasible);
  EXPECT_FALSE(feasible);
}

TEST(CostTermsTest, TotalCostCombinesTheWeightedTermsAndGates) {
  const CostParameters parameters = Parameters(KineticModel::kNearestNeighbor);
  const FramePairings f0 =
      MakeFrame({Blob(0, 0), Blob(1, 0)}, {Blob(0, 0), Blob(1, 0)},
                {MakePairing(0, 0, 1.0, {0, 0, 0}), MakePairing(1, 1, 3.0, {1, 0, 0})});
  const FramePairings f1 =
      MakeFrame({Blob(0, 0), Blob(1, 0)}, {Blob(0, 0)},
                {MakePairing(0, 0, 2.0, {0.5, 0, 0}), MakePairing(1, 0, 4.9, {3, 0, 0})});
  const SlotPairings x0 = {0, 1};
  // First frame: alpha f_E + beta1 f_C1 + beta2 f_C2, no f_K.
  const FrameCost first = EvaluateFrameCost(parameters, f0, x0, {});
  EXPECT_TRUE(first.feasible);
  EXPECT_DOUBLE_EQ(first.epipolar, 2.0);
  EXPECT_DOUBLE_EQ(first.missing, 0.0);
  EXPECT_DOUBLE_EQ(first.kinetic, 0.0);
  EXPECT_DOUBLE_EQ(first.total, 0.5 * 2.0);
  // Next frame: slot 0 moves 0.5, slot 1 leaves (dummy pairing, one switch).
  const SlotPairings x1 = {0, kDummy};
  const FrameCost next = EvaluateFrameCost(parameters, f1, x1, {&f0, &x0, nullptr, nullptr});
  EXPECT_TRUE(next.feasible);
  EXPECT_DOUBLE_EQ(next.epipolar, 2.0);
  EXPECT_DOUBLE_EQ(next.missing, 1.0 / 3.0);  // left blob 1 unexplained
  EXPECT_DOUBLE_EQ(next.duplicate, 0.0);
  EXPECT_DOUBLE_EQ(next.kinetic, (0.5 + 2.0) / 2.0);
  EXPECT_DOUBLE_EQ(next.total, 0.5 * 2.0 + 3.0 / 3.0 + 11.0 * 1.25);
  // Both objects on right blob 0: a duplicate; slot 1 moves 2.0 > eps_k.
  const SlotPairings shared = {0, 1};
  const FrameCost gated = EvaluateFrameCost(parameters, f1, shared, {&f0, &x0, nullptr, nullptr});
  EXPECT_DOUBLE_EQ(gated.duplicate, 1.0 / 3.0);
  EXPECT_FALSE(gated.feasible);
  EXPECT_EQ(gated.total, std::numeric_limits<double>::infinity());
  // The eps_e gate.
  CostParameters strict = parameters;
  strict.epipolar_threshold = 1.5;
  EXPECT_FALSE(EvaluateFrameCost(strict, f0, x0, {}).feasible);
}

TEST(CostTermsTest, SharingRules) {
  const FramePairings frame =
      MakeFrame({Blob(0, 0, true), Blob(1, 0)}, {Blob(0, 0), Blob(1, 0), Blob(2, 0)},
                {MakePairing(0, 0, 1, {}), MakePairing(0, 1, 1, {}), MakePairing(1, 1, 1, {}),
                 MakePairing(0, 2, 1, {})});
  const SlotPairings merged_shared = {0, 1};  // left 0 (merged) serves two objects
  const SlotPairings plain_shared = {1, 2};   // right 1 (not merged) serves two
  const SlotPairings triple = {0, 1, 3};      // left 0 serves three
  EXPECT_TRUE(SharingAllowed(BlobSharing::kAny, frame, plain_shared));
  EXPECT_TRUE(SharingAllowed(BlobSharing::kMerged, frame, merged_shared));
  EXPECT_FALSE(SharingAllowed(BlobSharing::kMerged, frame, plain_shared));
  EXPECT_FALSE(SharingAllowed(BlobSharing::kMerged, frame, triple));
  EXPECT_FALSE(SharingAllowed(BlobSharing::kNone, frame, merged_shared));
  EXPECT_TRUE(SharingAllowed(BlobSharing::kNone, frame, {0, 2}));
}

}  // namespace
}  // namespace swarmtrack
