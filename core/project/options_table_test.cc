// Every field of every options struct saved in a project has a line in its
// table (options_json.cc): a field left out is never saved, and an edit of
// it alone never reaches the Document, whose sync compares JSON.
#include "core/project/options_json.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <utility>

namespace swarmtrack {
namespace {

// Converts to any field type, so `T{AnyField{}, ...}` compiles exactly when
// T, an aggregate, has at least that many fields.
struct AnyField {
  template <typename T>
  operator T() const;  // declared only: used in unevaluated contexts
};

template <typename T, typename... Fields>
constexpr auto BraceInitializes(int) -> decltype(T{std::declval<Fields>()...}, true) {
  return true;
}
template <typename T, typename... Fields>
constexpr bool BraceInitializes(...) {
  return false;
}

template <typename T, size_t... I>
constexpr bool HasAtLeastFields(std::index_sequence<I...>) {
  return BraceInitializes<T, decltype((void)I, AnyField{})...>(0);
}

// The number of fields of an aggregate.
template <typename T, size_t N = 0>
constexpr size_t FieldCount() {
  if constexpr (HasAtLeastFields<T>(std::make_index_sequence<N + 1>{})) {
    return FieldCount<T, N + 1>();
  } else {
    return N;
  }
}

TEST(OptionsTables, EveryFieldHasAKey) {
  EXPECT_EQ(DetectionOptionsTable().Keys().size(), FieldCount<DetectionOptions>());
  EXPECT_EQ(ReconstructionOptionsTable().Keys().size(), FieldCount<ReconstructionOptions>());
  EXPECT_EQ(GoaOptionsTable().Keys().size(), FieldCount<GoaOptions>());
  EXPECT_EQ(RtOptionsTable().Keys().size(), FieldCount<RtOptions>());
  EXPECT_EQ(TrOptionsTable().Keys().size(), FieldCount<TrOptions>());
  EXPECT_EQ(TrsOptionsTable().Keys().size(), FieldCount<TrsOptions>());
  EXPECT_EQ(ReconstructionRunOptionsTable().Keys().size(),
            FieldCount<ReconstructionRunOptions>());
  EXPECT_EQ(RunCheckOptionsTable().Keys().size(), FieldCount<RunCheckOptions>());
}

// The counting itself: a struct of known shape.
struct ThreeFields {
  int a = 1;
  double b = 2.0;
  GoaOptions nested;
};
static_assert(FieldCount<ThreeFields>() == 3);

TEST(OptionsTables, MergedMarginRoundTrips) {
  ReconstructionOptions options;
  options.merged_epipolar_margin_px = 2.5;
  const auto json = ReconstructionOptionsTable().ToJson(options);
  ASSERT_TRUE(json.contains("merged_epipolar_margin_px"));
  const ReconstructionOptions back =
      ReconstructionOptionsTable().FromJson(nlohmann::json::parse(json.dump()), "p", "joint");
  EXPECT_EQ(back.merged_epipolar_margin_px, 2.5);
}

}  // namespace
}  // namespace swarmtrack
