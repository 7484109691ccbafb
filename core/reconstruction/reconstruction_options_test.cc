#include "core/reconstruction/reconstruction_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace swarmtrack {
namespace {

// Each out-of-range value alone gives exactly one problem, naming its field.
TEST(ReconstructionOptionsTest, EachOutOfRangeValueIsRefusedByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using O = ReconstructionOptions;
  const std::vector<std::pair<std::string, std::function<void(O&)>>> cases = {
      {"epipolar_threshold_px", [](O& o) { o.epipolar_threshold_px = 0; }},
      {"epipolar_threshold_px", [nan](O& o) { o.epipolar_threshold_px = nan; }},
      {"kinetic_threshold", [inf](O& o) { o.kinetic_threshold = inf; }},
      {"kinetic_threshold_ratio", [](O& o) { o.kinetic_threshold_ratio = 0; }},
      {"estimation_frames", [](O& o) { o.estimation_frames = 1; }},
      {"switch_penalty_ratio", [](O& o) { o.switch_penalty_ratio = 0; }},
      {"epipolar_weight", [](O& o) { o.epipolar_weight = -1; }},
      {"missing_match_weight", [](O& o) { o.missing_match_weight = -0.5; }},
      {"duplicate_match_weight", [nan](O& o) { o.duplicate_match_weight = nan; }},
      {"kinetic_weight", [](O& o) { o.kinetic_weight = -2; }},
      {"match_normalizer", [](O& o) { o.match_normalizer = 0; }},
      {"num_slots", [](O& o) { o.num_slots = -1; }},
      {"num_slots", [](O& o) { o.num_slots = 2000000; }},
      {"slot_margin_ratio", [](O& o) { o.slot_margin_ratio = -0.1; }},
      {"slot_margin", [](O& o) { o.slot_margin = -1; }},
      {"num_assignments", [](O& o) { o.num_assignments = 0; }},
      {"num_recompositions", [](O& o) { o.num_recompositions = 0; }},
      {"num_configurations", [](O& o) { o.num_configurations = 0; }},
      {"num_configurations", [](O& o) { o.num_configurations = 1000000; }},
      {"num_initial_assignments", [](O& o) { o.num_initial_assignments = 0; }},
      {"reverse_start_frames", [](O& o) { o.reverse_start_frames = -1; }},
      {"commit_delay", [](O& o) { o.commit_delay = 0; }},
      {"refine_depth", [](O& o) { o.refine_depth = -1; }},
      {"refine_hold", [](O& o) { o.refine_hold = 1001; }},
      {"bridge_max_gap", [](O& o) { o.bridge_max_gap = -2; }},
      {"bridge_gate_ratio", [](O& o) { o.bridge_gate_ratio = 0; }},
      {"bridge_min_length", [](O& o) { o.bridge_min_length = 1; }},
      {"merged_epipolar_margin_px", [](O& o) { o.merged_epipolar_margin_px = -1; }},
      {"sharing_price", [](O& o) { o.sharing_price = -1; }},
      {"pricing_rounds", [](O& o) { o.pricing_rounds = 101; }},
      {"num_threads", [](O& o) { o.num_threads = -1; }},
  };
  EXPECT_TRUE(O().Validate().empty());
  for (const auto& [field, set] : cases) {
    O options;
    set(options);
    const std::vector<std::string> problems = options.Validate();
    ASSERT_EQ(problems.size(), 1u) << field;
    EXPECT_EQ(problems.front().rfind(field, 0), 0u) << problems.front();
  }
  // N = 0 is not an error: it means "estimate N".
  O automatic;
  automatic.num_slots = 0;
  EXPECT_TRUE(automatic.Validate().empty());
}

}  // namespace
}  // namespace swarmtrack
