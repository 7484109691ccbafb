#include "app/cli/arg_parser.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/io/csv.h"

namespace swarmtrack::cli {
namespace {

std::string DefaultText(double value) { return FormatDouble(value); }

}  // namespace

ArgParser::ArgParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

void ArgParser::AddOption(Option option) { options_.push_back(std::move(option)); }

void ArgParser::Add(const std::string& name, std::string* value, const std::string& value_name,
                    const std::string& help) {
  AddOption({name, value_name, help, *value, false, false, [value](const std::string& text) {
               *value = text;
               return std::string();
             }});
}

void ArgParser::Add(const std::string& name, std::optional<std::string>* value,
                    const std::string& value_name, const std::string& help) {
  AddOption({name, value_name, help, value->value_or(""), false, false,
             [value](const std::string& text) {
               *value = text;
               return std::string();
             }});
}

void ArgParser::Add(const std::string& name, double* value, const std::string& value_name,
                    const std::string& help) {
  AddOption({name, value_name, help, DefaultText(*value), false, false,
             [value](const std::string& text) {
               double parsed = 0;
               if (!ParseDouble(text, &parsed)) return "expected a finite number, got '" + text + "'";
               *value = parsed;
               return std::string();
             }});
}

void ArgParser::Add(const std::string& name, int* value, const std::string& value_name,
                    const std::string& help) {
  AddOption({name, value_name, help, std::to_string(*value), false, false,
             [value](const std::string& text) {
               int64_t parsed = 0;
               if (!ParseInt(text, &parsed) || parsed < INT32_MIN || parsed > INT32_MAX) {
                 return "expected an integer, got '" + text + "'";
               }
               *value = static_cast<int>(parsed);
               return std::string();
             }});
}

void ArgParser::Add(const std::string& name, int64_t* value, const std::string& value_name,
                    const std::string& help) {
  AddOption({name, value_name, help, std::to_string(*value), false, false,
             [value](const std::string& text) {
               if (!ParseInt(text, value)) return "expected an integer, got '" + text + "'";
               return std::string();
             }});
}

void ArgParser::AddChoice(const std::string& name, std::string* value,
                          std::vector<std::string> choices, const std::string& help) {
  std::string value_name;
  for (const auto& choice : choices) value_name += (value_name.empty() ? "" : "|") + choice;
  AddOption({name, value_name, help, *value, false, false,
             [value, choices, value_name](const std::string& text) {
               if (std::find(choices.begin(), choices.end(), text) == choices.end()) {
                 return "expected one of " + value_name + ", got '" + text + "'";
               }
               *value = text;
               return std::string();
             }});
}

void ArgParser::AddFlag(const std::string& name, bool* value, const std::string& help) {
  AddSwitch(name, help, [value] { *value = true; });
}

void ArgParser::AddCustom(const std::string& name, const std::string& value_name,
                          const std::string& help, const std::string& default_text,
                          std::function<std::string(const std::string&)> set) {
  AddOption({name, value_name, help, default_text, false, false, std::move(set)});
}

void ArgParser::AddSwitch(const std::string& name, const std::string& help,
                          std::function<void()> on) {
  AddOption({name, "", help, "", false, false, [on = std::move(on)](const std::string&) {
               on();
               return std::string();
             }});
}

void ArgParser::Required(const std::string& name, std::string* value,
                         const std::string& value_name, const std::string& help) {
  Add(name, value, value_name, help);
  options_.back().required = true;
  options_.back().default_text.clear();
}

bool ArgParser::Given(const std::string& name) const {
  for (const Option& option : options_) {
    if (option.name == name) return option.given;
  }
  return false;
}

std::optional<int> ArgParser::Parse(int argc, char** argv, std::ostream& out,
                                    std::ostream& err) {
  auto usage_error = [&](const std::string& message) {
    err << "swarmtrack " << command_ << ": " << message << "\n"
        << "Try 'swarmtrack " << command_ << " --help'.\n";
    return kExitUsage;
  };
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      PrintUsage(out);
      return kExitSuccess;
    }
    std::string inline_value;
    bool has_inline_value = false;
    if (const size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_inline_value = true;
    }
    auto it = std::find_if(options_.begin(), options_.end(),
                           [&](const Option& option) { return option.name == arg; });
    if (it == options_.end()) return usage_error("unknown option '" + arg + "'");
    std::string value;
    if (!it->value_name.empty()) {
      if (has_inline_value) {
        value = inline_value;
      } else if (i + 1 < argc) {
        value = argv[++i];
      } else {
        return usage_error("option " + arg + " needs a value (" + it->value_name + ")");
      }
    } else if (has_inline_value) {
      return usage_error("option " + arg + " takes no value");
    }
    if (const std::string problem = it->set(value); !problem.empty()) {
      return usage_error(arg + ": " + problem);
    }
    it->given = true;
    given_values_[it->name] = value;
  }
  for (const Option& option : options_) {
    if (option.required && !option.given) {
      return usage_error("missing required option " + option.name);
    }
  }
  return std::nullopt;
}

std::vector<std::string> ArgParser::NameOptions(
    const std::vector<std::string>& problems,
    const std::function<std::vector<std::string>()>& validate) {
  if (problems.empty()) return {};
  // Problems `validate` does not report itself are not any option's to name.
  const std::vector<std::string> baseline = validate();
  const auto reported = [&baseline](const std::string& problem) {
    return std::find(baseline.begin(), baseline.end(), problem) != baseline.end();
  };
  std::vector<std::string> names(problems.size());
  for (Option& option : options_) {
    // Flags cannot be put back to false; required options have no default.
    if (!option.given || option.value_name.empty() || option.required) continue;
    option.set(option.default_text);
    const std::vector<std::string> remaining = validate();
    option.set(given_values_[option.name]);
    for (size_t k = 0; k < problems.size(); ++k) {
      if (!reported(problems[k])) continue;
      if (std::find(remaining.begin(), remaining.end(), problems[k]) != remaining.end()) continue;
      names[k] += (names[k].empty() ? "" : ", ") + option.name;
    }
  }
  validate();  // whatever it derives from the variables is as given again
  std::vector<std::string> named;
  for (size_t k = 0; k < problems.size(); ++k) {
    named.push_back(names[k].empty() ? problems[k] : names[k] + ": " + problems[k]);
  }
  return named;
}

void ArgParser::PrintUsage(std::ostream& out) const {
  out << "Usage: swarmtrack " << command_;
  for (const Option& option : options_) {
    if (option.required) out << ' ' << option.name << ' ' << option.value_name;
  }
  out << " [options]\n\n" << summary_ << "\n\nOptions:\n";
  for (const Option& option : options_) {
    std::string left = "  " + option.name;
    if (!option.value_name.empty()) left += " " + option.value_name;
    out << std::left << std::setw(30) << left;
    if (left.size() >= 30) out << "\n" << std::string(30, ' ');
    out << option.help;
    if (option.required) {
      out << " (required)";
    } else if (!option.value_name.empty() && !option.default_text.empty()) {
      out << " [default: " << option.default_text << "]";
    }
    out << "\n";
  }
  out << std::left << std::setw(30) << "  -h, --help" << "show this help\n";
  if (!epilog_.empty()) out << "\n" << epilog_ << "\n";
}

}  // namespace swarmtrack::cli
