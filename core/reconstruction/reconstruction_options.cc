#include "core/reconstruction/reconstruction_options.h"

#include <cmath>
#include <sstream>

namespace swarmtrack {
namespace {

// Bounds that keep a typo from exhausting memory.
constexpr int kMaxRanked = 100000;
constexpr int kMaxSlots = 1000000;

void RequirePositive(double value, const char* name, std::vector<std::string>* problems) {
  if (!(std::isfinite(value) && value > 0)) {
    std::ostringstream out;
    out << name << " must be a positive number, got " << value;
    problems->push_back(out.str());
  }
}

void RequireNonNegative(double value, const char* name, std::vector<std::string>* problems) {
  if (!(std::isfinite(value) && value >= 0)) {
    std::ostringstream out;
    out << name << " must be a number >= 0, got " << value;
    problems->push_back(out.str());
  }
}

void RequireRange(int value, int low, int high, const char* name,
                  std::vector<std::string>* problems) {
  if (value < low || value > high) {
    std::ostringstream out;
    out << name << " must be in [" << low << ", " << high << "], got " << value;
    problems->push_back(out.str());
  }
}

}  // namespace

const char* KineticModelName(KineticModel model) {
  switch (model) {
    case KineticModel::kNearestNeighbor:
      return "nn";
    case KineticModel::kSmoothMotion:
      return "sm";
    case KineticModel::kImageNearestNeighbor:
      return "imnn";
    case KineticModel::kImageSmoothMotion:
      return "imsm";
  }
  return "?";
}

std::optional<KineticModel> ParseKineticModel(const std::string& name) {
  for (KineticModel model :
       {KineticModel::kNearestNeighbor, KineticModel::kSmoothMotion,
        KineticModel::kImageNearestNeighbor, KineticModel::kImageSmoothMotion}) {
    if (name == KineticModelName(model)) return model;
  }
  return std::nullopt;
}

bool IsMetricModel(KineticModel model) {
  return model == KineticModel::kNearestNeighbor || model == KineticModel::kSmoothMotion;
}

int KineticHistory(KineticModel model) {
  return (model == KineticModel::kSmoothMotion || model == KineticModel::kImageSmoothMotion) ? 2
                                                                                             : 1;
}

const char* BlobSharingName(BlobSharing sharing) {
  switch (sharing) {
    case BlobSharing::kAny:
      return "any";
    case BlobSharing::kMerged:
      return "merged";
    case BlobSharing::kNone:
      return "none";
  }
  return "?";
}

std::optional<BlobSharing> ParseBlobSharing(const std::string& name) {
  for (BlobSharing sharing : {BlobSharing::kAny, BlobSharing::kMerged, BlobSharing::kNone}) {
    if (name == BlobSharingName(sharing)) return sharing;
  }
  return std::nullopt;
}

std::vector<std::string> ReconstructionOptions::Validate() const {
  std::vector<std::string> problems;
  RequirePositive(epipolar_threshold_px, "epipolar_threshold_px", &problems);
  if (!std::isfinite(kinetic_threshold)) {
    problems.push_back("kinetic_threshold must be finite (<= 0 for automatic)");
  }
  if (!(std::isfinite(kinetic_threshold_ratio) && kinetic_threshold_ratio > 0)) {
    problems.push_back("kinetic_threshold_ratio must be a positive number");
  }
  RequireRange(estimation_frames, 2, 1000000, "estimation_frames", &problems);
  RequirePositive(switch_penalty_ratio, "switch_penalty_ratio", &problems);
  RequireNonNegative(epipolar_weight, "epipolar_weight", &problems);
  RequireNonNegative(missing_match_weight, "missing_match_weight", &problems);
  RequireNonNegative(duplicate_match_weight, "duplicate_match_weight", &problems);
  RequireNonNegative(kinetic_weight, "kinetic_weight", &problems);
  RequirePositive(match_normalizer, "match_normalizer", &problems);
  RequireRange(num_slots, 0, kMaxSlots, "num_slots", &problems);
  RequireNonNegative(slot_margin_ratio, "slot_margin_ratio", &problems);
  RequireRange(slot_margin, 0, kMaxSlots, "slot_margin", &problems);
  RequireRange(num_assignments, 1, kMaxRanked, "num_assignments", &problems);
  RequireRange(num_recompositions, 1, kMaxRanked, "num_recompositions", &problems);
  RequireRange(num_configurations, 1, kMaxRanked, "num_configurations", &problems);
  RequireRange(num_initial_assignments, 1, kMaxRanked, "num_initial_assignments", &problems);
  RequireRange(reverse_start_frames, 0, 100000, "reverse_start_frames", &problems);
  RequireRange(commit_delay, 1, 100000, "commit_delay", &problems);
  RequireRange(refine_depth, 0, 1000, "refine_depth", &problems);
  RequireRange(refine_hold, 0, 1000, "refine_hold", &problems);
  RequireRange(bridge_max_gap, -1, 1000, "bridge_max_gap", &problems);
  RequirePositive(bridge_gate_ratio, "bridge_gate_ratio", &problems);
  RequireRange(bridge_min_length, 2, 1000000, "bridge_min_length", &problems);
  RequireRange(bridge_max_trim, 0, 3, "bridge_max_trim", &problems);
  if (!(bridge_ambiguity_ratio >= 1)) {
    problems.push_back("bridge_ambiguity_ratio must be >= 1, got " +
                       std::to_string(bridge_ambiguity_ratio));
  }
  RequireNonNegative(merged_epipolar_margin_px, "merged_epipolar_margin_px", &problems);
  RequireNonNegative(sharing_price, "sharing_price", &problems);
  RequireRange(pricing_rounds, 0, 100, "pricing_rounds", &problems);
  RequireRange(num_threads, 0, 1024, "num_threads", &problems);
  return problems;
}

}  // namespace swarmtrack
