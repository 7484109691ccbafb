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

// One table of the fields of an options struct, so writing, reading and the
// documentation of the project file never disagree. A field added to an
// options struct needs exactly one line in its table (options_json.cc).
template <typename Options>
class OptionsTable {
 public:
  OptionsTable& Number(const char* key, double Options::*member) {
    return Add(
        key, [member](const Options& o) { return nlohmann::ordered_json(o.*member); },
        [member](const nlohmann::json& value, Options* o, const std::string&,
                 const std::string&) -> std::optional<std::string> {
          if (!value.is_number()) return "expected a number, found " + TypeOf(value);
          o->*member = value.get<double>();
          return std::nullopt;
        });
  }

  OptionsTable& Integer(const char* key, int Options::*member) {
    return Add(
        key, [member](const Options& o) { return nlohmann::ordered_json(o.*member); },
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
  }

  OptionsTable& Boolean(const char* key, bool Options::*member) {
    return Add(
        key, [member](const Options& o) { return nlohmann::ordered_json(o.*member); },
        [member](const nlohmann::json& value, Options* o, const std::string&,
                 const std::string&) -> std::optional<std::string> {
          if (!value.is_boolean()) return "expected true or false, found " + TypeOf(value);
          o->*member = value.get<bool>();
          return std::nullopt;
        });
  }

  // An enum written as its name; `values` lists every value.
  template <typename Enum>
  OptionsTable& Choice(const char* key, Enum Options::*member, std::vector<Enum> values,
                       const char* (*name)(Enum)) {
    return Add(
        key, [member, name](const Options& o) { return nlohmann::ordered_json(name(o.*member)); },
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
  }

  // A member struct with its own table, written as a nested object and
  // checked by its own Validate().
  template <typename Sub>
  OptionsTable& Nested(const char* key, Sub Options::*member, const OptionsTable<Sub>& table) {
    return Add(
        key, [member, &table](const Options& o) { return table.ToJson(o.*member); },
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

  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const Field& field : fields_) keys.push_back(field.key);
    return keys;
  }

 private:
  using Setter = std::function<std::optional<std::string>(
      const nlohmann::json&, Options*, const std::string& file, const std::string& key)>;

  struct Field {
    std::string key;
    std::function<nlohmann::ordered_json(const Options&)> get;
    // Sets the member, or says what was wrong with the value (file and key
    // locate errors of nested tables).
    Setter set;
  };

  OptionsTable& Add(const char* key, std::function<nlohmann::ordered_json(const Options&)> get,
                    Setter set) {
    fields_.push_back({key, std::move(get), std::move(set)});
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
};

// The tables of the options saved in project files (and in JSON exports).
const OptionsTable<DetectionOptions>& DetectionOptionsTable();
const OptionsTable<ReconstructionOptions>& ReconstructionOptionsTable();
const OptionsTable<GoaOptions>& GoaOptionsTable();
const OptionsTable<RtOptions>& RtOptionsTable();
const OptionsTable<TrOptions>& TrOptionsTable();
const OptionsTable<TrsOptions>& TrsOptionsTable();
// {"method": "joint", "joint": {...}, "rt": {...}, "tr": {...}, "trs": {...}}
const OptionsTable<ReconstructionRunOptions>& ReconstructionRunOptionsTable();

}  // namespace swarmtrack
