#include "core/calibration/storage_tree.h"

#include "core/base/error.h"

#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string_view>

namespace swarmtrack {
namespace {

const StorageNode& NoneNode() {
  static const StorageNode none;
  return none;
}

[[noreturn]] void Fail(const std::string& path, int line, const std::string& message) {
  throw Error(ErrorCode::kParse, message, ErrorLocation{path, line, ""});
}

// 1-based line of byte offsets, for parsers that report offsets.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  int LineOf(size_t offset) const {
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                                newlines_.begin());
  }

 private:
  std::vector<size_t> newlines_;
};

bool ParseNumberToken(std::string_view token, double* value) {
  std::string_view body = token;
  bool negative = false;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  // YAML and OpenCV spell non-finite numbers .Inf and .Nan.
  std::string lower(body);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".inf") {
    *value = negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    return true;
  }
  if (lower == ".nan") {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (body.empty() || !(std::isdigit(static_cast<unsigned char>(body.front())) ||
                        body.front() == '.')) {
    return false;  // from_chars would take "inf" and "nan": those are strings here
  }
  double parsed = 0.0;
  const auto result = std::from_chars(body.data(), body.data() + body.size(), parsed);
  if (result.ec != std::errc() || result.ptr != body.data() + body.size()) return false;
  *value = negative ? -parsed : parsed;
  return true;
}

// A plain (unquoted) scalar is a number when it reads as one, as OpenCV types it.
StorageNode ScalarNode(const std::string& text, bool quoted, int line) {
  if (!quoted && !text.empty()) {
    std::string_view digits = text;
    if (digits.front() == '+') digits.remove_prefix(1);
    int64_t integer = 0;
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), integer);
    if (!digits.empty() && result.ec == std::errc() &&
        result.ptr == digits.data() + digits.size()) {
      return StorageNode::Int(integer, line);
    }
    double real = 0.0;
    if (ParseNumberToken(text, &real)) return StorageNode::Real(real, line);
  }
  return StorageNode::String(text, line);
}

// Bounds what a document may expand to: nesting depth and node count.
struct Budget {
  std::string path;
  size_t nodes_left = 0;

  void Enter(int depth, int line) {
    if (depth > kMaxStorageDepth) {
      Fail(path, line,
           "nesting deeper than " + std::to_string(kMaxStorageDepth) +
               " levels: not a calibration file");
    }
    if (nodes_left == 0) {
      Fail(path, line,
           "the document expands to more values than its text holds (YAML aliases "
           "\"*name\" are not supported in calibration files)");
    }
    --nodes_left;
  }
};

void InsertUnique(StorageNode* map, std::string key, StorageNode value, const Budget& budget,
                  int line) {
  if (key.empty()) Fail(budget.path, line, "syntax error: a key is empty");
  if (std::find(map->keys().begin(), map->keys().end(), key) != map->keys().end()) {
    Fail(budget.path, line, "syntax error: the key \"" + key + "\" appears twice in one map");
  }
  map->Insert(std::move(key), std::move(value));
}

// ---- YAML (yaml-cpp) ----

constexpr char kYamlTagPrefix[] = "tag:yaml.org,2002:";

int YamlLine(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

StorageNode FromYaml(const YAML::Node& node, int depth, Budget* budget) {
  const int line = YamlLine(node.Mark());
  budget->Enter(depth, line);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return StorageNode();
    case YAML::NodeType::Scalar:
      // yaml-cpp tags plain scalars "?" and quoted ones "!".
      return ScalarNode(node.Scalar(), node.Tag() != "?", line);
    case YAML::NodeType::Sequence: {
      StorageNode seq = StorageNode::Seq(line);
      for (const YAML::Node& element : node) seq.Append(FromYaml(element, depth + 1, budget));
      return seq;
    }
    case YAML::NodeType::Map: {
      StorageNode map = StorageNode::Map(line);
      const std::string& tag = node.Tag();
      if (tag.rfind(kYamlTagPrefix, 0) == 0) map.set_tag(tag.substr(sizeof(kYamlTagPrefix) - 1));
      for (const auto& entry : node) {
        const int key_line = YamlLine(entry.first.Mark());
        if (entry.first.IsNull()) Fail(budget->path, key_line, "syntax error: a key is empty");
        if (!entry.first.IsScalar()) {
          Fail(budget->path, key_line, "syntax error: a key must be a plain name");
        }
        InsertUnique(&map, entry.first.Scalar(), FromYaml(entry.second, depth + 1, budget), *budget,
                     key_line);
      }
      return map;
    }
  }
  return StorageNode();
}

StorageNode ParseYaml(std::string text, Budget* budget) {
  // OpenCV writes "%YAML:1.0", which is not a YAML 1.2 directive: keep the
  // line as a comment so line numbers stay.
  const size_t directive = text.find("%YAML");
  if (directive != std::string::npos) text[directive] = '#';
  try {
    const YAML::Node root = YAML::Load(text);
    return FromYaml(root, 0, budget);
  } catch (const YAML::Exception& e) {
    Fail(budget->path, YamlLine(e.mark), "syntax error: " + e.msg);
  }
}

// ---- XML (pugixml) ----

// OpenCV writes a list of scalars as whitespace-separated text, strings with
// spaces in double quotes.
std::vector<std::pair<std::string, bool>> SplitXmlTokens(std::string_view text, const Budget& budget,
                                                         int line) {
  std::vector<std::pair<std::string, bool>> tokens;
  size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    if (text[i] == '"') {
      const size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) {
        Fail(budget.path, line, "syntax error: a string opened with \" is not closed");
      }
      tokens.emplace_back(std::string(text.substr(i + 1, close - i - 1)), true);
      i = close + 1;
      continue;
    }
    size_t end = i;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    tokens.emplace_back(std::string(text.substr(i, end - i)), false);
    i = end;
  }
  return tokens;
}

StorageNode FromXml(const pugi::xml_node& element, int depth, const LineIndex& lines,
                    Budget* budget) {
  const int line = lines.LineOf(static_cast<size_t>(std::max<ptrdiff_t>(0, element.offset_debug())));
  budget->Enter(depth, line);
  std::string text;
  bool has_elements = false;
  bool has_sequence_elements = false;
  bool has_named_elements = false;
  for (const pugi::xml_node& child : element.children()) {
    if (child.type() == pugi::node_element) {
      has_elements = true;
      (std::string_view(child.name()) == "_" ? has_sequence_elements : has_named_elements) = true;
    } else if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      text += child.value();
    }
  }
  const std::string type_id = element.attribute("type_id").value();
  if (has_elements) {
    if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
      Fail(budget->path, line,
           std::string("syntax error: <") + element.name() + "> mixes text and elements");
    }
    if (has_sequence_elements && has_named_elements) {
      Fail(budget->path, line,
           std::string("syntax error: <") + element.name() +
               "> mixes list items <_> and named keys");
    }
    if (has_sequence_elements) {
      StorageNode seq = StorageNode::Seq(line);
      for (const pugi::xml_node& child : element.children("_")) {
        seq.Append(FromXml(child, depth + 1, lines, budget));
      }
      return seq;
    }
    StorageNode map = StorageNode::Map(line);
    if (!type_id.empty()) map.set_tag(type_id);
    for (const pugi::xml_node& child : element.children()) {
      if (child.type() != pugi::node_element) continue;
      const int child_line =
          lines.LineOf(static_cast<size_t>(std::max<ptrdiff_t>(0, child.offset_debug())));
      InsertUnique(&map, child.name(), FromXml(child, depth + 1, lines, budget), *budget,
                   child_line);
    }
    return map;
  }
  const auto tokens = SplitXmlTokens(text, *budget, line);
  if (tokens.size() == 1) return ScalarNode(tokens[0].first, tokens[0].second, line);
  StorageNode seq = StorageNode::Seq(line);
  for (const auto& [token, quoted] : tokens) {
    budget->Enter(depth + 1, line);
    seq.Append(ScalarNode(token, quoted, line));
  }
  return seq;
}

StorageNode ParseXml(const std::string& text, Budget* budget) {
  pugi::xml_document document;
  const pugi::xml_parse_result result =
      document.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  const LineIndex lines(text);
  if (!result) {
    Fail(budget->path, lines.LineOf(static_cast<size_t>(std::max<ptrdiff_t>(0, result.offset))),
         std::string("syntax error: ") + result.description());
  }
  const pugi::xml_node root = document.document_element();
  if (std::string_view(root.name()) != "opencv_storage") {
    Fail(budget->path,
         lines.LineOf(static_cast<size_t>(std::max<ptrdiff_t>(0, root.offset_debug()))),
         std::string("expected the root element <opencv_storage>, found <") + root.name() + ">");
  }
  StorageNode top = FromXml(root, 0, lines, budget);
  // An empty <opencv_storage/> is an empty map.
  if (top.IsSeq() && top.size() == 0) return StorageNode::Map(top.line());
  return top;
}

// ---- JSON (nlohmann-json) ----

using OrderedJson = nlohmann::ordered_json;

StorageNode FromJson(const OrderedJson& value, int depth, Budget* budget) {
  budget->Enter(depth, 0);
  switch (value.type()) {
    case OrderedJson::value_t::null:
    case OrderedJson::value_t::discarded:
      return StorageNode();
    case OrderedJson::value_t::boolean:
      return StorageNode::String(value.get<bool>() ? "true" : "false", 0);
    case OrderedJson::value_t::number_integer:
      return StorageNode::Int(value.get<int64_t>(), 0);
    case OrderedJson::value_t::number_unsigned: {
      const uint64_t number = value.get<uint64_t>();
      if (number <= static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
        return StorageNode::Int(static_cast<int64_t>(number), 0);
      }
      return StorageNode::Real(static_cast<double>(number), 0);
    }
    case OrderedJson::value_t::number_float:
      return StorageNode::Real(value.get<double>(), 0);
    case OrderedJson::value_t::string:
      return StorageNode::String(value.get<std::string>(), 0);
    case OrderedJson::value_t::binary:
      Fail(budget->path, 0, "syntax error: binary values are not supported");
    case OrderedJson::value_t::array: {
      StorageNode seq = StorageNode::Seq(0);
      for (const OrderedJson& element : value) seq.Append(FromJson(element, depth + 1, budget));
      return seq;
    }
    case OrderedJson::value_t::object: {
      StorageNode map = StorageNode::Map(0);
      for (const auto& [key, member] : value.items()) {
        // OpenCV marks matrices with a type_id member.
        if (key == "type_id" && member.is_string()) {
          map.set_tag(member.get<std::string>());
          continue;
        }
        InsertUnique(&map, key, FromJson(member, depth + 1, budget), *budget, 0);
      }
      return map;
    }
  }
  return StorageNode();
}

StorageNode ParseJson(const std::string& text, Budget* budget) {
  OrderedJson document;
  try {
    document = OrderedJson::parse(text);
  } catch (const OrderedJson::out_of_range& e) {
    // A number beyond double (found by rig_fuzzer): nlohmann gives no position.
    std::string reason = e.what();
    const size_t bracket = reason.find("] ");
    if (bracket != std::string::npos) reason = reason.substr(bracket + 2);
    Fail(budget->path, 0, "syntax error: " + reason);
  } catch (const OrderedJson::parse_error& e) {
    // Keep nlohmann's reason, drop its "[json.exception...] ... column N: " prefix.
    std::string reason = e.what();
    const size_t column = reason.find("column ");
    const size_t colon = column == std::string::npos ? std::string::npos : reason.find(": ", column);
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    const LineIndex lines(text);
    Fail(budget->path, lines.LineOf(e.byte > 0 ? e.byte - 1 : 0), "syntax error: " + reason);
  }
  return FromJson(document, 0, budget);
}

std::string ReadWholeFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw Error(ErrorCode::kFileNotFound, "is a directory, expected a calibration file",
                ErrorLocation{path, 0, ""});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(ErrorCode::kFileNotFound, "cannot open the file", ErrorLocation{path, 0, ""});
  }
  std::string text;
  std::array<char, 1 << 16> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<size_t>(in.gcount()));
    if (static_cast<int64_t>(text.size()) > kMaxStorageFileBytes) {
      Fail(path, 0,
           "larger than " + std::to_string(kMaxStorageFileBytes >> 20) +
               " MB: not a calibration file");
    }
  }
  if (in.bad()) {
    throw Error(ErrorCode::kIo, "reading the file failed", ErrorLocation{path, 0, ""});
  }
  return text;
}

}  // namespace

StorageNode StorageNode::Int(int64_t value, int line) {
  StorageNode node;
  node.kind_ = Kind::kInt;
  node.int_ = value;
  node.line_ = line;
  return node;
}

StorageNode StorageNode::Real(double value, int line) {
  StorageNode node;
  node.kind_ = Kind::kReal;
  node.real_ = value;
  node.line_ = line;
  return node;
}

StorageNode StorageNode::String(std::string value, int line) {
  StorageNode node;
  node.kind_ = Kind::kString;
  node.string_ = std::move(value);
  node.line_ = line;
  return node;
}

StorageNode StorageNode::Seq(int line) {
  StorageNode node;
  node.kind_ = Kind::kSeq;
  node.line_ = line;
  return node;
}

StorageNode StorageNode::Map(int line) {
  StorageNode node;
  node.kind_ = Kind::kMap;
  node.line_ = line;
  return node;
}

const StorageNode& StorageNode::operator[](size_t index) const {
  if (kind_ != Kind::kSeq || index >= children_.size()) return NoneNode();
  return children_[index];
}

const StorageNode& StorageNode::operator[](const std::string& key) const {
  if (kind_ != Kind::kMap) return NoneNode();
  const auto found = std::find(keys_.begin(), keys_.end(), key);
  if (found == keys_.end()) return NoneNode();
  return children_[static_cast<size_t>(found - keys_.begin())];
}

StorageNode& StorageNode::Append(StorageNode child) {
  children_.push_back(std::move(child));
  return children_.back();
}

void StorageNode::Insert(std::string key, StorageNode value) {
  if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) return;
  keys_.push_back(std::move(key));
  children_.push_back(std::move(value));
}

const char* StorageNode::KindName() const {
  switch (kind_) {
    case Kind::kNone:
      return "nothing";
    case Kind::kInt:
      return "an integer";
    case Kind::kReal:
      return "a number";
    case Kind::kString:
      return "a string";
    case Kind::kSeq:
      return "a list";
    case Kind::kMap:
      return "a map";
  }
  return "an unknown value";
}

StorageNode ParseStorageText(const std::string& text, const std::string& path) {
  if (text.empty()) Fail(path, 0, "the file is empty");
  // A calibration file is text; a NUL byte means a binary file given by mistake.
  const size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    Fail(path, LineIndex(text).LineOf(nul),
         "binary data (a NUL byte): expected a text file (YAML, XML or JSON)");
  }
  size_t start = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) start = 3;  // UTF-8 byte order mark
  start = text.find_first_not_of(" \t\r\n", start);
  if (start == std::string::npos) Fail(path, 0, "the file holds only blank space");
  Budget budget;
  budget.path = path;
  // Without aliases a document has at most about one value per byte.
  budget.nodes_left = 2 * text.size() + 16;
  StorageNode root;
  if (text.compare(start, 5, "%YAML") == 0) {
    root = ParseYaml(text, &budget);
  } else if (text[start] == '<') {
    root = ParseXml(text, &budget);
  } else if (text[start] == '{') {
    root = ParseJson(text, &budget);
  } else {
    Fail(path, 0,
         "not an OpenCV FileStorage file: YAML must start with \"%YAML:1.0\", XML with "
         "\"<?xml\", JSON with \"{\"");
  }
  if (!root.IsMap()) {
    Fail(path, root.line(),
         std::string("expected a map of keys at the top level, found ") + root.KindName());
  }
  return root;
}

StorageNode ReadStorageFile(const std::string& path) {
  return ParseStorageText(ReadWholeFile(path), path);
}

}  // namespace swarmtrack
