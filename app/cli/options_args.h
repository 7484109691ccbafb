#pragma once

#include "app/cli/arg_parser.h"
#include "core/project/options_json.h"

#include <string>
#include <vector>

namespace swarmtrack::cli {

// Binds a command-line flag for every field of `table` that names one
// (OptionText::flag), to that field of *options, with its help and its
// current value as the default: numbers and integers take a value, a choice
// takes one of its names, a boolean's flag sets it true (false for a
// "--no-" flag). Returns the flags bound, in table order.
template <typename Options>
std::vector<std::string> BindOptionsTable(ArgParser* args, const OptionsTable<Options>& table,
                                          Options* options) {
  std::vector<std::string> flags;
  for (const auto& field : table.fields()) {
    if (!field.text.flag) continue;
    const std::string flag = field.text.flag;
    flags.push_back(flag);
    switch (field.kind) {
      case OptionKind::kNumber:
        args->Add(flag, &(options->*field.number), field.text.value_name, field.text.help);
        break;
      case OptionKind::kInteger:
        args->Add(flag, &(options->*field.integer), field.text.value_name, field.text.help);
        break;
      case OptionKind::kBoolean: {
        const bool value = flag.rfind("--no-", 0) != 0;
        bool* member = &(options->*field.boolean);
        args->AddSwitch(flag, field.text.help, [member, value] { *member = value; });
        break;
      }
      case OptionKind::kChoice: {
        std::string names;
        for (const std::string& name : field.choice_names) names += (names.empty() ? "" : "|") + name;
        const int current = field.choice_index(*options);
        const std::string default_text =
            current >= 0 ? field.choice_names[static_cast<size_t>(current)] : "";
        args->AddCustom(flag, names, field.text.help, default_text,
                        [&field, options, names](const std::string& text) {
                          for (size_t i = 0; i < field.choice_names.size(); ++i) {
                            if (field.choice_names[i] == text) {
                              field.set_choice_index(options, static_cast<int>(i));
                              return std::string();
                            }
                          }
                          return "expected one of " + names + ", got '" + text + "'";
                        });
        break;
      }
      case OptionKind::kNested:
        break;  // nested tables bind their own fields
    }
  }
  return flags;
}

}  // namespace swarmtrack::cli
