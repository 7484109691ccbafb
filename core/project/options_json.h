#pragma once

#include "core/base/error.h"
#include "core/detection/blob_detector.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/reconstruction/reconstruction_options.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarmtrack {

// Marks a string for translation without Qt: lupdate reads it as
// QT_TRANSLATE_NOOP (-tr-function-alias), and the GUI translates it with
// QCoreApplication::translate(context, text). The tables use context "Options".
#define SWARMTRACK_TR(context, text) text

// What a person reads about one option, on the command line and in the GUI.
// Plain English; the GUI translates label, tooltip, section and choice labels
// in the context "Options".
struct OptionText {
  const char* flag = nullptr;   // command-line flag ("--epipolar-threshold"); nullptr = none.
                                // A boolean's flag sets it true, or false when it starts "--no-"
  const char* value_name = "";  // what the flag takes ("PX")
  const char* help = "";        // command-line help
  const char* label = nullptr;  // GUI label; nullptr = not in the generated form
  const char* tooltip = "";     // GUI tooltip
};

enum class OptionKind { kNumber, kInteger, kBoolean, kChoice, kNested };

// One table of the fields of an options struct: its JSON key, command-line
// flag, help, GUI label and tooltip, type and choices. The project file, the
// command-line flags (app/cli/options_args.h) and the GUI form
// (widgets/panels/options_form.h) are all made from it, and Validate() checks the
// values, so an option is added in exactly one place (options_json.cc).
template <typename Options>
class OptionsTable {
 public:
  struct Field {
    std::string key;
    OptionKind kind = OptionKind::kNumber;
    OptionText text;
    const char* section = nullptr;  // GUI heading the field comes under (the last Section())
    // Typed access, for the flags and the form (the one of `kind`).
    double Options::*number = nullptr;
    int Options::*integer = nullptr;
    bool Options::*boolean = nullptr;
    std::vector<std::string> choice_names;   // choices as written in JSON and on the CLI
    std::vector<const char*> choice_labels;  // choices in the GUI (same order)
    std::function<int(const Options&)> choice_index;
    std::function<void(Options*, int)> set_choice_index;
    std::function<nlohmann::ordered_json(const Options&)> get;
    // Sets the member, or says what was wrong with the value (file and key
    // locate errors of nested tables).
    std::function<std::optional<std::string>(const nlohmann::json&, Options*,
                                             const std::string& file, const std::string& key)>
        set;
  };

  // A GUI heading over the fields that follow.
  OptionsTable& Section(const char* title) {
    section_ = title;
    return *this;
  }

  OptionsTable& Number(const char* key, double Options::*member, OptionText text = {}) {
    Add(
        key, OptionKind::kNumber, text,
        [member](const Options& o) { return nlohmann::ordered_json(o.*member); },
        [member](const nlohmann::json& value, Options* o, const std::string&,
                 const std::string&) -> std::optional<std::string> {
          if (!value.is_number()) return "expected a number, found " + TypeOf(value);
          o->*member = value.get<double>();
          return std::nullopt;
        });
    fields_.back().number = member;
    return *this;
  }

  OptionsTable& Integer(const char* key, int Options::*member, OptionText text = {}) {
    Add(
        key, OptionKind::kInteger, text,
        [member](const Options& o) { return nlohmann::ordered_json(o.*member); },
        [member](const nlohmann::json& value, Options* o, const std::string&,
                 const std::string&) -> std::optional<std::string> {
          if (!value.is_number_integer()) return "expected an integer, found " + TypeOf(value);
          const bool fits =
              value.is_number_unsigned()
                  ? value.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<int>::max())
                  : value.get<int64_t>() >= std::numeric_limits<int>::min() &&
                        value.get<int64_t>() <= std::numeric_limits<int>::max();
          if (!fits) return "the integer " + value.dump() + " is out of range";
          o->*member = static_cast<int>(value.get<int64_t>());
          return std::nullopt;
        });
    fields_.back().integer = member;
    return *this;
  }

  OptionsTable& Boolean(const char* key, bool Options::*member, OptionText text = {}) {
    Add(
        key, OptionKind::kBoolean, text,
        [member](const Options& o) { return nlohmann::ordered_json(o.*member); },
        [member](const nlohmann::json& value, Options* o, const std::string&,
                 const std::string&) -> std::optional<std::string> {
          if (!value.is_boolean()) return "expected true or false, found " + TypeOf(value);
          o->*member = value.get<bool>();
          return std::nullopt;
        });
    fields_.back().boolean = member;
    return *this;
  }

  // An enum written as its name; `values` lists every value, in the order
  // the GUI offers them, and `labels` (when given) their GUI texts.
  template <typename Enum>
  OptionsTable& Choice(const char* key, Enum Options::*member, std::vector<Enum> values,
                       const char* (*name)(Enum), OptionText text = {},
                       std::vector<const char*> labels = {}) {
    Add(
        key, OptionKind::kChoice, text,
        [member, name](const Options& o) { return nlohmann::ordered_json(name(o.*member)); },
        [member, values, name](const nlohmann::json& value, Options* o, const std::string&,
                               const std::string&) -> std::optional<std::string> {
          std::string names;
          for (Enum candidate : values) {
            if (value.is_string() && value.get<std::string>() == name(candidate)) {
              o->*member = candidate;
              return std::nullopt;
            }
            names += names.empty() ? "" : ", ";
            names += std::string("\"") + name(candidate) + "\"";
          }
          return "expected one of " + names + ", found " + value.dump();
        });
    Field& field = fields_.back();
    for (Enum value : values) field.choice_names.push_back(name(value));
    field.choice_labels = labels.empty() ? std::vector<const char*>() : labels;
    field.choice_index = [member, values](const Options& o) {
      for (size_t i = 0; i < values.size(); ++i) {
        if (values[i] == o.*member) return static_cast<int>(i);
      }
      return -1;
    };
    field.set_choice_index = [member, values](Options* o, int index) {
      o->*member = values.at(static_cast<size_t>(index));
    };
    return *this;
  }

  // A member struct with its own table, written as a nested object and
  // checked by its own Validate().
  template <typename Sub>
  OptionsTable& Nested(const char* key, Sub Options::*member, const OptionsTable<Sub>& table) {
    return Add(
        key, OptionKind::kNested, {},
        [member, &table](const Options& o) { return table.ToJson(o.*member); },
        [member, &table](const nlohmann::json& value, Options* o, const std::string& file,
                         const std::string& where) -> std::optional<std::string> {
          o->*member = table.FromJson(value, file, where, o->*member);
          return std::nullopt;
        });
  }

  // Every field, in table order.
  nlohmann::ordered_json ToJson(const Options& options) const {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const Field& field : fields_) object[field.key] = field.get(options);
    return object;
  }

  // Reads an object written by ToJson over `start`. Missing keys keep their
  // values there (the defaults), so files written before a field existed still load. Throws
  // Error(kParse) located at file and `where`.key for a non-object, an unknown key or a wrong
  // value, and Error(kValidation) at `where` with Validate()'s problems.
  Options FromJson(const nlohmann::json& object, const std::string& file, const std::string& where,
                   Options start = Options()) const {
    if (!object.is_object()) {
      throw Error(ErrorCode::kParse, "expected an object, found " + TypeOf(object),
                  {file, 0, where});
    }
    Options options = std::move(start);
    for (const auto& [key, value] : object.items()) {
      const Field* field = Find(key);
      if (!field) {
        throw Error(ErrorCode::kParse, "unknown parameter (known: " + KnownKeys() + ")",
                    {file, 0, where + "." + key});
      }
      if (auto problem = field->set(value, &options, file, where + "." + key)) {
        throw Error(ErrorCode::kParse, *problem, {file, 0, where + "." + key});
      }
    }
    const std::vector<std::string> problems = options.Validate();
    if (!problems.empty()) {
      std::string message;
      for (const std::string& problem : problems)
        message += (message.empty() ? "" : "; ") + problem;
      throw Error(ErrorCode::kValidation, message, {file, 0, where});
    }
    return options;
  }

  // Every field, in table order.
  const std::vector<Field>& fields() const { return fields_; }

  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const Field& field : fields_) keys.push_back(field.key);
    return keys;
  }

 private:
  using Setter = std::function<std::optional<std::string>(
      const nlohmann::json&, Options*, const std::string& file, const std::string& key)>;

  OptionsTable& Add(const char* key, OptionKind kind, OptionText text,
                    std::function<nlohmann::ordered_json(const Options&)> get, Setter set) {
    Field field;
    field.key = key;
    field.kind = kind;
    field.text = text;
    field.section = section_;
    field.get = std::move(get);
    field.set = std::move(set);
    fields_.push_back(std::move(field));
    return *this;
  }

  const Field* Find(const std::string& key) const {
    for (const Field& field : fields_) {
      if (field.key == key) return &field;
    }
    return nullptr;
  }

  std::string KnownKeys() const {
    std::string keys;
    for (const Field& field : fields_) keys += (keys.empty() ? "" : ", ") + field.key;
    return keys;
  }

  static std::string TypeOf(const nlohmann::json& value) { return value.type_name(); }

  std::vector<Field> fields_;
  const char* section_ = nullptr;
};

// The tables of the options saved in project files (and in JSON exports).
const OptionsTable<DetectionOptions>& DetectionOptionsTable();
const OptionsTable<ReconstructionOptions>& ReconstructionOptionsTable();
const OptionsTable<GoaOptions>& GoaOptionsTable();
const OptionsTable<RtOptions>& RtOptionsTable();
const OptionsTable<TrOptions>& TrOptionsTable();
const OptionsTable<TrsOptions>& TrsOptionsTable();
const OptionsTable<RunCheckOptions>& RunCheckOptionsTable();
// {"method": "joint", "joint": {...}, "rt": {...}, "tr": {...}, "trs": {...},
//  "checks": {...}}
const OptionsTable<ReconstructionRunOptions>& ReconstructionRunOptionsTable();

// {"detection": {...}, "reconstruction": {...}}: the parameters a track
// export records (core/tracks/track_export.h, "parameters").
nlohmann::json RunParametersJson(const DetectionOptions& detection,
                                 const ReconstructionRunOptions& reconstruction);

}  // namespace swarmtrack
