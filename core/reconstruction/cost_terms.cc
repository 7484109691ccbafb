#include "core/reconstruction/cost_terms.h"

#include <algorithm>
#include <limits>

namespace swarmtrack {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Per-blob correspondence counts of a configuration: counts[i] for left blob
// i, counts[left.size() + j] for right blob j. Identical pairings used by two
// objects add one correspondence, as NOC counts distinct partner blobs.
std::vector<int> CorrespondenceCounts(const FramePairings& frame, const SlotPairings& slots) {
  std::vector<int32_t> used;
  used.reserve(slots.size());
  for (int32_t p : slots) {
    if (p != kDummy) used.push_back(p);
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<int> counts(frame.left.size() + frame.right.size(), 0);
  for (int32_t p : used) {
    const Pairing& pairing = frame.pairings[p];
    ++counts[pairing.left];
    ++counts[frame.left.size() + pairing.right];
  }
  return counts;
}

}  // namespace

CostParameters CostParameters::FromOptions(const ReconstructionOptions& options,
                                           double kinetic_threshold) {
  CostParameters parameters;
  parameters.model = options.kinetic_model;
  parameters.epipolar_threshold = options.epipolar_threshold_px;
  parameters.kinetic_threshold = kinetic_threshold;
  parameters.switch_penalty = options.switch_penalty_ratio * kinetic_threshold;
  parameters.alpha = options.epipolar_weight / options.epipolar_threshold_px;
  parameters.beta1 = options.missing_match_weight / options.match_normalizer;
  parameters.beta2 = options.duplicate_match_weight / options.match_normalizer;
  parameters.gamma = options.kinetic_weight / kinetic_threshold;
  return parameters;
}

KineticPosition KineticPositionOf(KineticModel model, const FramePairings& frame, int pairing) {
  const Pairing& p = frame.pairings[pairing];
  if (IsMetricModel(model)) return KineticPosition(p.point.x(), p.point.y(), p.point.z(), 0.0);
  const Eigen::Vector2d& l = frame.left_ideal[p.left];
  const Eigen::Vector2d& r = frame.right_ideal[p.right];
  return KineticPosition(l.x(), l.y(), r.x(), r.y());
}

double KineticDistance(KineticModel model, const KineticPosition& a, const KineticPosition& b) {
  const KineticPosition d = a - b;
  if (IsMetricModel(model)) return d.head<3>().norm();
  return d.head<2>().norm() + d.tail<2>().norm();
}

double KineticDeviation(KineticModel model, int history, const KineticPosition& current,
                        const KineticPosition& previous, const KineticPosition& before_previous) {
  const int j = std::min(history, KineticHistory(model));
  if (j <= 0) return 0.0;
  if (j == 1) return KineticDistance(model, current, previous);
  const KineticPosition predicted = 2.0 * previous - before_previous;
  return KineticDistance(model, current, predicted);
}

double EpipolarTerm(const FramePairings& frame, const SlotPairings& slots) {
  double sum = 0;
  int present = 0;
  for (int32_t p : slots) {
    if (p == kDummy) continue;
    sum += frame.pairings[p].cost;
    ++present;
  }
  return present > 0 ? sum / present : 0.0;
}

void OneToOneTerms(const FramePairings& frame, const SlotPairings& slots, double* missing,
                   double* duplicate) {
  *missing = 0;
  *duplicate = 0;
  const int blobs = frame.BlobCount();
  if (blobs == 0) return;
  int without = 0, extra = 0;
  for (int count : CorrespondenceCounts(frame, slots)) {
    if (count == 0) ++without;
    if (count > 1) extra += count - 1;
  }
  *missing = static_cast<double>(without) / blobs;
  *duplicate = static_cast<double>(extra) / blobs;
}

double KineticTerm(const CostParameters& parameters, const FramePairings& frame,
                   const SlotPairings& slots, const ConfigurationHistory& history, bool* feasible) {
  if (history.previous_frame == nullptr || history.previous_slots == nullptr) return 0.0;
  const SlotPairings& previous = *history.previous_slots;
  const size_t slot_count = std::max(slots.size(), previous.size());
  double sum = 0;
  int active = 0, switching = 0;
  for (size_t n = 0; n < slot_count; ++n) {
    const int32_t now = SlotAt(slots, n);
    const int32_t before = SlotAt(previous, n);
    if (now == kDummy && before == kDummy) continue;
    ++active;
    if (now == kDummy || before == kDummy) {
      ++switching;
      continue;
    }
    const KineticModel model = parameters.model;
    const KineticPosition current = KineticPositionOf(model, frame, now);
    const KineticPosition last = KineticPositionOf(model, *history.previous_frame, before);
    int available = 1;
    KineticPosition older = last;
    if (history.before_previous_frame != nullptr && history.before_previous_slots != nullptr) {
      const int32_t oldest = SlotAt(*history.before_previous_slots, n);
      if (oldest != kDummy) {
        available = 2;
        older = KineticPositionOf(model, *history.before_previous_frame, oldest);
      }
    }
    const double deviation = KineticDeviation(model, available, current, last, older);
    if (deviation > parameters.kinetic_threshold) *feasible = false;
    sum += deviation;
  }
  if (active == 0) return 0.0;
  return (sum + parameters.switch_penalty * switching) / active;
}

FrameCost EvaluateFrameCost(const CostParameters& parameters, const FramePairings& frame,
                            const SlotPairings& slots, const ConfigurationHistory& history) {
  FrameCost cost;
  for (int32_t p : slots) {
    if (p != kDummy && !(frame.pairings[p].cost < parameters.epipolar_threshold)) {
      cost.feasible = false;
    }
  }
  cost.epipolar = EpipolarTerm(frame, slots);
  OneToOneTerms(frame, slots, &cost.missing, &cost.duplicate);
  cost.kinetic = KineticTerm(parameters, frame, slots, history, &cost.feasible);
  cost.total = cost.feasible
                   ? parameters.alpha * cost.epipolar + parameters.beta1 * cost.missing +
                         parameters.beta2 * cost.duplicate + parameters.gamma * cost.kinetic
                   : kInfinity;
  return cost;
}

bool SharingAllowed(BlobSharing sharing, const FramePairings& frame, const SlotPairings& slots) {
  if (sharing == BlobSharing::kAny) return true;
  std::vector<int> users(frame.left.size() + frame.right.size(), 0);
  for (int32_t p : slots) {
    if (p == kDummy) continue;
    ++users[frame.pairings[p].left];
    ++users[frame.left.size() + frame.pairings[p].right];
  }
  for (size_t i = 0; i < users.size(); ++i) {
    if (users[i] <= 1) continue;
    if (sharing == BlobSharing::kNone || users[i] > 2) return false;
    const bool merged =
        i < frame.left.size() ? frame.left[i].merged : frame.right[i - frame.left.size()].merged;
    if (!merged) return false;
  }
  return true;
}

}  // namespace swarmtrack
