// Every option of every table round-trips through the project JSON and
// through its command-line flag, and has the texts the CLI and the GUI show:
// a field missing from a table fails core/project/options_table_test.cc, a
// table field without a flag or label fails here.
#include "app/cli/options_args.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace swarmtrack::cli {
namespace {

// Fields with no flag, on purpose: the detection threshold's two fields take
// one flag (--threshold, app/cli/detection_args.cc).
bool HasNoFlagOnPurpose(const std::string& key) {
  return key == "threshold_mode" || key == "threshold";
}

// A value other than the field's current one, as JSON and as CLI text.
template <typename Options>
void OtherValue(const typename OptionsTable<Options>::Field& field, const Options& options,
                Options* changed, std::string* text) {
  switch (field.kind) {
    case OptionKind::kNumber: {
      const double value = options.*field.number + 0.5;
      changed->*field.number = value;
      std::ostringstream out;
      out << value;
      *text = out.str();
      break;
    }
    case OptionKind::kInteger: {
      const int value = options.*field.integer + 1;
      changed->*field.integer = value;
      *text = std::to_string(value);
      break;
    }
    case OptionKind::kBoolean:
      changed->*field.boolean = !(options.*field.boolean);
      break;
    case OptionKind::kChoice: {
      const int index = (field.choice_index(options) + 1) % static_cast<int>(field.choice_names.size());
      field.set_choice_index(changed, index);
      *text = field.choice_names[static_cast<size_t>(index)];
      break;
    }
    case OptionKind::kNested:
      break;
  }
}

template <typename Options>
void CheckTable(const OptionsTable<Options>& table, const char* name) {
  SCOPED_TRACE(name);
  const Options defaults;
  for (const auto& field : table.fields()) {
    SCOPED_TRACE(field.key);
    if (field.kind == OptionKind::kNested) continue;
    // The texts the command line and the GUI show.
    EXPECT_TRUE(field.text.label != nullptr && *field.text.label) << "no GUI label";
    EXPECT_TRUE(field.text.tooltip && *field.text.tooltip) << "no GUI tooltip";
    EXPECT_TRUE(field.section != nullptr) << "no GUI section";
    if (field.kind == OptionKind::kChoice) {
      EXPECT_EQ(field.choice_labels.size(), field.choice_names.size()) << "choices without labels";
    }
    if (!field.text.flag) {
      EXPECT_TRUE(HasNoFlagOnPurpose(field.key)) << "no command-line flag";
      continue;
    }
    EXPECT_TRUE(field.text.help && *field.text.help) << "no command-line help";

    Options changed = defaults;
    std::string text;
    OtherValue<Options>(field, defaults, &changed, &text);
    ASSERT_NE(field.get(changed), field.get(defaults)) << "the test's value is the default";

    // JSON: written and read back.
    const nlohmann::ordered_json json = table.ToJson(changed);
    const Options read = table.FromJson(nlohmann::json::parse(json.dump()), "p.swarmproj", name);
    EXPECT_EQ(table.ToJson(read), json);

    // CLI: the flag sets exactly this field.
    Options parsed = defaults;
    ArgParser args("test", "test");
    BindOptionsTable(&args, table, &parsed);
    std::vector<std::string> words = {"test", field.text.flag};
    const bool is_switch = field.kind == OptionKind::kBoolean;
    if (!is_switch) words.push_back(text);
    // A boolean's flag turns it to the value its name says, so it must
    // differ from the default for the test to mean anything.
    if (is_switch) {
      const bool sets = std::string(field.text.flag).rfind("--no-", 0) != 0;
      ASSERT_EQ(sets, changed.*field.boolean) << "a switch that sets the default";
    }
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    std::ostringstream out, err;
    ASSERT_FALSE(args.Parse(static_cast<int>(argv.size()), argv.data(), out, err)) << err.str();
    EXPECT_EQ(table.ToJson(parsed), table.ToJson(changed));
  }
}

TEST(OptionsArgs, EveryOptionRoundTripsThroughJsonAndItsFlag) {
  CheckTable(DetectionOptionsTable(), "detection");
  CheckTable(ReconstructionOptionsTable(), "joint");
  CheckTable(ReconstructionRunOptionsTable(), "reconstruction");
  CheckTable(RunCheckOptionsTable(), "checks");
}

TEST(OptionsArgs, FlagsAreUniqueAcrossTheTablesACommandBinds) {
  std::vector<std::string> flags;
  ArgParser args("test", "test");
  ReconstructionRunOptions run;
  DetectionOptions detection;
  for (const auto& list : {BindOptionsTable(&args, ReconstructionRunOptionsTable(), &run),
                           BindOptionsTable(&args, ReconstructionOptionsTable(), &run.joint),
                           BindOptionsTable(&args, RunCheckOptionsTable(), &run.checks),
                           BindOptionsTable(&args, DetectionOptionsTable(), &detection)}) {
    for (const std::string& flag : list) {
      EXPECT_EQ(std::count(flags.begin(), flags.end(), flag), 0) << flag;
      flags.push_back(flag);
    }
  }
  EXPECT_GT(flags.size(), 40u);
}

TEST(OptionsArgs, BadChoiceNamesTheChoices) {
  ReconstructionOptions options;
  ArgParser args("test", "test");
  BindOptionsTable(&args, ReconstructionOptionsTable(), &options);
  std::vector<std::string> words = {"test", "--kinetic", "fast"};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  std::ostringstream out, err;
  EXPECT_EQ(args.Parse(3, argv.data(), out, err), kExitUsage);
  EXPECT_NE(err.str().find("sm|nn|imsm|imnn"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace swarmtrack::cli
